"""mocap.numpy and the raising conveniences, on real recordings, as a user scripts them."""
import os
import sys

import numpy as np

import mocap
import mocap.numpy as mnp
from checks import check, finish

data = sys.argv[1]
walk_path = os.path.join(data, "cmu-amc", "amc", "07_01-walk.amc")

# Positions: (frames, joints, 3), a view of the points, the values the reader computed.
reader = mocap.vtkMocapReader()
reader.SetFileName(walk_path)
walk = mocap.update(reader).GetOutput()
xyz = mnp.positions(reader)
check(xyz.shape == (316, 31, 3), "07_01: 316 frames x 31 joints x 3")
check(tuple(xyz[120, 5]) == walk.GetPoint(120 * 31 + 5), "frame 120, joint 5 as VTK holds it")
walk.GetPoints().SetPoint(7, 1.5, 2.5, 3.5)
check(tuple(xyz[0, 7]) == (1.5, 2.5, 3.5), "a view of VTK's points, not a copy")
check(mnp.joint_names(walk)[0] == "root", "joint names in point order")
check(mnp.positions(mocap.read(walk_path)).shape == (316, 31, 3), "mocap.read, then positions")

# Features as (frames, n) booleans, codes exact past 2^53, segments as the runs of the codes.
ids = ["B.footRightBackRelLegLeft", "B.footLeftBackRelLegRight"]
featured = mocap.compute_features(reader, FeatureNames=",".join(ids))
bits, names = mnp.features(featured)
check(names == ids and bits.shape == (316, 2) and bits.dtype == bool, "features: (frames, n) bool")
frames = featured.GetFrameTable()
check(all(bits[t, 1] == bool(frames.GetValueByName(t, ids[1]).ToInt()) for t in range(316)),
      "the bits are the frame table's")
check(not np.any(bits[:, 0] & bits[:, 1]), "never both feet behind the other leg")
codes = mnp.codes(featured)
check(codes.dtype == np.uint64 and np.array_equal(codes, bits[:, 0] + 2 * bits[:, 1].astype(np.uint64)),
      "codes: the sum of 2^i b_i")
segmentation = mocap.segment(featured)
segments = mnp.segments(segmentation)
starts = np.flatnonzero(np.r_[True, codes[1:] != codes[:-1]])
check(np.array_equal(segments["StartFrame"], starts) and np.array_equal(segments["FeatureCode"], codes[starts]),
      "segments: the runs of the codes")

wide = mocap.compute_features(reader, FeatureSet="A")
a_ids = mnp.features(wide)[1]
wide = mocap.compute_features(reader, FeatureSet="B")
many = (a_ids + mnp.features(wide)[1])[:64]
wide = mocap.compute_features(reader, FeatureNames=",".join(many))
wide_bits, _ = mnp.features(wide)
wide_codes = mnp.codes(wide)
check(wide_codes.max() > 2 ** 53, "64 features: codes past 2^53")
check(np.array_equal(wide_codes, (wide_bits.astype(np.uint64) << np.arange(64, dtype=np.uint64)).sum(axis=1)),
      "64 features: codes exact")

# Hits of a query as arrays.
index = mocap.vtkMocapIndex()
index.AddPath(os.path.join(data, "cmu-amc", "amc"))
search = mocap.query(index, reader, FirstFrame=30, LastFrame=200,
                     Features="A.footRightBack,A.footLeftBack", Top=5)
found = mnp.hits(search)
check(len(found["Document"]) == 5 and all("07_" in d for d in found["Document"]), "hits: documents as str")
check(np.all(found["EndFrame"] > found["StartFrame"]) and np.all(np.diff(found["Rank"]) == 1),
      "hits: frames and ranks as arrays")

# Failures raise MocapError with the core's message: no ASF, a missing file, a bad feature.
def raised(call):
    try:
        call()
    except mocap.MocapError as error:
        return str(error)
    return None

cartwheel = os.path.join(data, "cmu-amc", "amc", "49_08_cartwheel.amc")
message = raised(lambda: mocap.read(cartwheel))
check(message is not None and message.startswith(cartwheel + ": expected a skeleton (ASF)"),
      "no ASF: the core's message, naming the file: " + str(message))
message = raised(lambda: mocap.read(os.path.join(data, "no-such.bvh")))
check(message is not None and "no-such.bvh" in message and "no such file" in message,
      "a missing file: " + str(message))
message = raised(lambda: mocap.compute_features(reader, FeatureNames="A.kneeRightBent"))
check(message is not None and "found 'A.kneeRightBent'" in message, "an unknown feature: " + str(message))
check(mnp.positions(mocap.read(cartwheel, SkeletonFileName=os.path.join(data, "cmu-amc", "asf", "07-walk.asf"))).shape[1] == 31,
      "properties by name: the ASF given")
try:
    mocap.read(walk_path, SkeletonFile="x.asf")
    check(False, "an unknown property raises")
except AttributeError as error:
    check("SkeletonFile" in str(error), "an unknown property is named")
finish()
