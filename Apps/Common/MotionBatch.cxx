// SPDX-License-Identifier: BSD-3-Clause
#include "Common/MotionBatch.h"

#include "Common/Command.h"
#include "Common/MotionInput.h"
#include "Core/Diagnostics.h"
#include "Core/Motion.h"
#include "Core/Parallel.h"
#include "Readers/MotionLoader.h"

#include <atomic>
#include <filesystem>
#include <memory>
#include <ostream>

namespace mocap
{
namespace apps
{

bool NamesManyMotions(const std::vector<std::string>& paths)
{
  return paths.size() > 1 || (paths.size() == 1 && std::filesystem::is_directory(paths.front()));
}

MotionBatchReport RenderMotions(const std::vector<std::string>& paths, const MotionInput& input,
  int threads, const std::function<std::string(const Motion&, const std::string&)>& render,
  std::ostream& out, std::ostream& err,
  const std::function<void(std::size_t, std::size_t)>& progress)
{
  Diagnostics collect;
  const std::vector<MotionFileEntry> files = CollectMotionFiles(paths, collect);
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
      if (input.MakeLoadOptions(files[i].Path, options, diagnostics) &&
        LoadMotion(options, motion, diagnostics))
      {
        items[i].Text = render(motion, files[i].Path);
        items[i].Frames = motion.FrameCount;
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
