// SPDX-License-Identifier: BSD-3-Clause
#include "Common/OutputSafety.h"

#include "Common/FrameFiles.h"
#include "Core/Diagnostics.h"
#include "Core/FileText.h"

namespace mocap
{
namespace apps
{
namespace
{
ProtectedFiles& Inputs()
{
  static ProtectedFiles inputs;
  return inputs;
}
}

const ProtectedFiles& CommandInputs()
{
  return Inputs();
}

void CheckOutputs(const std::vector<NamedOutput>& outputs, const std::vector<std::string>& inputs)
{
  ProtectedFiles& read = Inputs();
  read = ProtectedFiles();
  for (const std::string& input : inputs)
  {
    if (!input.empty())
    {
      read.Add(input);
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
    if (output.Folder
        ? !AtomicFolder::CheckTarget(output.Path, IsAnimationFrameFile, diagnostics, read)
        : !ResolveOutputPath(output.Path, target, diagnostics))
    {
      throw UsageError(output.Option + ": " + diagnostics.FirstError());
    }
    target = output.Folder ? output.Path : target;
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
    if (!current.Stamp.Exists || output.Folder)
    {
      continue; // a new file, or a folder CheckTarget accepted
    }
    if (IsRecordingOrSkeleton(target))
    {
      throw UsageError(output.Option + ": expected a new file or one mocap wrote, found the " +
        "recording or skeleton " + output.Path + " (mocap never overwrites one)");
    }
    if (const std::string* name = read.Find(current.Stamp))
    {
      throw UsageError(output.Option + ": expected a file other than the inputs, found " +
        output.Path + (*name == output.Path ? "" : " (the same file as " + *name + ")") +
        ", which this command reads");
    }
  }
}

} // namespace apps
} // namespace mocap
