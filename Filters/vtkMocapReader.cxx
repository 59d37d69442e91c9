/*=========================================================================

  Program:   mocap
  Module:    vtkMocapReader.cxx

  Copyright (c) the mocap authors. BSD-3-Clause; see README.md.

=========================================================================*/
#include "vtkMocapReader.h"

#include "vtkErrorCode.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMocapPolyData.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"

#include "Core/Diagnostics.h"
#include "Readers/MotionLoader.h"

vtkStandardNewMacro(vtkMocapReader);

//------------------------------------------------------------------------------
vtkMocapReader::vtkMocapReader()
{
  this->SetNumberOfInputPorts(0);
}

//------------------------------------------------------------------------------
vtkMocapReader::~vtkMocapReader()
{
  this->SetFileName(nullptr);
  this->SetSkeletonFileName(nullptr);
  this->SetRoleMapFileName(nullptr);
}

//------------------------------------------------------------------------------
void vtkMocapReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent
     << "SkeletonFileName: " << (this->SkeletonFileName ? this->SkeletonFileName : "(none)")
     << "\n";
  os << indent << "FrameRate: " << this->FrameRate << "\n";
  os << indent << "RoleMapFileName: " << (this->RoleMapFileName ? this->RoleMapFileName : "(none)")
     << "\n";
}

//------------------------------------------------------------------------------
int vtkMocapReader::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  this->SetErrorCode(vtkErrorCode::NoError);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  if (!this->FileName || !*this->FileName)
  {
    vtkErrorMacro(<< "A FileName must be specified.");
    this->SetErrorCode(vtkErrorCode::NoFileNameError);
    return 0;
  }

  this->UpdateProgress(0.0);
  mocap::LoadOptions options;
  options.Path = this->FileName;
  options.SkeletonPath = this->SkeletonFileName ? this->SkeletonFileName : "";
  options.FrameRate = this->FrameRate;
  options.RoleMapPath = this->RoleMapFileName ? this->RoleMapFileName : "";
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
    return 0;
  }
  this->UpdateProgress(0.8);
  if (this->GetAbortExecute())
  {
    return 1;
  }
  vtkMocapPolyData::FromMotion(motion, output);
  this->UpdateProgress(1.0);
  return 1;
}
