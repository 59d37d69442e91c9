/*=========================================================================

  Program:   mocap
  Module:    vtkMocapPrecisionRecallPlot.cxx

  Copyright (c) the mocap authors. BSD-3-Clause; see README.md.

=========================================================================*/
#include "vtkMocapPrecisionRecallPlot.h"

#include "vtkAxis.h"
#include "vtkChartLegend.h"
#include "vtkChartXY.h"
#include "vtkContextView.h"
#include "vtkDataArray.h"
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

vtkStandardNewMacro(vtkMocapPrecisionRecallPlot);

//------------------------------------------------------------------------------
vtkMocapPrecisionRecallPlot::vtkMocapPrecisionRecallPlot()
{
  this->SetTitle("Precision and recall");
  this->SetHighlightedCurve("overall");
}

//------------------------------------------------------------------------------
vtkMocapPrecisionRecallPlot::~vtkMocapPrecisionRecallPlot()
{
  this->SetHighlightedCurve(nullptr);
}

//------------------------------------------------------------------------------
void vtkMocapPrecisionRecallPlot::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent
     << "HighlightedCurve: " << (this->HighlightedCurve ? this->HighlightedCurve : "(none)")
     << "\n";
}

//------------------------------------------------------------------------------
int vtkMocapPrecisionRecallPlot::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkTable* input = vtkTable::GetData(inputVector[0], 0);
  vtkImageData* output = vtkImageData::GetData(outputVector, 0);
  vtkDataArray* recall =
    input ? vtkArrayDownCast<vtkDataArray>(input->GetColumnByName("Recall")) : nullptr;
  if (!recall || input->GetNumberOfColumns() < 2)
  {
    vtkErrorMacro(<< "expected a table of a Recall column and precision columns, found "
                  << (recall ? "no precision column" : "no Recall column"));
    return 0;
  }
  this->UpdateProgress(0.1);

  vtkNew<vtkContextView> view;
  vtkNew<vtkChartXY> chart;
  vtkMocapOffscreenImage::SetUpChart(view, chart, this->Width, this->Height, this->Title);
  // The legend beside the plot, not over the top right where the best curves run.
  chart->SetShowLegend(true);
  chart->GetLegend()->SetInline(false);
  chart->GetLegend()->SetHorizontalAlignment(vtkChartLegend::RIGHT);
  chart->GetLegend()->SetVerticalAlignment(vtkChartLegend::TOP);

  // Okabe and Ito's colour-blind-safe colours, without the yellow, which vanishes on white; past
  // seven curves the colours come again dashed, then dotted.
  static const unsigned char colors[7][3] = { { 230, 159, 0 }, { 86, 180, 233 }, { 0, 158, 115 },
    { 0, 114, 178 }, { 213, 94, 0 }, { 204, 121, 167 }, { 120, 120, 120 } };
  static const int styles[3] = { vtkPen::SOLID_LINE, vtkPen::DASH_LINE, vtkPen::DOT_LINE };
  const std::string highlighted = this->HighlightedCurve ? this->HighlightedCurve : "";
  int curve = 0;
  for (vtkIdType c = 0; c < input->GetNumberOfColumns(); ++c)
  {
    const char* name = input->GetColumnName(c);
    if (!name || std::string(name) == "Recall" ||
      !vtkArrayDownCast<vtkDataArray>(input->GetColumn(c)))
    {
      continue;
    }
    vtkPlot* line = chart->AddPlot(vtkChart::LINE);
    line->SetInputData(input, "Recall", name);
    if (name == highlighted)
    {
      line->SetColor(0, 0, 0, 255);
      line->SetWidth(4.0);
    }
    else
    {
      const unsigned char* color = colors[curve % 7];
      line->SetColor(color[0], color[1], color[2], 255);
      line->GetPen()->SetLineType(styles[(curve / 7) % 3]);
      line->SetWidth(2.0);
      ++curve;
    }
  }
  for (int axis : { vtkAxis::LEFT, vtkAxis::BOTTOM })
  {
    vtkAxis* a = chart->GetAxis(axis);
    a->SetBehavior(vtkAxis::FIXED);
    a->SetRange(0.0, 1.0);
    a->SetTitle(axis == vtkAxis::LEFT ? "precision" : "recall");
  }
  this->UpdateProgress(0.5);

  if (!this->Capture(view->GetRenderWindow(), output))
  {
    return 0;
  }
  this->UpdateProgress(1.0);
  return 1;
}
