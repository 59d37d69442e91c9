"""Index a folder -> query by example -> gallery of the hits -> PNG.

    PYTHONPATH=build/lib/python3/dist-packages xvfb-run -a /usr/bin/python3 \
        Documentation/Examples/query_gallery.py ../shared/data kicks.png
"""
import os
import sys

import mocap
from vtkmodules.vtkIOImage import vtkPNGWriter

data, output = sys.argv[1], sys.argv[2]
hdm05 = os.path.join(data, "hdm05")

index = mocap.vtkMocapIndex()
for motion_class in ("kickLFront1Reps", "squat1Reps", "sneak2StepsLStart"):
    index.AddPath(os.path.join(hdm05, motion_class))

reader = mocap.vtkMocapReader()
reader.SetFileName(os.path.join(hdm05, "kickLFront1Reps", "HDM_bd_kickLFront1Reps_001_120.amc"))

query = mocap.vtkMocapQueryFilter()
query.SetInputConnection(reader.GetOutputPort())
query.SetIndex(index)
query.SetFirstFrame(40)
query.SetLastFrame(130)
query.SetFeatures("A.footLeftLift,A.kneeLeftAngle,A.kneeRightAngle,A.torsoBent")
query.SetTop(4)
query.SetMinimumRelevance(0)  # the best four, however likely relevant (by default only those at least 0.5 likely relevant)

gallery = mocap.vtkMocapHitGallery()
gallery.SetInputConnection(0, query.GetOutputPort())
gallery.SetInputConnection(1, reader.GetOutputPort())
gallery.SetIndex(index)
gallery.SetMaximumHits(4)
gallery.SetPosesPerHit(8)
gallery.SetTileSize(800, 130)
gallery.SetExampleFirstFrame(40)
gallery.SetExampleLastFrame(130)

writer = vtkPNGWriter()
writer.SetInputConnection(gallery.GetOutputPort())
writer.SetFileName(output)
writer.Write()
hits = query.GetOutput()
for row in range(hits.GetNumberOfRows()):
    print(hits.GetValueByName(row, "Rank").ToInt(), os.path.basename(hits.GetValueByName(row, "Document").ToString()))
