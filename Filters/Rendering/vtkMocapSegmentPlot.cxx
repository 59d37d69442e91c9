/*=========================================================================

  Program:   mocap
  Module:    vtkMocapSegmentPlot.cxx

  Copyright (c) the mocap authors. BSD-3-Clause; see README.md.

=========================================================================*/
#include "vtkMocapSegmentPlot.h"

#include "vtkAxis.h"
#include "vtkChartXY.h"
#include "vtkColorSeries.h"
#include "vtkContextView.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMocapCodeColors.h"
#include "vtkMocapOffscreenImage.h"
#include "vtkMocapPolyData.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPen.h"
#include "vtkPlotArea.h"
#include "vtkPlotLine.h"
#include "vtkRenderWindow.h"
#include "vtkStringArray.h"
#include "vtkTable.h"

#include "Core/Diagnostics.h"

#include <cstdint>
#include <set>
#include <sstream>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkMocapSegmentPlot);

namespace
{
// A filled strip of the chart: from `base` up to `base` + 0.8 in the frames where `on` holds,
// in `rgb` (0-255), its bounds added to `table` as columns named after `name`.
template <typename On>
void AddStrip(vtkChartXY* chart, vtkTable* table, const std::string& name, double base,
  vtkIdType frames, const On& on, const unsigned char rgb[3])
{
  vtkNew<vtkDoubleArray> low, high;
  low->SetName(("low " + name).c_str());
  high->SetName(("high " + name).c_str());
  low->SetNumberOfValues(frames);
  high->SetNumberOfValues(frames);
  for (vtkIdType t = 0; t < frames; ++t)
  {
    low->SetValue(t, base);
    high->SetValue(t, base + (on(t) ? 0.8 : 0.0));
  }
  table->AddColumn(low);
  table->AddColumn(high);
  auto* area = vtkPlotArea::SafeDownCast(chart->AddPlot(vtkChart::AREA));
  area->SetInputData(table);
  area->SetInputArray(0, "Time");
  area->SetInputArray(1, low->GetName());
  area->SetInputArray(2, high->GetName());
  area->SetColor(rgb[0], rgb[1], rgb[2], 255);
}

std::vector<std::string> SplitNames(const char* text)
{
  std::vector<std::string> names;
  std::stringstream stream(text ? text : "");
  std::string name;
  while (std::getline(stream, name, ','))
  {
    if (!name.empty())
    {
      names.push_back(name);
    }
  }
  return names;
}

std::vector<std::string> PlottedFeatures(vtkTable* table, const char* featureNames)
{
  std::vector<std::string> names = SplitNames(featureNames);
  if (names.empty() && table)
  {
    auto* ids = vtkStringArray::SafeDownCast(table->GetFieldData()->GetAbstractArray("FeatureIds"));
    for (vtkIdType i = 0; ids && i < ids->GetNumberOfValues(); ++i)
    {
      names.push_back(ids->GetValue(i));
    }
  }
  return names;
}
}

//------------------------------------------------------------------------------
vtkMocapSegmentPlot::vtkMocapSegmentPlot()
{
  this->SetTitle("Feature segmentation");
  this->Height = 300;
}

//------------------------------------------------------------------------------
vtkMocapSegmentPlot::~vtkMocapSegmentPlot()
{
  this->SetFeatureNames(nullptr);
}

//------------------------------------------------------------------------------
void vtkMocapSegmentPlot::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FeatureNames: " << (this->FeatureNames ? this->FeatureNames : "(none)") << "\n";
}

//------------------------------------------------------------------------------
int vtkMocapSegmentPlot::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkTable* input = vtkTable::GetData(inputVector[0], 0);
  vtkImageData* output = vtkImageData::GetData(outputVector, 0);
  const std::vector<std::string> names = PlottedFeatures(input, this->FeatureNames);
  vtkDataArray* time = vtkArrayDownCast<vtkDataArray>(input->GetColumnByName("Time"));
  if (!time || names.empty())
  {
    vtkErrorMacro(<< "expected a feature table (vtkMocapFeatureFilter's port 1: Time, feature "
                     "columns, field data FeatureIds), found "
                  << (time ? "no features to plot" : "no Time column"));
    return 0;
  }
  std::vector<vtkDataArray*> columns;
  for (const std::string& name : names)
  {
    vtkDataArray* column = vtkArrayDownCast<vtkDataArray>(input->GetColumnByName(name.c_str()));
    if (!column)
    {
      vtkErrorMacro(<< "expected a table column for feature '" << name << "', found none");
      return 0;
    }
    columns.push_back(column);
  }
  this->UpdateProgress(0.1);

  const vtkIdType frames = input->GetNumberOfRows();
  const int strips = static_cast<int>(names.size());
  vtkNew<vtkTable> plotTable;
  vtkNew<vtkDoubleArray> x;
  x->SetName("Time");
  x->SetNumberOfValues(frames);
  for (vtkIdType t = 0; t < frames; ++t)
  {
    x->SetValue(t, time->GetTuple1(t));
  }
  plotTable->AddColumn(x);

  vtkNew<vtkContextView> view;
  vtkNew<vtkChartXY> chart;
  vtkMocapOffscreenImage::SetUpChart(view, chart, this->Width, this->Height, this->Title);
  chart->SetShowLegend(false);

  vtkNew<vtkColorSeries> palette;
  palette->SetColorScheme(vtkColorSeries::BREWER_QUALITATIVE_DARK2);
  vtkNew<vtkDoubleArray> tickPositions;
  vtkNew<vtkStringArray> tickLabels;
  for (int i = 0; i < strips; ++i)
  {
    // Strip i spans [base, base + 0.8], the first feature on top.
    const double base = strips - 1 - i;
    const vtkColor3ub color = palette->GetColorRepeating(i);
    const unsigned char rgb[3] = { color.GetRed(), color.GetGreen(), color.GetBlue() };
    vtkDataArray* column = columns[i];
    AddStrip(
      chart, plotTable, names[i], base, frames,
      [&](vtkIdType t) { return column->GetTuple1(t) != 0; }, rgb);
    tickPositions->InsertNextValue(base + 0.4);
    tickLabels->InsertNextValue(names[i]);
  }

  // The segments band under the strips: each frame in its code's colour, the trajectory view's
  // (vtkMocapCodeColors), so that one segment looks the same in both figures.
  vtkDataArray* codes = vtkArrayDownCast<vtkDataArray>(input->GetColumnByName("FeatureCode"));
  const double lowest = codes ? -1.0 : 0.0; // the bottom of the lowest strip
  if (codes)
  {
    std::set<std::uint64_t> distinct;
    for (vtkIdType t = 0; t < frames; ++t)
    {
      distinct.insert(vtkMocapPolyData::FeatureCode(codes, t));
    }
    for (const std::uint64_t code : distinct)
    {
      double rgb[3];
      vtkMocapCodeColors::Color(code, rgb);
      const unsigned char bytes[3] = { static_cast<unsigned char>(255 * rgb[0]),
        static_cast<unsigned char>(255 * rgb[1]), static_cast<unsigned char>(255 * rgb[2]) };
      AddStrip(
        chart, plotTable, "segments " + std::to_string(code), -1.0, frames,
        [&](vtkIdType t) { return vtkMocapPolyData::FeatureCode(codes, t) == code; }, bytes);
    }
    tickPositions->InsertNextValue(-0.6);
    tickLabels->InsertNextValue("segments");
  }

  // Segment boundaries: where the plotted features' combined value changes.
  vtkNew<vtkTable> boundaryTable;
  vtkNew<vtkDoubleArray> boundaryX, boundaryY;
  boundaryX->SetName("x");
  boundaryY->SetName("y");
  for (vtkIdType t = 1; t < frames; ++t)
  {
    bool changed = false;
    for (vtkDataArray* column : columns)
    {
      changed = changed || column->GetTuple1(t) != column->GetTuple1(t - 1);
    }
    if (changed)
    {
      const double at = 0.5 * (time->GetTuple1(t - 1) + time->GetTuple1(t));
      boundaryX->InsertNextValue(at);
      boundaryY->InsertNextValue(lowest - 0.1);
      boundaryX->InsertNextValue(at);
      boundaryY->InsertNextValue(strips - 0.1);
    }
  }
  if (boundaryX->GetNumberOfValues() > 0)
  {
    boundaryTable->AddColumn(boundaryX);
    boundaryTable->AddColumn(boundaryY);
    auto* boundaries = vtkPlotLine::SafeDownCast(chart->AddPlot(vtkChart::LINE));
    boundaries->SetInputData(boundaryTable, "x", "y");
    boundaries->SetPolyLine(false);
    boundaries->SetColor(90, 90, 90, 255);
    boundaries->SetWidth(1.0);
  }

  vtkAxis* left = chart->GetAxis(vtkAxis::LEFT);
  left->SetCustomTickPositions(tickPositions, tickLabels);
  left->SetBehavior(vtkAxis::FIXED);
  left->SetRange(lowest - 0.3, strips);
  left->SetTitle("");
  left->SetGridVisible(false);
  vtkAxis* bottom = chart->GetAxis(vtkAxis::BOTTOM);
  bottom->SetTitle("time (s)");
  bottom->SetBehavior(vtkAxis::FIXED);
  bottom->SetRange(0.0, frames > 0 ? time->GetTuple1(frames - 1) : 1.0);
  bottom->SetGridVisible(false);
  this->UpdateProgress(0.5);

  if (!this->Capture(view->GetRenderWindow(), output))
  {
    return 0;
  }
  this->UpdateProgress(1.0);
  return 1;
}
