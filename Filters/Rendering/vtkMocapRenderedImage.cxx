/*=========================================================================

  Program:   mocap
  Module:    vtkMocapRenderedImage.cxx

  Copyright (c) the mocap authors. BSD-3-Clause; see README.md.

=========================================================================*/
#include "vtkMocapRenderedImage.h"

#include "vtkGL2PSExporter.h"
#include "vtkImageData.h"
#include "vtkMocapOffscreenImage.h"
#include "vtkNew.h"
#include "vtkRenderWindow.h"

#include "Core/AtomicOutput.h"
#include "Core/Diagnostics.h"

#include <cstdio>
#include <fstream>
#include <string>
#include <unistd.h>

namespace
{
// The GL2PS format of a file name's extension, or -1.
int VectorFormatOf(const char* fileName)
{
  const std::string name = fileName ? fileName : "";
  const auto endsWith = [&](const char* extension)
  {
    const std::string suffix = extension;
    return name.size() > suffix.size() &&
      name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0;
  };
  return endsWith(".svg") ? vtkGL2PSExporter::SVG_FILE
    : endsWith(".pdf")    ? vtkGL2PSExporter::PDF_FILE
    : endsWith(".eps")    ? vtkGL2PSExporter::EPS_FILE
    : endsWith(".ps")     ? vtkGL2PSExporter::PS_FILE
                          : -1;
}
}

//------------------------------------------------------------------------------
vtkMocapRenderedImage::vtkMocapRenderedImage() = default;

//------------------------------------------------------------------------------
vtkMocapRenderedImage::~vtkMocapRenderedImage()
{
  this->SetVectorFileName(nullptr);
}

//------------------------------------------------------------------------------
void vtkMocapRenderedImage::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "VectorFileName: " << (this->VectorFileName ? this->VectorFileName : "(none)")
     << "\n";
}

//------------------------------------------------------------------------------
bool vtkMocapRenderedImage::IsVectorFileName(const char* fileName)
{
  return VectorFormatOf(fileName) >= 0;
}

//------------------------------------------------------------------------------
std::string vtkMocapRenderedImage::VectorFileProblem(const char* fileName)
{
  const int format = VectorFormatOf(fileName);
  if (format < 0)
  {
    return std::string(fileName ? fileName : "") +
      ": expected a vector graphics file ending .svg, .pdf, .eps or .ps";
  }
  if (format == vtkGL2PSExporter::SVG_FILE && this->IsScene3D())
  {
    return std::string(fileName) + ": expected .pdf, .eps or .ps for a 3D scene (VTK exports 3D " +
      "geometry as a raster image, which this GL2PS embeds in PDF but not in SVG)";
  }
  return std::string();
}

//------------------------------------------------------------------------------
bool vtkMocapRenderedImage::Capture(vtkRenderWindow* window, vtkImageData* output)
{
  const bool vector = this->VectorFileName && *this->VectorFileName;
  const std::string problem = vector ? this->VectorFileProblem(this->VectorFileName) : "";
  if (!problem.empty())
  {
    vtkErrorMacro(<< problem);
    return false;
  }
  if (!vtkMocapOffscreenImage::Capture(window, output))
  {
    vtkErrorMacro(<< vtkMocapOffscreenImage::NoDisplay);
    return false;
  }
  if (!vector)
  {
    return true;
  }
  // GL2PS appends the extension to the prefix it is given and opens the file by name: it writes
  // in a private folder made beside the file (nobody else can plant a link there), renamed into
  // place, so a failed export leaves any earlier file whole.
  const std::string name = this->VectorFileName;
  mocap::Diagnostics diagnostics;
  std::string folder;
  if (!mocap::MakeTemporaryFolder(name, folder, diagnostics, true))
  {
    vtkErrorMacro(<< diagnostics.FirstError());
    return false;
  }
  const std::string prefix = folder + "/export";
  const std::string written = prefix + name.substr(name.rfind('.'));
  vtkNew<vtkGL2PSExporter> exporter;
  exporter->SetRenderWindow(window);
  exporter->SetFileFormat(VectorFormatOf(this->VectorFileName));
  exporter->SetFilePrefix(prefix.c_str());
  exporter->CompressOff();
  exporter->SetSortToBSP(); // correct depth order for overlapping 3D primitives
  exporter->TextAsPathOff();
  exporter->SilentOn();
  exporter->Write();
  if (!std::ifstream(written, std::ios::binary).good() ||
    std::rename(written.c_str(), name.c_str()) != 0)
  {
    std::remove(written.c_str());
    ::rmdir(folder.c_str());
    vtkErrorMacro(<< name << ": could not write the vector graphics file");
    return false;
  }
  ::rmdir(folder.c_str());
  return true;
}
