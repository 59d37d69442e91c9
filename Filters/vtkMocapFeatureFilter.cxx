/*=========================================================================

  Program:   mocap
  Module:    vtkMocapFeatureFilter.cxx

  Copyright (c) the mocap authors. BSD-3-Clause; see README.md.

=========================================================================*/
#include "vtkMocapFeatureFilter.h"

#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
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

#include "Features/FeatureSelectionParameters.h"
#include "Features/RelationalFeatures.h"

#include <algorithm>

vtkStandardNewMacro(vtkMocapFeatureFilter);

//------------------------------------------------------------------------------
vtkMocapFeatureFilter::vtkMocapFeatureFilter()
{
  this->SetNumberOfOutputPorts(2);
  this->SetFeatureSet("A");
}

//------------------------------------------------------------------------------
vtkMocapFeatureFilter::~vtkMocapFeatureFilter()
{
  this->SetFeatureSet(nullptr);
  this->SetFeatureGroup(nullptr);
  this->SetFeatureNames(nullptr);
}

//------------------------------------------------------------------------------
mocap::FeatureSelectionOptions vtkMocapFeatureFilter::GetSelectionOptions() const
{
  mocap::FeatureSelectionOptions options;
  options.Set = this->FeatureSet ? this->FeatureSet : "";
  options.Group = this->FeatureGroup ? this->FeatureGroup : "";
  options.Names = this->FeatureNames ? this->FeatureNames : "";
  options.Variant = this->QuirkVariant == FAITHFUL ? mocap::QuirkVariant::Faithful
                                                   : mocap::QuirkVariant::BodyRelative;
  return options;
}

//------------------------------------------------------------------------------
void vtkMocapFeatureFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  // The parameters of the core's table, by property, as its entries print them.
  const mocap::FeatureSelectionOptions options = this->GetSelectionOptions();
  for (const auto& entry : mocap::FeatureSelectionParameters())
  {
    const std::string value = entry.Get(options);
    os << indent << entry.Property << ": " << (value.empty() ? "(none)" : value) << "\n";
  }
  os << indent << "WholeSequence: " << (this->WholeSequence ? "on" : "off") << "\n";
}

//------------------------------------------------------------------------------
vtkTable* vtkMocapFeatureFilter::GetFrameTable()
{
  return vtkTable::SafeDownCast(this->GetOutputDataObject(1));
}

//------------------------------------------------------------------------------
int vtkMocapFeatureFilter::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

//------------------------------------------------------------------------------
int vtkMocapFeatureFilter::FillOutputPortInformation(int port, vtkInformation* info)
{
  if (port == 1)
  {
    info->Set(vtkDataObject::DATA_TYPE_NAME(), "vtkTable");
    return 1;
  }
  return this->Superclass::FillOutputPortInformation(port, info);
}

//------------------------------------------------------------------------------
int vtkMocapFeatureFilter::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  // Port 0 keeps the input's time steps (copied by the pipeline) unless it is whole; the table
  // never changes with time.
  if (this->WholeSequence)
  {
    vtkMocapTimeSteps::Unpublish(outputVector->GetInformationObject(0));
  }
  vtkMocapTimeSteps::Unpublish(outputVector->GetInformationObject(1));
  return 1;
}

//------------------------------------------------------------------------------
int vtkMocapFeatureFilter::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  // Features hold over time (hysteresis, velocities): they are computed on every frame.
  vtkMocapTimeSteps::RequestWholeSequences(inputVector, 1);
  return 1;
}

//------------------------------------------------------------------------------
bool vtkMocapFeatureFilter::ComputeFeatures(vtkPolyData* input)
{
  mocap::Diagnostics diagnostics;
  mocap::FeatureSelection selection;
  mocap::Motion motion;
  mocap::FeatureMatrix matrix;
  this->UpdateProgress(0.0);
  if (!mocap::ResolveFeatureSelection(this->GetSelectionOptions(), selection, diagnostics) ||
    !vtkMocapPolyData::ToMotion(input, motion, diagnostics) ||
    !mocap::ComputeFeatures(motion, selection, matrix, diagnostics))
  {
    vtkErrorMacro(<< diagnostics.FirstError());
    return false;
  }
  this->UpdateProgress(0.7);
  if (this->GetAbortExecute())
  {
    return false;
  }

  vtkPolyData* sequence = this->Featured;
  sequence->ShallowCopy(input);
  vtkTable* table = this->Frames;
  table->Initialize();
  const vtkIdType jointCount = motion.JointCount();
  const vtkIdType pointCount = input->GetNumberOfPoints();
  // Integers, as a double holds codes of at most 53 features exactly.
  vtkNew<vtkTypeUInt64Array> code;
  code->SetName("FeatureCode");
  code->SetNumberOfValues(pointCount);
  for (vtkIdType id = 0; id < pointCount; ++id)
  {
    code->SetValue(id, matrix.Codes[id / jointCount]);
  }
  sequence->GetPointData()->AddArray(code);

  vtkNew<vtkIntArray> frameColumn;
  frameColumn->SetName("Frame");
  vtkNew<vtkDoubleArray> timeColumn;
  timeColumn->SetName("Time");
  for (int t = 0; t < matrix.FrameCount; ++t)
  {
    frameColumn->InsertNextValue(t);
    timeColumn->InsertNextValue(t / motion.FrameRate);
  }
  table->AddColumn(frameColumn);
  table->AddColumn(timeColumn);

  vtkNew<vtkStringArray> ids;
  ids->SetName("FeatureIds");
  for (int i = 0; i < matrix.FeatureCount(); ++i)
  {
    ids->InsertNextValue(matrix.Ids[i]);
    vtkNew<vtkUnsignedCharArray> perPoint;
    perPoint->SetName(matrix.Ids[i].c_str());
    perPoint->SetNumberOfValues(pointCount);
    for (vtkIdType id = 0; id < pointCount; ++id)
    {
      perPoint->SetValue(id, matrix.Bit(static_cast<int>(id / jointCount), i));
    }
    sequence->GetPointData()->AddArray(perPoint);
    vtkNew<vtkUnsignedCharArray> column;
    column->SetName(matrix.Ids[i].c_str());
    column->SetNumberOfValues(matrix.FrameCount);
    for (int t = 0; t < matrix.FrameCount; ++t)
    {
      column->SetValue(t, matrix.Bit(t, i));
    }
    table->AddColumn(column);
  }
  vtkNew<vtkTypeUInt64Array> codeColumn;
  codeColumn->SetName("FeatureCode");
  for (std::uint64_t frameCode : matrix.Codes)
  {
    codeColumn->InsertNextValue(frameCode);
  }
  table->AddColumn(codeColumn);
  sequence->GetFieldData()->AddArray(ids);
  table->GetFieldData()->AddArray(ids);
  this->FeaturedTime.Modified();
  return true;
}

//------------------------------------------------------------------------------
int vtkMocapFeatureFilter::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkMocapTimeSteps::ReleaseWholeSequences(inputVector, 1);
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  // An animation asks for one pose after another of the same input: the features are computed
  // once for it, not once per time step.
  if (this->FeaturedTime <= std::max(this->GetMTime(), input->GetMTime()) &&
    !this->ComputeFeatures(input))
  {
    return this->GetAbortExecute() ? 1 : 0;
  }
  vtkTable::GetData(outputVector, 1)->ShallowCopy(this->Frames);
  vtkMocapTimeSteps::OutputAtRequestedTime(outputVector->GetInformationObject(0), this->Featured,
    vtkPolyData::GetData(outputVector, 0), this->WholeSequence);
  this->UpdateProgress(1.0);
  return 1;
}
