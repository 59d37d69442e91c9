"""Runs a Documentation/Examples script and compares its PNG with a baseline.

usage: CheckExampleImage.py SCRIPT DATA_DIR OUTPUT.png BASELINE.png
"""
import os
import runpy
import sys

from vtkmodules.vtkImagingCore import vtkImageDifference
from vtkmodules.vtkIOImage import vtkPNGReader

script, data, output, baseline = sys.argv[1:5]
sys.argv = [script, data, output]
runpy.run_path(script, run_name="__main__")

if not os.path.exists(baseline):
    print("ERROR: no baseline " + baseline + "; the new image is " + output)
    sys.exit(1)
images = []
for path in (output, baseline):
    reader = vtkPNGReader()
    reader.SetFileName(path)
    reader.Update()
    images.append(reader.GetOutput())
if images[0].GetDimensions() != images[1].GetDimensions():
    print("ERROR: size %s differs from the baseline's %s" % (images[0].GetDimensions(), images[1].GetDimensions()))
    sys.exit(1)
difference = vtkImageDifference()
difference.SetInputData(images[0])
difference.SetImageData(images[1])
difference.Update()
error = difference.GetThresholdedError()
print("image difference %.3f (threshold 10)" % error)
sys.exit(0 if error <= 10.0 else 1)
