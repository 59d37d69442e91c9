// SPDX-License-Identifier: BSD-3-Clause
#include "Query/QueryEngine.h"

#include "Core/Motion.h"
#include "Features/RelationalFeatures.h"
#include "Query/AutomaticFeatures.h"
#include "Query/HitSearch.h"

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <limits>

namespace mocap
{
namespace
{
// Uniformly resampled to at most `count` entries, so DTW stays cheap on long hits.
std::vector<std::uint64_t> Resampled(const std::vector<std::uint64_t>& codes, std::size_t count)
{
  if (codes.size() <= count)
  {
    return codes;
  }
  std::vector<std::uint64_t> out(count);
  for (std::size_t i = 0; i < count; ++i)
  {
    out[i] = codes[i * codes.size() / count];
  }
  return out;
}

struct GroupQuery
{
  std::size_t Group;
  std::uint32_t Mask;
  SegmentQuery Query;
  std::vector<std::uint64_t> FrameCodes; // the example's cropped per-frame codes
};

// Set bits, without a library call on CPUs compiled for without a popcount instruction.
inline int Popcount(std::uint64_t x)
{
#if defined(__POPCNT__)
  return __builtin_popcountll(x);
#else
  x = x - ((x >> 1) & 0x5555555555555555ull);
  x = (x & 0x3333333333333333ull) + ((x >> 2) & 0x3333333333333333ull);
  x = (x + (x >> 4)) & 0x0f0f0f0f0f0f0f0full;
  return static_cast<int>((x * 0x0101010101010101ull) >> 56);
#endif
}

double Overlap(const FrameHit& a, const FrameHit& b)
{
  if (a.Document != b.Document)
  {
    return 0;
  }
  const int common = std::min(a.EndFrame, b.EndFrame) - std::max(a.StartFrame, b.StartFrame) + 1;
  return std::max(0, common);
}
}

std::string_view QueryModeName(QueryMode mode)
{
  switch (mode)
  {
    case QueryMode::Exact:
      return "exact";
    case QueryMode::Fuzzy:
      return "fuzzy";
    case QueryMode::Adaptive:
      return "adaptive";
  }
  return "?";
}

bool ParseFixedPositions(
  std::string_view text, std::vector<int>& positions, Diagnostics& diagnostics)
{
  positions.clear();
  while (!text.empty())
  {
    const std::size_t comma = text.find(',');
    const std::string_view item = text.substr(0, comma);
    int position = 0;
    const auto parsed = std::from_chars(item.data(), item.data() + item.size(), position);
    if (item.empty() || parsed.ec != std::errc() || parsed.ptr != item.data() + item.size())
    {
      diagnostics.Error("query", 0,
        "expected fixed positions as integers such as 0,-1, found '" + std::string(item) + "'");
      return false;
    }
    positions.push_back(position);
    text = comma == std::string_view::npos ? std::string_view() : text.substr(comma + 1);
  }
  return true;
}

double HammingDtw(
  const std::vector<std::uint64_t>& a, const std::vector<std::uint64_t>& b, std::uint64_t mask)
{
  const std::size_t n = a.size(), m = b.size();
  const int bits = Popcount(mask);
  if (n == 0 || m == 0 || bits == 0)
  {
    return n == m ? 0.0 : 1.0;
  }
  // Accumulated cost and path length per cell, steps (1,0), (0,1), (1,1); ranking calls this
  // for every candidate hit, so the buffers are reused and the rows walked by pointer.
  thread_local std::vector<double> cost;
  thread_local std::vector<int> steps;
  cost.assign((n + 1) * (m + 1), std::numeric_limits<double>::infinity());
  steps.assign((n + 1) * (m + 1), 0);
  cost[0] = 0;
  const double perBit = 1.0 / bits;
  for (std::size_t i = 1; i <= n; ++i)
  {
    const double* costUp = cost.data() + (i - 1) * (m + 1);
    double* costRow = cost.data() + i * (m + 1);
    const int* stepsUp = steps.data() + (i - 1) * (m + 1);
    int* stepsRow = steps.data() + i * (m + 1);
    const std::uint64_t code = a[i - 1] & mask;
    for (std::size_t j = 1; j <= m; ++j)
    {
      const double local = Popcount((code ^ b[j - 1]) & mask) * perBit;
      // Diagonal first, then up, then left: the first of equal costs wins.
      double best = costUp[j - 1];
      int length = stepsUp[j - 1];
      if (costUp[j] < best)
      {
        best = costUp[j];
        length = stepsUp[j];
      }
      if (costRow[j - 1] < best)
      {
        best = costRow[j - 1];
        length = stepsRow[j - 1];
      }
      costRow[j] = best + local;
      stepsRow[j] = length + 1;
    }
  }
  return cost[n * (m + 1) + m] / steps[n * (m + 1) + m];
}

namespace
{
// Resolves `last` -1 to the example's end; reports frames outside the example.
bool ResolveExampleFrames(const Motion& example, int first, int& last, Diagnostics& diagnostics)
{
  if (last < 0)
  {
    last = example.FrameCount - 1;
  }
  if (first < 0 || first > last || last >= example.FrameCount)
  {
    diagnostics.Error(example.SourcePath.empty() ? "query" : example.SourcePath, 0,
      "expected example frames within 0.." + std::to_string(example.FrameCount - 1) +
        " with start <= end, found " + std::to_string(first) + "-" + std::to_string(last));
    return false;
  }
  return true;
}

// Drops hits overlapping a kept one by more than half of the shorter, in the order given.
void DropDuplicates(const std::vector<FrameHit>& hits, int top, std::vector<FrameHit>& kept)
{
  kept.clear();
  for (const FrameHit& hit : hits)
  {
    const bool duplicate = std::any_of(kept.begin(), kept.end(),
      [&](const FrameHit& other)
      {
        const int shorter =
          std::min(other.EndFrame - other.StartFrame, hit.EndFrame - hit.StartFrame) + 1;
        return Overlap(other, hit) > 0.5 * shorter;
      });
    if (!duplicate)
    {
      kept.push_back(hit);
      if (top > 0 && static_cast<int>(kept.size()) >= top)
      {
        break;
      }
    }
  }
}

// The query with fixed features. Without `rank`, the hits are the distinct candidates in
// database order, unscored: enough to count them. `matrices`, when given, are the example's
// features per index group, computed once for several searches.
bool RunFixedQuery(const MotionDatabase& database, const Motion& example, int first, int last,
  const QueryOptions& options, bool rank, const std::vector<FeatureMatrix>* matrices,
  QueryResult& result, Diagnostics& diagnostics)
{
  result = QueryResult();
  result.Features = options.Features;
  result.Mismatches = options.Mismatches;
  if (!ResolveExampleFrames(example, first, last, diagnostics))
  {
    return false;
  }

  // Which features to match on: all of every group, or the chosen ones (others masked).
  std::vector<std::uint32_t> masks(database.Groups.size(), 0);
  if (options.Features.empty())
  {
    for (std::size_t g = 0; g < database.Groups.size(); ++g)
    {
      masks[g] = (std::uint32_t(1) << database.Groups[g].Selection.Features.size()) - 1;
    }
  }
  else
  {
    // Names without a set prefix are taken from the index's own set.
    const char set = database.Groups.empty() || database.Groups[0].Selection.Features.empty()
      ? 'A'
      : database.Groups[0].Selection.Features[0]->Id[0];
    FeatureSelection chosen;
    if (!ParseFeatureSelection(options.Features, set, chosen, diagnostics))
    {
      return false;
    }
    for (const FeatureDefinition* feature : chosen.Features)
    {
      bool found = false;
      for (std::size_t g = 0; g < database.Groups.size(); ++g)
      {
        const auto& features = database.Groups[g].Selection.Features;
        const auto it = std::find(features.begin(), features.end(), feature);
        if (it != features.end())
        {
          masks[g] |= std::uint32_t(1) << (it - features.begin());
          found = true;
        }
      }
      if (!found)
      {
        std::string groups;
        for (const FeatureGroupIndex& group : database.Groups)
        {
          groups += (groups.empty() ? "" : ", ") + group.Name;
        }
        diagnostics.Error("query", 0,
          "expected features of the index's groups (" + groups + "), found '" +
            std::string(feature->Id) + "'");
        return false;
      }
    }
  }

  std::vector<GroupQuery> queries;
  for (std::size_t g = 0; g < database.Groups.size(); ++g)
  {
    if (masks[g] == 0)
    {
      continue;
    }
    const FeatureGroupIndex& group = database.Groups[g];
    FeatureMatrix computed;
    if (!matrices && !ComputeFeatures(example, group.Selection, computed, diagnostics))
    {
      return false;
    }
    const FeatureMatrix& matrix = matrices ? (*matrices)[g] : computed;
    GroupQuery query;
    query.Group = g;
    query.Mask = options.Mode == QueryMode::Exact
      ? (std::uint32_t(1) << group.Selection.Features.size()) - 1
      : masks[g];
    query.FrameCodes.assign(matrix.Codes.begin() + first, matrix.Codes.begin() + last + 1);
    query.Query = MakeSegmentQuery(query.FrameCodes, query.Mask);
    const int positions = static_cast<int>(query.Query.Positions.size());
    for (int fixed : options.FixedPositions)
    {
      const int index = fixed < 0 ? positions + fixed : fixed;
      if (index >= 0 && index < positions)
      {
        query.Query.Positions[index].Mismatchable = false;
      }
    }
    result.Groups.push_back(group.Name);
    result.Statistics.QuerySegments.push_back(positions);
    queries.push_back(std::move(query));
  }

  const auto started = std::chrono::steady_clock::now();
  std::vector<FrameHit> combined;
  for (std::size_t q = 0; q < queries.size(); ++q)
  {
    const GroupQuery& query = queries[q];
    const FeatureGroupIndex& group = database.Groups[query.Group];
    const std::vector<SegmentHit> segmentHits = options.Mode == QueryMode::Adaptive
      ? FindAdaptiveHits(group.Index, group.Starts, query.Query, options.Mismatches)
      : FindFuzzyHits(group.Index, group.Starts, query.Query, options.Mismatches);
    std::vector<FrameHit> hits;
    for (const SegmentHit& hit : segmentHits)
    {
      const auto [start, end] = database.FrameSpan(query.Group, hit.FirstSegment, hit.LastSegment);
      hits.push_back({ hit.Document, start, end,
        static_cast<int>(hit.LastSegment - hit.FirstSegment + 1), hit.Mismatches, 0.0 });
    }
    if (q == 0)
    {
      combined = std::move(hits);
      continue;
    }
    // Frame-domain intersection with the hits of the groups before (features.md §6.7).
    std::vector<FrameHit> both;
    for (const FrameHit& a : combined)
    {
      for (const FrameHit& b : hits)
      {
        const double common = Overlap(a, b);
        const int shorter = std::min(a.EndFrame - a.StartFrame, b.EndFrame - b.StartFrame) + 1;
        if (common > 0 && common >= options.CombineOverlap * shorter)
        {
          both.push_back(
            { a.Document, std::max(a.StartFrame, b.StartFrame), std::min(a.EndFrame, b.EndFrame),
              a.Segments + b.Segments, a.Mismatches + b.Mismatches, 0.0 });
        }
      }
    }
    combined = std::move(both);
  }
  result.Statistics.Candidates = combined.size();
  if (!rank)
  {
    std::sort(combined.begin(), combined.end(),
      [](const FrameHit& a, const FrameHit& b)
      { return a.Document != b.Document ? a.Document < b.Document : a.StartFrame < b.StartFrame; });
    DropDuplicates(combined, 0, result.Hits);
    return true;
  }

  // Ranking: frame-level DTW on the chosen features of every involved group.
  constexpr std::size_t samples = 64;
  std::vector<std::vector<std::uint64_t>> queryCodes;
  for (const GroupQuery& query : queries)
  {
    queryCodes.push_back(Resampled(query.FrameCodes, samples));
  }
  std::vector<std::vector<std::vector<std::uint64_t>>> documentCodes(queries.size());
  int featureBits = 0;
  for (const GroupQuery& query : queries)
  {
    featureBits += Popcount(query.Mask);
  }
  for (FrameHit& hit : combined)
  {
    double cost = 0;
    for (std::size_t q = 0; q < queries.size(); ++q)
    {
      auto& cache = documentCodes[q];
      if (cache.size() <= hit.Document)
      {
        cache.resize(database.Documents.size());
      }
      if (cache[hit.Document].empty())
      {
        cache[hit.Document] = database.FrameCodes(queries[q].Group, hit.Document);
      }
      const std::vector<std::uint64_t> span(cache[hit.Document].begin() + hit.StartFrame,
        cache[hit.Document].begin() + hit.EndFrame + 1);
      const int bits = Popcount(queries[q].Mask);
      cost += HammingDtw(queryCodes[q], Resampled(span, samples), queries[q].Mask) * bits;
    }
    hit.Score = featureBits > 0 ? cost / featureBits : 0;
  }
  const double queryLength = last - first + 1;
  const auto lengthRatio = [&](const FrameHit& hit)
  { return std::abs(std::log((hit.EndFrame - hit.StartFrame + 1) / queryLength)); };
  std::sort(combined.begin(), combined.end(),
    [&](const FrameHit& a, const FrameHit& b)
    {
      if (a.Score != b.Score)
      {
        return a.Score < b.Score;
      }
      if (a.Mismatches != b.Mismatches)
      {
        return a.Mismatches < b.Mismatches;
      }
      if (lengthRatio(a) != lengthRatio(b))
      {
        return lengthRatio(a) < lengthRatio(b);
      }
      return a.Document != b.Document ? a.Document < b.Document : a.StartFrame < b.StartFrame;
    });
  // De-duplicate: drop a hit overlapping a better one by more than half of the shorter.
  DropDuplicates(combined, options.Top, result.Hits);
  result.Statistics.Milliseconds =
    std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - started).count();
  return true;
}
}

bool RunQuery(const MotionDatabase& database, const Motion& example, int first, int last,
  const QueryOptions& options, QueryResult& result, Diagnostics& diagnostics)
{
  if (!options.AutomaticFeatures)
  {
    return RunFixedQuery(
      database, example, first, last, options, true, nullptr, result, diagnostics);
  }
  // Every example's features of every group, computed once for the choice; the main example's
  // (first) serve every search too.
  const auto describe = [&](const Motion& clip, int from, int to, ExampleFeatures& features)
  {
    features.First = from;
    features.Last = to;
    features.FrameRate = clip.FrameRate;
    return ResolveExampleFrames(clip, features.First, features.Last, diagnostics) &&
      database.ComputeGroupFeatures(clip, features.Matrices, diagnostics);
  };
  std::vector<ExampleFeatures> examples(1 + options.MoreExamples.size());
  if (!describe(example, first, last, examples[0]))
  {
    return false;
  }
  for (std::size_t e = 0; e < options.MoreExamples.size(); ++e)
  {
    const QueryOptions::Example& more = options.MoreExamples[e];
    if (!describe(*more.Clip, more.First, more.Last, examples[e + 1]))
    {
      return false;
    }
  }
  const std::vector<FeatureMatrix>& matrices = examples.front().Matrices;
  const FeatureChoice choice = ChooseFeatures(examples, FeatureChoiceOptions());
  // Every hit is gathered, and the search widened while it finds too few; the top K is cut last.
  QueryOptions fixed = options;
  fixed.AutomaticFeatures = false;
  fixed.Features = choice.Features;
  fixed.Top = 0;
  double milliseconds = 0;
  // Widening counts distinct candidates without ranking them; only the final search ranks.
  for (int extra = 0;; ++extra)
  {
    if (!RunFixedQuery(
          database, example, first, last, fixed, false, &matrices, result, diagnostics))
    {
      return false;
    }
    milliseconds += result.Statistics.Milliseconds;
    const int segments = result.Statistics.QuerySegments.empty()
      ? 0
      : *std::max_element(
          result.Statistics.QuerySegments.begin(), result.Statistics.QuerySegments.end());
    if (static_cast<int>(result.Hits.size()) >= options.MinimumHits || extra == 2 ||
      fixed.Mismatches + 1 > segments - 2)
    {
      break;
    }
    ++fixed.Mismatches;
  }
  if (!RunFixedQuery(database, example, first, last, fixed, true, &matrices, result, diagnostics))
  {
    return false;
  }
  result.Statistics.Milliseconds += milliseconds;
  if (options.Top > 0 && static_cast<int>(result.Hits.size()) > options.Top)
  {
    result.Hits.resize(options.Top);
  }
  return true;
}

} // namespace mocap
