/*=========================================================================

  Program:   mocap
  Module:    vtkMocapReader.cxx

  Copyright (c) the mocap authors. BSD-3-Clause; see README.md.

=========================================================================*/
#include "vtkMocapReader.h"

#include "vtkMocapIndex.h"

#include "Core/InputLimitParameters.h"

#include "vtkErrorCode.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMocapPolyData.h"
#include "vtkMocapTimeSteps.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"

#include "Core/Diagnostics.h"
#include "Index/MotionDatabase.h"
#include "Readers/MotionLoader.h"
#include "Readers/ReadParameters.h"

#include <algorithm>
#include <optional>

vtkStandardNewMacro(vtkMocapReader);
vtkCxxSetObjectMacro(vtkMocapReader, Index, vtkMocapIndex);
static_assert(mocap::RoleCount == 24, "vtkMocapReader::RoleRules holds one rule per role");

//------------------------------------------------------------------------------
vtkMocapReader::vtkMocapReader()
{
  this->SetNumberOfInputPorts(0);
  this->SetInputLimits(mocap::InputLimits());
}

//------------------------------------------------------------------------------
void vtkMocapReader::SetInputLimits(const mocap::InputLimits& limits)
{
  this->SetMaximumFileMiB(static_cast<vtkIdType>(limits.MaximumFileBytes >> 20));
  this->SetMaximumJoints(limits.MaximumJoints);
  this->SetMaximumNestingDepth(limits.MaximumNestingDepth);
  this->SetMaximumFrames(limits.MaximumFrames);
  this->SetMaximumJointFrames(limits.MaximumJointFrames);
  this->SetMaximumExpansion(limits.MaximumExpansion);
  this->SetMaximumFrameRate(limits.MaximumFrameRate);
  this->SetMaximumSceneSeconds(limits.MaximumSceneSeconds);
  // A caller that spells keys (the command line's "--") has its messages name its options;
  // otherwise they name this reader's properties.
  this->LimitKeyPrefix =
    limits.Naming == mocap::ParameterSpelling::Key ? limits.KeyPrefix : std::string();
}

//------------------------------------------------------------------------------
mocap::InputLimits vtkMocapReader::GetInputLimits() const
{
  mocap::InputLimits limits;
  limits.MaximumFileBytes = static_cast<std::uint64_t>(this->MaximumFileMiB) << 20;
  limits.MaximumJoints = this->MaximumJoints;
  limits.MaximumNestingDepth = this->MaximumNestingDepth;
  limits.MaximumFrames = this->MaximumFrames;
  limits.MaximumJointFrames = this->MaximumJointFrames;
  limits.MaximumExpansion = this->MaximumExpansion;
  limits.MaximumFrameRate = this->MaximumFrameRate;
  limits.MaximumSceneSeconds = this->MaximumSceneSeconds;
  limits.Naming = this->LimitKeyPrefix.empty() ? mocap::ParameterSpelling::Property
                                               : mocap::ParameterSpelling::Key;
  limits.KeyPrefix = this->LimitKeyPrefix;
  return limits;
}

//------------------------------------------------------------------------------
mocap::LoadOptions vtkMocapReader::GetLoadOptions() const
{
  mocap::LoadOptions options;
  options.SkeletonPath = this->SkeletonFileName ? this->SkeletonFileName : "";
  options.FrameRate = this->FrameRate;
  options.RoleMapPath = this->RoleMapFileName ? this->RoleMapFileName : "";
  options.SkeletonIndex = this->SkeletonIndex;
  options.SkeletonOption = "SkeletonFileName";
  options.Limits = this->GetInputLimits();
  return options;
}

//------------------------------------------------------------------------------
vtkMocapReader::~vtkMocapReader()
{
  this->SetFileName(nullptr);
  this->SetSkeletonFileName(nullptr);
  this->SetRoleMapFileName(nullptr);
  this->SetIndex(nullptr);
}

//------------------------------------------------------------------------------
void vtkMocapReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  // The parameters of the core's tables, by property, as their entries print them.
  const mocap::LoadOptions options = this->GetLoadOptions();
  for (const auto& entry : mocap::ReadParameters())
  {
    const std::string value = entry.Get(options);
    os << indent << entry.Property << ": " << (value.empty() ? "(none)" : value) << "\n";
  }
  for (const auto& entry : mocap::InputLimitParameters())
  {
    os << indent << entry.Property << ": " << entry.Get(options.Limits) << "\n";
  }
  os << indent << "WholeSequence: " << (this->WholeSequence ? "on" : "off") << "\n";
  os << indent << "Index: " << static_cast<void*>(this->Index) << "\n";
  os << indent << "RoleConvention: " << this->RoleConvention << "\n";
  os << indent << "FirstFrame: " << this->FirstFrame << "\n";
  os << indent << "LastFrame: " << this->LastFrame << "\n";
}

//------------------------------------------------------------------------------
bool vtkMocapReader::ReadSequence()
{
  if (this->SequenceTime > this->GetMTime() &&
    (!this->Index || this->SequenceTime > this->Index->GetMTime()))
  {
    return true;
  }
  this->Sequence->Initialize();
  this->SetErrorCode(vtkErrorCode::NoError);
  if (!this->FileName || !*this->FileName)
  {
    vtkErrorMacro(<< "A FileName must be specified.");
    this->SetErrorCode(vtkErrorCode::NoFileNameError);
    return false;
  }

  this->UpdateProgress(0.0);
  // The size first as set: in bytes a negative or huge MiB count would wrap.
  mocap::Diagnostics outOfRange;
  const auto spelling = mocap::ParameterSpelling::Property;
  const mocap::LoadOptions read = this->GetLoadOptions();
  if (!mocap::InputRanges::FileMiB.Check(
        static_cast<double>(this->MaximumFileMiB), spelling, outOfRange) ||
    !mocap::CheckInputLimits(read.Limits, spelling, outOfRange) ||
    !mocap::CheckParameters(mocap::ReadParameters(), read, spelling, outOfRange))
  {
    vtkErrorMacro(<< outOfRange.FirstError());
    this->SetErrorCode(vtkErrorCode::UserError);
    return false;
  }
  mocap::LoadOptions options = read;
  options.Path = this->FileName;
  const mocap::MotionDatabase* database = this->Index ? this->Index->GetDatabase() : nullptr;
  const int document = database ? database->FindDocument(this->FileName) : -1;
  if (document >= 0)
  {
    options = mocap::DocumentLoadOptions(database->Documents[document], options);
    options.RoleMapPath.clear();
  }
  mocap::Diagnostics diagnostics;
  mocap::Motion motion;
  const bool loaded = mocap::LoadMotion(options, motion, diagnostics);
  for (const mocap::Diagnostic& entry : diagnostics.Entries())
  {
    if (entry.Level == mocap::Severity::Warning)
    {
      vtkWarningMacro(<< entry.ToString());
    }
  }
  if (!loaded)
  {
    vtkErrorMacro(<< diagnostics.FirstError());
    this->SetErrorCode(vtkErrorCode::FileFormatError);
    return false;
  }
  this->UpdateProgress(0.8);
  this->RoleConvention = motion.Skel.RoleConventionName;
  std::copy(motion.Skel.RoleRules.begin(), motion.Skel.RoleRules.end(), this->RoleRules);
  const int last = this->LastFrame < 0 ? motion.FrameCount - 1 : this->LastFrame;
  if (this->FirstFrame < 0 || this->FirstFrame > last || last >= motion.FrameCount)
  {
    vtkErrorMacro(<< this->FileName << ": expected frames within 0.." << motion.FrameCount - 1
                  << ", found " << this->FirstFrame << "-" << last);
    this->SetErrorCode(vtkErrorCode::UserError);
    return false;
  }
  vtkMocapPolyData::FromMotion(motion, this->Sequence, this->FirstFrame, last);
  this->SequenceTime.Modified();
  return true;
}

//------------------------------------------------------------------------------
int vtkMocapReader::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  // The frames must be known to publish their times: the file is read here, once. A failed
  // read leaves no earlier file's points in the output (RequestData will not run).
  if (!this->ReadSequence())
  {
    vtkPolyData::GetData(outputVector, 0)->Initialize();
    return 0;
  }
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkIdType frames = 0;
  double rate = 0;
  if (this->WholeSequence || !vtkMocapTimeSteps::FramesOf(this->Sequence, frames, rate))
  {
    vtkMocapTimeSteps::Unpublish(outInfo);
  }
  else
  {
    vtkMocapTimeSteps::Publish(outInfo, frames, rate);
  }
  return 1;
}

//------------------------------------------------------------------------------
int vtkMocapReader::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  if (!this->ReadSequence())
  {
    output->Initialize();
    return 0;
  }
  if (this->GetAbortExecute())
  {
    return 1;
  }
  vtkMocapTimeSteps::OutputAtRequestedTime(
    outputVector->GetInformationObject(0), this->Sequence, output, this->WholeSequence);
  this->UpdateProgress(1.0);
  return 1;
}

//------------------------------------------------------------------------------
const char* vtkMocapReader::GetRoleRule(const char* role)
{
  const std::optional<mocap::Role> parsed =
    role ? mocap::RoleFromName(role) : std::optional<mocap::Role>();
  return parsed ? this->RoleRules[static_cast<int>(*parsed)].c_str() : nullptr;
}
