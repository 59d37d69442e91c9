// SPDX-License-Identifier: BSD-3-Clause
#include "Benchmarks/QueryBenchmark.h"

#include "Common/Json.h"

#include "Common/Command.h"
#include "Core/Motion.h"
#include "Core/Parallel.h"
#include "Index/IndexBuilder.h"
#include "Index/MotionDatabase.h"
#include "Query/HitSearch.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <ostream>
#include <random>

namespace mocap
{
namespace apps
{
namespace
{
using Clock = std::chrono::steady_clock;

double Seconds(Clock::time_point since)
{
  return std::chrono::duration<double>(Clock::now() - since).count();
}

// One group's segmentation of every document, read back from an index.
std::vector<std::vector<Segment>> Segmentations(const MotionDatabase& db, std::size_t group)
{
  const FeatureGroupIndex& g = db.Groups[group];
  std::vector<std::vector<Segment>> documents(db.Documents.size());
  for (std::size_t d = 0; d < db.Documents.size(); ++d)
  {
    for (std::uint32_t s = g.Starts[d]; s < g.Starts[d + 1]; ++s)
    {
      documents[d].push_back({ static_cast<int>(g.Index.StartFrame(s)), 0, g.Index.Code(s) });
    }
  }
  return documents;
}

struct Scaled
{
  InvertedIndex Index;
  DocumentStarts Starts{ 0 };
  long Frames = 0;
};

Scaled Replicate(const MotionDatabase& db, std::size_t group, int copies)
{
  const auto documents = Segmentations(db, group);
  Scaled scaled{ InvertedIndex(db.Groups[group].Index.FeatureCount()) };
  for (int c = 0; c < copies; ++c)
  {
    for (std::size_t d = 0; d < documents.size(); ++d)
    {
      scaled.Index.AppendDocument(documents[d]);
      scaled.Starts.push_back(scaled.Index.SegmentCount());
      scaled.Frames += db.Documents[d].FrameCount;
    }
  }
  scaled.Index.Compact();
  return scaled;
}

// Baseline (a): every segment of the stored feature sequences as a start, no index.
std::size_t LinearScan(const Scaled& db, const SegmentQuery& query)
{
  std::size_t hits = 0;
  const std::size_t count = query.Positions.size();
  const ArrayView<std::uint32_t> codes = db.Index.SegmentCodes();
  for (std::size_t d = 0; d + 1 < db.Starts.size(); ++d)
  {
    for (std::uint32_t k = db.Starts[d]; k + count <= db.Starts[d + 1]; ++k)
    {
      std::size_t n = 0;
      while (n < count && query.Positions[n].Set.Contains(codes[k + n]))
      {
        ++n;
      }
      hits += n == count ? 1 : 0;
    }
  }
  return hits;
}

// A query of `positions` sets cut from the database, so it hits at least once: exact takes
// consecutive codes, adaptive masks `free` features and merges equal neighbours.
bool CutQuery(
  const Scaled& db, std::mt19937& random, int positions, int freeFeatures, SegmentQuery& query)
{
  const int features = db.Index.FeatureCount();
  std::uint32_t mask = (1u << features) - 1;
  std::vector<int> order(features);
  for (int i = 0; i < features; ++i)
  {
    order[i] = i;
  }
  std::shuffle(order.begin(), order.end(), random);
  for (int i = 0; i < freeFeatures; ++i)
  {
    mask &= ~(1u << order[i]);
  }
  const std::uint32_t documents = static_cast<std::uint32_t>(db.Starts.size() - 1);
  const std::uint32_t d = random() % documents;
  const std::uint32_t begin = db.Starts[d], end = db.Starts[d + 1];
  if (end - begin < static_cast<std::uint32_t>(positions))
  {
    return false;
  }
  std::uint32_t k = begin + random() % (end - begin);
  if (freeFeatures > 0)
  {
    while (k > begin && (db.Index.Code(k - 1) & mask) == (db.Index.Code(k) & mask))
    {
      --k; // start at a run start of the masked codes
    }
  }
  query.Positions.clear();
  for (; k < end && static_cast<int>(query.Positions.size()) < positions; ++k)
  {
    const std::uint32_t code = db.Index.Code(k) & mask;
    if (query.Positions.empty() || query.Positions.back().Set.Code != code)
    {
      query.Positions.push_back({ { mask, code }, true });
    }
  }
  return static_cast<int>(query.Positions.size()) == positions;
}

struct Bucket
{
  long Queries = 0;
  double Hits = 0;
  double Ours = 0;
  long Compared = 0;       ///< queries the baseline also answered
  double OursCompared = 0; ///< our time on those
  double Baseline = 0;
};

// Subsequence DTW over joint positions (24 roles, root-relative): seconds per cost-matrix cell.
double DtwSecondsPerCell(const std::vector<Motion>& motions)
{
  std::vector<std::vector<double>> frames;
  for (const Motion& motion : motions)
  {
    if (!MissingRoles(motion.Skel, AllRoles()).empty())
    {
      continue;
    }
    for (int t = 0; t < motion.FrameCount && frames.size() < 20000; ++t)
    {
      std::vector<double> pose;
      for (Role role : AllRoles())
      {
        const Eigen::Vector3d p = motion.Position(t, role) - motion.Position(t, Role::Root);
        pose.insert(pose.end(), { p.x(), p.y(), p.z() });
      }
      frames.push_back(std::move(pose));
    }
  }
  const std::size_t queryLength = 120;
  const std::size_t n = frames.size();
  std::vector<double> previous(n + 1, 0.0), current(n + 1);
  const auto started = Clock::now();
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < queryLength; ++i)
  {
    current[0] = std::numeric_limits<double>::infinity();
    for (std::size_t j = 1; j <= n; ++j)
    {
      double distance = 0;
      const std::vector<double>& a = frames[(i * 37) % n];
      const std::vector<double>& b = frames[j - 1];
      for (std::size_t k = 0; k < a.size(); ++k)
      {
        distance += (a[k] - b[k]) * (a[k] - b[k]);
      }
      current[j] = std::sqrt(distance) + std::min({ previous[j], previous[j - 1], current[j - 1] });
    }
    std::swap(previous, current);
  }
  for (std::size_t j = 1; j <= n; ++j)
  {
    best = std::min(best, previous[j]);
  }
  const double seconds = Seconds(started);
  return best >= 0 ? seconds / (queryLength * static_cast<double>(n)) : 0;
}
}

void RunQueryBenchmark(const std::vector<LoadOptions>& loads, const QueryBenchmarkOptions& options,
  std::ostream& out, std::ostream& err)
{
  // Plain reading against building the index from the same files, one thread each.
  auto started = Clock::now();
  std::vector<Motion> motions;
  long frames = 0;
  for (const LoadOptions& load : loads)
  {
    Motion motion;
    Diagnostics diagnostics;
    if (LoadMotion(load, motion, diagnostics))
    {
      frames += motion.FrameCount;
      motions.push_back(std::move(motion));
    }
  }
  const double readSeconds = Seconds(started);
  MotionDatabase db;
  Diagnostics diagnostics;
  db.Configure(MotionDatabase::DefaultGroups('A'), 'A', QuirkVariant::BodyRelative, diagnostics);
  IndexBuildOptions build;
  for (const LoadOptions& load : loads)
  {
    build.Paths.push_back(load.Path);
  }
  build.Threads = 1;
  IndexBuildReport report;
  started = Clock::now();
  if (!AddMotionFiles(db, build, report, diagnostics))
  {
    throw CommandError(diagnostics.FirstError());
  }
  const double buildSeconds = Seconds(started);
  std::size_t segments = 0, bytes = 0;
  for (FeatureGroupIndex& group : db.Groups)
  {
    segments += group.Index.SegmentCount();
    bytes += group.Index.MemoryBytes() - (std::size_t(1) << group.Index.FeatureCount()) * 24;
  }
  out << "### Index build (" << db.Documents.size() << " documents, " << frames << " frames, "
      << segments << " segments in A.lower/A.upper/A.mix)\n\n"
      << "| measure | value |\n|---|---|\n"
      << "| plain reading (read + FK, 1 thread) | " << FormatNumber("%.2f s", readSeconds) << " |\n"
      << "| index build from the same files (read + FK + 31 features + segmentation + lists, 1 "
         "thread) | "
      << FormatNumber("%.2f s", buildSeconds) << " = "
      << FormatNumber("%.2fx", buildSeconds / readSeconds) << " plain reading |\n"
      << "| memory per segment (codes, start frames, lists) | "
      << FormatNumber("%.1f bytes", static_cast<double>(bytes) / segments) << " |\n\n";

  const std::size_t upper = 1; // A.upper, as the paper's Table 1
  const int copies = static_cast<int>((options.TargetFrames + frames - 1) / frames);
  const double dtwPerCell = DtwSecondsPerCell(motions);
  const std::vector<int> scales =
    options.Scales.empty() ? std::vector<int>{ copies, 10 * copies } : options.Scales;
  std::size_t scenario = 0; // per scale: 2 modes x 3 lengths + 2 mismatch scenarios
  for (const int replicas : scales)
  {
    const int scale = std::max(1, replicas / copies); // seeds the queries as before the option
    const Scaled scaled = Replicate(db, upper, replicas);
    err << "bench query: " << Counted(replicas, "copy") << ", " << scaled.Frames << " frames, "
        << scaled.Index.SegmentCount() << " A.upper segments\n";
    out << "### " << scaled.Frames << " frames (" << Counted(replicas, "copy")
        << " of the corpus), " << scaled.Index.SegmentCount()
        << " segments in the A.upper index\n\n"
        << "The index answers every query; the baseline the first "
        << std::min(options.BaselineQueries, options.Queries)
        << " of each scenario (--baseline-queries), which the speed-up compares, and must find "
           "the same hits.\n\n"
        << "| query | hits | queries | mean hits | mean ms (index) | mean ms (baseline) | speed-up "
           "|\n"
        << "|---|---|---|---|---|---|---|\n";
    std::mt19937 random(options.Seed + scale);
    double adaptiveMs = 0;
    long adaptiveCount = 0;
    // Exact, adaptive fuzzy, and adaptive fuzzy with one mismatch (its candidates from the
    // lists of V_0 and V_1, against the scan of every segment start it replaced).
    // Modes 2 and 3: one mismatch, with 6 of the 12 features masked and with none.
    for (const int mode : { 0, 1, 2, 3 })
    {
      const bool adaptive = mode > 0;
      const int mismatches = mode >= 2 ? 1 : 0;
      const int masked = mode == 1 || mode == 2 ? 6 : 0;
      for (const int positions : mode >= 2 ? std::vector<int>{ 10 } : std::vector<int>{ 5, 10, 20 })
      {
        if (options.Progress)
        {
          options.Progress(++scenario, 8 * scales.size());
        }
        Bucket buckets[4]; // 1-9, 10-99, >=100 hits, and all
        // The queries are cut in order from the seeded generator, then answered on the worker
        // threads, each with its baseline, and summed in query order: the serial run's counts.
        std::vector<SegmentQuery> queries;
        for (SegmentQuery query; static_cast<int>(queries.size()) < options.Queries;)
        {
          if (CutQuery(scaled, random, positions, masked, query))
          {
            queries.push_back(query);
          }
        }
        struct Answer
        {
          std::size_t Hits = 0;
          double Ours = 0;
          double Baseline = -1; // not compared
        };
        std::vector<Answer> answers(queries.size());
        ParallelFor(queries.size(), options.Threads,
          [&](std::size_t q)
          {
            const SegmentQuery& query = queries[q];
            auto t0 = Clock::now();
            const std::size_t hits = adaptive
              ? FindAdaptiveHits(scaled.Index, scaled.Starts, query, mismatches).size()
              : FindFuzzyHits(scaled.Index, scaled.Starts, query).size();
            const double ours = Seconds(t0);
            if (static_cast<int>(q) >= options.BaselineQueries)
            {
              answers[q] = { hits, ours };
              return;
            }
            t0 = Clock::now();
            const std::size_t expected = mode >= 2
              ? FindAdaptiveHitsByScan(scaled.Index, scaled.Starts, query, mismatches).size()
              : adaptive ? FindAdaptiveHitsByRuns(scaled.Index, scaled.Starts, query).size()
                         : LinearScan(scaled, query);
            const double baseline = Seconds(t0);
            if (hits != expected)
            {
              throw CommandError("benchmark: the index found " + std::to_string(hits) +
                " hits, the baseline " + std::to_string(expected));
            }
            answers[q] = { hits, ours, baseline };
          });
        for (const Answer& answer : answers)
        {
          const std::size_t hits = answer.Hits;
          for (Bucket* bucket : { &buckets[hits < 10 ? 0 : hits < 100 ? 1 : 2], &buckets[3] })
          {
            ++bucket->Queries;
            bucket->Hits += static_cast<double>(hits);
            bucket->Ours += answer.Ours;
            if (answer.Baseline >= 0)
            {
              ++bucket->Compared;
              bucket->OursCompared += answer.Ours;
              bucket->Baseline += answer.Baseline;
            }
          }
          if (mode == 1)
          {
            adaptiveMs += answer.Ours * 1000;
            ++adaptiveCount;
          }
        }
        const char* names[] = { "1-9", "10-99", ">=100", "all" };
        for (int b = 0; b < 4; ++b)
        {
          const Bucket& bucket = buckets[b];
          if (bucket.Queries == 0)
          {
            continue;
          }
          out << "| "
              << (mode == 2      ? "adaptive fuzzy, 1 mismatch, 64 codes per set"
                     : mode == 3 ? "adaptive, 1 mismatch, one code per set"
                     : adaptive  ? "adaptive fuzzy, 64 codes per set"
                                 : "exact")
              << ", " << positions << " segments vs "
              << (mode >= 2     ? "(d) scan of every segment start"
                     : adaptive ? "(b) paper R/T lists"
                                : "(a) linear scan")
              << " | " << names[b] << " | " << bucket.Queries << " | "
              << FormatNumber("%.1f", bucket.Hits / bucket.Queries) << " | "
              << FormatNumber("%.3f", 1000 * bucket.Ours / bucket.Queries) << " | "
              << FormatNumber("%.3f", 1000 * bucket.Baseline / std::max(bucket.Compared, 1L))
              << " | "
              << FormatNumber("%.1fx", bucket.Baseline / std::max(bucket.OursCompared, 1e-12))
              << " |\n";
        }
      }
    }
    // (c): subsequence DTW of a 120-frame query over every frame of this scale.
    const double dtwMs = dtwPerCell * 120.0 * static_cast<double>(scaled.Frames) * 1000;
    const double meanAdaptive = adaptiveCount ? adaptiveMs / adaptiveCount : 0;
    out << "\n(c) subsequence DTW on joint positions (24 roles x 3, root-relative) of a 120-frame "
           "query: "
        << FormatNumber("%.2f ns", dtwPerCell * 1e9) << " per cell measured over 20,000 frames, "
        << FormatNumber("%.0f ms", dtwMs) << " extrapolated to " << scaled.Frames
        << " frames = " << FormatNumber("%.0fx", dtwMs / std::max(meanAdaptive, 1e-9))
        << " the mean adaptive fuzzy index query (" << FormatNumber("%.3f ms", meanAdaptive)
        << ").\n\n";
  }
}

} // namespace apps
} // namespace mocap
