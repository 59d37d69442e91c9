// SPDX-License-Identifier: BSD-3-Clause
#include "Common/OutputSafety.h"

#include "Core/Diagnostics.h"
#include "Core/FileText.h"

#include <sys/stat.h>

namespace mocap
{
namespace apps
{
namespace
{
struct FileIdentity
{
  dev_t Device = 0;
  ino_t Inode = 0;
  bool operator==(const FileIdentity& other) const
  {
    return this->Device == other.Device && this->Inode == other.Inode;
  }
};

bool Identify(const std::string& path, FileIdentity& identity)
{
  struct stat status = {};
  if (::stat(path.c_str(), &status) != 0)
  {
    return false;
  }
  identity = { status.st_dev, status.st_ino };
  return true;
}
}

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
  std::vector<std::pair<FileIdentity, std::string>> read;
  for (const std::string& input : inputs)
  {
    FileIdentity identity;
    if (!input.empty() && Identify(input, identity))
    {
      read.emplace_back(identity, input);
    }
  }
  std::vector<std::pair<FileIdentity, std::string>> written;
  std::vector<std::pair<std::string, std::string>> newFiles;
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
    // Two options naming one new file are caught by its canonical spelling.
    const std::string canonical = CanonicalPath(target);
    for (const auto& [other, option] : newFiles)
    {
      if (other == canonical)
      {
        throw UsageError(output.Option + ": expected a file other than " + option + "'s, found " +
          output.Path + " again");
      }
    }
    newFiles.emplace_back(canonical, output.Option);
    FileIdentity identity;
    if (!Identify(target, identity))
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
      if (input == identity)
      {
        throw UsageError(output.Option + ": expected a file other than the inputs, found " +
          output.Path + (name == output.Path ? "" : " (the same file as " + name + ")") +
          ", which this command reads");
      }
    }
    for (const auto& [other, option] : written)
    {
      if (other == identity)
      {
        throw UsageError(output.Option + ": expected a file other than " + option + "'s, found " +
          output.Path + " again");
      }
    }
    written.emplace_back(identity, output.Option);
  }
}

} // namespace apps
} // namespace mocap
