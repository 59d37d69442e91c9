// SPDX-License-Identifier: BSD-3-Clause
#include "Common/OutputSafety.h"

#include "Core/Diagnostics.h"
#include "Core/FileText.h"

namespace mocap
{
namespace apps
{
bool IsRecordingOrSkeleton(const std::string& path)
{
  const std::string extension = LowerExtension(path);
  for (const char* kind : { ".bvh", ".amc", ".asf", ".c3d", ".fbx", ".glb", ".gltf", ".dae" })
  {
    if (extension == kind)
    {
      return true;
    }
  }
  return false;
}

void CheckOutputs(const std::vector<NamedOutput>& outputs, const std::vector<std::string>& inputs)
{
  std::vector<std::pair<FileStamp, std::string>> read;
  for (const std::string& input : inputs)
  {
    if (!input.empty())
    {
      read.emplace_back(StampOf(input), input);
    }
  }
  // Each output written so far: its canonical target (new files have no inode yet), its stamp
  // (hard links have no common spelling) and its option.
  struct Written
  {
    std::string Canonical;
    FileStamp Stamp;
    std::string Option;
  };
  std::vector<Written> written;
  for (const NamedOutput& output : outputs)
  {
    if (output.Path.empty())
    {
      continue;
    }
    Diagnostics diagnostics;
    std::string target;
    if (!ResolveOutputPath(output.Path, target, diagnostics))
    {
      throw UsageError(output.Option + ": " + diagnostics.FirstError());
    }
    const Written current{ CanonicalPath(target), StampOf(target), output.Option };
    for (const Written& other : written)
    {
      if (other.Canonical == current.Canonical || other.Stamp.SameFile(current.Stamp))
      {
        throw UsageError(output.Option + ": expected a file other than " + other.Option +
          "'s, found " + output.Path + " again");
      }
    }
    written.push_back(current);
    if (!current.Stamp.Exists)
    {
      continue; // a new file
    }
    if (IsRecordingOrSkeleton(target))
    {
      throw UsageError(output.Option + ": expected a new file or one mocap wrote, found the " +
        "recording or skeleton " + output.Path + " (mocap never overwrites one)");
    }
    for (const auto& [input, name] : read)
    {
      if (input.SameFile(current.Stamp))
      {
        throw UsageError(output.Option + ": expected a file other than the inputs, found " +
          output.Path + (name == output.Path ? "" : " (the same file as " + name + ")") +
          ", which this command reads");
      }
    }
  }
}

} // namespace apps
} // namespace mocap
