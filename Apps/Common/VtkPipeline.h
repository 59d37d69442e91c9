// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file VtkPipeline.h
 * @brief Runs a VTK pipeline for a command: errors of any watched algorithm become one
 * CommandError with the algorithm's message; warnings go to standard error.
 */
#ifndef mocap_apps_VtkPipeline_h
#define mocap_apps_VtkPipeline_h

#include "Common/Drawings.h" // RequireDisplay

#include <iosfwd>
#include <string>
#include <vector>

class vtkAlgorithm;
class vtkMocapIndex;
class vtkMocapReader;

namespace mocap
{
namespace apps
{

/// Updates `last` while watching every algorithm of `watched` (and their executives); throws
/// CommandError with the first error message.
void UpdatePipeline(
  vtkAlgorithm* last, const std::vector<vtkAlgorithm*>& watched, std::ostream& err);

struct MotionInput;
/// Reads `path` with the shared motion options: skeleton, frame rate, role map, input limits.
void ConfigureReader(vtkMocapReader* reader, const std::string& path, const MotionInput& input,
  vtkMocapIndex* index = nullptr);

/// ConfigureReader of a clip, "FILE" or "FILE:START-END" (frames, or seconds with an s, as
/// --example takes them; ExampleCut.h), the reader set to those frames; returns FILE. A malformed
/// clip is a UsageError naming `option`.
std::string ConfigureClipReader(vtkMocapReader* reader, const std::string& clip, const char* option,
  const MotionInput& input, std::ostream& err);

} // namespace apps
} // namespace mocap

#endif
