/*=========================================================================

  Program:   mocap
  Module:    vtkMocapTrajectoryView.cxx

  Copyright (c) the mocap authors. BSD-3-Clause; see README.md.

=========================================================================*/
#include "vtkMocapTrajectoryView.h"

#include "vtkActor.h"
#include "vtkBillboardTextActor3D.h"
#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCubeAxesActor.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkLegendBoxActor.h"
#include "vtkMocapCodeColors.h"
#include "vtkMocapGroundGrid.h"
#include "vtkMocapOffscreenImage.h"
#include "vtkMocapPolyData.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkStringArray.h"
#include "vtkTextActor.h"
#include "vtkTextProperty.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkMocapTrajectoryView);

namespace
{
// The feature identifiers of the input's codes, bit 0 first (field data FeatureIds).
std::vector<std::string> FeatureIdsOf(vtkPolyData* input)
{
  std::vector<std::string> ids;
  auto* stored =
    vtkStringArray::SafeDownCast(input->GetFieldData()->GetAbstractArray("FeatureIds"));
  for (vtkIdType i = 0; stored && i < stored->GetNumberOfValues(); ++i)
  {
    ids.push_back(stored->GetValue(i));
  }
  return ids;
}

// The legend: each code's colour and the features on in it, in code order; past twelve codes
// the eleven covering the most frames and a line for the rest, whose colours stay unnamed.
vtkSmartPointer<vtkLegendBoxActor> CodeLegend(const std::map<std::uint64_t, vtkIdType>& framesOf,
  const std::vector<std::string>& ids, int imageHeight)
{
  constexpr std::size_t shown = 12;
  std::vector<std::uint64_t> codes;
  for (const auto& [code, frames] : framesOf)
  {
    codes.push_back(code);
  }
  const std::size_t more = codes.size() > shown ? codes.size() - (shown - 1) : 0;
  if (more > 0)
  {
    std::stable_sort(codes.begin(), codes.end(),
      [&](std::uint64_t a, std::uint64_t b) { return framesOf.at(a) > framesOf.at(b); });
    codes.resize(shown - 1);
    std::sort(codes.begin(), codes.end());
  }
  vtkNew<vtkPolyData> swatch; // a filled square
  vtkNew<vtkPoints> corners;
  const double xy[4][2] = { { 0.0, 0.0 }, { 1.0, 0.0 }, { 1.0, 1.0 }, { 0.0, 1.0 } };
  for (const double* corner : xy)
  {
    corners->InsertNextPoint(corner[0], corner[1], 0.0);
  }

  vtkNew<vtkCellArray> square;
  const vtkIdType quad[4] = { 0, 1, 2, 3 };
  square->InsertNextCell(4, quad);
  swatch->SetPoints(corners);
  swatch->SetPolys(square);
  auto legend = vtkSmartPointer<vtkLegendBoxActor>::New();
  legend->SetNumberOfEntries(static_cast<int>(codes.size() + (more > 0 ? 1 : 0)));
  for (std::size_t e = 0; e < codes.size(); ++e)
  {
    double rgb[3];
    vtkMocapCodeColors::Color(codes[e], rgb);
    // The number while it is short; the features on tell the rest.
    const std::string number = codes[e] < 1000 ? std::to_string(codes[e]) + "  " : "";
    const std::string text = number + vtkMocapCodeColors::Name(codes[e], ids);
    legend->SetEntry(static_cast<int>(e), swatch, text.c_str(), rgb);
  }
  if (more > 0)
  {
    double grey[3] = { 0.3, 0.3, 0.3 };
    // No swatch: a point and no cell (a null symbol makes the vector export complain).
    vtkNew<vtkPolyData> none;
    vtkNew<vtkPoints> point;
    point->InsertNextPoint(0.0, 0.0, 0.0);
    none->SetPoints(point);
    legend->SetEntry(static_cast<int>(codes.size()), none.GetPointer(),
      ("and " + std::to_string(more) + " more codes").c_str(), grey);
  }
  legend->BorderOff();
  legend->GetEntryTextProperty()->SetColor(0.1, 0.1, 0.1);
  legend->GetEntryTextProperty()->SetFontSize(12);
  legend->GetEntryTextProperty()->BoldOff();
  legend->GetEntryTextProperty()->ItalicOff();
  legend->GetEntryTextProperty()->ShadowOff();
  legend->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
  // The legend fits its text to its box: 20 pixels a row keeps it at about 12 pt, however
  // few the rows (a box of a fixed share of the image blew three entries up to 26 pt).
  const double row = std::min(0.06, 20.0 / std::max(imageHeight, 1));
  const double rows = static_cast<double>(codes.size() + (more > 0 ? 1 : 0));
  legend->GetPositionCoordinate()->SetValue(0.63, 0.92 - row * rows);
  legend->GetPosition2Coordinate()->SetCoordinateSystemToNormalizedViewport();
  legend->GetPosition2Coordinate()->SetValue(0.36, row * rows);
  return legend;
}

// Axes along the floor grid's edges and up its corner, ticks labelled in the file's units.
vtkSmartPointer<vtkCubeAxesActor> UnitAxes(const double box[6], vtkCamera* camera)
{
  auto axes = vtkSmartPointer<vtkCubeAxesActor>::New();
  axes->SetBounds(const_cast<double*>(box));
  axes->SetCamera(camera);
  axes->SetFlyModeToOuterEdges();
  axes->SetXTitle("x");
  axes->SetYTitle("y (up)");
  axes->SetZTitle("z");
  axes->SetXLabelFormat("%-#.3g");
  axes->SetYLabelFormat("%-#.3g");
  axes->SetZLabelFormat("%-#.3g");
  axes->XAxisMinorTickVisibilityOff();
  axes->YAxisMinorTickVisibilityOff();
  axes->ZAxisMinorTickVisibilityOff();
  for (int axis = 0; axis < 3; ++axis)
  {
    for (vtkTextProperty* text :
      { axes->GetTitleTextProperty(axis), axes->GetLabelTextProperty(axis) })
    {
      text->SetColor(0.25, 0.25, 0.25);
      text->SetFontSize(11);
      text->BoldOff();
      text->ItalicOff();
      text->ShadowOff();
    }
  }
  for (vtkProperty* line :
    { axes->GetXAxesLinesProperty(), axes->GetYAxesLinesProperty(), axes->GetZAxesLinesProperty() })
  {
    line->SetColor(0.45, 0.45, 0.45);
  }
  axes->SetUse2DMode(1); // screen-space labels: readable at any distance, in any export
  return axes;
}

// The name a joint was asked for, beside a point of its trajectory.
vtkSmartPointer<vtkBillboardTextActor3D> JointLabel(const std::string& name, const double at[3])
{
  auto label = vtkSmartPointer<vtkBillboardTextActor3D>::New();
  label->SetInput(name.c_str());
  label->SetPosition(const_cast<double*>(at));
  label->SetDisplayOffset(8, -6);
  label->GetTextProperty()->SetFontSize(13);
  label->GetTextProperty()->SetColor(0.1, 0.1, 0.1);
  label->GetTextProperty()->BoldOn();
  label->GetTextProperty()->ShadowOff();
  return label;
}

// Joint indices named by role or joint name; reports the first unknown name.
bool ResolveJoints(
  const char* text, vtkFieldData* fields, std::map<int, std::string>& joints, std::string& unknown)
{
  std::stringstream stream(text ? text : "");
  std::string item;
  while (std::getline(stream, item, ','))
  {
    if (item.empty())
    {
      continue;
    }
    const int found = vtkMocapPolyData::FindJoint(fields, item);
    if (found < 0)
    {
      unknown = item;
      return false;
    }
    joints.emplace(found, item);
  }
  return !joints.empty();
}
}

//------------------------------------------------------------------------------
vtkMocapTrajectoryView::vtkMocapTrajectoryView()
{
  this->SetJoints("rankle,lankle");
  this->SetTitle("Trajectories by feature segment");
}

//------------------------------------------------------------------------------
vtkMocapTrajectoryView::~vtkMocapTrajectoryView()
{
  this->SetJoints(nullptr);
  this->SetTitle(nullptr);
}

//------------------------------------------------------------------------------
void vtkMocapTrajectoryView::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Joints: " << (this->Joints ? this->Joints : "(none)") << "\n";
  os << indent << "Title: " << (this->Title ? this->Title : "(none)") << "\n";
  os << indent << "Size: " << this->Size[0] << " x " << this->Size[1] << "\n";
  os << indent << "Azimuth: " << this->Azimuth << "\n";
  os << indent << "Elevation: " << this->Elevation << "\n";
}

//------------------------------------------------------------------------------
int vtkMocapTrajectoryView::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

//------------------------------------------------------------------------------
int vtkMocapTrajectoryView::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkMocapOffscreenImage::SetOutputInformation(
    outputVector->GetInformationObject(0), this->Size[0], this->Size[1]);
  return 1;
}

//------------------------------------------------------------------------------
int vtkMocapTrajectoryView::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkImageData* output = vtkImageData::GetData(outputVector, 0);
  auto* names = vtkStringArray::SafeDownCast(input->GetFieldData()->GetAbstractArray("JointNames"));
  vtkDataArray* codes = input->GetCellData()->GetArray("FeatureCode");
  vtkDataArray* jointIndex = input->GetCellData()->GetArray("JointIndex");
  if (!names || !codes || !jointIndex)
  {
    vtkErrorMacro(<< "expected segmented trajectories (vtkMocapSegmentationFilter's port 0: cell "
                     "data FeatureCode and JointIndex, field data JointNames)");
    return 0;
  }
  std::map<int, std::string> joints; // index, the name it was asked for by
  std::string unknown;
  if (!ResolveJoints(this->Joints, input->GetFieldData(), joints, unknown))
  {
    vtkErrorMacro(<< "expected joints given by canonical role or joint name, found '" << unknown
                  << "'");
    return 0;
  }

  // The chosen joints' segment polylines, with their codes.
  vtkNew<vtkPolyData> lines;
  lines->SetPoints(input->GetPoints());
  vtkNew<vtkCellArray> cells;
  vtkNew<vtkUnsignedCharArray> cellColors;
  cellColors->SetName("FeatureCodeColor");
  cellColors->SetNumberOfComponents(3);
  // Per code, the frames its segments cover on the chosen joints (the legend's order).
  std::map<std::uint64_t, vtkIdType> framesOf;
  // Each chosen joint's first and last positions.
  std::map<int, std::array<double, 3>> starts, ends;
  vtkNew<vtkIdList> ids;
  double bounds[6] = { VTK_DOUBLE_MAX, VTK_DOUBLE_MIN, VTK_DOUBLE_MAX, VTK_DOUBLE_MIN,
    VTK_DOUBLE_MAX, VTK_DOUBLE_MIN };
  for (vtkIdType cell = 0; cell < input->GetNumberOfCells(); ++cell)
  {
    if (!joints.count(static_cast<int>(jointIndex->GetTuple1(cell))))
    {
      continue;
    }
    input->GetCellPoints(cell, ids);
    cells->InsertNextCell(ids);
    const int joint = static_cast<int>(jointIndex->GetTuple1(cell));
    if (ids->GetNumberOfIds() > 0)
    {
      if (!starts.count(joint))
      {
        input->GetPoint(ids->GetId(0), starts[joint].data());
      }
      input->GetPoint(ids->GetId(ids->GetNumberOfIds() - 1), ends[joint].data());
    }
    const std::uint64_t code = vtkMocapPolyData::FeatureCode(codes, cell);
    double rgb[3];
    vtkMocapCodeColors::Color(code, rgb);
    cellColors->InsertNextTuple3(255 * rgb[0], 255 * rgb[1], 255 * rgb[2]);
    framesOf[code] += ids->GetNumberOfIds();
    for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
    {
      double p[3];
      input->GetPoint(ids->GetId(k), p);
      for (int axis = 0; axis < 3; ++axis)
      {
        bounds[2 * axis] = std::min(bounds[2 * axis], p[axis]);
        bounds[2 * axis + 1] = std::max(bounds[2 * axis + 1], p[axis]);
      }
    }
  }
  lines->SetLines(cells);
  lines->GetCellData()->SetScalars(cellColors);
  this->UpdateProgress(0.3);

  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(lines);
  mapper->SetScalarModeToUseCellData();
  mapper->SetColorModeToDirectScalars();
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetLineWidth(3.0);

  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(1.0, 1.0, 1.0);
  renderer->AddActor(actor);
  int labels = 0;
  for (const auto& [joint, name] : joints)
  {
    if (starts.count(joint))
    {
      // At the start and the end in turn, so joints side by side (the feet) keep theirs apart.
      const bool atStart = labels++ % 2 == 0;
      renderer->AddActor(JointLabel(name, (atStart ? starts : ends)[joint].data()));
    }
  }

  // The floor the whole body stands on (the lowest any joint goes), gridded in round steps of
  // the file's units under the trajectories; axes along it give the scale.
  double body[6];
  input->GetPoints()->GetBounds(body);
  const double step = vtkMocapGroundGrid::Fit(bounds);
  bounds[2] = body[2];
  renderer->AddActor(vtkMocapGroundGrid::Actor(bounds, body[2], step));
  vtkSmartPointer<vtkCubeAxesActor> axes = UnitAxes(bounds, renderer->GetActiveCamera());
  renderer->AddActor(axes);
  renderer->SetViewport(0.0, 0.0, 0.62, 0.92);
  vtkNew<vtkRenderer> overlay; // title and legend, outside the 3D viewport
  overlay->SetBackground(1.0, 1.0, 1.0);
  overlay->AddActor2D(CodeLegend(framesOf, FeatureIdsOf(input), this->Size[1]));
  vtkNew<vtkTextActor> title;
  title->SetInput(this->Title ? this->Title : "");
  title->GetTextProperty()->SetFontSize(16);
  title->GetTextProperty()->SetColor(0.1, 0.1, 0.1);
  title->SetDisplayPosition(10, this->Size[1] - 26);
  overlay->AddActor2D(title);
  vtkNew<vtkTextActor> scale;
  const std::string caption = "grid " + vtkMocapGroundGrid::Format(step) + " units of the file" +
    vtkMocapGroundGrid::InCentimetres(step, input->GetFieldData());
  scale->SetInput(caption.c_str());
  scale->GetTextProperty()->SetFontSize(11);
  scale->GetTextProperty()->SetColor(0.35, 0.35, 0.35);
  scale->SetDisplayPosition(10, 8);
  overlay->AddActor2D(scale);

  // Explicit camera direction: from +Z turned by the azimuth and elevation, +Y up; the distance
  // fits the chosen trajectories. The viewport leaves room for the title and the legend.
  double center[3];
  for (int axis = 0; axis < 3; ++axis)
  {
    center[axis] = 0.5 * (bounds[2 * axis] + bounds[2 * axis + 1]);
  }
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetFocalPoint(center);
  camera->SetPosition(center[0], center[1], center[2] + 1.0);
  camera->SetViewUp(0, 1, 0);
  camera->Azimuth(this->Azimuth);
  camera->Elevation(this->Elevation);
  camera->OrthogonalizeViewUp();
  renderer->ResetCamera(bounds);

  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetSize(this->Size[0], this->Size[1]);
  overlay->SetLayer(0);
  renderer->SetLayer(1);
  window->SetNumberOfLayers(2);
  window->AddRenderer(overlay);
  window->AddRenderer(renderer);
  if (!this->Capture(window, output))
  {
    return 0;
  }
  this->UpdateProgress(1.0);
  return 1;
}
