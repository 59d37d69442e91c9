// SPDX-License-Identifier: BSD-3-Clause
#include "Benchmarks/GrowthBenchmark.h"

#include "Common/Command.h"
#include "Common/Drawings.h"
#include "Common/Json.h"
#include "Common/OutputFile.h"
#include "Common/Programs.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <regex>
#include <sstream>

#include <fcntl.h>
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

struct ChildRun
{
  double Seconds = 0;
  double PeakMiB = 0;
  std::string Out;
};

// Runs this mocap with `arguments`, its standard output kept, its errors in `log`; fails unless
// it exits 0.
ChildRun RunMocapChild(const std::vector<std::string>& arguments, const std::string& log)
{
  const std::string outPath = log + ".out";
  std::fflush(nullptr);
  const std::string program = ComputingProgram(); // `mocap`, even when --plot runs mocap-draw
  const auto started = std::chrono::steady_clock::now();
  const pid_t child = ::fork();
  if (child == 0)
  {
    const int out = ::open(outPath.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int errors = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(out, 1);
    ::dup2(errors, 2);
    std::vector<char*> argv{ const_cast<char*>("mocap") };
    for (const std::string& argument : arguments)
    {
      argv.push_back(const_cast<char*>(argument.c_str()));
    }
    argv.push_back(nullptr);
    ::execv(program.c_str(), argv.data());
    ::_exit(127);
  }
  int status = 0;
  rusage usage = {};
  if (child < 0 || ::wait4(child, &status, 0, &usage) != child)
  {
    throw CommandError("bench growth: cannot run a child process");
  }
  ChildRun run;
  run.Seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  run.PeakMiB = usage.ru_maxrss / 1024.0; // kilobytes on Linux
  std::ifstream in(outPath);
  run.Out.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
  {
    std::ifstream errors(log);
    std::string first;
    std::getline(errors, first);
    throw CommandError("bench growth: mocap " + arguments.front() + " failed: " + first +
      " (the whole log: " + log + ")");
  }
  return run;
}

// Copy `k` of the corpus: every file under the roots, hard-linked (copied where links cannot
// be made) into <work>/corpus/copy-K/<root name>/...
std::string MakeCopy(const GrowthBenchmarkOptions& options, const std::string& work, int k)
{
  char name[32];
  std::snprintf(name, sizeof(name), "copy-%04d", k);
  const fs::path copy = fs::path(work) / "corpus" / name;
  if (fs::exists(copy / ".complete"))
  {
    return copy.string();
  }
  for (const std::string& root : options.Corpus)
  {
    const fs::path from(root);
    const fs::path to = copy / from.filename();
    const auto link = [&](const fs::path& file, const fs::path& target)
    {
      fs::create_directories(target.parent_path());
      std::error_code code;
      fs::create_hard_link(file, target, code);
      if (code)
      {
        fs::copy_file(file, target, fs::copy_options::overwrite_existing);
      }
    };
    if (fs::is_regular_file(from))
    {
      link(from, to);
      continue;
    }
    for (const fs::directory_entry& entry : fs::recursive_directory_iterator(from))
    {
      if (entry.is_regular_file() && !fs::exists(to / fs::relative(entry.path(), from)))
      {
        link(entry.path(), to / fs::relative(entry.path(), from));
      }
    }
  }
  std::ofstream(copy / ".complete") << "";
  return copy.string();
}

// The first number before `word` in `text` ("482 documents" -> 482), or 0.
double NumberBefore(const std::string& text, const std::string& word)
{
  std::smatch match;
  return std::regex_search(text, match, std::regex("([0-9]+(\\.[0-9]+)?) " + word))
    ? std::stod(match[1])
    : 0;
}

struct Row
{
  int Copies = 0;
  double Documents = 0;
  double Frames = 0;
  double IndexBytes = 0;
  ChildRun Build;
  ChildRun Verify;
  ChildRun Selective;
  double SelectiveHits = 0;
  ChildRun Automatic;
  double AutomaticCandidates = 0;
};

// The median of `repeat` runs (by wall time), the highest peak memory.
ChildRun MedianRun(const std::vector<std::string>& arguments, const std::string& log, int repeat)
{
  std::vector<ChildRun> runs;
  for (int r = 0; r < repeat; ++r)
  {
    runs.push_back(RunMocapChild(arguments, log));
  }
  double peak = 0;
  for (const ChildRun& run : runs)
  {
    peak = std::max(peak, run.PeakMiB);
  }
  std::sort(runs.begin(), runs.end(),
    [](const ChildRun& a, const ChildRun& b) { return a.Seconds < b.Seconds; });
  ChildRun median = runs[runs.size() / 2];
  median.PeakMiB = peak;
  return median;
}

void DrawPlot(const std::vector<Row>& rows, const std::string& path, std::ostream& err)
{
  std::vector<NamedColumn> columns;
  const auto column = [&](const char* name, const std::function<double(const Row&)>& value)
  {
    NamedColumn values{ name, {} };
    for (const Row& row : rows)
    {
      values.Values.push_back(value(row));
    }
    columns.push_back(std::move(values));
  };
  column("copies", [](const Row& row) { return row.Copies; });
  column("index size", [](const Row& row) { return row.IndexBytes; });
  column("build time", [](const Row& row) { return row.Build.Seconds; });
  column("build peak memory", [](const Row& row) { return row.Build.PeakMiB; });
  column("verify time", [](const Row& row) { return row.Verify.Seconds; });
  column("selective query time", [](const Row& row) { return row.Selective.Seconds; });
  column("automatic query time", [](const Row& row) { return row.Automatic.Seconds; });
  column("query peak memory", [](const Row& row) { return row.Automatic.PeakMiB; });
  WriteGrowthPlot(columns, "mocap index and query against corpus size (each relative to 1 copy)",
    "copies of the corpus", path, err);
}
}

void RunGrowthBenchmark(const GrowthBenchmarkOptions& options, std::ostream& out, std::ostream& err)
{
  if (!options.PlotPath.empty())
  {
    RequireDisplay(); // before the builds
  }
  const std::string selective = options.DataDirectory +
    "/hdm05/rotateArmsBothBackward1Reps/HDM_bd_rotateArmsBothBackward1Reps_001_120.amc";
  const std::string kick =
    options.DataDirectory + "/hdm05/kickLFront1Reps/HDM_bd_kickLFront1Reps_001_120.amc";
  for (const std::string& example : { selective, kick })
  {
    if (!fs::exists(example))
    {
      throw CommandError("bench growth: expected the example " + example +
        ", found no such file (the examples are HDM05 recordings of the shared data)");
    }
  }
  // Copies of the corpus made inside it would be copied again by the next scale, for ever.
  const auto resolved = [](const std::string& path)
  {
    const fs::path full = fs::weakly_canonical(path);
    return full.filename().empty() ? full.parent_path() : full; // "a/b/" as "a/b"
  };
  for (const std::string& root :
    options.WorkDirectory.empty() ? std::vector<std::string>() : options.Corpus)
  {
    const fs::path corpus = resolved(root), work = resolved(options.WorkDirectory);
    if (std::mismatch(corpus.begin(), corpus.end(), work.begin(), work.end()).first == corpus.end())
    {
      throw UsageError("--work: expected a folder outside the corpus, found " +
        options.WorkDirectory + " inside " + root);
    }
  }
  const bool temporary = options.WorkDirectory.empty();
  const std::string work = temporary
    ? (fs::temp_directory_path() / ("mocap-growth-" + std::to_string(::getpid()))).string()
    : options.WorkDirectory;
  fs::create_directories(work);
  const std::string log = work + "/growth-child.log";
  std::vector<std::string> copies;
  std::vector<Row> rows;
  const std::size_t steps = options.Scales.size() * 4;
  std::size_t step = 0;
  const auto progress = [&]
  {
    if (options.Progress)
    {
      options.Progress(++step, steps);
    }
  };
  for (const int scale : options.Scales)
  {
    while (static_cast<int>(copies.size()) < scale)
    {
      copies.push_back(MakeCopy(options, work, static_cast<int>(copies.size()) + 1));
    }
    Row row;
    row.Copies = scale;
    const std::string index = work + "/index-" + std::to_string(scale) + ".mocapidx";
    std::vector<std::string> build{ "index", "-q", "-j", std::to_string(options.Threads), "-o",
      index };
    build.insert(build.end(), copies.begin(), copies.end());
    row.Build = RunMocapChild(build, log);
    row.Documents = NumberBefore(row.Build.Out, "documents");
    row.Frames = NumberBefore(row.Build.Out, "frames");
    row.IndexBytes = static_cast<double>(fs::file_size(index));
    progress();
    row.Verify = MedianRun({ "index", "--verify", index }, log, 1);
    progress();
    row.Selective =
      MedianRun({ "query", index, "--example", selective, "--features",
                  "A.handRightLift,A.handLeftLift,A.elbowRightAngle,A.elbowLeftAngle" },
        log, options.Repeat);
    row.SelectiveHits = NumberBefore(row.Selective.Out, "candidate hits");
    progress();
    row.Automatic =
      MedianRun({ "query", index, "--example", kick + ":40-130" }, log, options.Repeat);
    row.AutomaticCandidates = NumberBefore(row.Automatic.Out, "candidate hits");
    progress();
    rows.push_back(row);
    err << "bench growth: " << Counted(scale, "copy") << ", " << FormatNumber("%.0f", row.Frames)
        << " frames, index " << FormatNumber("%.1f MB", row.IndexBytes / 1e6) << ", built in "
        << FormatNumber("%.1f s", row.Build.Seconds) << "\n";
  }
  out << "| copies | documents | frames | index MB | bytes per frame | build s | build peak MiB | "
         "verify s | selective query ms (candidates) | its peak MiB | automatic query ms "
         "(candidates) | its peak MiB |\n"
      << "|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const Row& row : rows)
  {
    out << "| " << row.Copies << " | " << FormatNumber("%.0f", row.Documents) << " | "
        << FormatNumber("%.0f", row.Frames) << " | " << FormatNumber("%.1f", row.IndexBytes / 1e6)
        << " | " << FormatNumber("%.1f", row.IndexBytes / std::max(row.Frames, 1.0)) << " | "
        << FormatNumber("%.1f", row.Build.Seconds) << " | "
        << FormatNumber("%.0f", row.Build.PeakMiB) << " | "
        << FormatNumber("%.2f", row.Verify.Seconds) << " | "
        << FormatNumber("%.0f", row.Selective.Seconds * 1000) << " ("
        << FormatNumber("%.0f", row.SelectiveHits) << ") | "
        << FormatNumber("%.0f", row.Selective.PeakMiB) << " | "
        << FormatNumber("%.0f", row.Automatic.Seconds * 1000) << " ("
        << FormatNumber("%.0f", row.AutomaticCandidates) << ") | "
        << FormatNumber("%.0f", row.Automatic.PeakMiB) << " |\n";
  }
  out << "\nselective: --example " << fs::path(selective).filename().string()
      << " --features A.handRightLift,A.handLeftLift,A.elbowRightAngle,A.elbowLeftAngle; "
         "automatic: --example "
      << fs::path(kick).filename().string()
      << ":40-130 (features chosen from the example); each the median of "
      << Counted(options.Repeat, "run") << " of the whole process, peak memory the highest.\n";
  if (!options.PlotPath.empty())
  {
    DrawPlot(rows, options.PlotPath, err);
    ReportWritten(err, options.PlotPath,
      "a log-log plot of " + Counted(static_cast<long>(rows.size()), "scale"));
  }
  if (temporary)
  {
    fs::remove_all(work);
  }
}

} // namespace apps
} // namespace mocap
