// SPDX-License-Identifier: BSD-3-Clause
// vtkMocapGrowthPlot on a table shaped as `mocap bench growth --plot` makes it (copies, then
// measures of several units), compared with Data/Baseline/TestMocapGrowthPlot.png; a value
// that a logarithmic axis cannot show is an error naming it.
#include "MocapImageTest.h"
#include "vtkCommand.h"
#include "vtkDoubleArray.h"
#include "vtkExecutive.h"
#include "vtkImageData.h"
#include "vtkMocapGrowthPlot.h"
#include "vtkNew.h"
#include "vtkTable.h"

#include <cmath>
#include <iostream>

int TestMocapGrowthPlot(int argc, char* argv[])
{
  vtkNew<vtkTable> table;
  const double copies[] = { 1, 10, 70, 500 };
  const char* names[] = { "copies", "index size", "build time", "query time" };
  for (const char* name : names)
  {
    vtkNew<vtkDoubleArray> column;
    column->SetName(name);
    for (const double size : copies)
    {
      const double value = name == names[0] ? size
        : name == names[1]                  ? 2.8e6 * size
        : name == names[2]                  ? 1.5 * std::pow(size, 0.95)
                                            : 0.05 * std::pow(size, 0.1);
      column->InsertNextValue(value);
    }
    table->AddColumn(column);
  }
  vtkNew<vtkMocapGrowthPlot> plot;
  plot->SetInputData(table);
  plot->SetTitle("growth, test data");
  plot->SetSizeTitle("copies of the corpus");
  plot->SetWidth(640);
  plot->SetHeight(480);
  plot->Update();
  plot->Print(std::cout);
  int dimensions[3];
  plot->GetOutput()->GetDimensions(dimensions);
  if (dimensions[0] != 640 || dimensions[1] != 480)
  {
    std::cerr << "unexpected image size " << dimensions[0] << " x " << dimensions[1] << "\n";
    return EXIT_FAILURE;
  }

  vtkNew<vtkTable> zero;
  zero->DeepCopy(table);
  vtkArrayDownCast<vtkDoubleArray>(zero->GetColumn(3))->SetValue(2, 0.0);
  vtkNew<vtkMocapGrowthPlot> broken;
  broken->SetInputData(zero);
  if (!MocapReportsError(broken,
        "expected positive values to draw on logarithmic axes, found 0 "
        "in column query time, row 2"))
  {
    return EXIT_FAILURE;
  }

  return MocapCompareWithBaseline(plot, argc, argv);
}
