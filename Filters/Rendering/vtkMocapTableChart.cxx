/*=========================================================================

  Program:   mocap
  Module:    vtkMocapTableChart.cxx

  Copyright (c) the mocap authors. BSD-3-Clause; see README.md.

=========================================================================*/
#include "vtkMocapTableChart.h"

#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMocapOffscreenImage.h"

//------------------------------------------------------------------------------
vtkMocapTableChart::vtkMocapTableChart() = default;

//------------------------------------------------------------------------------
vtkMocapTableChart::~vtkMocapTableChart()
{
  this->SetTitle(nullptr);
}

//------------------------------------------------------------------------------
void vtkMocapTableChart::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Title: " << (this->Title ? this->Title : "(none)") << "\n";
  os << indent << "Width: " << this->Width << "\n";
  os << indent << "Height: " << this->Height << "\n";
}

//------------------------------------------------------------------------------
int vtkMocapTableChart::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkTable");
  return 1;
}

//------------------------------------------------------------------------------
int vtkMocapTableChart::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkMocapOffscreenImage::SetOutputInformation(
    outputVector->GetInformationObject(0), this->Width, this->Height);
  return 1;
}
