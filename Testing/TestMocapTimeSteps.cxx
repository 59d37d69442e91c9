// SPDX-License-Identifier: BSD-3-Clause
// Skeleton sequences in a time-aware pipeline, on a real walk (CMU 07_01): the reader publishes a
// time step per frame and outputs one frame's pose when asked for a time, through
// vtkStreamingDemandDrivenPipeline's UPDATE_TIME_STEP; the feature filter gives the pose with
// its features computed over the whole walk; segmentation asks for the whole sequence; a few
// time steps rendered offscreen show the walker moving.
#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkDataObject.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkIntArray.h"
#include "vtkMocapFeatureFilter.h"
#include "vtkMocapPolyData.h"
#include "vtkMocapReader.h"
#include "vtkMocapSegmentationFilter.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkTable.h"
#include "vtkUnsignedCharArray.h"
#include "vtkWindowToImageFilter.h"

#include "MocapTestCheck.h"

#include <cmath>
#include <iostream>
#include <string>
#include <vector>

namespace
{
// The pixels of an image, to compare frames.
std::vector<unsigned char> Pixels(vtkImageData* image)
{
  vtkUnsignedCharArray* scalars =
    vtkUnsignedCharArray::SafeDownCast(image->GetPointData()->GetScalars());
  return std::vector<unsigned char>(
    scalars->GetPointer(0), scalars->GetPointer(0) + scalars->GetNumberOfValues());
}
}

int TestMocapTimeSteps(int, char*[])
{
  vtkNew<vtkMocapReader> reader;
  reader->SetFileName((std::string(MOCAP_DATA_DIR) + "/cmu-bvh/07/07_01.bvh").c_str());
  reader->UpdateInformation();
  vtkInformation* out = reader->GetOutputInformation(0);
  Check(out->Has(vtkStreamingDemandDrivenPipeline::TIME_STEPS()), "the reader publishes times");
  const int steps = out->Length(vtkStreamingDemandDrivenPipeline::TIME_STEPS());
  const double* times = out->Get(vtkStreamingDemandDrivenPipeline::TIME_STEPS());
  const double* range = out->Get(vtkStreamingDemandDrivenPipeline::TIME_RANGE());

  // No time asked for: the whole sequence.
  reader->Update();
  vtkNew<vtkPolyData> whole;
  whole->DeepCopy(reader->GetOutput());
  const vtkIdType joints =
    whole->GetFieldData()->GetAbstractArray("JointNames")->GetNumberOfValues();
  const double rate = whole->GetFieldData()->GetArray("FrameRate")->GetTuple1(0);
  const vtkIdType frames = whole->GetNumberOfPoints() / joints;
  std::cout << joints << " joints, " << frames << " frames\n";
  Check(joints > 20 && frames > 300, "07_01: every joint, every frame");
  Check(steps == frames && times[0] == 0.0 && std::abs(times[100] - 100 / rate) < 1e-12 && range &&
      range[0] == 0.0 && range[1] == times[steps - 1],
    "a time step per frame, frame / rate, and their range");

  // A time asked for through the pipeline's request: that frame's pose, joints and bones.
  out->Set(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP(), times[100]);
  reader->Update();
  vtkPolyData* pose = reader->GetOutput();
  Check(pose->GetNumberOfPoints() == joints && pose->GetNumberOfLines() == joints - 1,
    "frame 100: a point per joint, a line per bone");
  double a[3], b[3];
  pose->GetPoint(5, a);
  whole->GetPoint(100 * joints + 5, b);
  Check(a[0] == b[0] && a[1] == b[1] && a[2] == b[2], "joint 5 where the sequence has it at 100");
  Check(pose->GetPointData()->GetArray("FrameIndex")->GetTuple1(0) == 100, "the frame's arrays");
  Check(pose->GetInformation()->Get(vtkDataObject::DATA_TIME_STEP()) == times[100],
    "the pose carries its time");
  reader->UpdateTimeStep(times[100] + 0.4 / rate); // between frames: the frame begun
  Check(reader->GetOutput()->GetPointData()->GetArray("FrameIndex")->GetTuple1(0) == 100,
    "a time between frames shows the frame begun");
  reader->UpdateTimeStep(1e9);
  Check(reader->GetOutput()->GetPointData()->GetArray("FrameIndex")->GetTuple1(0) == frames - 1,
    "a time past the end shows the last frame");

  // Features at a time: computed over the whole walk, the frame's pose given.
  vtkNew<vtkMocapFeatureFilter> features;
  features->SetInputConnection(reader->GetOutputPort());
  features->SetFeatureNames("B.footRightBackRelLegLeft,B.footLeftBackRelLegRight");
  vtkNew<vtkMocapFeatureFilter> wholeFeatures;
  wholeFeatures->SetInputConnection(reader->GetOutputPort());
  wholeFeatures->SetFeatureNames("B.footRightBackRelLegLeft,B.footLeftBackRelLegRight");
  wholeFeatures->WholeSequenceOn();
  wholeFeatures->UpdateTimeStep(times[200]);
  Check(wholeFeatures->GetOutput()->GetNumberOfPoints() == joints * frames &&
      !wholeFeatures->GetOutputInformation(0)->Has(vtkStreamingDemandDrivenPipeline::TIME_STEPS()),
    "WholeSequence: every frame at any time, no time steps");
  vtkDataArray* wholeCodes = wholeFeatures->GetOutput()->GetPointData()->GetArray("FeatureCode");
  int changes = 0;
  for (vtkIdType f = 150; f < 260; f += 10)
  {
    features->UpdateTimeStep(times[f]);
    vtkPolyData* featured = features->GetOutput();
    vtkDataArray* codes = featured->GetPointData()->GetArray("FeatureCode");
    Check(featured->GetNumberOfPoints() == joints && codes &&
        vtkMocapPolyData::FeatureCode(codes, 3) ==
          vtkMocapPolyData::FeatureCode(wholeCodes, f * joints + 3),
      "the pose's features are the whole walk's at its frame");
    changes += f > 150 &&
      vtkMocapPolyData::FeatureCode(wholeCodes, f * joints) !=
        vtkMocapPolyData::FeatureCode(wholeCodes, (f - 10) * joints);
  }
  Check(changes > 0, "the feet alternate over those frames");
  Check(features->GetOutputInformation(0)->Has(vtkStreamingDemandDrivenPipeline::TIME_STEPS()) &&
      !features->GetOutputInformation(1)->Has(vtkStreamingDemandDrivenPipeline::TIME_STEPS()),
    "the featured poses change with time, the frame table does not");

  // Segmentation needs every frame: asked for a time, it asks its input for none.
  vtkNew<vtkMocapSegmentationFilter> segmentation;
  segmentation->SetInputConnection(features->GetOutputPort());
  segmentation->Update();
  const vtkIdType segments = segmentation->GetSegmentTable()->GetNumberOfRows();
  segmentation->UpdateTimeStep(times[120]);
  Check(segments > 5 && segmentation->GetSegmentTable()->GetNumberOfRows() == segments &&
      segmentation->GetOutput()->GetNumberOfPoints() == joints * frames,
    "segmentation at a time: the whole walk's segments");
  Check(!segmentation->GetOutputInformation(0)->Has(vtkStreamingDemandDrivenPipeline::TIME_STEPS()),
    "segments publish no time steps");

  // An animation: four time steps rendered offscreen, the camera fixed on the whole walk.
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(reader->GetOutputPort());
  mapper->ScalarVisibilityOff();
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetLineWidth(3);
  actor->GetProperty()->SetColor(0.1, 0.2, 0.6);
  vtkNew<vtkRenderer> renderer;
  renderer->AddActor(actor);
  renderer->SetBackground(1, 1, 1);
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetSize(240, 180);
  window->AddRenderer(renderer);
  double bounds[6];
  whole->GetBounds(bounds);
  renderer->ResetCamera(bounds);
  std::vector<std::vector<unsigned char>> images;
  for (const vtkIdType f : { vtkIdType(0), frames / 3, 2 * frames / 3, frames - 1 })
  {
    reader->UpdateTimeStep(times[f]);
    window->Render();
    Check(reader->GetOutput()->GetNumberOfPoints() == joints, "the mapper draws the pose");
    vtkNew<vtkWindowToImageFilter> grab;
    grab->SetInput(window);
    grab->Update();
    images.push_back(Pixels(grab->GetOutput()));
    std::size_t inked = 0;
    for (std::size_t p = 0; p < images.back().size(); p += 3)
    {
      inked += images.back()[p] < 128;
    }
    Check(inked > 30, "each frame draws a skeleton");
  }
  for (std::size_t k = 1; k < images.size(); ++k)
  {
    Check(images[k] != images[k - 1], "the walker moves from one time step to the next");
  }

  // WholeSequence: no time steps, the whole walk at any time.
  reader->WholeSequenceOn();
  reader->UpdateInformation();
  Check(!reader->GetOutputInformation(0)->Has(vtkStreamingDemandDrivenPipeline::TIME_STEPS()),
    "WholeSequence publishes no time steps");
  reader->UpdateTimeStep(times[100]);
  Check(reader->GetOutput()->GetNumberOfPoints() == joints * frames, "WholeSequence: every frame");
  return MocapTestResult();
}
