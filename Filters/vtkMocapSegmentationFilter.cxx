/*=========================================================================

  Program:   mocap
  Module:    vtkMocapSegmentationFilter.cxx

  Copyright (c) the mocap authors. BSD-3-Clause; see README.md.

=========================================================================*/
#include "vtkMocapSegmentationFilter.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkMocapPolyData.h"
#include "vtkMocapTimeSteps.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"
#include "vtkTable.h"
#include "vtkTypeUInt64Array.h"
#include "vtkUnsignedCharArray.h"

#include "Segmentation/Segment.h"

#include <string>
#include <vector>

vtkStandardNewMacro(vtkMocapSegmentationFilter);

namespace
{
template <typename ArrayT>
vtkNew<ArrayT> Named(const char* name)
{
  vtkNew<ArrayT> array;
  array->SetName(name);
  return array;
}
}

//------------------------------------------------------------------------------
vtkMocapSegmentationFilter::vtkMocapSegmentationFilter()
{
  this->SetNumberOfOutputPorts(2);
}

//------------------------------------------------------------------------------
void vtkMocapSegmentationFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}

//------------------------------------------------------------------------------
vtkTable* vtkMocapSegmentationFilter::GetSegmentTable()
{
  return vtkTable::SafeDownCast(this->GetOutputDataObject(1));
}

//------------------------------------------------------------------------------
int vtkMocapSegmentationFilter::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

//------------------------------------------------------------------------------
int vtkMocapSegmentationFilter::FillOutputPortInformation(int port, vtkInformation* info)
{
  if (port == 1)
  {
    info->Set(vtkDataObject::DATA_TYPE_NAME(), "vtkTable");
    return 1;
  }
  return this->Superclass::FillOutputPortInformation(port, info);
}

//------------------------------------------------------------------------------
int vtkMocapSegmentationFilter::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkMocapTimeSteps::UnpublishAll(outputVector); // the same at every time
  return 1;
}

//------------------------------------------------------------------------------
int vtkMocapSegmentationFilter::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  vtkMocapTimeSteps::RequestWholeSequences(inputVector, 1);
  return 1;
}

//------------------------------------------------------------------------------
int vtkMocapSegmentationFilter::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkMocapTimeSteps::ReleaseWholeSequences(inputVector, 1);
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  vtkTable* table = vtkTable::GetData(outputVector, 1);

  vtkDataArray* codes = input->GetPointData()->GetArray("FeatureCode");
  auto* ids = vtkStringArray::SafeDownCast(input->GetFieldData()->GetAbstractArray("FeatureIds"));
  auto* names = vtkStringArray::SafeDownCast(input->GetFieldData()->GetAbstractArray("JointNames"));
  vtkDataArray* rate = input->GetFieldData()->GetArray("FrameRate");
  if (!codes || !ids || !names || !rate || names->GetNumberOfValues() == 0)
  {
    vtkErrorMacro(<< "expected a featured skeleton sequence (vtkMocapFeatureFilter's output: point "
                     "array FeatureCode, field data FeatureIds, JointNames, FrameRate), found "
                  << (codes ? "" : "no FeatureCode ") << (ids ? "" : "no FeatureIds ")
                  << (names ? "" : "no JointNames ") << (rate ? "" : "no FrameRate"));
    return 0;
  }
  const vtkIdType jointCount = names->GetNumberOfValues();
  const vtkIdType frameCount = input->GetNumberOfPoints() / jointCount;
  std::vector<std::uint64_t> frameCodes(frameCount);
  for (vtkIdType t = 0; t < frameCount; ++t)
  {
    frameCodes[t] = vtkMocapPolyData::FeatureCode(codes, t * jointCount);
  }
  const std::vector<mocap::Segment> segments = mocap::SegmentCodes(frameCodes);
  this->UpdateProgress(0.3);

  output->SetPoints(input->GetPoints());
  output->GetPointData()->PassData(input->GetPointData());
  output->GetFieldData()->PassData(input->GetFieldData());
  vtkNew<vtkCellArray> lines;
  auto segmentIndex = Named<vtkIntArray>("SegmentIndex");
  auto code = Named<vtkTypeUInt64Array>("FeatureCode");
  auto startFrame = Named<vtkIntArray>("StartFrame");
  auto endFrame = Named<vtkIntArray>("EndFrame");
  auto jointIndex = Named<vtkIntArray>("JointIndex");
  vtkNew<vtkIdList> line;
  for (vtkIdType joint = 0; joint < jointCount; ++joint)
  {
    for (std::size_t s = 0; s < segments.size(); ++s)
    {
      const mocap::Segment& segment = segments[s];
      const vtkIdType last = std::min<vtkIdType>(segment.EndFrame() + 1, frameCount - 1);
      // A line needs two points: a one-frame segment at the very end starts a frame early.
      const vtkIdType first =
        std::max<vtkIdType>(0, std::min<vtkIdType>(segment.StartFrame, last - 1));
      line->Reset();
      for (vtkIdType t = first; t <= last; ++t)
      {
        line->InsertNextId(t * jointCount + joint);
      }
      lines->InsertNextCell(line);
      segmentIndex->InsertNextValue(static_cast<int>(s));
      code->InsertNextValue(segment.Code);
      startFrame->InsertNextValue(segment.StartFrame);
      endFrame->InsertNextValue(segment.EndFrame());
      jointIndex->InsertNextValue(static_cast<int>(joint));
    }
    if (joint % 8 == 0)
    {
      this->UpdateProgress(0.3 + 0.6 * joint / jointCount);
      if (this->GetAbortExecute())
      {
        return 1;
      }
    }
  }
  output->SetLines(lines);
  for (vtkDataArray* array : { static_cast<vtkDataArray*>(segmentIndex),
         static_cast<vtkDataArray*>(code), static_cast<vtkDataArray*>(startFrame),
         static_cast<vtkDataArray*>(endFrame), static_cast<vtkDataArray*>(jointIndex) })
  {
    output->GetCellData()->AddArray(array);
  }

  const double frameRate = rate->GetTuple1(0);
  auto tableIndex = Named<vtkIntArray>("SegmentIndex");
  auto tableStart = Named<vtkIntArray>("StartFrame");
  auto tableEnd = Named<vtkIntArray>("EndFrame");
  auto tableFrames = Named<vtkIntArray>("Frames");
  auto startTime = Named<vtkDoubleArray>("StartTime");
  auto endTime = Named<vtkDoubleArray>("EndTime");
  auto tableCode = Named<vtkTypeUInt64Array>("FeatureCode");
  for (std::size_t s = 0; s < segments.size(); ++s)
  {
    tableIndex->InsertNextValue(static_cast<int>(s));
    tableStart->InsertNextValue(segments[s].StartFrame);
    tableEnd->InsertNextValue(segments[s].EndFrame());
    tableFrames->InsertNextValue(segments[s].Length);
    startTime->InsertNextValue(segments[s].StartFrame / frameRate);
    endTime->InsertNextValue(segments[s].EndFrame() / frameRate);
    tableCode->InsertNextValue(segments[s].Code);
  }
  for (vtkAbstractArray* column : { static_cast<vtkAbstractArray*>(tableIndex),
         static_cast<vtkAbstractArray*>(tableStart), static_cast<vtkAbstractArray*>(tableEnd),
         static_cast<vtkAbstractArray*>(tableFrames), static_cast<vtkAbstractArray*>(startTime),
         static_cast<vtkAbstractArray*>(endTime), static_cast<vtkAbstractArray*>(tableCode) })
  {
    table->AddColumn(column);
  }
  for (vtkIdType i = 0; i < ids->GetNumberOfValues(); ++i)
  {
    auto bit = Named<vtkUnsignedCharArray>(ids->GetValue(i).c_str());
    for (const mocap::Segment& segment : segments)
    {
      bit->InsertNextValue(static_cast<unsigned char>((segment.Code >> i) & 1u));
    }
    table->AddColumn(bit);
  }
  table->GetFieldData()->AddArray(ids);
  this->UpdateProgress(1.0);
  return 1;
}
