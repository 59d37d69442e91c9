// SPDX-License-Identifier: BSD-3-Clause
// vtkMocapSegmentPlot on a real squat (HDM05 bd 001): knee and foot features as binary strips
// with segment boundaries, compared with Data/Baseline/TestMocapSegmentPlot.png.
#include "MocapImageTest.h"
#include "vtkImageData.h"
#include "vtkMocapFeatureFilter.h"
#include "vtkMocapReader.h"
#include "vtkMocapSegmentPlot.h"
#include "vtkNew.h"

#include <iostream>
#include <string>

int TestMocapSegmentPlot(int argc, char* argv[])
{
  vtkNew<vtkMocapReader> reader;
  reader->SetFileName(
    (std::string(MOCAP_DATA_DIR) + "/hdm05/squat1Reps/HDM_bd_squat1Reps_001_120.amc").c_str());
  vtkNew<vtkMocapFeatureFilter> features;
  features->SetInputConnection(reader->GetOutputPort());
  features->SetFeatureNames(
    "A.kneeRightAngle,A.kneeLeftAngle,A.footRightLift,A.footLeftLift,A.handRightFront,A.torsoBent");
  vtkNew<vtkMocapSegmentPlot> plot;
  plot->SetInputConnection(features->GetOutputPort(1));
  plot->SetTitle("HDM_bd_squat1Reps_001");
  plot->SetWidth(700);
  plot->SetHeight(vtkMocapSegmentPlot::RecommendedHeight(6));
  plot->Update();
  plot->Print(std::cout);
  int dimensions[3];
  plot->GetOutput()->GetDimensions(dimensions);
  if (dimensions[0] != 700 || dimensions[1] != 90 + 34 * (6 + 1)) // six strips and the band
  {
    std::cerr << "unexpected image size " << dimensions[0] << " x " << dimensions[1] << "\n";
    return EXIT_FAILURE;
  }
  return MocapCompareWithBaseline(plot, argc, argv);
}
