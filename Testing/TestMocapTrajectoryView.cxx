// SPDX-License-Identifier: BSD-3-Clause
// vtkMocapTrajectoryView on a real walk (CMU 07_01): both ankles' trajectories coloured by the
// segments of the feet-behind features, compared with Data/Baseline/TestMocapTrajectoryView.png.
#include "MocapImageTest.h"
#include "vtkImageData.h"
#include "vtkMocapCodeColors.h"
#include "vtkMocapFeatureFilter.h"
#include "vtkMocapReader.h"
#include "vtkMocapSegmentationFilter.h"
#include "vtkMocapTrajectoryView.h"
#include "vtkNew.h"
#include "vtkTable.h"

#include <cmath>
#include <iostream>
#include <set>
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

  // A code's colour is a function of the code alone; its name, the features on in it.
  double seven[3], again[3], one[3], two[3];
  vtkMocapCodeColors::Color(7, seven);
  vtkMocapCodeColors::Color(7, again);
  vtkMocapCodeColors::Color(1, one);
  vtkMocapCodeColors::Color(2, two);
  const bool stable = seven[0] == again[0] && seven[1] == again[1] && seven[2] == again[2];
  const bool apart =
    std::abs(one[0] - two[0]) + std::abs(one[1] - two[1]) + std::abs(one[2] - two[2]) > 0.3;
  const bool named = vtkMocapCodeColors::Name(5, { "A.a", "A.b", "B.c" }) == "a + c" &&
    vtkMocapCodeColors::Name(0, { "A.a" }) == "none on";
  // All of set A: more codes than the legend names, drawn all the same.
  vtkNew<vtkMocapFeatureFilter> all;
  all->SetInputConnection(reader->GetOutputPort());
  vtkNew<vtkMocapSegmentationFilter> many;
  many->SetInputConnection(all->GetOutputPort());
  vtkNew<vtkMocapTrajectoryView> crowded;
  crowded->SetInputConnection(many->GetOutputPort());
  crowded->SetJoints("rankle,lankle,root");
  crowded->Update();
  many->Update();
  std::set<vtkTypeUInt64> distinct;
  for (vtkIdType row = 0; row < many->GetSegmentTable()->GetNumberOfRows(); ++row)
  {
    distinct.insert(many->GetSegmentTable()->GetValueByName(row, "FeatureCode").ToTypeUInt64());
  }
  const bool drawn = crowded->GetOutput()->GetNumberOfPoints() == 640 * 480 && distinct.size() > 12;
  if (!stable || !apart || !named || !drawn)
  {
    std::cerr << crowded->GetOutput()->GetNumberOfPoints() << " pixels, " << distinct.size()
              << " codes\n";
    std::cerr << "code colours: stable " << stable << ", apart " << apart << ", named " << named
              << ", drawn with many codes " << drawn << "\n";
    return EXIT_FAILURE;
  }
  return MocapCompareWithBaseline(view, argc, argv);
}
