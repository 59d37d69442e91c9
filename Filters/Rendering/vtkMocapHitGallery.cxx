/*=========================================================================

  Program:   mocap
  Module:    vtkMocapHitGallery.cxx

  Copyright (c) the mocap authors. BSD-3-Clause; see README.md.

=========================================================================*/
#include "vtkMocapHitGallery.h"

#include "vtkActor.h"
#include "vtkAlgorithmOutput.h"
#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkContextActor.h"
#include "vtkContextScene.h"
#include "vtkGlyph3D.h"
#include "vtkIdList.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMocapFlatPoses.h"
#include "vtkMocapHitSequences.h"
#include "vtkMocapIndex.h"
#include "vtkMocapOffscreenImage.h"
#include "vtkMocapPolyData.h"
#include "vtkMocapTimeSteps.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkRendererCollection.h"
#include "vtkSphereSource.h"
#include "vtkTable.h"
#include "vtkTextActor.h"
#include "vtkTextProperty.h"
#include "vtkTubeFilter.h"
#include "vtkUnsignedCharArray.h"

#include "Core/Motion.h"
#include "Core/ParameterRange.h"
#include "Core/Roles.h"

#include <Eigen/Geometry>

#include <cmath>
#include <cstdio>
#include <filesystem>

vtkStandardNewMacro(vtkMocapHitGallery);

// The hits' recordings as read for a table and an index: an animation's frames draw from them.
struct vtkMocapHitGallery::ReadHits
{
  std::vector<vtkMocapHitSequences::Hit> Hits;
  std::shared_ptr<mocap::Motion> Example; // the example input as a motion, when there is one
  vtkMTimeType ExampleTime = 0;
  vtkMTimeType TableTime = 0;
  vtkMTimeType IndexTime = 0;
  int FirstHit = 0;
  int MaximumHits = 0;
};
vtkCxxSetObjectMacro(vtkMocapHitGallery, Index, vtkMocapIndex);

namespace
{
struct Tile
{
  const mocap::Motion* Motion = nullptr;
  int First = 0;
  int Last = 0;
  std::string Label;
  bool IsExample = false;
  int Shown = -1; // an animation's one frame, or -1 for poses across First..Last
};

// The side of the body each joint is on: the joints from a left hip or shoulder down are left,
// likewise right, the rest the trunk and head (a clavicle role may be a joint both sides share).
enum class Side
{
  Centre,
  Left,
  Right,
};
std::vector<Side> JointSides(const mocap::Skeleton& skeleton)
{
  std::vector<Side> sides(skeleton.JointCount(), Side::Centre);
  const auto mark = [&](Side side, mocap::Role role)
  {
    const int first = skeleton.RoleJoint(role);
    for (int j = first; first >= 0 && j < skeleton.JointCount(); ++j)
    {
      // Parents come before their children: a joint is on the side when one above it is.
      for (int k = j; k >= 0; k = skeleton.Joints[k].Parent)
      {
        if (k == first)
        {
          sides[j] = side;
          break;
        }
      }
    }
  };
  mark(Side::Left, mocap::Role::LHip);
  mark(Side::Left, mocap::Role::LShoulder);
  mark(Side::Right, mocap::Role::RHip);
  mark(Side::Right, mocap::Role::RShoulder);
  return sides;
}

void AddColor(vtkUnsignedCharArray* colors, const double rgb[3])
{
  colors->InsertNextTuple3(255 * rgb[0], 255 * rgb[1], 255 * rgb[2]);
}

// The colours a tile draws with: the trunk's, the left limbs', the right limbs'.
struct Palette
{
  const double* Centre;
  const double* Left;
  const double* Right;
  const double* Of(Side side) const
  {
    return side == Side::Left ? this->Left : side == Side::Right ? this->Right : this->Centre;
  }
};

// The tile's poses, each root-centred in XZ, turned so the first pose faces +Z (the viewer)
// and then by the azimuth,
// standing on y = 0, placed left to right; returns the skeleton lines (a bone coloured by its
// child joint's side, a joint by its own) and the body height.
vtkNew<vtkPolyData> PoseStrip(const Tile& tile, int poses, double azimuthDegrees,
  const Palette& palette, double& height, double& width, std::vector<int>& frames, double& spacing)
{
  const mocap::Motion& motion = *tile.Motion;
  const std::vector<Side> sides = JointSides(motion.Skel);
  frames.clear();
  for (int i = 0; i < poses; ++i)
  {
    frames.push_back(tile.Shown >= 0 ? tile.Shown
        : poses == 1                 ? tile.First
                                     : tile.First + (tile.Last - tile.First) * i / (poses - 1));
  }
  const auto p = [&](int frame, mocap::Role role)
  { return Eigen::Vector3d(motion.Position(frame, role)); };
  // Heading from the tile's first frame's hip axis: forward = left x up (Y up, facing +Z).
  Eigen::Vector3d left = p(tile.First, mocap::Role::LHip) - p(tile.First, mocap::Role::RHip);
  left.y() = 0;
  const Eigen::Vector3d forward = left.cross(Eigen::Vector3d::UnitY());
  const double angle = std::atan2(forward.x(), forward.z());
  const Eigen::Matrix3d turn =
    Eigen::AngleAxisd(azimuthDegrees * M_PI / 180.0 - angle, Eigen::Vector3d::UnitY())
      .toRotationMatrix();
  // Only the body drawn: joints above the root role (Bandai's joint_Root, SMPL's root on the
  // floor) would draw a bone from the floor to the hips.
  const int rootJoint = motion.Skel.RoleJoint(mocap::Role::Root);
  std::vector<bool> inBody(motion.JointCount(), false);
  for (int j = 0; j < motion.JointCount(); ++j)
  {
    const int parent = motion.Skel.Joints[j].Parent;
    inBody[j] = j == rootJoint || (parent >= 0 && inBody[parent]);
  }
  // Over the poses drawn; in an animation over all the tile's frames, so that the floor and the
  // scale hold still while the actor jumps or crouches.
  std::vector<int> measured = frames;
  if (tile.Shown >= 0)
  {
    measured.clear();
    for (int frame = tile.First; frame <= tile.Last; ++frame)
    {
      measured.push_back(frame);
    }
  }
  double lowest = VTK_DOUBLE_MAX, highest = VTK_DOUBLE_MIN;
  for (int frame : measured)
  {
    for (int j = 0; j < motion.JointCount(); ++j)
    {
      if (!inBody[j])
      {
        continue;
      }
      lowest = std::min(lowest, motion.Position(frame, j).y());
      highest = std::max(highest, motion.Position(frame, j).y());
    }
  }
  height = std::max(highest - lowest, 1e-6);
  spacing = 0.75 * height;
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> lines;
  vtkNew<vtkUnsignedCharArray> jointColors, boneColors;
  jointColors->SetNumberOfComponents(3);
  boneColors->SetNumberOfComponents(3);
  for (std::size_t i = 0; i < frames.size(); ++i)
  {
    const Eigen::Vector3d root = p(frames[i], mocap::Role::Root);
    const vtkIdType base = points->GetNumberOfPoints();
    for (int j = 0; j < motion.JointCount(); ++j)
    {
      // Joints above the body are drawn at its root, out of sight.
      Eigen::Vector3d q = (inBody[j] ? Eigen::Vector3d(motion.Position(frames[i], j)) : root) -
        Eigen::Vector3d(root.x(), lowest, root.z());
      q = turn * q;
      points->InsertNextPoint(q.x() + spacing * static_cast<double>(i), q.y(), q.z());
      AddColor(jointColors, palette.Of(sides[j]));
      const int parent = motion.Skel.Joints[j].Parent;
      if (parent >= 0 && inBody[parent])
      {
        const vtkIdType segment[2] = { base + parent, base + j };
        lines->InsertNextCell(2, segment);
        AddColor(boneColors, palette.Of(sides[j]));
      }
    }
  }
  // The ground line under the poses.
  const vtkIdType a = points->InsertNextPoint(-0.4 * height, 0, 0);
  const vtkIdType b = points->InsertNextPoint(spacing * (poses - 1) + 0.4 * height, 0, 0);
  const vtkIdType ground[2] = { a, b };
  lines->InsertNextCell(2, ground);
  const double groundColor[3] = { 0.55, 0.55, 0.55 };
  AddColor(boneColors, groundColor);
  AddColor(jointColors, groundColor);
  AddColor(jointColors, groundColor);
  width = spacing * (poses - 1) + 0.8 * height;
  vtkNew<vtkPolyData> strip;
  strip->SetPoints(points);
  strip->SetLines(lines);
  strip->GetPointData()->SetScalars(jointColors);
  strip->GetCellData()->SetScalars(boneColors);
  return strip;
}

// The strip solid, for pixels: bones as tubes, joints as spheres, lit.
void AddSolidStrip(vtkPolyData* strip, double height, vtkRenderer* renderer)
{
  vtkNew<vtkTubeFilter> tubes;
  tubes->SetInputData(strip);
  tubes->SetRadius(0.012 * height);
  tubes->SetNumberOfSides(8);
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(12);
  sphere->SetPhiResolution(8);
  sphere->SetRadius(0.018 * height);
  vtkNew<vtkGlyph3D> joints;
  joints->SetInputData(strip);
  joints->SetSourceConnection(sphere->GetOutputPort());
  joints->ScalingOff();
  joints->SetColorModeToColorByScalar();
  // Bones take their cells' colours, joints their points'.
  for (vtkAlgorithm* part :
    { static_cast<vtkAlgorithm*>(tubes), static_cast<vtkAlgorithm*>(joints) })
  {
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputConnection(part->GetOutputPort());
    mapper->SetColorModeToDirectScalars();
    if (part == tubes.Get())
    {
      mapper->SetScalarModeToUseCellData();
    }
    else
    {
      mapper->SetScalarModeToUsePointData();
    }
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    renderer->AddActor(actor);
  }
}

// The strip flat, for vector graphics: its bones as 2D lines (stick figures), projected
// through the tile's orthographic camera (looking down -z at `center`, `scale` world units from
// the middle to the top) into the tile's `width` x `height` pixels, far bones first so that near
// ones cover them, over `background` when given (the renderer's is part of the raster GL2PS
// leaves out of SVG). VTK hands GL2PS 3D geometry only as a raster; 2D context items stay vector.
void AddFlatStrip(vtkPolyData* strip, vtkRenderer* renderer, const double center[2], double scale,
  int width, int height, const double* background)
{
  const double perUnit = 0.5 * height / scale;
  const auto pixel = [&](vtkIdType id, double& x, double& y)
  {
    const double* p = strip->GetPoint(id);
    x = 0.5 * width + (p[0] - center[0]) * perUnit;
    y = 0.5 * height + (p[1] - center[1]) * perUnit;
  };
  vtkCellArray* lines = strip->GetLines();
  auto* boneColors = vtkUnsignedCharArray::SafeDownCast(strip->GetCellData()->GetScalars());
  std::vector<std::pair<double, vtkIdType>> order; // mean depth, cell
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < lines->GetNumberOfCells(); ++c)
  {
    lines->GetCellAtId(c, ids);
    order.emplace_back(strip->GetPoint(ids->GetId(0))[2] + strip->GetPoint(ids->GetId(1))[2], c);
  }
  std::stable_sort(order.begin(), order.end());
  vtkNew<vtkMocapFlatPoses> poses;
  if (background)
  {
    poses->SetBackground(width, height, background);
  }
  for (const auto& [depth, c] : order)
  {
    lines->GetCellAtId(c, ids);
    double rgb[3], x0, y0, x1, y1;
    for (int k = 0; k < 3; ++k)
    {
      rgb[k] = boneColors->GetComponent(c, k) / 255.0;
    }
    pixel(ids->GetId(0), x0, y0);
    pixel(ids->GetId(1), x1, y1);
    poses->AddBone(x0, y0, x1, y1, rgb);
  }
  vtkNew<vtkContextActor> actor;
  actor->GetScene()->AddItem(poses);
  renderer->AddActor(actor);
}

// The example's tile: its frames clamped to the recording, its label with the range.
Tile ExampleTile(const mocap::Motion& example, int firstFrame, int lastFrame)
{
  const int last =
    std::clamp(lastFrame < 0 ? example.FrameCount - 1 : lastFrame, 0, example.FrameCount - 1);
  const int first = std::clamp(firstFrame, 0, last);
  char range[64];
  std::snprintf(range, sizeof(range), "  frames %d-%d", first, last);
  return { &example, first, last,
    "query  " + std::filesystem::path(example.SourcePath).filename().string() + range, true };
}

// The tile's label at its top; a narrow tile (an animation's) gives the file name a line of its
// own, the rank, frames and score under it.
void AddTileLabel(std::string text, const int tileSize[2], vtkRenderer* renderer)
{
  vtkNew<vtkTextActor> label;
  label->GetTextProperty()->SetFontSize(14);
  label->GetTextProperty()->SetColor(0.15, 0.15, 0.15);
  const std::size_t frameRange = text.find("  frames");
  const std::size_t name = text.find("  ");
  if (tileSize[0] < 600 && frameRange != std::string::npos && name < frameRange)
  {
    text = text.substr(name + 2, frameRange - name - 2) + "\n" + text.substr(0, name) +
      text.substr(frameRange);
    label->GetTextProperty()->SetFontSize(11);
    label->GetTextProperty()->SetVerticalJustificationToTop();
    label->SetPosition(6, tileSize[1] - 4);
  }
  else
  {
    label->SetPosition(6, tileSize[1] - 20);
  }
  label->SetInput(text.c_str());
  renderer->AddActor2D(label);
}

// How the tiles are drawn.
struct TileLook
{
  int Poses = 6;
  double Azimuth = 35.0;
  Palette Colors{ nullptr, nullptr, nullptr };
  int Size[2] = { 900, 150 };
  bool Flat = false;                  // for vector graphics: stick figures of 2D lines
  const double* Background = nullptr; // the tile's fill in flat drawing, if not white
};

// One tile: its poses (solid, or flat for vector graphics), its label, each pose's time in its
// recording under its feet, and an orthographic front view fitted to the strip with room for
// the label at the top and the times below.
void DrawTile(const Tile& tile, const TileLook& look, vtkRenderer* renderer)
{
  double height = 1, width = 1, spacing = 1;
  std::vector<int> frames;
  vtkNew<vtkPolyData> strip;
  strip->ShallowCopy(
    PoseStrip(tile, look.Poses, look.Azimuth, look.Colors, height, width, frames, spacing));
  if (!look.Flat)
  {
    AddSolidStrip(strip, height, renderer);
  }
  AddTileLabel(tile.Label, look.Size, renderer);
  const double rate = tile.Motion->FrameRate > 0 ? tile.Motion->FrameRate : 1;
  for (std::size_t i = 0; i < frames.size(); ++i)
  {
    char time[32];
    std::snprintf(time, sizeof(time), "%.2f s", frames[i] / rate);
    vtkNew<vtkTextActor> stamp;
    stamp->SetInput(time);
    stamp->GetTextProperty()->SetFontSize(11);
    stamp->GetTextProperty()->SetColor(0.35, 0.35, 0.35);
    stamp->GetTextProperty()->SetJustificationToCentered();
    stamp->GetPositionCoordinate()->SetCoordinateSystemToWorld();
    stamp->GetPositionCoordinate()->SetValue(spacing * static_cast<double>(i), -0.15 * height, 0);
    renderer->AddActor2D(stamp);
  }
  const double aspect = static_cast<double>(look.Size[0]) / look.Size[1];
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->ParallelProjectionOn();
  const double center[2] = { width / 2 - 0.4 * height, 0.49 * height };
  camera->SetFocalPoint(center[0], center[1], 0);
  camera->SetPosition(center[0], center[1], 10 * height);
  camera->SetViewUp(0, 1, 0);
  camera->SetParallelScale(std::max(0.69 * height, 0.52 * width / aspect));
  camera->SetClippingRange(5 * height, 15 * height);
  if (look.Flat)
  {
    AddFlatStrip(strip, renderer, center, camera->GetParallelScale(), look.Size[0], look.Size[1],
      look.Background);
  }
}
}

//------------------------------------------------------------------------------
vtkMocapHitGallery::vtkMocapHitGallery()
{
  this->SetNumberOfInputPorts(2);
}

//------------------------------------------------------------------------------
vtkMocapHitGallery::~vtkMocapHitGallery()
{
  this->SetIndex(nullptr);
}

//------------------------------------------------------------------------------
void vtkMocapHitGallery::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Index: " << this->Index << "\n";
  os << indent << "PosesPerHit: " << this->PosesPerHit << "\n";
  os << indent << "FirstHit: " << this->FirstHit << "\n";
  os << indent << "MaximumHits: " << this->MaximumHits << "\n";
  os << indent << "Columns: " << this->Columns << "\n";
  os << indent << "TileSize: " << this->TileSize[0] << " x " << this->TileSize[1] << "\n";
  os << indent << "ViewAzimuth: " << this->ViewAzimuth << "\n";
  os << indent << "ExampleFirstFrame: " << this->ExampleFirstFrame << "\n";
  os << indent << "ExampleLastFrame: " << this->ExampleLastFrame << "\n";
  os << indent << "HitColor: " << this->HitColor[0] << " " << this->HitColor[1] << " "
     << this->HitColor[2] << "\n";
  os << indent << "ExampleColor: " << this->ExampleColor[0] << " " << this->ExampleColor[1] << " "
     << this->ExampleColor[2] << "\n";
  os << indent << "LeftColor: " << this->LeftColor[0] << " " << this->LeftColor[1] << " "
     << this->LeftColor[2] << "\n";
  os << indent << "RightColor: " << this->RightColor[0] << " " << this->RightColor[1] << " "
     << this->RightColor[2] << "\n";
  os << indent << "ExampleBackground: " << this->ExampleBackground[0] << " "
     << this->ExampleBackground[1] << " " << this->ExampleBackground[2] << "\n";
  os << indent << "AnimationTime: " << this->AnimationTime << "\n";
  os << indent << "AnimationDuration: " << this->AnimationDuration << "\n";
}

//------------------------------------------------------------------------------
vtkMTimeType vtkMocapHitGallery::GetMTime()
{
  const vtkMTimeType mine = this->Superclass::GetMTime();
  return this->Index ? std::max(mine, this->Index->GetMTime()) : mine;
}

//------------------------------------------------------------------------------
const mocap::ParameterRange vtkMocapHitGallery::PosesRange{ "poses", "PosesPerHit", 1, 64 };
const mocap::ParameterRange vtkMocapHitGallery::ColumnsRange{ "columns", "Columns", 1, 64 };

//------------------------------------------------------------------------------
void vtkMocapHitGallery::GetGrid(int hits, bool withExample, int& rows, int& columns)
{
  const int tiles = std::max(1, hits + (withExample ? 1 : 0));
  const int perRow = std::max(1, this->Columns); // out of range it is refused, never divided by
  rows = (tiles + perRow - 1) / perRow;
  columns = std::min(perRow, tiles);
}

//------------------------------------------------------------------------------
void vtkMocapHitGallery::GetImageSize(int hits, bool withExample, int size[2])
{
  int rows = 0, columns = 0;
  this->GetGrid(hits, withExample, rows, columns);
  size[0] = this->TileSize[0] * columns;
  size[1] = this->TileSize[1] * rows;
}

//------------------------------------------------------------------------------
int vtkMocapHitGallery::FillInputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), port == 0 ? "vtkTable" : "vtkPolyData");
  if (port == 1)
  {
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  }
  return 1;
}

//------------------------------------------------------------------------------
int vtkMocapHitGallery::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkMocapTimeSteps::UnpublishAll(outputVector); // the same at every time
  mocap::Diagnostics outOfRange;
  if (!PosesRange.Check(this->PosesPerHit, mocap::ParameterSpelling::Property, outOfRange) ||
    !ColumnsRange.Check(this->Columns, mocap::ParameterSpelling::Property, outOfRange))
  {
    vtkErrorMacro(<< outOfRange.FirstError());
    return 0;
  }
  // A tile for each hit there is, up to MaximumHits: no blank tiles. The image's size is asked
  // for before the table exists, so the table's producer runs first (the gallery needs its rows
  // in any case, and drawing costs more than querying).
  int hits = this->MaximumHits;
  if (vtkAlgorithm* producer = this->GetInputAlgorithm(0, 0))
  {
    const int port = this->GetInputConnection(0, 0)->GetIndex();
    producer->Update(port);
    if (auto* table = vtkTable::SafeDownCast(producer->GetOutputDataObject(port)))
    {
      hits = static_cast<int>(
        std::clamp<vtkIdType>(table->GetNumberOfRows() - this->FirstHit, 0, this->MaximumHits));
    }
  }
  int size[2];
  this->GetImageSize(hits, this->GetNumberOfInputConnections(1) > 0, size);
  vtkMocapOffscreenImage::SetOutputInformation(
    outputVector->GetInformationObject(0), size[0], size[1]);
  return 1;
}

//------------------------------------------------------------------------------
int vtkMocapHitGallery::RequestUpdateExtent(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkMocapTimeSteps::RequestWholeSequences(inputVector, 2);
  return this->Superclass::RequestUpdateExtent(request, inputVector, outputVector);
}

//------------------------------------------------------------------------------
int vtkMocapHitGallery::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkMocapTimeSteps::ReleaseWholeSequences(inputVector, 2);
  if (!vtkMocapOffscreenImage::HasDisplay()) // before reading any recording
  {
    vtkErrorMacro(<< vtkMocapOffscreenImage::NoDisplay);
    return 0;
  }
  vtkTable* hits = vtkTable::GetData(inputVector[0], 0);
  vtkPolyData* exampleData =
    this->GetNumberOfInputConnections(1) > 0 ? vtkPolyData::GetData(inputVector[1], 0) : nullptr;
  vtkImageData* output = vtkImageData::GetData(outputVector, 0);
  // The motions to draw: the example, then each hit's document.
  mocap::Diagnostics diagnostics;
  if (!this->UpdateReadHits(hits, exampleData, diagnostics))
  {
    vtkErrorMacro(<< diagnostics.FirstError());
    return 0;
  }
  std::vector<Tile> tiles;
  if (this->Read->Example)
  {
    tiles.push_back(
      ExampleTile(*this->Read->Example, this->ExampleFirstFrame, this->ExampleLastFrame));
  }
  for (const vtkMocapHitSequences::Hit& hit : this->Read->Hits)
  {
    tiles.push_back({ hit.Motion.get(), hit.First, hit.Last, hit.Label, false });
  }
  // An animation's frame: each tile's frame at AnimationTime, at its recording's rate.
  this->AnimationDuration = 0;
  for (Tile& tile : tiles)
  {
    if (!mocap::MissingRoles(
          tile.Motion->Skel, { mocap::Role::Root, mocap::Role::LHip, mocap::Role::RHip })
           .empty())
    {
      vtkErrorMacro(<< "expected the roles root, lhip and rhip in " << tile.Motion->SourcePath
                    << " to place its poses");
      return 0;
    }
    const double rate = tile.Motion->FrameRate > 0 ? tile.Motion->FrameRate : 1;
    this->AnimationDuration =
      std::max(this->AnimationDuration, (tile.Last - tile.First + 1) / rate);
    if (this->AnimationTime >= 0)
    {
      tile.Shown = std::min(
        tile.Last, tile.First + static_cast<int>(std::floor(this->AnimationTime * rate + 1e-9)));
    }
  }
  this->UpdateProgress(0.4);

  // As RequestInformation sized it: a tile for each hit read.
  const int tileHits = static_cast<int>(this->Read->Hits.size());
  int size[2];
  this->GetImageSize(tileHits, exampleData != nullptr, size);
  int rows = 0, columns = 0;
  this->GetGrid(tileHits, exampleData != nullptr, rows, columns);
  // One window for the gallery's life: an animation renders into it frame after frame without
  // a new OpenGL context each time.
  if (!this->Window)
  {
    this->Window = vtkSmartPointer<vtkRenderWindow>::New();
    this->Window->SetOffScreenRendering(1);
  }
  vtkRenderWindow* window = this->Window;
  while (window->GetRenderers()->GetFirstRenderer())
  {
    window->RemoveRenderer(window->GetRenderers()->GetFirstRenderer());
  }
  window->SetSize(size[0], size[1]);
  TileLook look;
  look.Poses = this->AnimationTime >= 0 ? 1 : this->PosesPerHit;
  look.Azimuth = this->ViewAzimuth;
  look.Size[0] = this->TileSize[0];
  look.Size[1] = this->TileSize[1];
  look.Flat = this->VectorFileName && *this->VectorFileName;
  for (int t = 0; t < rows * columns; ++t)
  {
    const int row = t / columns, column = t % columns;
    vtkNew<vtkRenderer> renderer;
    renderer->SetViewport(static_cast<double>(column) / columns,
      1.0 - static_cast<double>(row + 1) / rows, static_cast<double>(column + 1) / columns,
      1.0 - static_cast<double>(row) / rows);
    const bool filled = t < static_cast<int>(tiles.size());
    const bool highlighted = filled && tiles[t].IsExample;
    const double white[3] = { 1.0, 1.0, 1.0 };
    renderer->SetBackground(highlighted ? this->ExampleBackground : white);
    window->AddRenderer(renderer);
    if (filled)
    {
      look.Colors = { highlighted ? this->ExampleColor : this->HitColor, this->LeftColor,
        this->RightColor };
      look.Background = highlighted ? this->ExampleBackground : nullptr;
      DrawTile(tiles[t], look, renderer);
    }
  }
  if (!this->Capture(window, output))
  {
    return 0;
  }
  this->UpdateProgress(1.0);
  return 1;
}

//------------------------------------------------------------------------------
bool vtkMocapHitGallery::UpdateReadHits(
  vtkTable* hits, vtkPolyData* exampleData, mocap::Diagnostics& diagnostics)
{
  // Reading the hits' recordings takes most of the time; rendering them all the rest. What was
  // read serves again while the example, the table, the index and the rows stay (an animation's
  // frames).
  const vtkMTimeType indexTime = this->Index ? this->Index->GetMTime() : 0;
  const vtkMTimeType exampleTime = exampleData ? exampleData->GetMTime() : 0;
  if (this->Read && this->Read->ExampleTime == exampleTime &&
    this->Read->TableTime == hits->GetMTime() && this->Read->IndexTime == indexTime &&
    this->Read->FirstHit == this->FirstHit && this->Read->MaximumHits == this->MaximumHits)
  {
    return true;
  }
  this->Read.reset();
  auto read = std::make_shared<ReadHits>();
  if (exampleData)
  {
    read->Example = std::make_shared<mocap::Motion>();
    if (!vtkMocapPolyData::ToMotion(exampleData, *read->Example, diagnostics))
    {
      return false;
    }
  }
  read->ExampleTime = exampleTime;
  if (!vtkMocapHitSequences::ReadHits(this->Index, hits, this->FirstHit, this->MaximumHits,
        read->Hits, diagnostics, [this](double done) { this->UpdateProgress(0.4 * done); }))
  {
    return false;
  }
  read->TableTime = hits->GetMTime();
  read->IndexTime = indexTime;
  read->FirstHit = this->FirstHit;
  read->MaximumHits = this->MaximumHits;
  this->Read = read;
  return true;
}
