"""Without an X display (ctest runs this with DISPLAY empty), the algorithms that render report
an error and leave their output empty; the process goes on (VTK 9.1 itself would abort)."""
import os
import sys

import mocap
from checks import check, finish

data = sys.argv[1]
walk = mocap.read(os.path.join(data, "cmu-amc", "amc", "07_01-walk.amc"))
features = mocap.compute_features(walk, FeatureNames="B.footRightBackRelLegLeft,B.footLeftBackRelLegRight")
plot = mocap.vtkMocapSegmentPlot()
plot.SetInputConnection(features.GetOutputPort(1))
try:
    mocap.update(plot)
    check(False, "a segment plot without a display raises")
except mocap.MocapError as error:
    check(str(error) == "no X display: run under xvfb-run -a", "the way out: " + str(error))
segmentation = mocap.segment(features)  # held: a consumer does not keep its producer alive
view = mocap.vtkMocapTrajectoryView()
view.SetInputConnection(segmentation.GetOutputPort())
try:
    mocap.update(view)
    check(False, "a trajectory view without a display raises")
except mocap.MocapError as error:
    check("no X display" in str(error), "the trajectory view says so too")
check(plot.GetOutput().GetNumberOfPoints() == 0, "nothing drawn")
finish()
