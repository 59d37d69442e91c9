// SPDX-License-Identifier: BSD-3-Clause
// vtkMocapTemplateHeatMap on a template learnt from two CMU walks (07_01, 07_02): a cell per
// feature and tenth of a second, white to dark blue, masked cells pale red; compared with
// Data/Baseline/TestMocapTemplateHeatMap.png.
#include "MocapImageTest.h"
#include "vtkImageData.h"
#include "vtkMocapReader.h"
#include "vtkMocapTemplateFilter.h"
#include "vtkMocapTemplateHeatMap.h"
#include "vtkNew.h"

#include <iostream>
#include <string>

int TestMocapTemplateHeatMap(int argc, char* argv[])
{
  const std::string data = MOCAP_DATA_DIR;
  vtkNew<vtkMocapReader> first, second;
  first->SetFileName((data + "/cmu-amc/amc/07_01-walk.amc").c_str());
  second->SetFileName((data + "/cmu-amc/amc/07_02-walk.amc").c_str());
  vtkNew<vtkMocapTemplateFilter> walks;
  walks->AddInputConnection(first->GetOutputPort());
  walks->AddInputConnection(second->GetOutputPort());
  walks->SetLabel("walk");
  vtkNew<vtkMocapTemplateHeatMap> heat;
  heat->SetInputConnection(walks->GetOutputPort());
  heat->SetCellSize(4);
  heat->Update();
  heat->Print(std::cout);
  int dimensions[3];
  heat->GetOutput()->GetDimensions(dimensions);
  int columns[3];
  walks->GetOutput()->GetDimensions(columns);
  if (dimensions[0] != 4 * columns[0] || dimensions[1] != 4 * 79)
  {
    std::cerr << "expected 4 px a cell, found " << dimensions[0] << " x " << dimensions[1] << "\n";
    return EXIT_FAILURE;
  }
  return MocapCompareWithBaseline(heat, argc, argv);
}
