// SPDX-License-Identifier: BSD-3-Clause
// vtkMocapTrajectoryView on a real walk (CMU 07_01): both ankles' trajectories coloured by the
// segments of the feet-behind features, compared with Data/Baseline/TestMocapTrajectoryView.png.
#include "MocapImageTest.h"
#include "vtkImageData.h"
#include "vtkMocapFeatureFilter.h"
#include "vtkMocapReader.h"
#include "vtkMocapSegmentationFilter.h"
#include "vtkMocapTrajectoryView.h"
#include "vtkNew.h"

#include <iostream>
#include <string>

int TestMocapTrajectoryView(int argc, char* argv[])
{
  vtkNew<vtkMocapReader> reader;
  reader->SetFileName((std::string(MOCAP_DATA_DIR) + "/cmu-amc/amc/07_01-walk.amc").c_str());
  vtkNew<vtkMocapFeatureFilter> features;
  features->SetInputConnection(reader->GetOutputPort());
  features->SetFeatureNames("B.footRightBackRelLegLeft,B.footLeftBackRelLegRight");
  vtkNew<vtkMocapSegmentationFilter> segmentation;
  segmentation->SetInputConnection(features->GetOutputPort());
  vtkNew<vtkMocapTrajectoryView> view;
  view->SetInputConnection(segmentation->GetOutputPort());
  view->SetJoints("rankle,lankle,root");
  view->SetTitle("CMU 07_01 walk: ankles and root by segment");
  view->SetSize(640, 400);
  view->SetAzimuth(60);
  view->SetElevation(25);
  view->Update();
  view->Print(std::cout);
  return MocapCompareWithBaseline(view, argc, argv);
}
