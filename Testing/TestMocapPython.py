"""The wrapped mocap package from the build tree, driven as a user scripts a pipeline."""
import os
import sys

import mocap
from checks import check, finish
from vtkmodules.vtkCommonCore import vtkCommand

data = sys.argv[1]

reader = mocap.vtkMocapReader()
reader.SetFileName(os.path.join(data, "cmu-amc", "amc", "07_01-walk.amc"))
reader.Update()
sequence = reader.GetOutput()
names = sequence.GetFieldData().GetAbstractArray("JointNames")
check(sequence.GetNumberOfPoints() == 31 * 316, "07_01 AMC: 31 joints x 316 frames")
check(names.GetValue(0) == "root", "joint 0 is the ASF root")
check(sequence.GetFieldData().GetArray("FrameRate").GetValue(0) == 120.0, "AMC default rate")
# fkref/cmu_amc_07_01.csv, AMC frame 1 (frame 0 here): root at (8.87208, 15.7511, -31.7081).
x, y, z = sequence.GetPoint(0)
check(abs(x - 8.87208) < 1e-9 and abs(y - 15.7511) < 1e-9 and abs(z + 31.7081) < 1e-9,
      "root position of frame 0 matches fkref")

# A missing skeleton is one clear error, reported through VTK's error event.
errors = []
broken = mocap.vtkMocapReader()
broken.SetFileName(os.path.join(data, "cmu-amc", "amc", "49_08_cartwheel.amc"))
broken.GetExecutive().AddObserver(vtkCommand.ErrorEvent, lambda o, e: errors.append(e))
broken.AddObserver(vtkCommand.ErrorEvent, lambda o, e: errors.append(e))
broken.Update()
check(len(errors) >= 1, "a missing ASF raises an error event")
check(broken.GetErrorCode() != 0, "a missing ASF sets the error code")

# ...and the same file loads once a CMU skeleton is given explicitly.
broken.SetSkeletonFileName(os.path.join(data, "cmu-amc", "asf", "07-walk.asf"))
broken.Update()
check(broken.GetOutput().GetNumberOfPoints() > 0, "49_08 loads with an explicit CMU ASF")

# Input limits are reader properties: below the skeleton's 31 joints the file is refused.
errors.clear()
broken.SetMaximumJoints(20)
broken.Update()
check(broken.GetMaximumJoints() == 20 and broken.GetErrorCode() != 0, "a joint limit refuses the file")
broken.SetMaximumJoints(31)
broken.Update()
check(broken.GetOutput().GetNumberOfPoints() > 0, "the file loads within the limit")
# AMC files are read at 120 Hz: a frame-rate limit below that refuses them.
broken.SetMaximumFrameRate(60)
broken.Update()
check(broken.GetMaximumFrameRate() == 60 and broken.GetErrorCode() != 0, "a rate limit refuses the file")
broken.SetMaximumFrameRate(10000)
broken.Update()
check(broken.GetOutput().GetNumberOfPoints() > 0 and broken.GetMaximumExpansion() == 32,
      "the file loads within the rate limit")
# The scene reader's time limit has the command line's default and range (--max-scene-seconds).
check(broken.GetMaximumSceneSeconds() == 600, "scenes get 600 s by default")
# Out of range, a limit is refused when the file is read, as the command line refuses it (it was
# clamped to another value in silence).
for name, value, words in (("MaximumSceneSeconds", -5, "MaximumSceneSeconds: expected 0.01 to 86400, found -5"),
                           ("MaximumJoints", 0, "MaximumJoints: expected 1 to 1000000, found 0"),
                           ("MaximumFileMiB", -1, "MaximumFileMiB: expected 1 to 1048576, found -1")):
    limited = mocap.vtkMocapReader()
    limited.SetFileName(os.path.join(data, "cmu-bvh", "07", "07_01.bvh"))
    getattr(limited, "Set" + name)(value)
    try:
        mocap.update(limited)
        check(False, name + " %g refused" % value)
    except mocap.MocapError as error:
        check(words in str(error), name + ": " + str(error))

# A pipeline as in ParaView: reader -> features -> segmentation.
features = mocap.vtkMocapFeatureFilter()
features.SetInputConnection(reader.GetOutputPort())
features.SetFeatureNames("B.footRightBackRelLegLeft,B.footLeftBackRelLegRight")
segmentation = mocap.vtkMocapSegmentationFilter()
segmentation.SetInputConnection(features.GetOutputPort())
segmentation.Update()
segments = segmentation.GetSegmentTable()
check(features.GetFrameTable().GetNumberOfRows() == 316, "one feature row per frame")
check(segments.GetNumberOfRows() >= 5, "walking alternates the feet: several segments")
codes = [segments.GetValueByName(row, "FeatureCode").ToInt()
         for row in range(segments.GetNumberOfRows())]
check(3 not in codes, "never both feet behind the other leg")
check(segmentation.GetOutput().GetNumberOfLines() == 31 * segments.GetNumberOfRows(),
      "one polyline per joint and segment")

# Set C (travel in the body's frame) through the same filter: a walk back travels backwards.
back = mocap.compute_features(
    mocap.read(os.path.join(data, "bandai-ds1", "data", "dataset-1_walk-back_normal_001.bvh")),
    FeatureNames="C.travelForward,C.travelBackward")
back_table = back.GetFrameTable()
backwards = sum(back_table.GetValueByName(row, "C.travelBackward").ToInt()
                for row in range(back_table.GetNumberOfRows()))
check(backwards == back_table.GetNumberOfRows(), "C.travelBackward in every frame of a walk back")

# 64 features: the codes are 64-bit integers, exact past a double's 53 bits; the segments are
# the runs of the per-frame bits, summed here from the table's 0/1 columns.
wide = mocap.vtkMocapFeatureFilter()
wide.SetInputConnection(reader.GetOutputPort())
wide.SetFeatureSet("A")
wide.Update()
ids = [wide.GetFrameTable().GetColumnName(c) for c in range(2, wide.GetFrameTable().GetNumberOfColumns() - 1)]
wide.SetFeatureSet("B")
wide.Update()
ids += [wide.GetFrameTable().GetColumnName(c) for c in range(2, wide.GetFrameTable().GetNumberOfColumns() - 1)]
wide.SetFeatureSet("A")  # for names without a set; these have theirs
wide.SetFeatureNames(",".join(ids[:64]))
wide_segments = mocap.vtkMocapSegmentationFilter()
wide_segments.SetInputConnection(wide.GetOutputPort())
wide_segments.Update()
table = wide.GetFrameTable()
frame_codes = [sum(int(table.GetValueByName(t, name).ToInt()) << i for i, name in enumerate(ids[:64]))
               for t in range(table.GetNumberOfRows())]
runs = [c for t, c in enumerate(frame_codes) if t == 0 or c != frame_codes[t - 1]]
check(any(c > 2 ** 53 for c in frame_codes), "64 features: codes past 2^53")
check(wide.GetOutput().GetPointData().GetArray("FeatureCode").GetClassName() == "vtkTypeUInt64Array",
      "64 features: an integer code array")
stored = wide_segments.GetSegmentTable()
check([stored.GetValueByName(r, "FeatureCode").ToTypeUInt64() for r in range(stored.GetNumberOfRows())] == runs,
      "64 features: the segments are the runs of the bits, codes exact")

# Time steps, as a ParaView animation asks for them: one per frame, a pose per time.
from vtkmodules.vtkCommonExecutionModel import vtkStreamingDemandDrivenPipeline as sddp
timed = mocap.vtkMocapReader()
timed.SetFileName(os.path.join(data, "cmu-amc", "amc", "07_01-walk.amc"))
timed.UpdateInformation()
out_info = timed.GetOutputInformation(0)
steps = [out_info.Get(sddp.TIME_STEPS(), k) for k in range(out_info.Length(sddp.TIME_STEPS()))]
check(len(steps) == 316 and steps[120] == 1.0, "a time step per frame at 120 Hz")
out_info.Set(sddp.UPDATE_TIME_STEP(), steps[120])
timed.Update()
pose = timed.GetOutput()
check(pose.GetNumberOfPoints() == 31 and pose.GetNumberOfLines() == 30, "the pose of frame 120: joints, bones")
check(pose.GetPoint(0) == sequence.GetPoint(120 * 31), "the root where the sequence has it")
timed_features = mocap.vtkMocapFeatureFilter()
timed_features.SetInputConnection(timed.GetOutputPort())
timed_features.SetFeatureNames("B.footRightBackRelLegLeft,B.footLeftBackRelLegRight")
timed_features.UpdateTimeStep(steps[200])
whole_codes = features.GetOutput().GetPointData().GetArray("FeatureCode")
check(timed_features.GetOutput().GetNumberOfPoints() == 31 and
      timed_features.GetOutput().GetPointData().GetArray("FeatureCode").GetValue(0) == whole_codes.GetValue(200 * 31),
      "features at a time: the whole walk's at that frame")
timed.WholeSequenceOn()
timed.UpdateTimeStep(steps[200])
check(timed.GetOutput().GetNumberOfPoints() == 31 * 316, "WholeSequence: every frame at any time")

# Query by example from Python: index two walks, query with a stretch of 07_01.
index = mocap.vtkMocapIndex()
check(index.AddPath(os.path.join(data, "cmu-amc", "amc")) == 1, "index the CMU AMC folder")
check(index.GetNumberOfDocuments() == 14, "14 CMU AMC files have their ASF")
query = mocap.vtkMocapQueryFilter()
query.SetInputConnection(reader.GetOutputPort())
query.SetIndex(index)
query.SetFirstFrame(30)
query.SetLastFrame(200)
query.SetFeatures("A.footRightBack,A.footLeftBack")
query.SetTop(5)
query.Update()
hits = query.GetOutput()
check(hits.GetNumberOfRows() == 5, "five hits")
documents = [hits.GetValueByName(row, "Document").ToString() for row in range(hits.GetNumberOfRows())]
check(all("07_" in document for document in documents), "the hits are subject 07's walks")
# ...and their frames as skeleton sequences, read as indexed (the data module's reading).
hit_sequences = mocap.vtkMocapHitSequences()
hit_sequences.SetInputConnection(query.GetOutputPort())
hit_sequences.SetIndex(index)
hit_sequences.Update()
blocks = hit_sequences.GetOutput()
first_hit = blocks.GetBlock(0)
check(blocks.GetNumberOfBlocks() == 5 and first_hit.GetNumberOfPoints() ==
      31 * (hits.GetValueByName(0, "EndFrame").ToInt() - hits.GetValueByName(0, "StartFrame").ToInt() + 1),
      "a skeleton sequence per hit, of the hit's frames")

# Further examples of the class on input 1 guide the automatic choice, cropped per example:
# another walk of the actor agrees with the feet the first walk alone chooses.
def matched_features(table):
    return table.GetFieldData().GetAbstractArray("MatchedFeatures").GetValue(0)


query.SetFeatures(None)
query.SetSearches(1)
query.Update()
alone = matched_features(query.GetOutput())
check(alone.startswith("A.foot"), "one walk chooses the feet: " + alone)
another = mocap.vtkMocapReader()
another.SetFileName(os.path.join(data, "cmu-amc", "amc", "07_02-walk.amc"))
query.AddMoreExampleConnection(another.GetOutputPort())
query.SetMoreExampleFrames(0, 30, 200)
query.Update()
check(query.GetNumberOfInputConnections(1) == 1, "one further example")
check(query.GetMoreExampleFirstFrame(0) == 30 and query.GetMoreExampleLastFrame(0) == 200,
      "its frames")
chosen = matched_features(query.GetOutput())
check(chosen == alone, "two walks agree with the first: " + chosen)
check(query.GetOutput().GetNumberOfRows() == 5, "five hits from two examples")

# A motion template of two walks: image data of columns x features, drawn as a heat map, saved
# and read back.
import tempfile
walks = mocap.vtkMocapTemplateFilter()
walks.AddInputConnection(reader.GetOutputPort())
walks.AddInputConnection(another.GetOutputPort())
walks.SetLabel("walk")
walks.Update()
learnt = walks.GetOutput()
columns, features_count, _ = learnt.GetDimensions()
check(features_count == 79, "a template row per feature of sets A, B and C")
check(columns > 10, "a template column per 0.1 s: %d" % columns)
check(learnt.GetPointData().GetArray("Value") is not None and
      learnt.GetPointData().GetArray("Reliable") is not None, "values and their reliability")
check(learnt.GetFieldData().GetAbstractArray("Label").GetValue(0) == "walk", "the label")
heat = mocap.vtkMocapTemplateHeatMap()
heat.SetInputConnection(walks.GetOutputPort())
heat.SetCellSize(3)
heat.Update()
check(heat.GetOutput().GetDimensions() == (3 * columns, 3 * 79, 1), "a 3 px square per cell")
saved = os.path.join(tempfile.mkdtemp(), "walk.mocaptpl")
check(walks.SaveTemplate(saved) == 1, "the template saved")
read = mocap.vtkMocapTemplateFilter()
read.SetFileName(saved)
read.Update()
check(read.GetOutput().GetDimensions() == learnt.GetDimensions(), "read back alike")

# The precision/recall plot renders a table of curves offscreen (run under xvfb-run).
from vtkmodules.vtkCommonCore import vtkDoubleArray
from vtkmodules.vtkCommonDataModel import vtkPolyData, vtkTable
curves = vtkTable()
for name, values in (("Recall", [level / 10 for level in range(11)]),
                     ("overall", [0.9 - 0.8 * level / 10 for level in range(11)])):
    column = vtkDoubleArray()
    column.SetName(name)
    for value in values:
        column.InsertNextValue(value)
    curves.AddColumn(column)
plot = mocap.vtkMocapPrecisionRecallPlot()
plot.SetInputData(curves)
plot.SetWidth(320)
plot.SetHeight(240)
plot.Update()
check(plot.GetOutput().GetDimensions() == (320, 240, 1), "a 320 x 240 precision/recall image")

# Vector graphics beside the pixels: the same chart as SVG, its text as text.
vector_path = os.path.join(tempfile.mkdtemp(), "curves.svg")
plot.SetVectorFileName(vector_path)
plot.Update()
with open(vector_path) as svg:
    svg_text = svg.read()
check(svg_text.startswith("<?xml") and ">recall</text>" in svg_text, "the chart as SVG with its text")
check(mocap.vtkMocapRenderedImage.IsVectorFileName("a.pdf") and
      not mocap.vtkMocapRenderedImage.IsVectorFileName("a.png"), "vector file names by extension")

# The viewer, driven through its interactor as a user would: space plays, ticks advance.
viewer = mocap.vtkMocapMotionViewer()
walk = vtkPolyData()
walk.ShallowCopy(features.GetOutput())
check(viewer.AddSequence(walk, "walk") == 0, "a sequence to view")
viewer.SetSize(480, 320)
check(viewer.Initialize(True), "the viewer's window, offscreen")
interactor = viewer.GetInteractor()
interactor.SetKeySym("space")
interactor.InvokeEvent("KeyPressEvent")
for _ in range(5):
    interactor.InvokeEvent("TimerEvent")
check(viewer.GetPlaying() and viewer.GetCurrentFrame() > 0, "playing: %d" % viewer.GetCurrentFrame())
check(viewer.PressKey("End") and viewer.GetCurrentFrame() == viewer.GetNumberOfFrames() - 1,
      "End: the last frame")
check(not viewer.PressKey("w"), "other keys are the camera's")

# Issue 31, finding 9: the conveniences raise when anything upstream failed (they returned empty
# tables), a failed read keeps no earlier file's points, and the filters refuse the values the
# command line refuses, in the same words but for the property's name.
def raises(call, words):
    try:
        call()
    except mocap.MocapError as error:
        return words in str(error)
    return False


failing = mocap.vtkMocapReader()
failing.SetFileName(os.path.join(data, "cmu-amc", "amc", "07_01-walk.amc"))
failing.Update()
check(failing.GetOutput().GetNumberOfPoints() == 31 * 316, "a first file read")
failing.SetFileName(os.path.join(data, "missing.bvh"))
upstream = mocap.vtkMocapFeatureFilter()
upstream.SetInputConnection(failing.GetOutputPort())
upstream.SetFeatureNames("A.footRightBack")
check(raises(lambda: mocap.segment(upstream), "missing.bvh: cannot open: no such file"),
      "mocap.segment raises the reader's error")
check(failing.GetOutput().GetNumberOfPoints() == 0, "the failed read keeps no earlier points")
check(raises(lambda: mocap.query(index, failing, Features="A.footRightBack"),
             "missing.bvh: cannot open"), "mocap.query raises the reader's error")
walk_path = os.path.join(data, "cmu-bvh", "07", "07_01.bvh")
for rate in (-5, float("nan")):
    check(raises(lambda: mocap.read(walk_path, FrameRate=rate),
                 "FrameRate: expected 0 to 1000000, found"),
          "FrameRate %g refused, as --frame-rate is" % rate)
for name, value, words in (("Top", -1, "Top: expected 0 to 1000000, found -1"),
                           ("Mismatches", 10 ** 6, "Mismatches: expected 0 to 1000, found 1000000"),
                           ("LengthPenalty", float("nan"), "LengthPenalty: expected 0 to 1, found nan")):
    check(raises(lambda: mocap.query(index, reader, Features="A.footRightBack", **{name: value}),
                 words), name + " refused as the command line refuses it")

# The gallery's columns had a range of 1 to 16 in the filter and 1 to 64 in `mocap gallery`
# (which then laid out another grid than it had sized): one range now, refused outside.
gallery = mocap.vtkMocapHitGallery()
gallery.SetInputConnection(query.GetOutputPort())
gallery.SetIndex(index)
for name, value in (("Columns", 0), ("Columns", 65), ("PosesPerHit", 0)):
    getattr(gallery, "Set" + name)(value)
    check(raises(lambda: mocap.update(gallery), "%s: expected 1 to 64, found %d" % (name, value)),
          "gallery %s %d refused" % (name, value))
    getattr(gallery, "Set" + name)(1)

print(reader)
print(features)
print(query)
print(walks)
print(heat)
finish()
