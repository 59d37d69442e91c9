"""Reader -> features -> segmentation -> trajectories coloured by segment -> PNG.

    PYTHONPATH=build/lib/python3/dist-packages xvfb-run -a /usr/bin/python3 \
        Documentation/Examples/trajectories_by_segment.py ../shared/data walk.png
"""
import os
import sys

import mocap
from vtkmodules.vtkIOImage import vtkPNGWriter

data, output = sys.argv[1], sys.argv[2]

reader = mocap.vtkMocapReader()
reader.SetFileName(os.path.join(data, "cmu-amc", "amc", "07_01-walk.amc"))

# The paper's F2: right/left foot behind the other leg's plane.
features = mocap.vtkMocapFeatureFilter()
features.SetInputConnection(reader.GetOutputPort())
features.SetFeatureNames("A.footRightBack,A.footLeftBack")

segmentation = mocap.vtkMocapSegmentationFilter()
segmentation.SetInputConnection(features.GetOutputPort())

view = mocap.vtkMocapTrajectoryView()
view.SetInputConnection(segmentation.GetOutputPort())
view.SetJoints("rankle,lankle,headtop")
view.SetTitle("CMU 07_01: ankles and head by F2 segment")
view.SetSize(640, 400)
view.SetAzimuth(60)

writer = vtkPNGWriter()
writer.SetInputConnection(view.GetOutputPort())
writer.SetFileName(output)
writer.Write()
print("segments:", segmentation.GetSegmentTable().GetNumberOfRows(), "->", output)
