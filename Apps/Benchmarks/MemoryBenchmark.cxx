// SPDX-License-Identifier: BSD-3-Clause
#include "Benchmarks/MemoryBenchmark.h"

#include "Common/Json.h"
#include "Core/Diagnostics.h"
#include "Core/Motion.h"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <ostream>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

namespace mocap
{
namespace apps
{
namespace
{
namespace fs = std::filesystem;

struct Measurement
{
  bool Read = false;
  double PeakMiB = 0;
  std::string Error;
};

// Loads in a forked child, so each figure is that file's peak alone; the first error line
// comes back through a pipe.
Measurement MeasureChild(const LoadOptions* load)
{
  int channel[2];
  Measurement measurement;
  if (::pipe(channel) != 0)
  {
    measurement.Error = "cannot create a pipe";
    return measurement;
  }
  std::fflush(nullptr);
  const pid_t child = ::fork();
  if (child == 0)
  {
    ::close(channel[0]);
    int code = 0;
    if (load)
    {
      Motion motion;
      Diagnostics diagnostics;
      if (!LoadMotion(*load, motion, diagnostics))
      {
        const std::string error = diagnostics.FirstError();
        (void)!::write(channel[1], error.data(), error.size());
        code = 3;
      }
    }
    ::_exit(code);
  }
  ::close(channel[1]);
  char buffer[4096];
  ssize_t count = 0;
  while ((count = ::read(channel[0], buffer, sizeof(buffer))) > 0)
  {
    measurement.Error.append(buffer, static_cast<std::size_t>(count));
  }
  ::close(channel[0]);
  int status = 0;
  rusage usage = {};
  if (child < 0 || ::wait4(child, &status, 0, &usage) != child)
  {
    measurement.Error = "cannot start a child process";
    return measurement;
  }
  measurement.Read = WIFEXITED(status) && WEXITSTATUS(status) == 0;
  measurement.PeakMiB = usage.ru_maxrss / 1024.0; // kilobytes on Linux
  if (!WIFEXITED(status))
  {
    measurement.Error = "killed by signal " + std::to_string(WTERMSIG(status));
  }
  return measurement;
}

// A BVH whose root carries the only channels and 300 channel-less joints: one row of six zeros
// (12 bytes) stands for 301 joints' positions (7 KiB).
void WriteSparseBvh(const std::string& path, int frames)
{
  std::ofstream file(path);
  file << "HIERARCHY\nROOT root\n{\n OFFSET 0 0 0\n CHANNELS 6 Xposition Yposition Zposition "
          "Zrotation Xrotation Yrotation\n";
  for (int j = 0; j < 300; ++j)
  {
    file << " JOINT j" << j << "\n {\n  OFFSET 0 1 0\n  CHANNELS 0\n }\n";
  }
  file << "}\nMOTION\nFrames: " << frames << "\nFrame Time: 0.01\n";
  for (int f = 0; f < frames; ++f)
  {
    file << "0 0 0 0 0 0\n";
  }
}

// An AMC of bare frame numbers: 8 bytes of text a frame, each standing for every bone's pose.
void WriteBareAmc(const std::string& path, int frames)
{
  std::ofstream file(path);
  file << ":FULLY-SPECIFIED\n:DEGREES\n";
  for (int f = 1; f <= frames; ++f)
  {
    file << f << '\n';
  }
}
}

bool RunMemoryBenchmark(const std::vector<LoadOptions>& loads, const std::string& hdm05Skeleton,
  std::ostream& out, std::ostream& err)
{
  std::vector<std::pair<std::string, LoadOptions>> files;
  for (const LoadOptions& load : loads)
  {
    files.emplace_back(load.Path, load);
  }
  std::string folderTemplate = (fs::temp_directory_path() / "mocap-bench-memory-XXXXXX").string();
  if (!::mkdtemp(folderTemplate.data()))
  {
    err << "bench memory: cannot create a temporary folder\n";
    return false;
  }
  const fs::path folder = folderTemplate;
  LoadOptions hostile = loads.empty() ? LoadOptions() : loads.front();
  hostile.SkeletonPath.clear();
  if (!hdm05Skeleton.empty())
  {
    hostile.Path = (folder / "HDM_bd_bareFrames_001_120.amc").string();
    hostile.SkeletonPath = hdm05Skeleton;
    err << "bench memory: writing " << hostile.Path << "\n";
    WriteBareAmc(hostile.Path, 3000000);
    files.emplace_back("hostile: 3x10^6 bare AMC frame numbers", hostile);
  }
  hostile.Path = (folder / "sparse.bvh").string();
  hostile.SkeletonPath.clear();
  WriteSparseBvh(hostile.Path, 1000000);
  files.emplace_back("hostile: BVH of 300 channel-less joints, 10^6 rows", hostile);

  const Measurement baseline = MeasureChild(nullptr);
  out << "| file | MB | outcome | peak RSS MiB | above the process MiB | per file byte | bound "
         "MiB | within |\n|---|---|---|---|---|---|---|---|\n";
  bool within = true;
  for (const auto& [name, load] : files)
  {
    err << "bench memory: reading " << load.Path << "\n";
    const Measurement measured = MeasureChild(&load);
    std::error_code code;
    const double bytes = static_cast<double>(fs::file_size(load.Path, code));
    const double above = std::max(0.0, measured.PeakMiB - baseline.PeakMiB);
    const double bound = MemoryBoundFactor * bytes / (1 << 20) + MemoryBoundSlackMiB;
    const bool ok = above <= bound;
    within = within && ok;
    std::string outcome = measured.Read ? "read" : "refused";
    if (!measured.Read && !measured.Error.empty())
    {
      outcome += ": " + measured.Error.substr(measured.Error.find(": ") + 2, 90);
    }
    out << "| " << name << " | " << FormatNumber("%.1f", bytes / 1e6) << " | " << outcome << " | "
        << FormatNumber("%.0f", measured.PeakMiB) << " | " << FormatNumber("%.0f", above) << " | "
        << FormatNumber("%.1f", bytes > 0 ? above * (1 << 20) / bytes : 0.0) << " | "
        << FormatNumber("%.0f", bound) << " | " << (ok ? "yes" : "NO") << " |\n";
  }
  out << "Process baseline (a child that reads nothing): " << FormatNumber("%.0f", baseline.PeakMiB)
      << " MiB. Bound: " << FormatNumber("%.0f", MemoryBoundFactor) << " x file size + "
      << FormatNumber("%.0f", MemoryBoundSlackMiB) << " MiB above the baseline.\n";
  std::error_code removed;
  fs::remove_all(folder, removed);
  return within;
}

} // namespace apps
} // namespace mocap
