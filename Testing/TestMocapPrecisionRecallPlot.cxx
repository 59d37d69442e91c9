// SPDX-License-Identifier: BSD-3-Clause
// vtkMocapPrecisionRecallPlot on a table shaped as `mocap eval --plot` writes it (Recall, then
// overall and per-class precision), compared with Data/Baseline/TestMocapPrecisionRecallPlot.png;
// a table without a Recall column is an error.
#include "MocapImageTest.h"
#include "vtkCommand.h"
#include "vtkDoubleArray.h"
#include "vtkExecutive.h"
#include "vtkImageData.h"
#include "vtkMocapPrecisionRecallPlot.h"
#include "vtkNew.h"
#include "vtkTable.h"

#include <cmath>
#include <iostream>

int TestMocapPrecisionRecallPlot(int argc, char* argv[])
{
  vtkNew<vtkTable> table;
  const char* names[] = { "Recall", "overall", "squat1Reps", "kickLFront1Reps" };
  for (const char* name : names)
  {
    vtkNew<vtkDoubleArray> column;
    column->SetName(name);
    column->SetNumberOfValues(11);
    for (int level = 0; level <= 10; ++level)
    {
      const double r = level / 10.0;
      const double value = name == names[0] ? r
        : name == names[1]                  ? 0.8 * (1 - r * r)
        : name == names[2]                  ? 0.95 - 0.6 * r
                                            : 0.7 * std::exp(-2 * r);
      column->SetValue(level, value);
    }
    table->AddColumn(column);
  }
  vtkNew<vtkMocapPrecisionRecallPlot> plot;
  plot->SetInputData(table);
  plot->SetTitle("HDM05, leave-one-out");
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

  vtkNew<vtkTable> noRecall;
  noRecall->AddColumn(table->GetColumn(1));
  vtkNew<vtkMocapPrecisionRecallPlot> broken;
  broken->SetInputData(noRecall);
  if (!MocapReportsError(broken,
        "expected a table of a Recall column and precision columns, "
        "found no Recall column"))
  {
    return EXIT_FAILURE;
  }

  return MocapCompareWithBaseline(plot, argc, argv);
}
