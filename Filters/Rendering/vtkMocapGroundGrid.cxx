/*=========================================================================

  Program:   mocap
  Module:    vtkMocapGroundGrid.cxx

  Copyright (c) the mocap authors. BSD-3-Clause; see README.md.

=========================================================================*/
#include "vtkMocapGroundGrid.h"

#include "vtkActor.h"
#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

//------------------------------------------------------------------------------
double vtkMocapGroundGrid::Fit(double bounds[6])
{
  const double span = std::max(bounds[1] - bounds[0], bounds[5] - bounds[4]);
  const double rough = std::max(span, 1e-9) / 6.0;
  const double decade = std::pow(10.0, std::floor(std::log10(rough)));
  double step = 10.0 * decade;
  for (const double multiple : { 5.0, 2.0, 1.0 })
  {
    step = multiple * decade >= rough ? multiple * decade : step;
  }
  for (const int axis : { 0, 2 })
  {
    bounds[2 * axis] = std::floor(bounds[2 * axis] / step) * step;
    bounds[2 * axis + 1] = std::ceil(bounds[2 * axis + 1] / step) * step;
  }
  return step;
}

//------------------------------------------------------------------------------
std::string vtkMocapGroundGrid::Format(double step)
{
  char text[32];
  std::snprintf(text, sizeof(text), "%g", step);
  return text;
}

//------------------------------------------------------------------------------
std::string vtkMocapGroundGrid::InCentimetres(double step, vtkFieldData* fieldData)
{
  vtkDataArray* unit = fieldData ? fieldData->GetArray("CentimetresPerUnit") : nullptr;
  if (!unit || unit->GetNumberOfTuples() < 1 || !(unit->GetTuple1(0) > 0))
  {
    return "";
  }
  const double centimetres = step * unit->GetTuple1(0);
  char text[48];
  if (centimetres >= 100)
  {
    std::snprintf(text, sizeof(text), " (%.3g m)", centimetres / 100);
  }
  else
  {
    std::snprintf(text, sizeof(text), " (%.3g cm)", centimetres);
  }
  return text;
}

//------------------------------------------------------------------------------
vtkSmartPointer<vtkActor> vtkMocapGroundGrid::Actor(const double bounds[6], double y, double step)
{
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> lines;
  const auto line = [&](double xa, double za, double xb, double zb)
  {
    const vtkIdType ends[2] = { points->InsertNextPoint(xa, y, za),
      points->InsertNextPoint(xb, y, zb) };
    lines->InsertNextCell(2, ends);
  };
  for (double x = bounds[0]; x <= bounds[1] + 0.5 * step; x += step)
  {
    line(x, bounds[4], x, bounds[5]);
  }
  for (double z = bounds[4]; z <= bounds[5] + 0.5 * step; z += step)
  {
    line(bounds[0], z, bounds[1], z);
  }
  vtkNew<vtkPolyData> grid;
  grid->SetPoints(points);
  grid->SetLines(lines);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(grid);
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(0.82, 0.82, 0.82);
  actor->GetProperty()->SetLineWidth(1.0);
  actor->GetProperty()->LightingOff();
  return actor;
}
