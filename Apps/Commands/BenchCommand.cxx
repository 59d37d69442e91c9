// SPDX-License-Identifier: BSD-3-Clause
#include "Commands/BenchCommand.h"

#include "Common/Json.h"

#include "Benchmarks/GrowthBenchmark.h"
#include "Benchmarks/MemoryBenchmark.h"
#include "Benchmarks/QueryBenchmark.h"
#include "Benchmarks/RetrievalBenchmark.h"
#include "Core/Diagnostics.h"
#include "Core/FileText.h"
#include "Core/Parallel.h"
#include "Core/RoleInference.h"
#include "Features/RelationalFeatures.h"
#include "Readers/SceneReader.h"
#include "Segmentation/Segment.h"

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <limits>
#include <numeric>
#include <ostream>
#include <sstream>

namespace mocap
{
namespace apps
{
namespace
{
using Clock = std::chrono::steady_clock;

// The best of `repeat` runs; `progress` (if any) hears of each run done.
double BestSeconds(int repeat, const std::function<void()>& work,
  const std::function<void(std::size_t, std::size_t)>& progress)
{
  double best = std::numeric_limits<double>::infinity();
  for (int i = 0; i < repeat; ++i)
  {
    const auto start = Clock::now();
    work();
    best = std::min(best, std::chrono::duration<double>(Clock::now() - start).count());
    if (progress)
    {
      progress(i + 1, repeat);
    }
  }
  return best;
}

// The parse limit: read the bytes and convert every number-looking token with from_chars.
double TokenizeNumbers(const std::string& path, Diagnostics& diagnostics)
{
  std::string text;
  ReadFileText(path, text, diagnostics);
  double sum = 0;
  const char* p = text.data();
  const char* end = p + text.size();
  while (p < end)
  {
    while (p < end && (*p == ' ' || *p == '\t' || *p == '\r' || *p == '\n'))
    {
      ++p;
    }
    const char* start = p;
    while (p < end && !(*p == ' ' || *p == '\t' || *p == '\r' || *p == '\n'))
    {
      ++p;
    }
    double value = 0;
    if (std::from_chars(start, p, value).ec == std::errc())
    {
      sum += value;
    }
  }
  return sum;
}

std::string ShellQuote(const std::string& text)
{
  std::string quoted = "'";
  for (char c : text)
  {
    quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  }
  return quoted + "'";
}
}

std::string BenchCommand::Summary() const
{
  return "measure throughput against baselines run in the same process (read, features, query, "
         "retrieval)";
}

std::string BenchCommand::Usage() const
{
  return "mocap bench read|features|query|retrieval|memory [PATH...] [--repeat N] [--queries N]\n"
         "mocap bench growth [PATH...] --scales 1,10,100,500 [--work DIR] [--plot FILE.png]\n\n"
         "Reads every motion under PATH (default: the shared data's cmu-bvh and hdm05 folders)\n"
         "and reports read + forward kinematics in MB/s and frames/s, beside (a) a pass over the\n"
         "same files that only reads the bytes and converts numbers with std::from_chars, and\n"
         "(b) `assimp info` on the BVH files (process start-up measured with `assimp version` and\n"
         "reported separately), and (c) the BVH files read by assimp's importer through the scene\n"
         "reader FBX and glTF files take (in a child process); it also times role mapping alone. "
         "Each figure "
         "is the best of N runs; ratios compare figures of the\n"
         "same run, since absolute times on a shared machine are noisy. features: features and\n"
         "segmentation beside read + FK. query: the paper's Table 1 search scenarios beside a\n"
         "linear scan, the paper's list algorithms and DTW. retrieval: whole automatic queries\n"
         "(features, search, ranking) beside the DTW baseline, query after query (default: the\n"
         "shared data's hdm05 folder). memory: the peak memory of reading the three largest\n"
         "recordings and two hostile files, each in a child process, against the documented\n"
         "bound (exits 1 beyond it). growth: real indexes of copies of the corpus (hard links),\n"
         "built, verified and queried by child processes, as a table and a log-log plot.\n"
         "Documentation/Commands/bench.md has the details.\n\n"
         "Example: mocap bench read --repeat 5";
}

void BenchCommand::AddOptions(
  po::options_description& options, po::positional_options_description& positional)
{
  options.add_options()("stage", po::value(&this->Stage),
    "what to measure: read, features, query, retrieval, memory")("path",
    po::value(&this->Paths)->multitoken(),
    "motion files or folders [Default: read: <data>/cmu-bvh and <data>/hdm05; features, query: "
    "<data>; retrieval: <data>/hdm05]")("repeat,n", po::value(&this->Repeat)->default_value(3),
    "runs per figure; the best is reported (read, features)")("queries",
    po::value(&this->Queries)->default_value(10000),
    "random queries per scenario (query); example recordings, evenly spread, at most one per "
    "document (retrieval)")("assimp", po::value(&this->Assimp)->default_value("assimp"),
    "the assimp command line tool (Debian: assimp-utils); 'none' skips that baseline (read)")(
    "quiet,q", po::bool_switch(&this->Quiet), "no progress display [Default: off]");
  options.add_options()("baseline-queries", po::value(&this->BaselineQueries)->default_value(1000),
    "query: of each scenario's queries, the first this many are answered by the baseline too, "
    "which checks the hits and gives the speed-up");
  options.add_options()("scales", po::value(&this->ScalesText),
    "query, growth: database sizes to measure, as copies of the corpus, comma-separated, e.g. "
    "1,7,70,500 [Default: query: the copies reaching the paper's 1.3 M frames (D180), and ten "
    "times as many; growth: 1,10]")("work", po::value(&this->WorkDirectory),
    "growth: the folder for the copies (hard links) and the indexes, kept [Default: a temporary "
    "folder, removed]")("plot", po::value(&this->PlotPath),
    "growth: the log-log plot to write, PNG or .svg, .pdf, .eps or .ps: vector graphics [Default: "
    "none]")("threads,j", po::value(&this->Threads)->default_value(0),
    "worker threads: read, features: over the files and motions of each measured pass (the "
    "tokenizer baseline too; (b) and (c) stay serial); query: each scenario's queries; "
    "retrieval: the examples, each by the index then DTW; growth: the index builds; the counts "
    "are the serial run's; 0 uses every hardware thread");
  this->Input.AddOptions(options);
  positional.add("stage", 1).add("path", -1);
}

void BenchCommand::Validate(const po::variables_map&)
{
  if (this->Stage != "read" && this->Stage != "features" && this->Stage != "query" &&
    this->Stage != "retrieval" && this->Stage != "memory" && this->Stage != "growth")
  {
    throw UsageError("expected the stage 'read', 'features', 'query', 'retrieval', 'memory' or "
                     "'growth', found '" +
      this->Stage + "'");
  }
  RequireRange("--threads", this->Threads, 0, 1024);
  RequireRange("--queries", this->Queries, 1, 100000000);
  RequireRange("--baseline-queries", this->BaselineQueries, 1, 100000000);
  this->Scales.clear();
  std::stringstream scales(this->ScalesText);
  for (std::string item; std::getline(scales, item, ',');)
  {
    int copies = 0;
    const auto parsed = std::from_chars(item.data(), item.data() + item.size(), copies);
    if (item.empty() || parsed.ec != std::errc() || parsed.ptr != item.data() + item.size())
    {
      throw UsageError(
        "--scales: expected copies of the corpus such as 1,7,70, found '" + this->ScalesText + "'");
    }
    RequireRange("--scales", copies, 1, 100000);
    this->Scales.push_back(copies);
  }
  RequireRange("--repeat", this->Repeat, 1, 1000);
  this->Input.Validate();
}

BenchCommand::Corpus BenchCommand::CollectCorpus(
  const std::vector<std::string>& defaults, std::ostream& err) const
{
  const std::vector<std::string> paths = this->Paths.empty() ? defaults : this->Paths;
  if (paths.empty() || (paths.size() == 1 && paths.front().empty()))
  {
    throw CommandError("bench: expected recordings to time: name them, or set MOCAP_DATA_DIR to "
                       "the shared data folder (an installed mocap has no default)");
  }
  Diagnostics diagnostics;
  Corpus corpus;
  for (const MotionFileEntry& entry : CollectMotionFiles(paths, diagnostics))
  {
    LoadOptions options;
    Diagnostics search;
    // A benchmark times what the readers read: a FIFO or device named on the command line is
    // refused as the readers refuse it, before any size is asked of it.
    if (!CheckReadableFile(entry.Path, diagnostics))
    {
      continue;
    }
    if (!this->Input.MakeLoadOptions(entry.Path, options, search))
    {
      ++corpus.Skipped; // an AMC without its ASF, as `mocap info` skips it
      continue;
    }
    const double size = static_cast<double>(std::filesystem::file_size(entry.Path));
    corpus.Bytes += size;
    if (LowerExtension(entry.Path) == ".bvh")
    {
      corpus.BvhFiles.push_back(entry.Path);
      corpus.BvhBytes += size;
    }
    corpus.Loads.push_back(options);
  }
  ThrowIfErrors(diagnostics);
  if (corpus.Loads.empty())
  {
    throw CommandError("no motion files under the given paths");
  }
  err << "bench " << this->Stage << ": " << corpus.Loads.size() << " files ("
      << corpus.BvhFiles.size() << " BVH), " << FormatNumber("%.1f", corpus.Bytes / 1e6) << " MB";
  if (corpus.Skipped)
  {
    err << ", " << corpus.Skipped << " AMC without skeleton skipped";
  }
  err << ", best of " << this->Repeat << " runs\n";
  return corpus;
}

int BenchCommand::Execute(std::ostream& out, std::ostream& err)
{
  const std::string data = DefaultDataDirectory();
  if (this->Stage == "features")
  {
    return this->RunFeatures(this->CollectCorpus({ data }, err), out, err);
  }
  if (this->Stage == "query")
  {
    QueryBenchmarkOptions options;
    options.Queries = this->Queries;
    options.BaselineQueries = this->BaselineQueries;
    options.Scales = this->Scales;
    options.Threads = this->Threads;
    if (!this->Quiet)
    {
      options.Progress = ProgressLine(err, "bench query:", "scenarios");
    }
    RunQueryBenchmark(this->CollectCorpus({ data }, err).Loads, options, out, err);
    return 0;
  }
  if (this->Stage == "growth")
  {
    GrowthBenchmarkOptions options;
    options.Corpus = this->Paths.empty() ? std::vector<std::string>{ data } : this->Paths;
    options.Scales = this->Scales.empty() ? std::vector<int>{ 1, 10 } : this->Scales;
    if (!std::is_sorted(options.Scales.begin(), options.Scales.end()))
    {
      throw UsageError(
        "--scales: expected increasing copies for growth, found '" + this->ScalesText + "'");
    }
    options.WorkDirectory = this->WorkDirectory;
    options.PlotPath = this->PlotPath;
    options.DataDirectory = data;
    options.Threads = this->Threads;
    options.Repeat = this->Repeat;
    if (!this->Quiet)
    {
      options.Progress = ProgressLine(err, "bench growth:", "steps");
    }
    RunGrowthBenchmark(options, out, err);
    return 0;
  }
  if (this->Stage == "memory")
  {
    // The largest recordings, where reading needs the most memory.
    std::vector<LoadOptions> loads =
      this->CollectCorpus({ data + "/cmu-bvh", data + "/hdm05", data + "/bandai-ds1" }, err).Loads;
    std::vector<std::pair<std::uintmax_t, std::size_t>> sizes;
    for (std::size_t i = 0; i < loads.size(); ++i)
    {
      std::error_code code;
      sizes.emplace_back(std::filesystem::file_size(loads[i].Path, code), i);
    }
    std::sort(sizes.rbegin(), sizes.rend());
    std::vector<LoadOptions> largest;
    for (std::size_t i = 0; i < sizes.size() && i < 3; ++i)
    {
      largest.push_back(loads[sizes[i].second]);
    }
    const std::string skeleton = data + "/hdm05/HDM_bd.asf";
    const bool within = RunMemoryBenchmark(
      largest, std::filesystem::exists(skeleton) ? skeleton : std::string(), out, err);
    if (!within)
    {
      throw CommandError("bench memory: reading a file took more memory than the bound");
    }
    return 0;
  }
  if (this->Stage == "retrieval")
  {
    RetrievalBenchmarkOptions options;
    options.Queries = this->Queries;
    options.Threads = this->Threads;
    if (!this->Quiet)
    {
      options.Progress = ProgressLine(err, "bench retrieval:", "queries");
    }
    RunRetrievalBenchmark(this->CollectCorpus({ data + "/hdm05" }, err).Loads, options, out, err);
    return 0;
  }
  return this->RunRead(this->CollectCorpus({ data + "/cmu-bvh", data + "/hdm05" }, err), out, err);
}

double BenchCommand::Measure(
  const std::string& what, std::ostream& err, const std::function<void()>& work) const
{
  return BestSeconds(this->Repeat, work,
    this->Quiet ? nullptr : ProgressLine(err, "bench " + this->Stage + ": " + what + ", run", ""));
}

long BenchCommand::ReadAll(const Corpus& corpus, bool bvhOnly, std::vector<Motion>* motions) const
{
  std::vector<const LoadOptions*> chosen;
  for (const LoadOptions& options : corpus.Loads)
  {
    if (!bvhOnly || LowerExtension(options.Path) == ".bvh")
    {
      chosen.push_back(&options);
    }
  }
  std::vector<Motion> read(motions ? chosen.size() : 0);
  std::vector<long> frames(chosen.size(), 0);
  ParallelFor(chosen.size(), this->Threads,
    [&](std::size_t i)
    {
      Motion motion;
      Diagnostics local;
      if (!LoadMotion(*chosen[i], motion, local))
      {
        throw CommandError(local.FirstError());
      }
      frames[i] = motion.FrameCount;
      if (motions)
      {
        read[i] = std::move(motion);
      }
    });
  for (Motion& motion : read)
  {
    motions->push_back(std::move(motion));
  }
  return std::accumulate(frames.begin(), frames.end(), 0L);
}

void BenchCommand::PrintRow(std::ostream& out, const std::string& name, double seconds,
  double bytes, long frames, const std::string& ratio)
{
  out << "| " << name << " | " << FormatNumber("%.3f", seconds) << " | "
      << (bytes > 0 ? FormatNumber("%.1f", bytes / 1e6 / seconds) : std::string("-")) << " | "
      << FormatNumber("%.0f", frames / seconds) << " | " << ratio << " |\n";
}

int BenchCommand::RunFeatures(const Corpus& corpus, std::ostream& out, std::ostream& err)
{
  std::vector<Motion> motions;
  const long frames = ReadAll(corpus, false, &motions);
  const double readSeconds =
    this->Measure("read + FK, all files", err, [&] { ReadAll(corpus, false, nullptr); });
  out << "| measure | seconds | MB/s | frames/s | ratio |\n|---|---|---|---|---|\n";
  PrintRow(out, "read + FK, all files", readSeconds, corpus.Bytes, frames, "1.00 (baseline)");
  for (const char* set : { "A", "B" })
  {
    FeatureSelection selection;
    Diagnostics diagnostics;
    ParseFeatureSelection(set, 'A', selection, diagnostics);
    std::vector<std::size_t> segmentsOf(motions.size(), 0);
    const double seconds = this->Measure(std::string("features + segmentation, set ") + set, err,
      [&]
      {
        ParallelFor(motions.size(), this->Threads,
          [&](std::size_t i)
          {
            FeatureMatrix matrix;
            Diagnostics local;
            if (!ComputeFeatures(motions[i], selection, matrix, local))
            {
              throw CommandError(local.FirstError());
            }
            segmentsOf[i] = SegmentCodes(matrix.Codes).size();
          });
      });
    const std::size_t segments =
      std::accumulate(segmentsOf.begin(), segmentsOf.end(), std::size_t(0));
    PrintRow(out,
      std::string("features + segmentation, set ") + set + " (" +
        std::to_string(selection.Features.size()) + " features, " + std::to_string(segments) +
        " segments)",
      seconds, 0, frames, FormatNumber("%.2f", seconds / readSeconds) + "x read + FK time");
  }
  return 0;
}

int BenchCommand::RunRead(const Corpus& corpus, std::ostream& out, std::ostream& err)
{
  const double bytes = corpus.Bytes, bvhBytes = corpus.BvhBytes;
  const std::vector<std::string>& bvhFiles = corpus.BvhFiles;
  long frames = 0, bvhFrames = 0;
  double checksum = 0;
  std::vector<double> sums(corpus.Loads.size(), 0.0);
  const double tokenizeSeconds = this->Measure("(a) tokenize, all files", err,
    [&]
    {
      ParallelFor(corpus.Loads.size(), this->Threads,
        [&](std::size_t i)
        {
          Diagnostics diagnostics;
          sums[i] = TokenizeNumbers(corpus.Loads[i].Path, diagnostics);
        });
    });
  checksum = std::accumulate(sums.begin(), sums.end(), 0.0);
  const double readSeconds =
    this->Measure("read + FK, all files", err, [&] { frames = ReadAll(corpus, false, nullptr); });
  const double bvhReadSeconds =
    this->Measure("read + FK, BVH files", err, [&] { bvhFrames = ReadAll(corpus, true, nullptr); });

  out << "| measure | seconds | MB/s | frames/s | ratio |\n|---|---|---|---|---|\n";
  const auto row = [&](const std::string& name, double seconds, double mb, long count,
                     const std::string& ratio) { PrintRow(out, name, seconds, mb, count, ratio); };
  row("(a) from_chars tokenize, all files", tokenizeSeconds, bytes, frames, "1.00 (baseline a)");
  row("read + FK, all files", readSeconds, bytes, frames,
    FormatNumber("%.2f", readSeconds / tokenizeSeconds) + "x (a)'s time");
  row("read + FK, BVH files", bvhReadSeconds, bvhBytes, bvhFrames, "1.00 (baseline for b)");

  // Role inference alone, on the skeletons just read (with their first frames, as readers run
  // it). The motions are freed before (c): each scene read forks, which costs with the memory held.
  double rolesSeconds = 0;
  {
    std::vector<Motion> motions;
    ReadAll(corpus, false, &motions);
    rolesSeconds = this->Measure("role mapping", err,
      [&]
      {
        ParallelFor(motions.size(), this->Threads,
          [&](std::size_t i) { AssignRoles(motions[i].Skel, motions[i].Positions.data()); });
      });
  }
  row("role mapping (built-in or inferred), all files", rolesSeconds, 0, frames,
    FormatNumber("%.3f", 100.0 * rolesSeconds / readSeconds) + " % of read + FK time");
  // assimp's BVH importer through the scene reader that FBX and glTF files take (in a child
  // process, as every scene read), and (b), serial: a process forked while other threads run
  // could inherit their locks held.
  const double sceneSeconds = this->Measure("(c) scene reader, BVH files", err,
    [&]
    {
      for (const std::string& file : bvhFiles)
      {
        Motion motion;
        Diagnostics local;
        if (!ReadSceneFile(file, motion, local))
        {
          throw CommandError(local.FirstError());
        }
      }
    });
  if (!bvhFiles.empty())
  {
    row(SceneReadsInChildProcess() ? "(c) scene reader (assimp in a child process), BVH files"
                                   : "(c) scene reader (assimp in process), BVH files",
      sceneSeconds, bvhBytes, bvhFrames,
      FormatNumber("%.1f", sceneSeconds / bvhReadSeconds) + "x our time");
  }
  if (this->Assimp != "none" && !bvhFiles.empty())
  {
    const std::string quiet = " > /dev/null 2>&1";
    if (std::system((ShellQuote(this->Assimp) + " version" + quiet).c_str()) != 0)
    {
      err << "warning: '" << this->Assimp
          << "' does not run; skipping baseline (b) (install assimp-utils)\n";
    }
    else
    {
      const double startupSeconds = this->Measure("(b) assimp start-up", err,
        [&]
        {
          for (std::size_t i = 0; i < bvhFiles.size(); ++i)
          {
            std::system((ShellQuote(this->Assimp) + " version" + quiet).c_str());
          }
        });
      const double assimpSeconds = this->Measure("(b) assimp info, BVH files", err,
        [&]
        {
          for (const std::string& file : bvhFiles)
          {
            std::system((ShellQuote(this->Assimp) + " info " + ShellQuote(file) + quiet).c_str());
          }
        });
      row("(b) assimp info, BVH files", assimpSeconds, bvhBytes, bvhFrames,
        FormatNumber("%.1f", assimpSeconds / bvhReadSeconds) + "x our time");
      row("(b) minus process start-up", assimpSeconds - startupSeconds, bvhBytes, bvhFrames,
        FormatNumber("%.1f", (assimpSeconds - startupSeconds) / bvhReadSeconds) + "x our time");
    }
  }
  err << "checksum " << checksum << '\n';
  return 0;
}

} // namespace apps
} // namespace mocap
