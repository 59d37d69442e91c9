"""Segmentation plot of chosen features over time -> PNG (the paper's Fig. 4/5 style).

    PYTHONPATH=build/lib/python3/dist-packages xvfb-run -a /usr/bin/python3 \
        Documentation/Examples/segmentation_plot.py ../shared/data hop.png
"""
import os
import sys

import mocap
from vtkmodules.vtkIOImage import vtkPNGWriter

data, output = sys.argv[1], sys.argv[2]
names = "A.footRightHighVel,A.footLeftHighVel,A.kneeRightAngle,A.kneeLeftAngle,A.handRightHighVel"

reader = mocap.vtkMocapReader()
reader.SetFileName(os.path.join(data, "hdm05", "hopBothLegs1hops", "HDM_bd_hopBothLegs1hops_001_120.amc"))

features = mocap.vtkMocapFeatureFilter()
features.SetInputConnection(reader.GetOutputPort())
features.SetFeatureNames(names)

plot = mocap.vtkMocapSegmentPlot()
plot.SetInputConnection(features.GetOutputPort(1))
plot.SetTitle("HDM05 hop on both legs")
plot.SetWidth(700)
plot.SetHeight(mocap.vtkMocapSegmentPlot.RecommendedHeight(len(names.split(","))))

writer = vtkPNGWriter()
writer.SetInputConnection(plot.GetOutputPort())
writer.SetFileName(output)
writer.Write()
print(output)
