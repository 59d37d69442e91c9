// SPDX-License-Identifier: BSD-3-Clause
#include "Commands/ExportCommand.h"

#include "Common/Csv.h"
#include "Common/MotionBatch.h"
#include "Common/OutputFile.h"
#include "Core/Diagnostics.h"

#include <algorithm>
#include <atomic>
#include <charconv>
#include <cstdio>
#include <memory>
#include <ostream>
#include <sstream>

namespace mocap
{
namespace apps
{
namespace
{
int ParseIndex(const std::string& text, const std::string& list)
{
  int value = -1;
  const auto result = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || result.ec != std::errc() || result.ptr != text.data() + text.size() ||
    value < 0)
  {
    throw UsageError("--frames: expected frame indices such as 0,99,200-210, found '" + list +
      "' ('" + text + "' is not a frame index)");
  }
  return value;
}

void WriteRows(
  const Motion& motion, const std::string& label, const std::vector<int>& frames, std::ostream& out)
{
  const std::string file = CsvField(label);
  char line[512];
  for (int frame : frames)
  {
    for (int joint = 0; joint < motion.JointCount(); ++joint)
    {
      const auto p = motion.Position(frame, joint);
      std::snprintf(line, sizeof(line), ",%.15g,%.15g,%.15g\n", p.x(), p.y(), p.z());
      out << file << ',' << frame << ',' << CsvField(motion.Skel.Joints[joint].Name) << line;
    }
  }
}
}

std::string ExportCommand::Summary() const
{
  return "write joint world positions as CSV (file,frame,joint,x,y,z)";
}

std::string ExportCommand::Usage() const
{
  return "mocap export PATH... [--frames LIST] [-o OUT.csv]\n\n"
         "One row per frame and joint, in raw file units and axes. `frame` is the 0-based index\n"
         "of the frame as read (AMC frame number 1 is frame 0). ASF/AMC rows are `root` and each\n"
         "bone's far end, named as in the ASF; BVH rows are every joint, End Sites as\n"
         "<Parent>_Nub. Writes to standard output unless -o is given. Several files or a\n"
         "folder: every recording's rows, in the order of the files, read on every core (-j);\n"
         "--frames then keeps, of each recording, the listed frames it has.\n\n"
         "Example: mocap export ../shared/data/cmu-bvh/07/07_01.bvh --frames 0,100 -o walk.csv";
}

void ExportCommand::AddOptions(
  po::options_description& options, po::positional_options_description& positional)
{
  options.add_options()("file", po::value(&this->Paths)->multitoken(),
    "motion files or folders (walked as mocap index walks them)")("threads,j",
    po::value(&this->Threads)->default_value(0),
    "worker threads over many recordings; 0 uses every hardware thread")("frames",
    po::value(&this->Frames),
    "frames to write, 0-based: indices and ranges such as 0,99,200-210 [Default: all]")("output,o",
    po::value(&this->OutputPath),
    "CSV file to write (written to a temporary name, then renamed) [Default: standard output]");
  this->Input.AddOptions(options);
  positional.add("file", -1);
}

void ExportCommand::Validate(const po::variables_map& variables)
{
  if (!variables.count("file"))
  {
    throw UsageError("expected a motion FILE");
  }
  RequireRange("--threads", this->Threads, 0, 1024);
  this->Input.Validate();
  if (!this->Frames.empty())
  {
    ParseFrameRanges(this->Frames);
  }
}

std::vector<std::pair<int, int>> ExportCommand::ParseFrameRanges(const std::string& text)
{
  std::vector<std::pair<int, int>> ranges;
  std::stringstream stream(text);
  std::string item;
  while (std::getline(stream, item, ','))
  {
    const std::size_t dash = item.find('-');
    if (dash == std::string::npos)
    {
      const int frame = ParseIndex(item, text);
      ranges.emplace_back(frame, frame);
      continue;
    }
    const int first = ParseIndex(item.substr(0, dash), text);
    const int last = ParseIndex(item.substr(dash + 1), text);
    if (last < first)
    {
      throw UsageError(
        "--frames: expected ranges first-last with first <= last, found '" + item + "'");
    }
    ranges.emplace_back(first, last);
  }
  if (ranges.empty())
  {
    throw UsageError("--frames: expected at least one frame index, found '" + text + "'");
  }
  return ranges;
}

std::vector<int> ExportCommand::ParseFrameList(const std::string& text)
{
  return Expand(ParseFrameRanges(text));
}

std::vector<int> ExportCommand::Expand(const std::vector<std::pair<int, int>>& ranges)
{
  std::vector<int> frames;
  for (const auto& [first, last] : ranges)
  {
    for (int frame = first; frame <= last; ++frame)
    {
      frames.push_back(frame);
    }
  }
  std::sort(frames.begin(), frames.end());
  frames.erase(std::unique(frames.begin(), frames.end()), frames.end());
  return frames;
}

int ExportCommand::Execute(std::ostream& out, std::ostream& err)
{
  std::unique_ptr<OutputFile> file;
  if (!this->OutputPath.empty())
  {
    file = std::make_unique<OutputFile>(this->OutputPath);
  }
  std::ostream& stream = file ? file->Stream() : out;
  const char* header = "file,frame,joint,x,y,z\n";
  std::string what;
  if (NamesManyMotions(this->Paths))
  {
    stream << header;
    const std::vector<int> listed =
      this->Frames.empty() ? std::vector<int>() : ParseFrameList(this->Frames);
    std::atomic<long long> rows{ 0 };
    const MotionBatchReport report = RenderMotions(
      this->Paths, this->Input, this->Threads,
      [&](const Motion& motion, const std::string& path, const FrameSpan& span)
      {
        // The listed frames the recording (or its clip) has.
        const std::vector<int> frames = this->Frames.empty()
          ? Expand({ { span.First, span.Last } })
          : std::vector<int>(std::lower_bound(listed.begin(), listed.end(), span.First),
              std::upper_bound(listed.begin(), listed.end(), span.Last));
        rows += static_cast<long long>(frames.size()) * motion.JointCount();
        std::ostringstream text;
        WriteRows(motion, path, frames, text);
        return text.str();
      },
      stream, err);
    what = Counted(rows.load(), "row") + " of " +
      Counted(static_cast<long long>(report.Written), "recording");
  }
  else
  {
    const std::string path = ClipFiles(this->Paths).front();
    Motion motion;
    const FrameSpan span = LoadNamedMotion(this->Input, this->Paths.front(), motion, err);
    std::vector<int> frames = Expand({ { span.First, span.Last } }); // all of them, or the clip's
    if (!this->Frames.empty())
    {
      // Checked before expanding, so "0-2000000000" costs nothing.
      const std::vector<std::pair<int, int>> ranges = ParseFrameRanges(this->Frames);
      for (const auto& range : ranges)
      {
        if (range.second >= motion.FrameCount)
        {
          throw UsageError("--frames: expected frames 0.." + std::to_string(motion.FrameCount - 1) +
            " of " + path + ", found " + std::to_string(range.second));
        }
      }
      frames = Expand(ranges);
      // Of a clip, the listed frames within it.
      frames.erase(std::remove_if(frames.begin(), frames.end(),
                     [&](int frame) { return frame < span.First || frame > span.Last; }),
        frames.end());
    }
    stream << header;
    WriteRows(motion, path, frames, stream);
    what = Counted(static_cast<long long>(frames.size()) * motion.JointCount(), "row") + " (" +
      Counted(static_cast<long long>(frames.size()), "frame") + " x " +
      Counted(motion.JointCount(), "joint") + ") of " + path;
  }
  if (file)
  {
    file->Commit();
    ReportWritten(err, this->OutputPath, what);
  }
  return 0;
}

} // namespace apps
} // namespace mocap
