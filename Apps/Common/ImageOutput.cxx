// SPDX-License-Identifier: BSD-3-Clause
#include "Common/ImageOutput.h"

#include "Common/Command.h"
#include "Common/OutputFile.h"

#include "vtkAlgorithm.h"
#include "vtkMocapRenderedImage.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkUnsignedCharArray.h"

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
  this->Vector = std::make_unique<ScratchOutput>(path);
  rendered->SetVectorFileName(this->Vector->Scratch().c_str());
}

ImageOutput::~ImageOutput() = default;

bool ImageOutput::IsVector(const std::string& path)
{
  return vtkMocapRenderedImage::IsVectorFileName(path.c_str());
}

void ImageOutput::Write()
{
  if (this->Vector)
  {
    this->Vector->Commit("vector graphics file");
    return;
  }
  const std::string bytes = EncodePng(this->Image, this->Path);
  OutputFile file(this->Path);
  file.Stream().write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  file.Commit();
}

std::string ImageOutput::EncodePng(vtkAlgorithm* image, const std::string& name)
{
  vtkNew<vtkPNGWriter> writer;
  writer->SetInputConnection(image->GetOutputPort());
  writer->WriteToMemoryOn();
  writer->Write();
  vtkUnsignedCharArray* bytes = writer->GetResult();
  if (!bytes || bytes->GetNumberOfValues() == 0)
  {
    throw CommandError(name + ": could not encode the image as PNG");
  }
  return std::string(
    reinterpret_cast<const char*>(bytes->GetPointer(0)), bytes->GetNumberOfValues());
}

} // namespace apps
} // namespace mocap
