/*=========================================================================

  Program:   mocap
  Module:    vtkMocapMotionViewer.cxx

  Copyright (c) the mocap authors. BSD-3-Clause; see README.md.

=========================================================================*/
#include "vtkMocapMotionViewer.h"

#include "vtkActor.h"
#include "vtkCallbackCommand.h"
#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkInteractorStyleTrackballCamera.h"
#include "vtkMocapCodeColors.h"
#include "vtkMocapGroundGrid.h"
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
#include "vtkProperty2D.h"
#include "vtkRenderWindow.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkRenderer.h"
#include "vtkSliderRepresentation2D.h"
#include "vtkSliderWidget.h"
#include "vtkSmartPointer.h"
#include "vtkStringArray.h"
#include "vtkTextActor.h"
#include "vtkTextProperty.h"
#include "vtkUnsignedCharArray.h"
#include "vtkWindowToImageFilter.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkMocapMotionViewer);

namespace
{
// The timer's period: playback shows at most one tick's worth of frames per render.
constexpr int TickMilliseconds = 33;

// A sequence as the viewer shows it: its frames' codes, segment starts and root joint.
struct Shown
{
  vtkSmartPointer<vtkPolyData> Sequence;
  std::string Caption;
  long long Frames = 0;
  double Rate = 0;
  vtkIdType Joints = 0;
  int Root = 0;
  std::vector<std::uint64_t> Codes;     // per frame; all 0 without FeatureCode
  std::vector<long long> SegmentStarts; // first frame of each run of equal codes
  std::vector<std::string> FeatureIds;
  vtkDataArray* FrameIndex = nullptr; // the recording's frame numbers, when present
};

vtkSmartPointer<vtkTextActor> Text(int size, double grey)
{
  auto text = vtkSmartPointer<vtkTextActor>::New();
  text->GetTextProperty()->SetFontSize(size);
  text->GetTextProperty()->SetColor(grey, grey, grey);
  text->GetTextProperty()->ShadowOff();
  return text;
}
}

struct vtkMocapMotionViewer::Internals
{
  std::vector<Shown> Sequences;
  vtkNew<vtkRenderWindow> Window;
  vtkNew<vtkRenderer> Renderer;
  vtkSmartPointer<vtkRenderWindowInteractor> Interactor;
  vtkNew<vtkPolyData> Pose;
  vtkNew<vtkActor> Bones;
  vtkNew<vtkActor> Joints;
  vtkNew<vtkActor> Trajectory;
  vtkSmartPointer<vtkActor> Grid;
  vtkSmartPointer<vtkTextActor> Status = Text(15, 0.1);
  vtkSmartPointer<vtkTextActor> Features = Text(14, 0.15);
  vtkSmartPointer<vtkTextActor> Keys = Text(11, 0.4);
  vtkNew<vtkSliderRepresentation2D> SliderShape;
  vtkNew<vtkSliderWidget> Slider;
  vtkNew<vtkCallbackCommand> OnKey;
  vtkNew<vtkCallbackCommand> OnTimer;
  vtkNew<vtkCallbackCommand> OnSlide;
  vtkNew<vtkWindowToImageFilter> Image;
  int Timer = -1;
  bool Initialized = false;
};

//------------------------------------------------------------------------------
vtkMocapMotionViewer::vtkMocapMotionViewer()
  : Internal(new Internals)
{
}

//------------------------------------------------------------------------------
vtkMocapMotionViewer::~vtkMocapMotionViewer()
{
  if (this->Internal->Interactor)
  {
    this->Internal->Slider->SetInteractor(nullptr);
    this->Internal->Interactor->RemoveObserver(this->Internal->OnKey);
    this->Internal->Interactor->RemoveObserver(this->Internal->OnTimer);
  }
}

//------------------------------------------------------------------------------
void vtkMocapMotionViewer::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Sequences: " << this->Internal->Sequences.size() << "\n";
  os << indent << "Size: " << this->Size[0] << " x " << this->Size[1] << "\n";
  os << indent << "CurrentSequence: " << this->Sequence << "\n";
  os << indent << "CurrentFrame: " << this->Frame << "\n";
  os << indent << "Playing: " << (this->Playing ? "yes" : "no") << "\n";
  os << indent << "Controls: " << (this->Controls ? "on" : "off") << "\n";
}

//------------------------------------------------------------------------------
int vtkMocapMotionViewer::AddSequence(vtkPolyData* sequence, const char* caption)
{
  Shown shown;
  vtkIdType frames = 0;
  if (!sequence || !vtkMocapTimeSteps::FramesOf(sequence, frames, shown.Rate) || frames <= 0)
  {
    vtkErrorMacro(<< "expected a skeleton sequence (vtkMocapPolyData: field data JointNames, "
                     "JointParents, FrameRate), found "
                  << (sequence ? "another data set" : "none"));
    return -1;
  }
  shown.Sequence = sequence;
  shown.Caption = caption ? caption : "";
  shown.Frames = frames;
  shown.Joints = sequence->GetNumberOfPoints() / frames;
  shown.Root = std::max(0, vtkMocapPolyData::FindJoint(sequence->GetFieldData(), "root"));
  vtkDataArray* codes = sequence->GetPointData()->GetArray("FeatureCode");
  shown.FrameIndex = sequence->GetPointData()->GetArray("FrameIndex");
  for (long long f = 0; f < frames; ++f)
  {
    shown.Codes.push_back(codes ? vtkMocapPolyData::FeatureCode(codes, f * shown.Joints) : 0);
    if (f == 0 || shown.Codes[f] != shown.Codes[f - 1])
    {
      shown.SegmentStarts.push_back(f);
    }
  }
  if (auto* ids =
        vtkStringArray::SafeDownCast(sequence->GetFieldData()->GetAbstractArray("FeatureIds")))
  {
    for (vtkIdType i = 0; i < ids->GetNumberOfValues(); ++i)
    {
      shown.FeatureIds.push_back(ids->GetValue(i));
    }
  }
  this->Internal->Sequences.push_back(std::move(shown));
  this->Modified();
  return static_cast<int>(this->Internal->Sequences.size()) - 1;
}

//------------------------------------------------------------------------------
int vtkMocapMotionViewer::GetNumberOfSequences()
{
  return static_cast<int>(this->Internal->Sequences.size());
}

//------------------------------------------------------------------------------
long long vtkMocapMotionViewer::GetNumberOfFrames()
{
  return this->Internal->Sequences.empty() ? 0 : this->Internal->Sequences[this->Sequence].Frames;
}

//------------------------------------------------------------------------------
bool vtkMocapMotionViewer::Initialize(bool offScreen)
{
  Internals& in = *this->Internal;
  if (in.Initialized)
  {
    return true; // one window for the viewer's life
  }
  if (in.Sequences.empty())
  {
    vtkErrorMacro(<< "expected a sequence to show (AddSequence), found none");
    return false;
  }
  if (!vtkMocapOffscreenImage::HasDisplay())
  {
    vtkErrorMacro(<< vtkMocapOffscreenImage::NoDisplay);
    return false;
  }
  in.Window->SetSize(this->Size[0], this->Size[1]);
  in.Window->SetOffScreenRendering(offScreen ? 1 : 0);
  in.Window->SetWindowName("mocap view");
  in.Window->AddRenderer(in.Renderer);
  in.Image->SetInput(in.Window);
  in.Image->SetInputBufferTypeToRGB();
  in.Image->ReadFrontBufferOff();
  in.Renderer->SetBackground(1.0, 1.0, 1.0);

  vtkNew<vtkPolyDataMapper> boneMapper;
  boneMapper->SetInputData(in.Pose);
  boneMapper->ScalarVisibilityOff();
  in.Bones->SetMapper(boneMapper);
  in.Bones->GetProperty()->SetLineWidth(5.0);
  in.Bones->GetProperty()->SetRenderLinesAsTubes(true);
  vtkNew<vtkPolyDataMapper> jointMapper;
  jointMapper->SetInputData(in.Pose);
  jointMapper->ScalarVisibilityOff();
  in.Joints->SetMapper(jointMapper);
  in.Joints->GetProperty()->SetRepresentationToPoints();
  in.Joints->GetProperty()->SetPointSize(9.0);
  in.Joints->GetProperty()->SetRenderPointsAsSpheres(true);
  in.Joints->GetProperty()->SetColor(0.25, 0.25, 0.25);
  in.Renderer->AddActor(in.Bones);
  in.Renderer->AddActor(in.Joints);
  in.Renderer->AddActor(in.Trajectory);

  in.Status->GetTextProperty()->SetVerticalJustificationToTop();
  in.Status->SetDisplayPosition(12, this->Size[1] - 12);
  in.Features->GetTextProperty()->SetJustificationToLeft();
  in.Features->GetTextProperty()->SetVerticalJustificationToTop();
  in.Features->SetDisplayPosition(this->Size[0] * 3 / 4, this->Size[1] - 56);
  in.Keys->SetInput("space play/pause   Left/Right a frame   Home/End   n/p next/previous hit   "
                    "mouse: turn, pan, zoom   q quit");
  in.Keys->SetDisplayPosition(12, 8);
  in.Renderer->AddActor2D(in.Status);
  in.Renderer->AddActor2D(in.Features);
  if (this->Controls)
  {
    in.Renderer->AddActor2D(in.Keys);
  }

  // The interactor exists offscreen too: scripts and tests drive the viewer through it.
  in.Interactor = vtkSmartPointer<vtkRenderWindowInteractor>::New();
  vtkMocapOffscreenImage::UseSharedDisplay(in.Window);
  in.Interactor->SetRenderWindow(in.Window);
  vtkNew<vtkInteractorStyleTrackballCamera> style;
  in.Interactor->SetInteractorStyle(style);
  in.OnKey->SetClientData(this);
  in.OnKey->SetCallback(
    [](vtkObject* caller, unsigned long, void* self, void*)
    {
      auto* viewer = static_cast<vtkMocapMotionViewer*>(self);
      auto* interactor = static_cast<vtkRenderWindowInteractor*>(caller);
      if (viewer->PressKey(interactor->GetKeySym()))
      {
        viewer->Internal->OnKey->AbortFlagOn(); // not the style's too ('p' picks, 'w' wires)
        viewer->Render();
      }
    });
  in.OnKey->SetPassiveObserver(0);
  // Key presses arrive twice, as a key and as a character: both are the viewer's.
  in.Interactor->AddObserver(vtkCommand::KeyPressEvent, in.OnKey, 1.0);
  in.Interactor->AddObserver(vtkCommand::CharEvent, in.OnKey, 1.0);
  in.OnTimer->SetClientData(this);
  in.OnTimer->SetCallback(
    [](vtkObject*, unsigned long, void* self, void*)
    {
      auto* viewer = static_cast<vtkMocapMotionViewer*>(self);
      viewer->Tick();
      viewer->Render();
    });
  in.Interactor->AddObserver(vtkCommand::TimerEvent, in.OnTimer);

  in.SliderShape->SetMinimumValue(0.0);
  in.SliderShape->SetMaximumValue(1.0);
  in.SliderShape->GetPoint1Coordinate()->SetCoordinateSystemToNormalizedDisplay();
  in.SliderShape->GetPoint1Coordinate()->SetValue(0.05, 0.08);
  in.SliderShape->GetPoint2Coordinate()->SetCoordinateSystemToNormalizedDisplay();
  in.SliderShape->GetPoint2Coordinate()->SetValue(0.95, 0.08);
  in.SliderShape->SetSliderLength(0.015);
  in.SliderShape->SetSliderWidth(0.03);
  in.SliderShape->SetTubeWidth(0.006);
  in.SliderShape->SetLabelFormat("%.0f");
  in.SliderShape->GetSliderProperty()->SetColor(0.2, 0.2, 0.2);
  in.SliderShape->GetTubeProperty()->SetColor(0.7, 0.7, 0.7);
  in.SliderShape->GetCapProperty()->SetColor(0.5, 0.5, 0.5);
  in.SliderShape->GetLabelProperty()->SetColor(0.2, 0.2, 0.2);
  in.SliderShape->GetSelectedProperty()->SetColor(0.0, 0.45, 0.7);
  in.Slider->SetInteractor(in.Interactor);
  in.Slider->SetRepresentation(in.SliderShape);
  in.Slider->SetAnimationModeToJump();
  in.OnSlide->SetClientData(this);
  in.OnSlide->SetCallback(
    [](vtkObject*, unsigned long, void* self, void*)
    {
      auto* viewer = static_cast<vtkMocapMotionViewer*>(self);
      viewer->SetCurrentFrame(std::llround(viewer->Internal->SliderShape->GetValue()));
    });
  in.Slider->AddObserver(vtkCommand::InteractionEvent, in.OnSlide);
  in.Initialized = true;
  in.Interactor->Initialize();
  in.Slider->SetEnabled(this->Controls ? 1 : 0);
  this->ShowSequence();
  return true;
}

//------------------------------------------------------------------------------
void vtkMocapMotionViewer::ShowSequence()
{
  Internals& in = *this->Internal;
  const Shown& shown = in.Sequences[this->Sequence];
  // The root's path over the whole sequence, each step in its frame's code colour.
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> steps;
  vtkNew<vtkUnsignedCharArray> colors;
  colors->SetNumberOfComponents(3);
  for (long long f = 0; f < shown.Frames; ++f)
  {
    points->InsertNextPoint(shown.Sequence->GetPoint(f * shown.Joints + shown.Root));
    if (f > 0)
    {
      const vtkIdType step[2] = { f - 1, f };
      steps->InsertNextCell(2, step);
      double rgb[3];
      vtkMocapCodeColors::Color(shown.Codes[f], rgb);
      colors->InsertNextTuple3(255 * rgb[0], 255 * rgb[1], 255 * rgb[2]);
    }
  }
  vtkNew<vtkPolyData> path;
  path->SetPoints(points);
  path->SetLines(steps);
  path->GetCellData()->SetScalars(colors);
  vtkNew<vtkPolyDataMapper> pathMapper;
  pathMapper->SetInputData(path);
  pathMapper->SetScalarModeToUseCellData();
  pathMapper->SetColorModeToDirectScalars();
  in.Trajectory->SetMapper(pathMapper);
  in.Trajectory->GetProperty()->SetLineWidth(3.0);

  // The floor under everything the sequence does, the camera fitted to it.
  double bounds[6];
  shown.Sequence->GetPoints()->GetBounds(bounds);
  const double floorY = bounds[2];
  const double step = vtkMocapGroundGrid::Fit(bounds);
  if (in.Grid)
  {
    in.Renderer->RemoveActor(in.Grid);
  }
  in.Grid = vtkMocapGroundGrid::Actor(bounds, floorY, step);
  in.Renderer->AddActor(in.Grid);
  double center[3];
  for (int axis = 0; axis < 3; ++axis)
  {
    center[axis] = 0.5 * (bounds[2 * axis] + bounds[2 * axis + 1]);
  }
  vtkCamera* camera = in.Renderer->GetActiveCamera();
  camera->SetFocalPoint(center);
  camera->SetPosition(center[0], center[1], center[2] + 1.0);
  camera->SetViewUp(0, 1, 0);
  camera->Azimuth(30.0);
  camera->Elevation(15.0);
  camera->OrthogonalizeViewUp();
  in.Renderer->ResetCamera(bounds);
  in.SliderShape->SetMinimumValue(0.0);
  in.SliderShape->SetMaximumValue(static_cast<double>(std::max<long long>(shown.Frames - 1, 1)));
  this->ShowFrame();
}

//------------------------------------------------------------------------------
void vtkMocapMotionViewer::ShowFrame()
{
  Internals& in = *this->Internal;
  if (!in.Initialized)
  {
    return;
  }
  const Shown& shown = in.Sequences[this->Sequence];
  vtkMocapTimeSteps::ExtractPose(shown.Sequence, this->Frame, in.Pose);
  vtkNew<vtkCellArray> joints;
  for (vtkIdType j = 0; j < in.Pose->GetNumberOfPoints(); ++j)
  {
    joints->InsertNextCell(1, &j);
  }
  in.Pose->SetVerts(joints);
  double rgb[3];
  vtkMocapCodeColors::Color(shown.Codes[this->Frame], rgb);
  in.Bones->GetProperty()->SetColor(rgb);
  in.Status->SetInput(this->StatusText().c_str());
  in.Features->SetInput(("features on\n" + this->FeaturesOnText()).c_str());
  in.Features->GetTextProperty()->SetColor(0.15, 0.15, 0.15);
  in.SliderShape->SetValue(static_cast<double>(this->Frame));
  this->Modified();
}

//------------------------------------------------------------------------------
void vtkMocapMotionViewer::SetCurrentSequence(int sequence)
{
  if (this->Internal->Sequences.empty())
  {
    return;
  }
  const int last = static_cast<int>(this->Internal->Sequences.size()) - 1;
  this->Sequence = std::max(0, std::min(sequence, last));
  this->Frame = 0;
  if (this->Internal->Initialized)
  {
    this->ShowSequence();
  }
}

//------------------------------------------------------------------------------
void vtkMocapMotionViewer::SetCurrentFrame(long long frame)
{
  const long long frames = this->GetNumberOfFrames();
  this->Frame = std::max(0LL, std::min(frame, frames - 1));
  this->ShowFrame();
}

//------------------------------------------------------------------------------
void vtkMocapMotionViewer::Play()
{
  Internals& in = *this->Internal;
  this->Playing = true;
  if (in.Interactor && in.Timer < 0)
  {
    in.Timer = in.Interactor->CreateRepeatingTimer(TickMilliseconds);
  }
  this->ShowFrame();
}

//------------------------------------------------------------------------------
void vtkMocapMotionViewer::Pause()
{
  Internals& in = *this->Internal;
  this->Playing = false;
  if (in.Interactor && in.Timer >= 0)
  {
    in.Interactor->DestroyTimer(in.Timer);
    in.Timer = -1;
  }
  this->ShowFrame();
}

//------------------------------------------------------------------------------
void vtkMocapMotionViewer::Tick()
{
  if (!this->Playing || this->Internal->Sequences.empty())
  {
    return;
  }
  const Shown& shown = this->Internal->Sequences[this->Sequence];
  const long long step = std::max(1LL, std::llround(shown.Rate * TickMilliseconds / 1000.0));
  this->SetCurrentFrame((this->Frame + step) % shown.Frames);
}

//------------------------------------------------------------------------------
bool vtkMocapMotionViewer::PressKey(const char* keySym)
{
  const std::string key = keySym ? keySym : "";
  const long long frames = this->GetNumberOfFrames();
  if (key == "space")
  {
    this->Playing ? this->Pause() : this->Play();
  }
  else if (key == "Right")
  {
    this->SetCurrentFrame(this->Frame + 1);
  }
  else if (key == "Left")
  {
    this->SetCurrentFrame(this->Frame - 1);
  }
  else if (key == "Home")
  {
    this->SetCurrentFrame(0);
  }
  else if (key == "End")
  {
    this->SetCurrentFrame(frames - 1);
  }
  else if (key == "n" || key == "Next")
  {
    this->SetCurrentSequence(this->Sequence + 1);
  }
  else if (key == "p" || key == "Prior")
  {
    this->SetCurrentSequence(this->Sequence - 1);
  }
  else
  {
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
std::string vtkMocapMotionViewer::FeaturesOnText()
{
  if (this->Internal->Sequences.empty())
  {
    return "none";
  }
  const Shown& shown = this->Internal->Sequences[this->Sequence];
  std::string text;
  const std::uint64_t code = shown.Codes[this->Frame];
  for (std::size_t i = 0; i < shown.FeatureIds.size() && i < 64; ++i)
  {
    if ((code >> i) & 1U)
    {
      text += (text.empty() ? "" : "\n") + shown.FeatureIds[i];
    }
  }
  return text.empty() ? "none" : text;
}

//------------------------------------------------------------------------------
std::string vtkMocapMotionViewer::StatusText()
{
  if (this->Internal->Sequences.empty())
  {
    return "";
  }
  const Shown& shown = this->Internal->Sequences[this->Sequence];
  const auto segment =
    std::upper_bound(shown.SegmentStarts.begin(), shown.SegmentStarts.end(), this->Frame) -
    shown.SegmentStarts.begin();
  char line[160];
  const long long recorded = shown.FrameIndex
    ? static_cast<long long>(shown.FrameIndex->GetTuple1(this->Frame * shown.Joints))
    : this->Frame;
  std::snprintf(line, sizeof(line), "frame %lld (%lld of %lld)  %.2f s  segment %lld of %zu  %s",
    recorded, this->Frame + 1, shown.Frames, shown.Rate > 0 ? this->Frame / shown.Rate : 0.0,
    static_cast<long long>(segment), shown.SegmentStarts.size(),
    !this->Controls   ? ""
      : this->Playing ? "playing"
                      : "paused");
  std::string status = shown.Caption + "\n" + line;
  if (this->Internal->Sequences.size() > 1)
  {
    status += "   [" + std::to_string(this->Sequence + 1) + " of " +
      std::to_string(this->Internal->Sequences.size()) + "]";
  }
  return status;
}

//------------------------------------------------------------------------------
void vtkMocapMotionViewer::Render()
{
  if (this->Internal->Initialized)
  {
    this->Internal->Window->Render();
    this->Internal->Image->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkMocapMotionViewer::Start()
{
  if (this->Internal->Initialized)
  {
    this->Render();
    this->Internal->Interactor->Start();
  }
}

//------------------------------------------------------------------------------
vtkRenderWindow* vtkMocapMotionViewer::GetRenderWindow()
{
  return this->Internal->Window;
}

//------------------------------------------------------------------------------
vtkRenderWindowInteractor* vtkMocapMotionViewer::GetInteractor()
{
  return this->Internal->Interactor;
}

//------------------------------------------------------------------------------
vtkAlgorithm* vtkMocapMotionViewer::GetImage()
{
  return this->Internal->Image;
}
