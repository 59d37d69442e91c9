// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file ImageOutput.h
 * @brief A command's image file: PNG, or vector graphics (.svg, .pdf, .eps, .ps) for the images
 * that are rendered scenes (plots, trajectory views, galleries), written through GL2PS.
 */
#ifndef mocap_apps_ImageOutput_h
#define mocap_apps_ImageOutput_h

#include "Common/ScratchOutput.h"

#include <memory>
#include <string>

class vtkAlgorithm;

namespace mocap
{
namespace apps
{

class ImageOutput
{
public:
  /// Prepares `image` to be written to `path`: a vector extension sets the image's
  /// VectorFileName to a scratch file beside `path` (so construct this before the pipeline
  /// runs); throws UsageError when `image` is not a rendered scene and `path` asks for vectors.
  ImageOutput(vtkAlgorithm* image, const std::string& path);
  /// Removes the scratch file, if any.
  ~ImageOutput();
  ImageOutput(const ImageOutput&) = delete;
  ImageOutput& operator=(const ImageOutput&) = delete;

  /// True when `path` names a vector graphics file (.svg, .pdf, .eps, .ps).
  static bool IsVector(const std::string& path);

  /// The PNG bytes of `image`'s current output; throws CommandError naming `name` when it cannot
  /// be encoded.
  static std::string EncodePng(vtkAlgorithm* image, const std::string& name);

  /// After the pipeline ran: writes the PNG, or the vector file the image wrote, to the path
  /// (temporary name, then renamed); throws CommandError when it cannot.
  void Write();

private:
  vtkAlgorithm* Image;
  std::string Path;
  std::unique_ptr<ScratchOutput> Vector; ///< what the image writes as vectors; none for PNG
};

} // namespace apps
} // namespace mocap

#endif
