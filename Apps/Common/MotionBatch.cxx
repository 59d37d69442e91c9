// SPDX-License-Identifier: BSD-3-Clause
#include "Common/MotionBatch.h"

#include "Common/Command.h"
#include "Common/ExampleCut.h"
#include "Common/MotionInput.h"
#include "Core/Diagnostics.h"
#include "Core/Motion.h"
#include "Core/Parallel.h"
#include "Readers/MotionLoader.h"

#include <atomic>
#include <filesystem>
#include <map>
#include <memory>
#include <ostream>

namespace mocap
{
namespace apps
{

bool NamesManyMotions(const std::vector<std::string>& paths)
{
  const std::vector<std::string> files = ClipFiles(paths);
  return files.size() > 1 || (files.size() == 1 && std::filesystem::is_directory(files.front()));
}

std::vector<std::string> ClipFiles(const std::vector<std::string>& paths)
{
  std::vector<std::string> files;
  for (const std::string& path : paths)
  {
    files.push_back(ExampleCut::Parse(path, "FILE", UsageExit).Path);
  }
  return files;
}

std::vector<NamedRecording> CollectRecordings(
  const std::vector<std::string>& paths, Diagnostics& diagnostics)
{
  // A clip's file, and the clip as given, for its frames once the file is read.
  std::map<std::string, std::string> clips;
  const std::vector<std::string> files = ClipFiles(paths);
  for (std::size_t p = 0; p < paths.size(); ++p)
  {
    if (files[p] != paths[p])
    {
      clips[files[p]] = paths[p];
    }
  }
  std::vector<NamedRecording> recordings;
  for (MotionFileEntry& file : CollectMotionFiles(files, diagnostics))
  {
    const auto clip = file.FoundInFolder ? clips.end() : clips.find(file.Path);
    std::string named = clip == clips.end() ? file.Path : clip->second;
    recordings.push_back({ std::move(file), std::move(named) });
  }
  return recordings;
}

FrameSpan FramesNamed(const std::string& path, const Motion& motion)
{
  const ExampleCut cut = ExampleCut::Parse(path, "FILE", UsageExit);
  int first = 0, last = -1;
  cut.Frames(motion.FrameRate, first, last);
  last = last < 0 ? motion.FrameCount - 1 : last;
  if (first > last || last >= motion.FrameCount)
  {
    throw CommandError(cut.Path + ": expected frames within 0.." +
      std::to_string(motion.FrameCount - 1) + ", found " + std::to_string(first) + "-" +
      std::to_string(last));
  }
  return { first, last };
}

MotionBatchReport RenderMotions(const std::vector<std::string>& paths, const MotionInput& input,
  int threads,
  const std::function<std::string(const Motion&, const std::string&, const FrameSpan&)>& render,
  std::ostream& out, std::ostream& err,
  const std::function<void(std::size_t, std::size_t)>& progress)
{
  Diagnostics collect;
  const std::vector<NamedRecording> files = CollectRecordings(paths, collect);
  ThrowIfErrors(collect);
  struct Item
  {
    std::string Text;
    std::string Error;
    long long Frames = 0;
  };
  std::vector<Item> items(files.size());
  MotionBatchReport report;
  ParallelForInOrder(
    files.size(), threads,
    [&](std::size_t i)
    {
      Diagnostics diagnostics;
      LoadOptions options;
      Motion motion;
      if (input.MakeLoadOptions(files[i].File.Path, options, diagnostics) &&
        LoadMotion(options, motion, diagnostics))
      {
        const FrameSpan span = FramesNamed(files[i].NamedAs, motion);
        items[i].Text = render(motion, files[i].File.Path, span);
        items[i].Frames = span.Last - span.First + 1;
      }
      else
      {
        items[i].Error = diagnostics.FirstError();
      }
    },
    [&](std::size_t i)
    {
      Item& item = items[i];
      if (!item.Error.empty())
      {
        err << "warning: skipped " << item.Error << "\n";
        ++report.Skipped;
      }
      else
      {
        out << item.Text;
        ++report.Written;
        report.Frames += item.Frames;
      }
      item = Item(); // written: its memory goes
    },
    progress);
  if (report.Written == 0)
  {
    throw CommandError(files.empty()
        ? "no motion files under the given paths"
        : "none of the " + Counted(static_cast<long long>(files.size()), "recording") +
          " could be read (each warned of above)");
  }
  return report;
}

} // namespace apps
} // namespace mocap
