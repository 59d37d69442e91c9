/*=========================================================================

  Program:   mocap
  Module:    vtkMocapTemplateFilter.cxx

  Copyright (c) the mocap authors. BSD-3-Clause; see README.md.

=========================================================================*/
#include "vtkMocapTemplateFilter.h"

#include "vtkAlgorithmOutput.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMocapIndex.h"
#include "vtkMocapPolyData.h"
#include "vtkMocapTimeSteps.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStringArray.h"
#include "vtkUnsignedCharArray.h"

#include "Core/Motion.h"
#include "Query/MotionTemplate.h"
#include "Query/QueryParameters.h"

#include <algorithm>
#include <cmath>
#include <vector>

vtkStandardNewMacro(vtkMocapTemplateFilter);
vtkCxxSetObjectMacro(vtkMocapTemplateFilter, Index, vtkMocapIndex);

//------------------------------------------------------------------------------
vtkMocapTemplateFilter::vtkMocapTemplateFilter()
  : Options(new mocap::TemplateOptions)
{
}

//------------------------------------------------------------------------------
bool vtkMocapTemplateFilter::SetParameter(const char* key, const char* value)
{
  mocap::Diagnostics diagnostics;
  bool changed = false;
  if (!mocap::SetParameterChanged(mocap::TemplateParameters(), *this->Options, key ? key : "",
        value ? value : "", mocap::ParameterSpelling::Key, changed, diagnostics))
  {
    vtkErrorMacro(<< diagnostics.FirstError());
    return false;
  }
  if (changed)
  {
    this->Modified();
  }
  return true;
}

//------------------------------------------------------------------------------
std::string vtkMocapTemplateFilter::GetParameter(const char* key)
{
  const auto* entry = mocap::FindParameter(
    mocap::TemplateParameters(), key ? key : "", mocap::ParameterSpelling::Key);
  return entry ? entry->Get(*this->Options) : std::string();
}

// A property over a member of the core's TemplateOptions.
#define vtkMocapTemplateProperty(Name, Type, Member)                                               \
  void vtkMocapTemplateFilter::Set##Name(Type value)                                               \
  {                                                                                                \
    if (this->Options->Member != value)                                                            \
    {                                                                                              \
      this->Options->Member = value;                                                               \
      this->Modified();                                                                            \
    }                                                                                              \
  }                                                                                                \
  Type vtkMocapTemplateFilter::Get##Name()                                                         \
  {                                                                                                \
    return this->Options->Member;                                                                  \
  }

vtkMocapTemplateProperty(MaskDeviation, double, MaskDeviation);
vtkMocapTemplateProperty(Searches, int, Searches);
vtkMocapTemplateProperty(MaximumAutomaticFeatures, int, Choice.MaximumFeatures);

//------------------------------------------------------------------------------
vtkMocapTemplateFilter::~vtkMocapTemplateFilter()
{
  this->SetIndex(nullptr);
  this->SetFileName(nullptr);
  this->SetLabel(nullptr);
}

//------------------------------------------------------------------------------
void vtkMocapTemplateFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Index: " << this->Index << "\n";
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "Label: " << (this->Label ? this->Label : "(none)") << "\n";
  for (const auto& entry : mocap::TemplateParameters())
  {
    os << indent << entry.Property << ": " << entry.Get(*this->Options) << "\n";
  }
}

//------------------------------------------------------------------------------
vtkMTimeType vtkMocapTemplateFilter::GetMTime()
{
  const vtkMTimeType mine = this->Superclass::GetMTime();
  return this->Index ? std::max(mine, this->Index->GetMTime()) : mine;
}

//------------------------------------------------------------------------------
const mocap::MotionTemplate* vtkMocapTemplateFilter::GetTemplate() const
{
  return this->Template.get();
}

//------------------------------------------------------------------------------
int vtkMocapTemplateFilter::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  info->Set(vtkAlgorithm::INPUT_IS_REPEATABLE(), 1);
  info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  return 1;
}

//------------------------------------------------------------------------------
bool vtkMocapTemplateFilter::MakeTemplate(vtkInformationVector* inputs)
{
  mocap::Diagnostics diagnostics;
  auto made = std::make_unique<mocap::MotionTemplate>();
  const int examples = this->GetNumberOfInputConnections(0);
  if (examples == 0)
  {
    if (!this->FileName || !mocap::LoadTemplate(this->FileName, *made, diagnostics))
    {
      vtkErrorMacro(<< (this->FileName ? diagnostics.FirstError()
                                       : "expected examples on input 0 or a FileName"));
      return false;
    }
    this->Template = std::move(made);
    return true;
  }
  mocap::MotionDatabase defaults;
  const mocap::MotionDatabase* database = this->Index ? this->Index->GetDatabase() : nullptr;
  if (!database || database->Groups.empty())
  {
    defaults.Configure(mocap::MotionDatabase::DefaultGroups('A'), 'A',
      mocap::QuirkVariant::BodyRelative, diagnostics);
    database = &defaults;
  }
  // The examples' data, brought up to date: the template's extent depends on them.
  std::vector<mocap::Motion> motions(examples);
  std::vector<mocap::TemplateExample> clips;
  for (int e = 0; e < examples; ++e)
  {
    this->GetInputAlgorithm(0, e)->Update(this->GetInputConnection(0, e)->GetIndex());
    vtkPolyData* input = vtkPolyData::GetData(inputs, e);
    if (!vtkMocapPolyData::ToMotion(input, motions[e], diagnostics))
    {
      vtkErrorMacro(<< "example " << e << ": " << diagnostics.FirstError());
      return false;
    }
    clips.push_back({ &motions[e], 0, -1 });
  }
  if (!mocap::CheckParameters(mocap::TemplateParameters(), *this->Options,
        mocap::ParameterSpelling::Property, diagnostics) ||
    !mocap::LearnTemplate(*database, clips, *this->Options, *made, diagnostics))
  {
    vtkErrorMacro(<< diagnostics.FirstError());
    return false;
  }
  made->Label = this->Label ? this->Label : "";
  this->Template = std::move(made);
  return true;
}

//------------------------------------------------------------------------------
int vtkMocapTemplateFilter::RequestInformation(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkMocapTimeSteps::UnpublishAll(outputVector); // the same at every time
  this->Template.reset();
  if (!this->MakeTemplate(inputVector[0]))
  {
    return 0;
  }
  const int columns = this->Template->Columns, features = this->Template->FeatureCount();
  const int extent[6] = { 0, columns - 1, 0, features - 1, 0, 0 };
  vtkInformation* data = outputVector->GetInformationObject(0);
  data->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  const double spacing[3] = { 1.0 / mocap::TraceRate, 1.0, 1.0 };
  data->Set(vtkDataObject::SPACING(), spacing, 3);
  vtkDataObject::SetPointDataActiveScalarInfo(data, VTK_FLOAT, 1);
  return 1;
}

//------------------------------------------------------------------------------
int vtkMocapTemplateFilter::RequestUpdateExtent(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkMocapTimeSteps::RequestWholeSequences(inputVector, 1);
  return this->Superclass::RequestUpdateExtent(request, inputVector, outputVector);
}

//------------------------------------------------------------------------------
int vtkMocapTemplateFilter::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkMocapTimeSteps::ReleaseWholeSequences(inputVector, 1);
  if (!this->Template)
  {
    return 0;
  }
  const mocap::MotionTemplate& motionTemplate = *this->Template;
  const int columns = motionTemplate.Columns, features = motionTemplate.FeatureCount();

  vtkImageData* data = vtkImageData::GetData(outputVector, 0);
  data->SetExtent(0, columns - 1, 0, features - 1, 0, 0);
  data->SetSpacing(1.0 / mocap::TraceRate, 1.0, 1.0);
  vtkNew<vtkFloatArray> values;
  values->SetName("Value");
  vtkNew<vtkUnsignedCharArray> reliable;
  reliable->SetName("Reliable");
  values->SetNumberOfValues(static_cast<vtkIdType>(columns) * features);
  reliable->SetNumberOfValues(values->GetNumberOfValues());
  for (int f = 0; f < features; ++f)
  {
    for (int c = 0; c < columns; ++c)
    {
      const std::size_t cell = static_cast<std::size_t>(c) * features + f;
      const vtkIdType point = static_cast<vtkIdType>(f) * columns + c;
      values->SetValue(point, motionTemplate.Values[cell]);
      reliable->SetValue(point, motionTemplate.Reliable[cell]);
    }
  }
  data->GetPointData()->SetScalars(values);
  data->GetPointData()->AddArray(reliable);
  vtkNew<vtkStringArray> names;
  names->SetName("Features");
  for (const std::string& id : motionTemplate.Features)
  {
    names->InsertNextValue(id);
  }
  data->GetFieldData()->AddArray(names);
  for (const auto& [name, text] : { std::pair{ "Label", &motionTemplate.Label },
         std::pair{ "SearchFeatures", &motionTemplate.SearchFeatures } })
  {
    vtkNew<vtkStringArray> field;
    field->SetName(name);
    field->InsertNextValue(*text);
    data->GetFieldData()->AddArray(field);
  }
  this->UpdateProgress(1.0);
  return 1;
}

//------------------------------------------------------------------------------
int vtkMocapTemplateFilter::SaveTemplate(const char* fileName)
{
  mocap::Diagnostics diagnostics;
  if (!this->Template || !fileName || !mocap::SaveTemplate(*this->Template, fileName, diagnostics))
  {
    vtkErrorMacro(<< (!this->Template ? std::string("expected an updated template, found none")
                      : !fileName     ? std::string("expected a file name")
                                      : diagnostics.FirstError()));
    return 0;
  }
  return 1;
}
