/*=========================================================================

  Program:   mocap
  Module:    vtkMocapTimeSteps.cxx

  Copyright (c) the mocap authors. BSD-3-Clause; see README.md.

=========================================================================*/
#include "vtkMocapTimeSteps.h"

#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkDataObject.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationIntegerKey.h"
#include "vtkInformationIntegerRequestKey.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace
{
// WHOLE_SEQUENCE's kind: a request the source meets again when its data is not what was asked.
class vtkInformationMocapWholeSequenceKey : public vtkInformationIntegerRequestKey
{
public:
  vtkInformationMocapWholeSequenceKey(const char* name, const char* location)
    : vtkInformationIntegerRequestKey(name, location)
  {
    this->DataKey = vtkMocapTimeSteps::DATA_WHOLE_SEQUENCE();
  }
};
}

vtkInformationKeyMacro(vtkMocapTimeSteps, DATA_WHOLE_SEQUENCE, Integer);
vtkInformationKeySubclassMacro(vtkMocapTimeSteps, WHOLE_SEQUENCE, MocapWholeSequence, Integer);

//------------------------------------------------------------------------------
void vtkMocapTimeSteps::Publish(vtkInformation* outInfo, vtkIdType frames, double rate)
{
  if (frames <= 0 || rate <= 0)
  {
    vtkMocapTimeSteps::Unpublish(outInfo);
    return;
  }
  std::vector<double> times(static_cast<std::size_t>(frames));
  for (vtkIdType f = 0; f < frames; ++f)
  {
    times[f] = f / rate;
  }
  outInfo->Set(
    vtkStreamingDemandDrivenPipeline::TIME_STEPS(), times.data(), static_cast<int>(times.size()));
  const double range[2] = { times.front(), times.back() };
  outInfo->Set(vtkStreamingDemandDrivenPipeline::TIME_RANGE(), range, 2);
}

//------------------------------------------------------------------------------
void vtkMocapTimeSteps::Unpublish(vtkInformation* outInfo)
{
  outInfo->Remove(vtkStreamingDemandDrivenPipeline::TIME_STEPS());
  outInfo->Remove(vtkStreamingDemandDrivenPipeline::TIME_RANGE());
}

//------------------------------------------------------------------------------
void vtkMocapTimeSteps::UnpublishAll(vtkInformationVector* outputVector)
{
  for (int port = 0; port < outputVector->GetNumberOfInformationObjects(); ++port)
  {
    vtkMocapTimeSteps::Unpublish(outputVector->GetInformationObject(port));
  }
}

//------------------------------------------------------------------------------
void vtkMocapTimeSteps::RequestWholeSequences(vtkInformationVector** inputVector, int ports)
{
  for (int port = 0; port < ports; ++port)
  {
    for (int c = 0; c < inputVector[port]->GetNumberOfInformationObjects(); ++c)
    {
      vtkInformation* inInfo = inputVector[port]->GetInformationObject(c);
      inInfo->Remove(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP());
      inInfo->Set(vtkMocapTimeSteps::WHOLE_SEQUENCE(), 1);
    }
  }
}

//------------------------------------------------------------------------------
void vtkMocapTimeSteps::ReleaseWholeSequences(vtkInformationVector** inputVector, int ports)
{
  for (int port = 0; port < ports; ++port)
  {
    for (int c = 0; c < inputVector[port]->GetNumberOfInformationObjects(); ++c)
    {
      inputVector[port]->GetInformationObject(c)->Remove(vtkMocapTimeSteps::WHOLE_SEQUENCE());
    }
  }
}

//------------------------------------------------------------------------------
vtkIdType vtkMocapTimeSteps::RequestedFrame(vtkInformation* outInfo, vtkIdType frames, double rate)
{
  if (!outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP()) ||
    outInfo->Get(vtkMocapTimeSteps::WHOLE_SEQUENCE()) == 1 || frames <= 0 || rate <= 0)
  {
    return -1;
  }
  const double time = outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP());
  // The published times are frame / rate: the small allowance keeps each on its own frame.
  const double frame = std::floor(time * rate + 1e-6);
  return static_cast<vtkIdType>(std::clamp(frame, 0.0, static_cast<double>(frames - 1)));
}

//------------------------------------------------------------------------------
bool vtkMocapTimeSteps::FramesOf(vtkPolyData* sequence, vtkIdType& frames, double& rate)
{
  vtkFieldData* fields = sequence->GetFieldData();
  vtkAbstractArray* names = fields->GetAbstractArray("JointNames");
  vtkDataArray* rates = fields->GetArray("FrameRate");
  if (!names || names->GetNumberOfValues() == 0 || !rates || rates->GetNumberOfTuples() == 0)
  {
    return false;
  }
  frames = sequence->GetNumberOfPoints() / names->GetNumberOfValues();
  rate = rates->GetTuple1(0);
  return true;
}

//------------------------------------------------------------------------------
void vtkMocapTimeSteps::ExtractPose(vtkPolyData* sequence, vtkIdType frame, vtkPolyData* pose)
{
  vtkFieldData* fields = sequence->GetFieldData();
  const vtkIdType joints = fields->GetAbstractArray("JointNames")->GetNumberOfValues();
  auto* parents = vtkIntArray::SafeDownCast(fields->GetAbstractArray("JointParents"));
  pose->Initialize();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(joints);
  vtkPointData* from = sequence->GetPointData();
  vtkPointData* to = pose->GetPointData();
  to->CopyAllocate(from, joints);
  for (vtkIdType j = 0; j < joints; ++j)
  {
    points->SetPoint(j, sequence->GetPoint(frame * joints + j));
    to->CopyData(from, frame * joints + j, j);
  }
  pose->SetPoints(points);
  vtkNew<vtkCellArray> bones;
  for (vtkIdType j = 0; parents && j < joints; ++j)
  {
    const int parent = parents->GetValue(j);
    if (parent >= 0)
    {
      const vtkIdType bone[2] = { parent, j };
      bones->InsertNextCell(2, bone);
    }
  }
  pose->SetLines(bones);
  pose->GetFieldData()->PassData(fields);
  pose->GetInformation()->Remove(vtkMocapTimeSteps::DATA_WHOLE_SEQUENCE());
  double rate = 0;
  vtkIdType frames = 0;
  if (vtkMocapTimeSteps::FramesOf(sequence, frames, rate) && rate > 0)
  {
    pose->GetInformation()->Set(vtkDataObject::DATA_TIME_STEP(), frame / rate);
  }
}

//------------------------------------------------------------------------------
vtkIdType vtkMocapTimeSteps::OutputAtRequestedTime(
  vtkInformation* outInfo, vtkPolyData* sequence, vtkPolyData* output, bool wholeSequence)
{
  vtkIdType frames = 0;
  double rate = 0;
  const vtkIdType frame = !wholeSequence && vtkMocapTimeSteps::FramesOf(sequence, frames, rate)
    ? vtkMocapTimeSteps::RequestedFrame(outInfo, frames, rate)
    : -1;
  if (frame < 0)
  {
    output->ShallowCopy(sequence);
    output->GetInformation()->Remove(vtkDataObject::DATA_TIME_STEP());
    output->GetInformation()->Set(vtkMocapTimeSteps::DATA_WHOLE_SEQUENCE(), 1);
    return -1;
  }
  vtkMocapTimeSteps::ExtractPose(sequence, frame, output);
  return frame;
}
