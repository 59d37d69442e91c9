/*=========================================================================

  Program:   mocap
  Module:    vtkMocapOffscreenImage.cxx

  Copyright (c) the mocap authors. BSD-3-Clause; see README.md.

=========================================================================*/
#include "vtkMocapOffscreenImage.h"

#include "vtkDataObject.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkNew.h"
#include "vtkRenderWindow.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkWindowToImageFilter.h"

//------------------------------------------------------------------------------
void vtkMocapOffscreenImage::SetOutputInformation(vtkInformation* outInfo, int width, int height)
{
  const int extent[6] = { 0, width - 1, 0, height - 1, 0, 0 };
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  vtkDataObject::SetPointDataActiveScalarInfo(outInfo, VTK_UNSIGNED_CHAR, 3);
}

//------------------------------------------------------------------------------
void vtkMocapOffscreenImage::Capture(vtkRenderWindow* window, vtkImageData* output)
{
  window->Render();
  vtkNew<vtkWindowToImageFilter> capture;
  capture->SetInput(window);
  capture->SetInputBufferTypeToRGB();
  capture->ReadFrontBufferOff();
  capture->Update();
  output->ShallowCopy(capture->GetOutput());
}
