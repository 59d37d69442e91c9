/*=========================================================================

  Program:   mocap
  Module:    vtkMocapOffscreenImage.cxx

  Copyright (c) the mocap authors. BSD-3-Clause; see README.md.

=========================================================================*/
#include "vtkMocapOffscreenImage.h"

#include "vtkChartXY.h"
#include "vtkContextScene.h"
#include "vtkContextView.h"
#include "vtkDataObject.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkNew.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkTextProperty.h"
#include "vtkWindowToImageFilter.h"

#include <X11/Xlib.h>

#include <chrono>
#include <cstdlib>
#include <thread>

namespace
{
// One X connection for every offscreen image of the process, opened with retries: Xvfb refuses
// rapid connection attempts now and then (733 of 3000 XOpenDisplay calls in a row failed, each
// then succeeding within a few retries), and VTK 9.1 aborts with "bad X server connection" when
// its own single attempt fails. Never closed: it ends with the process.
void* SharedDisplay()
{
  static Display* const display = []
  {
    Display* opened = nullptr;
    const char* name = std::getenv("DISPLAY");
    for (int attempt = 0; name && *name && attempt < 100 && !opened; ++attempt)
    {
      opened = XOpenDisplay(nullptr);
      if (!opened)
      {
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
      }
    }
    return opened;
  }();
  return display;
}
}

//------------------------------------------------------------------------------
void vtkMocapOffscreenImage::SetOutputInformation(vtkInformation* outInfo, int width, int height)
{
  const int extent[6] = { 0, width - 1, 0, height - 1, 0, 0 };
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  vtkDataObject::SetPointDataActiveScalarInfo(outInfo, VTK_UNSIGNED_CHAR, 3);
}

//------------------------------------------------------------------------------
bool vtkMocapOffscreenImage::HasDisplay()
{
  return SharedDisplay() != nullptr;
}

//------------------------------------------------------------------------------
void vtkMocapOffscreenImage::UseSharedDisplay(vtkRenderWindow* window)
{
  window->SetDisplayId(SharedDisplay());
}

//------------------------------------------------------------------------------
bool vtkMocapOffscreenImage::Capture(vtkRenderWindow* window, vtkImageData* output)
{
  // VTK 9.1 aborts the process when it renders without an X server: refuse first.
  if (!vtkMocapOffscreenImage::HasDisplay())
  {
    return false;
  }
  // vtkContextView attaches an X interactor, which the first Render initialises on a connection
  // of its own and crashes in XSync when that connection failed. An offscreen image needs none.
  window->SetInteractor(nullptr);
  vtkMocapOffscreenImage::UseSharedDisplay(window);
  window->Render();
  vtkNew<vtkWindowToImageFilter> capture;
  capture->SetInput(window);
  capture->SetInputBufferTypeToRGB();
  capture->ReadFrontBufferOff();
  capture->Update();
  output->ShallowCopy(capture->GetOutput());
  return true;
}

//------------------------------------------------------------------------------
void vtkMocapOffscreenImage::SetUpChart(
  vtkContextView* view, vtkChartXY* chart, int width, int height, const char* title)
{
  view->GetRenderWindow()->SetOffScreenRendering(1);
  view->GetRenderWindow()->SetSize(width, height);
  view->GetRenderer()->SetBackground(1.0, 1.0, 1.0);
  view->GetScene()->AddItem(chart);
  chart->SetTitle(title ? title : "");
  chart->GetTitleProperties()->SetFontSize(16);
}
