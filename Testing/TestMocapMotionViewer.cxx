// SPDX-License-Identifier: BSD-3-Clause
// vtkMocapMotionViewer driven as a user drives it, by events injected through its interactor:
// space plays, timer ticks advance at the recording's rate, arrows and Home/End step, n/p change
// the sequence, a click on the slider jumps; the features listed are those on at the frame; the
// window, after the script, compared with Data/Baseline/TestMocapMotionViewer.png.
#include "MocapImageTest.h"
#include "MocapTestCheck.h"
#include "vtkCommand.h"
#include "vtkMocapFeatureFilter.h"
#include "vtkMocapMotionViewer.h"
#include "vtkMocapReader.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkTable.h"

#include <iostream>
#include <string>

namespace
{
void Press(vtkRenderWindowInteractor* interactor, const char* key)
{
  interactor->SetKeySym(key);
  interactor->SetKeyCode(key[1] == '\0' ? key[0] : 0);
  interactor->InvokeEvent(vtkCommand::KeyPressEvent);
}

void Tick(vtkRenderWindowInteractor* interactor, int ticks)
{
  for (int i = 0; i < ticks; ++i)
  {
    interactor->InvokeEvent(vtkCommand::TimerEvent);
  }
}

// A left click at pixel (x, y), y from the bottom, as the X interactor would pass it on.
void Click(vtkRenderWindowInteractor* interactor, int x, int y)
{
  interactor->SetEventPosition(x, y);
  interactor->InvokeEvent(vtkCommand::MouseMoveEvent);
  interactor->InvokeEvent(vtkCommand::LeftButtonPressEvent);
  interactor->InvokeEvent(vtkCommand::LeftButtonReleaseEvent);
}
}

int TestMocapMotionViewer(int argc, char* argv[])
{
  vtkNew<vtkMocapReader> reader;
  reader->SetFileName((std::string(MOCAP_DATA_DIR) + "/cmu-amc/amc/07_01-walk.amc").c_str());
  vtkNew<vtkMocapFeatureFilter> features;
  features->SetInputConnection(reader->GetOutputPort());
  features->SetFeatureNames("A.footRightBack,A.footLeftBack,A.handRightLift");
  features->Update();
  vtkNew<vtkPolyData> walk;
  walk->ShallowCopy(features->GetOutput());
  vtkNew<vtkMocapMotionViewer> viewer;
  Check(viewer->AddSequence(walk, "07_01-walk.amc") == 0,
    "viewer->AddSequence(walk, \"07_01-walk.amc\") == 0");
  Check(viewer->AddSequence(walk, "07_01-walk.amc again") == 1,
    "viewer->AddSequence(walk, \"07_01-walk.amc again\") == 1");
  viewer->SetSize(800, 500);
  Check(viewer->Initialize(true), "viewer->Initialize(true)");
  vtkRenderWindowInteractor* interactor = viewer->GetInteractor();
  const long long frames = viewer->GetNumberOfFrames();
  Check(frames == 316, "frames == 316");

  // Paused, a tick does nothing; playing, a tick is 33 ms of the 120 Hz walk: 4 frames.
  Tick(interactor, 3);
  Check(viewer->GetCurrentFrame() == 0 && !viewer->GetPlaying(),
    "viewer->GetCurrentFrame() == 0 && !viewer->GetPlaying()");
  Press(interactor, "space");
  Check(viewer->GetPlaying(), "viewer->GetPlaying()");
  Tick(interactor, 10);
  Check(viewer->GetCurrentFrame() == 40, "viewer->GetCurrentFrame() == 40");
  Press(interactor, "space");
  Tick(interactor, 5);
  Check(!viewer->GetPlaying() && viewer->GetCurrentFrame() == 40,
    "!viewer->GetPlaying() && viewer->GetCurrentFrame() == 40");
  Press(interactor, "Right");
  Press(interactor, "Right");
  Press(interactor, "Left");
  Check(viewer->GetCurrentFrame() == 41, "viewer->GetCurrentFrame() == 41");
  Press(interactor, "End");
  Check(viewer->GetCurrentFrame() == frames - 1, "viewer->GetCurrentFrame() == frames - 1");
  Press(interactor, "Right"); // clamped
  Check(viewer->GetCurrentFrame() == frames - 1, "viewer->GetCurrentFrame() == frames - 1");
  // Playback loops at the end.
  Press(interactor, "space");
  Tick(interactor, 1);
  Check(viewer->GetCurrentFrame() == 3, "viewer->GetCurrentFrame() == 3");
  Press(interactor, "space");
  Press(interactor, "Home");
  Check(viewer->GetCurrentFrame() == 0, "viewer->GetCurrentFrame() == 0");

  // n and p step through the sequences (the hits), each from its first frame.
  Press(interactor, "Right");
  Press(interactor, "n");
  Check(viewer->GetCurrentSequence() == 1 && viewer->GetCurrentFrame() == 0,
    "viewer->GetCurrentSequence() == 1 && viewer->GetCurrentFrame() == 0");
  Check(viewer->StatusText().find("07_01-walk.amc again\n") == 0,
    "viewer->StatusText().find(\"07_01-walk.amc again\\n\") == 0");
  Check(viewer->StatusText().find("[2 of 2]") != std::string::npos,
    "viewer->StatusText().find(\"[2 of 2]\") != std::string::npos");
  Press(interactor, "n"); // clamped
  Check(viewer->GetCurrentSequence() == 1, "viewer->GetCurrentSequence() == 1");
  Press(interactor, "p");
  Check(viewer->GetCurrentSequence() == 0, "viewer->GetCurrentSequence() == 0");

  // A click halfway along the slider (5 % to 95 % of the width, at 8 % of the height) jumps to
  // the middle of the walk.
  Click(interactor, 400, 40);
  const long long middle = viewer->GetCurrentFrame();
  Check(middle > frames / 2 - 8 && middle < frames / 2 + 8,
    "middle > frames / 2 - 8 && middle < frames / 2 + 8");

  // The features listed are those on at the frame, as the feature filter says.
  auto* table = vtkTable::SafeDownCast(features->GetOutputDataObject(1));
  for (const long long frame : { 0LL, 40LL, 100LL, 200LL, middle })
  {
    viewer->SetCurrentFrame(frame);
    std::string expected;
    for (const char* id : { "A.footRightBack", "A.footLeftBack", "A.handRightLift" })
    {
      if (table->GetValueByName(frame, id).ToInt() != 0)
      {
        expected += (expected.empty() ? "" : "\n") + std::string(id);
      }
    }
    Check(viewer->FeaturesOnText() == (expected.empty() ? "none" : expected),
      "viewer->FeaturesOnText() == (expected.empty() ? \"none\" : expected)");
  }
  viewer->SetCurrentFrame(100);
  Check(viewer->StatusText().find("frame 100 (101 of 316)  0.83 s") != std::string::npos,
    "viewer->StatusText().find(\"frame 100 (101 of 316)  0.83 s\") != std::string::npos");
  std::cout << viewer->StatusText() << "\n" << viewer->FeaturesOnText() << "\n";
  viewer->Print(std::cout);

  viewer->SetCurrentFrame(41); // the right foot behind: a colour and a feature listed
  viewer->Render();
  viewer->GetImage()->Update();
  return MocapTestResult() == EXIT_SUCCESS
    ? MocapCompareWithBaseline(viewer->GetImage(), argc, argv)
    : EXIT_FAILURE;
}
