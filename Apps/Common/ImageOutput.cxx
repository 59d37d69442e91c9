// SPDX-License-Identifier: BSD-3-Clause
#include "Common/ImageOutput.h"

#include "Common/Command.h"
#include "Common/OutputFile.h"

#include "vtkAlgorithm.h"
#include "vtkMocapRenderedImage.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkUnsignedCharArray.h"

#include <cstdio>
#include <fstream>
#include <iterator>
#include <unistd.h>

namespace mocap
{
namespace apps
{

ImageOutput::ImageOutput(vtkAlgorithm* image, const std::string& path)
  : Image(image)
  , Path(path)
{
  if (!IsVector(path))
  {
    return;
  }
  auto* rendered = vtkMocapRenderedImage::SafeDownCast(image);
  if (!rendered)
  {
    throw UsageError("-o " + path + ": expected a .png file for this image (vector graphics are " +
      "written for plots, trajectory views and galleries)");
  }
  const std::string problem = rendered->VectorFileProblem(path.c_str());
  if (!problem.empty())
  {
    throw UsageError("-o " + problem);
  }
  this->Scratch =
    path + ".tmp-" + std::to_string(::getpid()) + "-vector" + path.substr(path.rfind('.'));
  rendered->SetVectorFileName(this->Scratch.c_str());
}

ImageOutput::~ImageOutput()
{
  if (!this->Scratch.empty())
  {
    std::remove(this->Scratch.c_str());
  }
}

bool ImageOutput::IsVector(const std::string& path)
{
  return vtkMocapRenderedImage::IsVectorFileName(path.c_str());
}

void ImageOutput::Write()
{
  OutputFile file(this->Path);
  if (!this->Scratch.empty())
  {
    std::ifstream vector(this->Scratch, std::ios::binary);
    if (!vector)
    {
      throw CommandError(this->Path + ": the vector graphics were not written");
    }
    file.Stream() << vector.rdbuf();
    file.Commit();
    return;
  }
  vtkNew<vtkPNGWriter> writer;
  writer->SetInputConnection(this->Image->GetOutputPort());
  writer->WriteToMemoryOn();
  writer->Write();
  vtkUnsignedCharArray* bytes = writer->GetResult();
  if (!bytes || bytes->GetNumberOfValues() == 0)
  {
    throw CommandError(this->Path + ": could not encode the image as PNG");
  }
  file.Stream().write(
    reinterpret_cast<const char*>(bytes->GetPointer(0)), bytes->GetNumberOfValues());
  file.Commit();
}

} // namespace apps
} // namespace mocap
