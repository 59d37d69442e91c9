/*=========================================================================

  Program:   mocap
  Module:    vtkMocapTemplateHeatMap.cxx

  Copyright (c) the mocap authors. BSD-3-Clause; see README.md.

=========================================================================*/
#include "vtkMocapTemplateHeatMap.h"

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <algorithm>

vtkStandardNewMacro(vtkMocapTemplateHeatMap);

//------------------------------------------------------------------------------
void vtkMocapTemplateHeatMap::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "CellSize: " << this->CellSize << "\n";
}

//------------------------------------------------------------------------------
int vtkMocapTemplateHeatMap::RequestInformation(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  int extent[6];
  inputVector[0]->GetInformationObject(0)->Get(
    vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent);
  const int columns = extent[1] - extent[0] + 1, features = extent[3] - extent[2] + 1;
  const int pixels[6] = { 0, columns * this->CellSize - 1, 0, features * this->CellSize - 1, 0, 0 };
  vtkInformation* out = outputVector->GetInformationObject(0);
  out->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), pixels, 6);
  const double spacing[3] = { 1, 1, 1 };
  out->Set(vtkDataObject::SPACING(), spacing, 3);
  vtkDataObject::SetPointDataActiveScalarInfo(out, VTK_UNSIGNED_CHAR, 3);
  return 1;
}

//------------------------------------------------------------------------------
int vtkMocapTemplateHeatMap::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  // Every cell is drawn: the whole input, whatever part of the picture is asked for.
  vtkInformation* in = inputVector[0]->GetInformationObject(0);
  in->Set(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(),
    in->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()), 6);
  return 1;
}

//------------------------------------------------------------------------------
int vtkMocapTemplateHeatMap::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkImageData* input = vtkImageData::GetData(inputVector[0]);
  vtkDataArray* values = input ? input->GetPointData()->GetArray("Value") : nullptr;
  vtkDataArray* reliable = input ? input->GetPointData()->GetArray("Reliable") : nullptr;
  if (!values || !reliable)
  {
    vtkErrorMacro(<< "expected a motion template (vtkMocapTemplateFilter): point arrays Value "
                     "and Reliable");
    return 0;
  }
  int dimensions[3];
  input->GetDimensions(dimensions);
  const int columns = dimensions[0], features = dimensions[1], size = this->CellSize;
  vtkImageData* picture = vtkImageData::GetData(outputVector);
  picture->SetExtent(0, columns * size - 1, 0, features * size - 1, 0, 0);
  picture->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  auto* rgb = static_cast<unsigned char*>(picture->GetScalarPointer());
  const int width = columns * size;
  for (int f = 0; f < features; ++f)
  {
    for (int c = 0; c < columns; ++c)
    {
      const vtkIdType point = static_cast<vtkIdType>(f) * columns + c;
      const double v = std::clamp(values->GetTuple1(point), 0.0, 1.0);
      unsigned char colour[3] = { static_cast<unsigned char>(255 - v * (255 - 16)),
        static_cast<unsigned char>(255 - v * (255 - 48)),
        static_cast<unsigned char>(255 - v * (255 - 128)) };
      if (reliable->GetTuple1(point) == 0)
      {
        colour[0] = 250;
        colour[1] = static_cast<unsigned char>(200 - 60 * v);
        colour[2] = static_cast<unsigned char>(200 - 60 * v);
      }
      const int row = (features - 1 - f) * size; // image rows run bottom up
      for (int y = row; y < row + size; ++y)
      {
        for (int x = c * size; x < (c + 1) * size; ++x)
        {
          std::copy(colour, colour + 3, rgb + 3 * (static_cast<std::size_t>(y) * width + x));
        }
      }
    }
    this->UpdateProgress(static_cast<double>(f + 1) / features);
  }
  return 1;
}
