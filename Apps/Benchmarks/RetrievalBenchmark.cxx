// SPDX-License-Identifier: BSD-3-Clause
#include "Benchmarks/RetrievalBenchmark.h"

#include "Common/Command.h"
#include "Common/Json.h"
#include "Core/Motion.h"
#include "Core/Parallel.h"
#include "Evaluation/Evaluation.h"
#include "Index/MotionDatabase.h"

#include <algorithm>
#include <chrono>
#include <ostream>

namespace mocap
{
namespace apps
{
namespace
{
double Median(std::vector<double> values)
{
  if (values.empty())
  {
    return 0;
  }
  std::sort(values.begin(), values.end());
  const std::size_t middle = values.size() / 2;
  return values.size() % 2 ? values[middle] : 0.5 * (values[middle - 1] + values[middle]);
}

double Mean(const std::vector<double>& values)
{
  double sum = 0;
  for (double value : values)
  {
    sum += value;
  }
  return values.empty() ? 0 : sum / static_cast<double>(values.size());
}

// Milliseconds of one retrieval call with the example just read, as `mocap query` and
// `mocap eval` run it; fails the benchmark on an error.
double TimeQuery(const Retriever& retrieve, const LoadOptions& load)
{
  Diagnostics diagnostics;
  Motion example;
  if (!LoadMotion(load, example, diagnostics))
  {
    throw CommandError(diagnostics.FirstError());
  }
  std::vector<FrameHit> hits;
  const auto start = std::chrono::steady_clock::now();
  if (!retrieve(example, 0, -1, {}, hits, diagnostics))
  {
    throw CommandError(diagnostics.FirstError());
  }
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
    .count();
}
}

void RunRetrievalBenchmark(const std::vector<LoadOptions>& loads,
  const RetrievalBenchmarkOptions& options, std::ostream& out, std::ostream& err)
{
  Diagnostics diagnostics;
  MotionDatabase database;
  database.Configure(
    MotionDatabase::DefaultGroups('A'), 'A', QuirkVariant::BodyRelative, diagnostics);
  std::vector<PoseSequence> poses;
  long frames = 0;
  for (const LoadOptions& load : loads)
  {
    Motion motion;
    PoseSequence sequence;
    if (!LoadMotion(load, motion, diagnostics) ||
      !database.Add(motion, load.SkeletonPath, diagnostics) ||
      !MakePoseSequence(motion, 0, -1, 1, sequence, diagnostics))
    {
      throw CommandError(diagnostics.FirstError());
    }
    frames += motion.FrameCount;
    poses.push_back(std::move(sequence));
  }
  if (poses.empty())
  {
    throw CommandError("expected motions to benchmark retrieval on, found none");
  }

  QueryOptions automatic;
  automatic.MinimumRelevance = 0; // every candidate, as eval ranks them
  automatic.Top = 0;
  const Retriever index = IndexRetriever(database, automatic);
  const Retriever dtw = DtwRetriever(poses, 1, PoseDtwOptions());
  const std::size_t count =
    std::min<std::size_t>(poses.size(), static_cast<std::size_t>(std::max(1, options.Queries)));
  std::vector<double> indexMs(count), dtwMs(count), ratios(count);
  const std::size_t threads = ThreadCount(options.Threads, count);
  ParallelFor(
    count, options.Threads,
    [&](std::size_t q)
    {
      // Evenly spread over the documents, so every class of a sorted corpus takes part.
      const LoadOptions& load = loads[q * poses.size() / count];
      indexMs[q] = TimeQuery(index, load);
      dtwMs[q] = TimeQuery(dtw, load);
      ratios[q] = dtwMs[q] / std::max(indexMs[q], 1e-6);
    },
    options.Progress);

  out << "Whole queries by example, each example by the index then by DTW on one of " << threads
      << (threads == 1 ? " thread" : " threads") << ": " << count << " recordings of "
      << poses.size() << " (" << frames
      << " frames) as examples, each searched in all of them.\n\n";
  out << "| method | mean ms | median ms | DTW / this, ratio of means | median of per-query "
         "ratios | smallest per-query ratio |\n";
  out << "|---|---|---|---|---|---|\n";
  out << "| index, automatic selection, every hit ranked on every feature | "
      << FormatNumber("%.3f", Mean(indexMs)) << " | " << FormatNumber("%.3f", Median(indexMs))
      << " | " << FormatNumber("%.0f", Mean(dtwMs) / Mean(indexMs)) << "x | "
      << FormatNumber("%.0f", Median(ratios)) << "x | "
      << FormatNumber("%.0f", *std::min_element(ratios.begin(), ratios.end())) << "x |\n";
  out << "| DTW on normalised joint positions, full frame rate (baseline) | "
      << FormatNumber("%.1f", Mean(dtwMs)) << " | " << FormatNumber("%.1f", Median(dtwMs))
      << " | 1x | 1x | 1x |\n";
}

} // namespace apps
} // namespace mocap
