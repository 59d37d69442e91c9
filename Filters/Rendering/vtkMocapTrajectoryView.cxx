/*=========================================================================

  Program:   mocap
  Module:    vtkMocapTrajectoryView.cxx

  Copyright (c) the mocap authors. BSD-3-Clause; see README.md.

=========================================================================*/
#include "vtkMocapTrajectoryView.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkColorSeries.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkLookupTable.h"
#include "vtkMocapOffscreenImage.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkScalarBarActor.h"
#include "vtkStringArray.h"
#include "vtkTextActor.h"
#include "vtkTextProperty.h"

#include <cmath>
#include <set>
#include <sstream>
#include <string>

vtkStandardNewMacro(vtkMocapTrajectoryView);

namespace
{
// Joint indices named by role or joint name; reports the first unknown name.
bool ResolveJoints(const char* text, vtkStringArray* names, vtkStringArray* roles,
  std::set<int>& joints, std::string& unknown)
{
  std::stringstream stream(text ? text : "");
  std::string item;
  while (std::getline(stream, item, ','))
  {
    if (item.empty())
    {
      continue;
    }
    int found = -1;
    for (vtkIdType j = 0; j < names->GetNumberOfValues() && found < 0; ++j)
    {
      std::stringstream playing(roles ? roles->GetValue(j) : std::string());
      std::string role;
      while (std::getline(playing, role, ','))
      {
        found = role == item ? static_cast<int>(j) : found;
      }
      found = names->GetValue(j) == item ? static_cast<int>(j) : found;
    }
    if (found < 0)
    {
      unknown = item;
      return false;
    }
    joints.insert(found);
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
  auto* roles = vtkStringArray::SafeDownCast(input->GetFieldData()->GetAbstractArray("JointRoles"));
  vtkDataArray* codes = input->GetCellData()->GetArray("FeatureCode");
  vtkDataArray* jointIndex = input->GetCellData()->GetArray("JointIndex");
  if (!names || !codes || !jointIndex)
  {
    vtkErrorMacro(<< "expected segmented trajectories (vtkMocapSegmentationFilter's port 0: cell "
                     "data FeatureCode and JointIndex, field data JointNames)");
    return 0;
  }
  std::set<int> joints;
  std::string unknown;
  if (!ResolveJoints(this->Joints, names, roles, joints, unknown))
  {
    vtkErrorMacro(<< "expected joints given by canonical role or joint name, found '" << unknown
                  << "'");
    return 0;
  }

  // The chosen joints' segment polylines, with their codes.
  vtkNew<vtkPolyData> lines;
  lines->SetPoints(input->GetPoints());
  vtkNew<vtkCellArray> cells;
  vtkNew<vtkDoubleArray> cellCodes;
  cellCodes->SetName("FeatureCode");
  std::set<double> distinct;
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
    cellCodes->InsertNextValue(codes->GetTuple1(cell));
    distinct.insert(codes->GetTuple1(cell));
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
  lines->GetCellData()->SetScalars(cellCodes);
  this->UpdateProgress(0.3);

  vtkNew<vtkColorSeries> palette;
  palette->SetColorScheme(vtkColorSeries::BREWER_QUALITATIVE_SET1);
  vtkNew<vtkLookupTable> lookup;
  lookup->IndexedLookupOn();
  lookup->SetNumberOfTableValues(static_cast<vtkIdType>(distinct.size()));
  int index = 0;
  for (double value : distinct)
  {
    const vtkColor3ub color = palette->GetColorRepeating(index);
    lookup->SetTableValue(
      index, color.GetRed() / 255.0, color.GetGreen() / 255.0, color.GetBlue() / 255.0, 1.0);
    lookup->SetAnnotation(vtkVariant(value), std::to_string(static_cast<long long>(value)));
    ++index;
  }
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(lines);
  mapper->SetLookupTable(lookup);
  mapper->SetScalarModeToUseCellData();
  mapper->UseLookupTableScalarRangeOn();
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetLineWidth(3.0);

  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(1.0, 1.0, 1.0);
  renderer->AddActor(actor);
  renderer->SetViewport(0.0, 0.0, 0.84, 0.92);
  vtkNew<vtkRenderer> overlay; // title and legend, outside the 3D viewport
  overlay->SetBackground(1.0, 1.0, 1.0);
  vtkNew<vtkScalarBarActor> legend;
  legend->SetLookupTable(lookup);
  legend->SetTitle("code");
  legend->SetMaximumNumberOfColors(static_cast<int>(distinct.size()));
  legend->GetTitleTextProperty()->SetColor(0.1, 0.1, 0.1);
  legend->GetAnnotationTextProperty()->SetColor(0.1, 0.1, 0.1);
  legend->SetPosition(0.86, 0.1);
  legend->SetWidth(0.12);
  legend->SetHeight(0.8);
  overlay->AddActor2D(legend);
  vtkNew<vtkTextActor> title;
  title->SetInput(this->Title ? this->Title : "");
  title->GetTextProperty()->SetFontSize(16);
  title->GetTextProperty()->SetColor(0.1, 0.1, 0.1);
  title->SetDisplayPosition(10, this->Size[1] - 26);
  overlay->AddActor2D(title);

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
  if (!vtkMocapOffscreenImage::Capture(window, output))
  {
    vtkErrorMacro(<< vtkMocapOffscreenImage::NoDisplay);
    return 0;
  }
  this->UpdateProgress(1.0);
  return 1;
}
