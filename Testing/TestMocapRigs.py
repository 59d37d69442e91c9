"""Mixed rigs from Python: an index over HDM05 ASF/AMC, CMU BVH, Bandai and the rigs folder (its
glTF skin included) keeps each document's roles; readers given the index reuse them; a query
finds hits on several rigs and the gallery renders them."""
import os
import sys
import tempfile

import mocap
from checks import check, finish

data = sys.argv[1]


rigs = os.path.join(data, "rigs")
poser = os.path.join(rigs, "poser_sl_musclebeach.bvh")

# A role map for the Poser files only: their head top is the head joint, not the hair's tip.
folder = tempfile.mkdtemp()
role_map = os.path.join(folder, "rigs.roles")
with open(role_map, "w") as out:
    out.write("# Poser's hair is not the top of the head\n[poser_*.bvh]\nheadtop head\n")

index = mocap.vtkMocapIndex()
index.SetRoleMapFileName(role_map)
for path in (rigs, os.path.join(data, "hdm05", "kickLFront1Reps"), os.path.join(data, "bandai-ds1"),
             os.path.join(data, "cmu-bvh")):
    check(index.AddPath(path) == 1, "index " + path)
    check(index.GetNumberOfSkippedFiles() == 0, "nothing skipped in " + path)


def document(name):
    for d in range(index.GetNumberOfDocuments()):
        if index.GetDocumentPath(d).endswith(name):
            return d
    return -1


d = document("poser_sl_musclebeach.bvh")
check(d >= 0, "the Poser file is a document")
check(index.GetDocumentRoleConvention(d) == "role-map", "its roles come from the role map")
check(index.GetDocumentRoleJoint(d, "headtop") == "head", "the map's head top")
check(index.GetDocumentRoleJoint(d, "lknee") == "lShin", "the other roles inferred by name")
cesium = document("gltf_cesium_man.glb")
check(index.GetDocumentRoleConvention(cesium) == "inferred (topology)", "CesiumMan by topology")
check(index.GetDocumentRoleConvention(document("07_01.bvh")) == "cmu-bvh", "CMU's convention")

# A reader given the index reads a document with the roles it was indexed with, without the map.
reader = mocap.vtkMocapReader()
reader.SetFileName(poser)
reader.SetIndex(index)
reader.Update()
check(reader.GetRoleConvention() == "role-map", "the reader reuses the stored roles")
check("stored in the index" in reader.GetRoleRule("headtop"), reader.GetRoleRule("headtop"))
alone = mocap.vtkMocapReader()
alone.SetFileName(poser)
alone.Update()
check(alone.GetRoleConvention() == "inferred (names)", "without the index, roles by name")
check(alone.GetRoleRule("lknee") == "named as a knee, side by name", alone.GetRoleRule("lknee"))

# The Mixamo walk finds walks of Bandai's and CMU's rigs besides itself, and renders them.
example = mocap.vtkMocapReader()
example.SetFileName(os.path.join(rigs, "mixamo_freebvh.bvh"))
example.SetIndex(index)
query = mocap.vtkMocapQueryFilter()
query.SetInputConnection(example.GetOutputPort())
query.SetIndex(index)
query.SetMinimumRelevance(0)  # the best six, likely relevant or not
query.SetTop(6)
query.Update()
hits = query.GetOutput()
folders = {os.path.basename(os.path.dirname(hits.GetValueByName(row, "Document").ToString()))
           for row in range(hits.GetNumberOfRows())}
check(hits.GetNumberOfRows() == 6, "six hits")
check({"rigs", "data"} <= folders and any(f.isdigit() for f in folders),
      "hits from the rigs folder, Bandai (data/) and CMU (07/, 09/, ...): " + str(folders))
gallery = mocap.vtkMocapHitGallery()
gallery.SetInputConnection(0, query.GetOutputPort())
gallery.SetInputConnection(1, example.GetOutputPort())
gallery.SetIndex(index)
gallery.SetMaximumHits(6)
gallery.Update()
width, height, _ = gallery.GetOutput().GetDimensions()
check(width > 0 and height > 6 * 100, "a gallery of the example and six hits")

print(index)
print(reader)
finish()
