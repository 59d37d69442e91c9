/*=========================================================================

  Program:   mocap
  Module:    vtkMocapGrowthPlot.cxx

  Copyright (c) the mocap authors. BSD-3-Clause; see README.md.

=========================================================================*/
#include "vtkMocapGrowthPlot.h"

#include "vtkAxis.h"
#include "vtkChartLegend.h"
#include "vtkChartXY.h"
#include "vtkColorSeries.h"
#include "vtkContextView.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMocapOffscreenImage.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPen.h"
#include "vtkPlot.h"
#include "vtkRenderWindow.h"
#include "vtkTable.h"

#include <string>

vtkStandardNewMacro(vtkMocapGrowthPlot);

//------------------------------------------------------------------------------
vtkMocapGrowthPlot::vtkMocapGrowthPlot()
{
  this->SetTitle("Growth with the corpus");
}

//------------------------------------------------------------------------------
vtkMocapGrowthPlot::~vtkMocapGrowthPlot()
{
  this->SetSizeTitle(nullptr);
}

//------------------------------------------------------------------------------
void vtkMocapGrowthPlot::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "SizeTitle: " << (this->SizeTitle ? this->SizeTitle : "(none)") << "\n";
}

//------------------------------------------------------------------------------
int vtkMocapGrowthPlot::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkTable* input = vtkTable::GetData(inputVector[0], 0);
  vtkImageData* output = vtkImageData::GetData(outputVector, 0);
  vtkDataArray* size = input ? vtkArrayDownCast<vtkDataArray>(input->GetColumn(0)) : nullptr;
  if (!size || input->GetNumberOfColumns() < 2 || input->GetNumberOfRows() < 1)
  {
    vtkErrorMacro(<< "expected a table of a size column and measure columns, found "
                  << (size ? "no measure or no row" : "no numeric first column"));
    return 0;
  }
  // Every measure relative to its first value, and the line of slope 1.
  vtkNew<vtkTable> relative;
  const vtkIdType rows = input->GetNumberOfRows();
  for (vtkIdType c = 0; c < input->GetNumberOfColumns(); ++c)
  {
    vtkDataArray* column = vtkArrayDownCast<vtkDataArray>(input->GetColumn(c));
    const char* name = input->GetColumnName(c);
    if (!column || !name)
    {
      continue;
    }
    vtkNew<vtkDoubleArray> values;
    values->SetName(c == 0 ? name : (std::string(name) + " / first").c_str());
    values->SetNumberOfValues(rows);
    const double first = column->GetComponent(0, 0);
    for (vtkIdType r = 0; r < rows; ++r)
    {
      const double value = column->GetComponent(r, 0);
      if (!(value > 0) || !(first > 0))
      {
        vtkErrorMacro(<< "expected positive values to draw on logarithmic axes, found " << value
                      << " in column " << name << ", row " << r);
        return 0;
      }
      values->SetValue(r, c == 0 ? value : value / first);
    }
    relative->AddColumn(values);
  }
  vtkNew<vtkDoubleArray> linear;
  linear->SetName("linear (slope 1)");
  linear->SetNumberOfValues(rows);
  for (vtkIdType r = 0; r < rows; ++r)
  {
    linear->SetValue(r, size->GetComponent(r, 0) / size->GetComponent(0, 0));
  }
  relative->AddColumn(linear);
  this->UpdateProgress(0.1);

  vtkNew<vtkContextView> view;
  vtkNew<vtkChartXY> chart;
  vtkMocapOffscreenImage::SetUpChart(view, chart, this->Width, this->Height, this->Title);
  chart->SetShowLegend(true);
  chart->GetLegend()->SetHorizontalAlignment(vtkChartLegend::LEFT);
  chart->GetLegend()->SetVerticalAlignment(vtkChartLegend::TOP);
  vtkNew<vtkColorSeries> palette;
  palette->SetColorScheme(vtkColorSeries::BREWER_QUALITATIVE_DARK2);
  const std::string sizeName = relative->GetColumnName(0);
  for (vtkIdType c = 1; c < relative->GetNumberOfColumns(); ++c)
  {
    vtkPlot* line = chart->AddPlot(vtkChart::LINE);
    line->SetInputData(relative, sizeName, relative->GetColumnName(c));
    if (c + 1 == relative->GetNumberOfColumns())
    {
      line->SetColor(0, 0, 0, 255);
      line->SetWidth(1.0);
      line->GetPen()->SetLineType(vtkPen::DASH_LINE);
    }
    else
    {
      const vtkColor3ub color = palette->GetColorRepeating(static_cast<int>(c - 1));
      line->SetColor(color.GetRed(), color.GetGreen(), color.GetBlue(), 255);
      line->SetWidth(2.5);
    }
  }
  for (int axis : { vtkAxis::LEFT, vtkAxis::BOTTOM })
  {
    vtkAxis* a = chart->GetAxis(axis);
    a->SetLogScale(true);
    a->SetTitle(axis == vtkAxis::LEFT ? "relative to the first size"
        : this->SizeTitle             ? this->SizeTitle
                                      : sizeName);
  }
  this->UpdateProgress(0.5);

  if (!this->Capture(view->GetRenderWindow(), output))
  {
    return 0;
  }
  this->UpdateProgress(1.0);
  return 1;
}
