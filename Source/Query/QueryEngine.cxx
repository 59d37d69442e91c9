// SPDX-License-Identifier: BSD-3-Clause
#include "Query/QueryEngine.h"

#include "Core/Motion.h"
#include "Features/RelationalFeatures.h"
#include "Query/AutomaticFeatures.h"
#include "Query/HitSearch.h"
#include "Query/MotionTemplate.h"
#include "Query/RunDtw.h"
#include "Query/ScoreCalibration.h"
#include "Query/TraceDtw.h"

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <unordered_map>

namespace mocap
{
namespace
{
struct GroupQuery
{
  std::size_t Group;
  std::uint32_t Mask;
  SegmentQuery Query;
  std::vector<std::uint64_t> FrameCodes; // the example's cropped per-frame codes
};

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

std::string_view QueryRankingName(QueryRanking ranking)
{
  switch (ranking)
  {
    case QueryRanking::Traces:
      return "traces";
    case QueryRanking::AllFeatures:
      return "all";
    case QueryRanking::ChosenFeatures:
      return "chosen";
  }
  return "?";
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

namespace
{
bool InDatabaseOrder(const FrameHit& a, const FrameHit& b)
{
  return a.Document != b.Document ? a.Document < b.Document : a.StartFrame < b.StartFrame;
}

// What a hit is compared on: one group's features of `Mask`, and the example's runs of them.
struct RankingTerm
{
  std::size_t Group;
  std::uint64_t Mask;
  int Bits; // features in Mask
  std::vector<Segment> ExampleRuns;
};

// Working memory of ranking, reused across hits.
struct RankingBuffers
{
  std::vector<Segment> HitRuns;
  RunDtwBuffers Runs;
  TraceDtwBuffers Traces;
  std::unique_ptr<TraceColumnCosts> Columns; // with a trace to rank on
  std::uint32_t Document = ~0u;              // whose columns Columns holds
  int DocumentColumns = 0;
  FeatureTrace Coarse; // that document's trace at the ranking's coarser rate
};

// A query with fixed features, ready to search: one segment query per involved group, and what
// ranks the hits: the chosen features, or every feature of every group.
struct PreparedQuery
{
  std::vector<GroupQuery> Queries;
  std::vector<std::string> Groups;
  std::vector<int> QuerySegments;
  bool RankOnAll = false;    // every feature of every group, not only the chosen ones
  bool RankOnTraces = false; // their traces where the database has them, else their codes
  std::vector<RankingTerm> Ranking;
  // With RankOnTraces: the example's trace columns of its frames, and which cells are reliable
  // (empty: all; a template's mask otherwise).
  FeatureTrace Trace;
  std::vector<std::uint8_t> TraceMask;
  TraceWeights Weights; // per feature of Trace (applied to it already); empty: all count alike
  // Trace is this many times coarser than TraceRate (a long example's: CoarsenRanking).
  int TraceFactor = 1;
};

// A long example (or template) is compared at a coarser rate, at most this many columns, so that
// a hit costs at most this squared, whatever the example's length.
constexpr int MaximumRankingColumns = 40;

// Coarsens the ranking trace (and its mask: a coarse cell is reliable when all its cells are)
// to at most MaximumRankingColumns columns.
void CoarsenRanking(PreparedQuery& prepared)
{
  const int factor = (prepared.Trace.Columns + MaximumRankingColumns - 1) / MaximumRankingColumns;
  if (factor <= 1)
  {
    return;
  }
  prepared.TraceFactor = factor;
  prepared.Trace = CoarserTrace(prepared.Trace, factor);
  if (!prepared.TraceMask.empty())
  {
    FeatureTrace mask;
    mask.Features = prepared.Trace.Features;
    mask.Stride = prepared.Trace.Stride;
    mask.Columns = static_cast<int>(prepared.TraceMask.size()) / mask.Stride;
    mask.Values = prepared.TraceMask;
    const FeatureTrace coarse = CoarserTrace(mask, factor);
    prepared.TraceMask.assign(coarse.Values.size(), 0);
    for (std::size_t k = 0; k < coarse.Values.size(); ++k)
    {
      prepared.TraceMask[k] = coarse.Values[k] == 255 ? 255 : 0;
    }
  }
}

// Weighs the ranking's features by how much their body parts move in the examples (`activity`,
// one per feature, FeatureActivity): (activity / the highest)^exponent, so that the features a
// motion is about count most; 0 weighs all alike.
void WeighFeatures(PreparedQuery& prepared, const std::vector<double>& activity, double exponent)
{
  const int features = prepared.Trace.Features;
  if (exponent <= 0 || prepared.Trace.Columns == 0 || static_cast<int>(activity.size()) != features)
  {
    return;
  }
  const double top = *std::max_element(activity.begin(), activity.end());
  if (!(top > 0))
  {
    return;
  }
  prepared.Weights.assign(prepared.Trace.Stride, 0);
  for (int f = 0; f < features; ++f)
  {
    prepared.Weights[f] = static_cast<std::uint16_t>(
      std::lround(256.0 * std::pow(std::max(0.0, activity[f]) / top, exponent)));
  }
  WeighColumns(prepared.Trace.Values.data(), prepared.Trace.Columns, prepared.Trace.Stride,
    prepared.Weights, prepared.Trace.Values.data());
}

// Masks, segment queries and fixed positions from the options' features. `matrices`, when
// given, are the example's features per index group, computed once for several searches;
// `first` and `last` are resolved frames.
bool PrepareQuery(const MotionDatabase& database, const Motion& example, int first, int last,
  const QueryOptions& options, const std::vector<FeatureMatrix>* matrices,
  const FeatureTrace* trace, PreparedQuery& prepared, Diagnostics& diagnostics)
{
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

  // Ranking on every feature needs every group's; otherwise the involved groups' suffice.
  const bool rankAll = options.Ranking != QueryRanking::ChosenFeatures;
  prepared.RankOnAll = rankAll;
  prepared.RankOnTraces = options.Ranking == QueryRanking::Traces;
  const auto rankOn = [&](std::size_t g, std::uint64_t mask,
                        const std::vector<std::uint64_t>& codes) {
    prepared.Ranking.push_back({ g, mask, CountBits(mask), MaskedRuns(codes, mask) });
  };
  std::vector<FeatureMatrix> computed;
  FeatureTrace computedTrace;
  if (!matrices && rankAll)
  {
    if (!database.ComputeGroupFeatures(example, computed, diagnostics, &computedTrace))
    {
      return false;
    }
    matrices = &computed;
    trace = &computedTrace;
  }
  // The example's trace columns of frames [first, last].
  if (prepared.RankOnTraces && trace && trace->Columns > 0)
  {
    const int from = std::min(TraceColumn(first, example.FrameRate), trace->Columns - 1);
    const int to = std::min(TraceColumn(last, example.FrameRate), trace->Columns - 1);
    prepared.Trace = FeatureTrace::Zero(trace->Features, to - from + 1);
    std::copy(trace->Column(from), trace->Column(from) + prepared.Trace.Values.size(),
      prepared.Trace.Values.begin());
  }
  const auto cropped = [&](const FeatureMatrix& matrix)
  {
    return std::vector<std::uint64_t>(
      matrix.Codes.begin() + first, matrix.Codes.begin() + last + 1);
  };
  for (std::size_t g = 0; g < database.Groups.size(); ++g)
  {
    const FeatureGroupIndex& group = database.Groups[g];
    const std::uint32_t all = (std::uint32_t(1) << group.Selection.Features.size()) - 1;
    if (masks[g] == 0 && !rankAll)
    {
      continue;
    }
    FeatureMatrix own;
    if (!matrices && !ComputeFeatures(example, group.Selection, own, diagnostics))
    {
      return false;
    }
    const FeatureMatrix& matrix = matrices ? (*matrices)[g] : own;
    if (rankAll)
    {
      rankOn(g, all, cropped(matrix));
    }
    if (masks[g] == 0)
    {
      continue;
    }
    GroupQuery query;
    query.Group = g;
    query.Mask = options.Mode == QueryMode::Exact ? all : masks[g];
    query.FrameCodes = cropped(matrix);
    query.Query = MakeSegmentQuery(query.FrameCodes, query.Mask);
    if (!rankAll)
    {
      rankOn(g, query.Mask, query.FrameCodes);
    }
    const int positions = static_cast<int>(query.Query.Positions.size());
    for (int fixed : options.FixedPositions)
    {
      const int index = fixed < 0 ? positions + fixed : fixed;
      if (index >= 0 && index < positions)
      {
        query.Query.Positions[index].Mismatchable = false;
      }
    }
    prepared.Groups.push_back(group.Name);
    prepared.QuerySegments.push_back(positions);
    prepared.Queries.push_back(std::move(query));
  }
  return true;
}

// The candidates of an m-mismatch search: every group's hits, intersected in the frame domain.
std::vector<FrameHit> SearchCandidates(const MotionDatabase& database,
  const PreparedQuery& prepared, QueryMode mode, int mismatches, double combineOverlap)
{
  std::vector<FrameHit> combined;
  for (std::size_t q = 0; q < prepared.Queries.size(); ++q)
  {
    const GroupQuery& query = prepared.Queries[q];
    const FeatureGroupIndex& group = database.Groups[query.Group];
    const std::vector<SegmentHit> segmentHits = mode == QueryMode::Adaptive
      ? FindAdaptiveHits(group.Index, group.Starts, query.Query, mismatches)
      : FindFuzzyHits(group.Index, group.Starts, query.Query, mismatches);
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
    // Frame-domain intersection with the hits of the groups before (features.md §6.7), each
    // hit against those of its own document.
    std::sort(hits.begin(), hits.end(), InDatabaseOrder);
    std::vector<FrameHit> both;
    for (const FrameHit& a : combined)
    {
      const auto sameDocument = std::lower_bound(hits.begin(), hits.end(), a.Document,
        [](const FrameHit& hit, std::uint32_t document) { return hit.Document < document; });
      for (auto b = sameDocument;
           b != hits.end() && b->Document == a.Document && b->StartFrame <= a.EndFrame; ++b)
      {
        const double common = Overlap(a, *b);
        const int shorter = std::min(a.EndFrame - a.StartFrame, b->EndFrame - b->StartFrame) + 1;
        if (common > 0 && common >= combineOverlap * shorter)
        {
          both.push_back(
            { a.Document, std::max(a.StartFrame, b->StartFrame), std::min(a.EndFrame, b->EndFrame),
              a.Segments + b->Segments, a.Mismatches + b->Mismatches, 0.0 });
        }
      }
    }
    combined = std::move(both);
  }
  return combined;
}

// The cost of a hit: a DTW over the traces of every feature where both sides have them
// (TraceDtw.h), else over the runs of the terms' codes (RunDtw.h), group by group weighted by
// their numbers of features. Hits of one document in a row share the costs of its columns.
double HitCost(const MotionDatabase& database, const PreparedQuery& prepared, const FrameHit& hit,
  RankingBuffers& buffers)
{
  if (buffers.Columns && hit.Document < database.Traces.size() &&
    database.Traces[hit.Document].Columns > 0)
  {
    const int factor = prepared.TraceFactor;
    if (buffers.Document != hit.Document)
    {
      const FeatureTrace* trace = &database.Traces[hit.Document];
      if (factor > 1)
      {
        buffers.Coarse = CoarserTrace(*trace, factor);
        trace = &buffers.Coarse;
      }
      buffers.Columns->SetDocument(
        { trace->Values.data(), nullptr, trace->Columns, trace->Stride, trace->Features });
      buffers.Document = hit.Document;
      buffers.DocumentColumns = trace->Columns;
    }
    const double rate = database.Documents[hit.Document].FrameRate;
    const int from =
      std::min(TraceColumn(hit.StartFrame, rate) / factor, buffers.DocumentColumns - 1);
    const int to = std::min(TraceColumn(hit.EndFrame, rate) / factor, buffers.DocumentColumns - 1);
    return TraceDtw(*buffers.Columns, from, to, buffers.Traces);
  }
  double cost = 0;
  int bits = 0;
  for (const RankingTerm& term : prepared.Ranking)
  {
    buffers.HitRuns.clear();
    database.SpanRuns(
      term.Group, hit.Document, hit.StartFrame, hit.EndFrame, term.Mask, buffers.HitRuns);
    cost += RunDtw(term.ExampleRuns, buffers.HitRuns, term.Mask, buffers.Runs) * term.Bits;
    bits += term.Bits;
  }
  return bits > 0 ? cost / bits : 0;
}

// Ranks candidates best first (features.md §6.8), drops overlapping duplicates and keeps `top`.
// With every feature to rank on, the distinct hits are ordered by it, so no duplicate costs a
// full DTW.
// What a stretch of the database of the example's duration costs in the median, whatever the
// search found: the costs of BackgroundStretches stretches spread evenly over all frames.
constexpr int BackgroundStretches = 64;
double BackgroundCost(const MotionDatabase& database, const PreparedQuery& prepared,
  double exampleSeconds, RankingBuffers& buffers)
{
  const long frames = database.FrameCount();
  std::vector<double> costs;
  if (frames <= 0)
  {
    return 0;
  }
  std::uint32_t document = 0;
  long before = 0; // frames of the documents before `document`
  for (int k = 0; k < BackgroundStretches; ++k)
  {
    const long at = (2 * k + 1) * frames / (2 * BackgroundStretches);
    while (document + 1 < database.Documents.size() &&
      at >= before + database.Documents[document].FrameCount)
    {
      before += database.Documents[document].FrameCount;
      ++document;
    }
    const IndexedDocument& doc = database.Documents[document];
    const int length = std::max(1, static_cast<int>(exampleSeconds * doc.FrameRate));
    FrameHit stretch;
    stretch.Document = document;
    stretch.StartFrame =
      std::max(0, std::min(static_cast<int>(at - before), doc.FrameCount - length));
    stretch.EndFrame = std::min(doc.FrameCount - 1, stretch.StartFrame + length - 1);
    costs.push_back(HitCost(database, prepared, stretch, buffers));
  }
  std::nth_element(costs.begin(), costs.begin() + costs.size() / 2, costs.end());
  return costs[costs.size() / 2];
}

// Calibrates the ranked hits against the background cost (ScoreCalibration.h), then keeps those
// at least `minimumRelevance` likely relevant, at most `top` (0: all).
void KeepLikelyAndTop(
  std::vector<FrameHit>& hits, double background, double minimumRelevance, int top)
{
  CalibrateHits(hits, background);
  if (minimumRelevance > 0)
  {
    hits.erase(std::remove_if(hits.begin(), hits.end(),
                 [&](const FrameHit& hit) { return hit.Relevance < minimumRelevance; }),
      hits.end());
  }
  if (top > 0 && static_cast<int>(hits.size()) > top)
  {
    hits.resize(top);
  }
}

void RankCandidates(const MotionDatabase& database, PreparedQuery prepared, double exampleSeconds,
  double lengthPenalty, double minimumRelevance, std::vector<FrameHit>& candidates, int top,
  std::vector<FrameHit>& hits)
{
  // Ranked on the chosen features, their cost orders the candidates; ranked on every feature,
  // overlapping candidates are told apart by mismatches and length alone (every chosen cost is
  // close to 0 when few features are chosen), and only the survivors cost a DTW.
  RankingBuffers buffers;
  CoarsenRanking(prepared);
  if (prepared.Trace.Columns > 0 && database.HasTraces())
  {
    buffers.Columns = std::make_unique<TraceColumnCosts>(
      TraceSpan{ prepared.Trace.Values.data(),
        prepared.TraceMask.empty() ? nullptr : prepared.TraceMask.data(), prepared.Trace.Columns,
        prepared.Trace.Stride, prepared.Trace.Features },
      prepared.Weights);
  }
  // How far a hit's length is from the query's: part of the cost (lengthPenalty per unit of
  // log ratio: a snippet a third of the example's length pays 0.044 at 0.04), and the
  // tie-breaker of equal costs.
  // Durations, not frames: documents may be recorded at other rates than the example.
  const auto lengthRatio = [&](const FrameHit& hit)
  {
    const double seconds =
      (hit.EndFrame - hit.StartFrame + 1) / database.Documents[hit.Document].FrameRate;
    return std::abs(std::log(seconds / exampleSeconds));
  };
  for (FrameHit& hit : candidates)
  {
    hit.Score = prepared.RankOnAll
      ? 0
      : HitCost(database, prepared, hit, buffers) + lengthPenalty * lengthRatio(hit);
  }
  const auto better = [](const std::pair<FrameHit, double>& a, const std::pair<FrameHit, double>& b)
  {
    if (a.first.Score != b.first.Score)
    {
      return a.first.Score < b.first.Score;
    }
    if (a.first.Mismatches != b.first.Mismatches)
    {
      return a.first.Mismatches < b.first.Mismatches;
    }
    if (a.second != b.second)
    {
      return a.second < b.second;
    }
    return InDatabaseOrder(a.first, b.first);
  };
  const auto sortHits = [&](std::vector<FrameHit>& ranked)
  {
    std::vector<std::pair<FrameHit, double>> keyed;
    keyed.reserve(ranked.size());
    for (const FrameHit& hit : ranked)
    {
      keyed.emplace_back(hit, lengthRatio(hit));
    }
    std::sort(keyed.begin(), keyed.end(), better);
    for (std::size_t i = 0; i < keyed.size(); ++i)
    {
      ranked[i] = keyed[i].first;
    }
  };
  sortHits(candidates);
  // De-duplicate: drop a hit overlapping a better one by more than half of the shorter.
  if (!prepared.RankOnAll)
  {
    DropOverlappingHits(candidates, 0, hits);
    KeepLikelyAndTop(
      hits, BackgroundCost(database, prepared, exampleSeconds, buffers), minimumRelevance, top);
    return;
  }
  DropOverlappingHits(candidates, 0, hits);
  // Costed document by document, so each document's columns are compared once.
  std::vector<std::size_t> order(hits.size());
  for (std::size_t k = 0; k < order.size(); ++k)
  {
    order[k] = k;
  }
  std::sort(order.begin(), order.end(),
    [&](std::size_t a, std::size_t b) { return InDatabaseOrder(hits[a], hits[b]); });
  for (std::size_t k : order)
  {
    hits[k].Score =
      HitCost(database, prepared, hits[k], buffers) + lengthPenalty * lengthRatio(hits[k]);
  }
  sortHits(hits);
  KeepLikelyAndTop(
    hits, BackgroundCost(database, prepared, exampleSeconds, buffers), minimumRelevance, top);
}

// How many candidates are distinct (no two overlapping by more than half of the shorter).
std::size_t DistinctCount(std::vector<FrameHit> candidates)
{
  std::sort(candidates.begin(), candidates.end(), InDatabaseOrder);
  std::vector<FrameHit> distinct;
  DropOverlappingHits(candidates, 0, distinct);
  return distinct.size();
}

double MillisecondsSince(std::chrono::steady_clock::time_point started)
{
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - started)
    .count();
}

void Describe(const std::vector<PreparedQuery>& searches, QueryResult& result)
{
  for (const PreparedQuery& search : searches)
  {
    result.Groups.insert(result.Groups.end(), search.Groups.begin(), search.Groups.end());
    result.Statistics.QuerySegments.insert(result.Statistics.QuerySegments.end(),
      search.QuerySegments.begin(), search.QuerySegments.end());
  }
}
}

void DropOverlappingHits(const std::vector<FrameHit>& hits, int top, std::vector<FrameHit>& kept)
{
  kept.clear();
  // Only hits of one document can overlap: each is compared with the kept ones of its document.
  std::unordered_map<std::uint32_t, std::vector<std::size_t>> keptOfDocument;
  for (const FrameHit& hit : hits)
  {
    std::vector<std::size_t>& same = keptOfDocument[hit.Document];
    const bool duplicate = std::any_of(same.begin(), same.end(),
      [&](std::size_t k)
      {
        const FrameHit& other = kept[k];
        const int shorter =
          std::min(other.EndFrame - other.StartFrame, hit.EndFrame - hit.StartFrame) + 1;
        return Overlap(other, hit) > 0.5 * shorter;
      });
    if (!duplicate)
    {
      same.push_back(kept.size());
      kept.push_back(hit);
      if (top > 0 && static_cast<int>(kept.size()) >= top)
      {
        break;
      }
    }
  }
}

// Mismatches beyond what the example's query can spend (two segments must match) would be
// clamped silently, fixed positions beyond it ignored: refuse them instead.
static bool CheckMismatches(const PreparedQuery& prepared, int mismatches,
  const std::vector<int>& fixedPositions, const Motion& example, Diagnostics& diagnostics)
{
  const int segments = prepared.QuerySegments.empty()
    ? 0
    : *std::max_element(prepared.QuerySegments.begin(), prepared.QuerySegments.end());
  const std::string ofThisExample =
    " for this example of " + std::to_string(segments) + (segments == 1 ? " segment" : " segments");
  // A fixed position outside the longest query would be ignored by every group.
  for (int fixed : fixedPositions)
  {
    if (fixed >= segments || fixed < -segments)
    {
      diagnostics.Expected(example.SourcePath, 0,
        "fixed positions from " + std::to_string(-segments) + " to " +
          std::to_string(segments - 1) + ofThisExample,
        std::to_string(fixed));
      return false;
    }
  }
  const int most = std::max(0, segments - 2);
  if (mismatches <= most)
  {
    return true;
  }
  diagnostics.Expected(example.SourcePath, 0,
    "0 to " + std::to_string(most) + " mismatches" + ofThisExample + " (at least two must match)",
    std::to_string(mismatches));
  return false;
}

namespace
{
// Searches each prepared query and ranks the union of their candidates into `result`, by the
// first one's ranking. With `widen`, each search takes one more mismatch at a time, up to two
// more, while it finds too few distinct hits.
void SearchAndRank(const MotionDatabase& database, const std::vector<PreparedQuery>& searches,
  const QueryOptions& options, double exampleSeconds, bool widen, QueryResult& result)
{
  const auto started = std::chrono::steady_clock::now();
  std::vector<FrameHit> candidates;
  for (const PreparedQuery& search : searches)
  {
    const int segments = search.QuerySegments.empty()
      ? 0
      : *std::max_element(search.QuerySegments.begin(), search.QuerySegments.end());
    int mismatches = options.Mismatches;
    std::vector<FrameHit> found;
    for (int extra = 0;; ++extra, ++mismatches)
    {
      found = SearchCandidates(database, search, options.Mode, mismatches, options.CombineOverlap);
      if (!widen || static_cast<int>(DistinctCount(found)) >= options.MinimumHits || extra == 2 ||
        mismatches + 1 > segments - 2)
      {
        break;
      }
    }
    result.Mismatches = std::max(&search == &searches.front() ? 0 : result.Mismatches, mismatches);
    candidates.insert(candidates.end(), found.begin(), found.end());
  }
  if (searches.size() > 1)
  {
    std::sort(candidates.begin(), candidates.end(), InDatabaseOrder);
  }
  result.Statistics.Candidates = candidates.size();
  RankCandidates(database, searches.front(), exampleSeconds, options.LengthPenalty,
    options.MinimumRelevance, candidates, options.Top, result.Hits);
  result.Statistics.Milliseconds = MillisecondsSince(started);
}

// The searches of a feature list: ';' separates searches, ',' the features of one.
std::vector<std::string> SplitSearches(const std::string& features)
{
  std::vector<std::string> searches;
  for (std::size_t start = 0; start < features.size();)
  {
    const std::size_t end = std::min(features.find(';', start), features.size());
    if (end > start)
    {
      searches.push_back(features.substr(start, end - start));
    }
    start = end + 1;
  }
  return searches;
}

// Prepares one query per search of `features` (SplitSearches); the first also ranks.
bool PrepareSearches(const MotionDatabase& database, const Motion& example, int first, int last,
  const QueryOptions& options, const std::string& features,
  const std::vector<FeatureMatrix>* matrices, const FeatureTrace* trace,
  std::vector<PreparedQuery>& searches, Diagnostics& diagnostics)
{
  std::vector<std::string> each = SplitSearches(features);
  if (each.empty())
  {
    each.emplace_back(); // every feature
  }
  searches.assign(each.size(), PreparedQuery());
  for (std::size_t k = 0; k < each.size(); ++k)
  {
    QueryOptions one = options;
    one.Features = each[k];
    if (!PrepareQuery(
          database, example, first, last, one, matrices, trace, searches[k], diagnostics))
    {
      return false;
    }
  }
  return true;
}

// A template read as an example at the trace rate: per group, its codes (a feature holds where
// its value is at least 0.5); its values as the trace.
void TemplateAsExample(const MotionTemplate& motionTemplate, std::vector<FeatureMatrix>& matrices)
{
  const int features = motionTemplate.FeatureCount();
  matrices.assign(motionTemplate.Groups.size(), FeatureMatrix());
  for (std::size_t g = 0; g < motionTemplate.Groups.size(); ++g)
  {
    const int count = static_cast<int>(motionTemplate.GroupFeatures[g].size());
    FeatureMatrix& matrix = matrices[g];
    matrix.Ids = motionTemplate.GroupFeatures[g];
    matrix.FrameCount = motionTemplate.Columns;
    matrix.Bits.assign(static_cast<std::size_t>(motionTemplate.Columns) * count, 0);
    matrix.Codes.assign(motionTemplate.Columns, 0);
    for (int f = 0; f < count; ++f)
    {
      // The group's feature among the values' (CheckTemplateMatches made sure it is there).
      const auto found = std::find(motionTemplate.Features.begin(), motionTemplate.Features.end(),
        motionTemplate.GroupFeatures[g][f]);
      if (found == motionTemplate.Features.end())
      {
        continue;
      }
      const std::size_t at = found - motionTemplate.Features.begin();
      for (int c = 0; c < motionTemplate.Columns; ++c)
      {
        const bool on = motionTemplate.Values[static_cast<std::size_t>(c) * features + at] >= 0.5f;
        matrix.Bits[static_cast<std::size_t>(c) * count + f] = on;
        matrix.Codes[c] |= on ? std::uint64_t(1) << f : 0;
      }
    }
  }
}

// Ranks on the template's values and mask instead of the example's trace, its features weighed
// by their activity in its examples.
void RankOnTemplate(
  const MotionTemplate& motionTemplate, double activityWeighting, PreparedQuery& prepared)
{
  if (prepared.RankOnTraces)
  {
    prepared.Trace = motionTemplate.AsTrace();
    prepared.TraceMask = motionTemplate.Mask();
    WeighFeatures(prepared, motionTemplate.Activity, activityWeighting);
  }
}
}

bool RunTemplateQuery(const MotionDatabase& database, const MotionTemplate& motionTemplate,
  const QueryOptions& options, QueryResult& result, Diagnostics& diagnostics)
{
  result = QueryResult();
  const std::string name =
    "template" + (motionTemplate.Label.empty() ? std::string() : " " + motionTemplate.Label);
  if (!CheckTemplateMatches(motionTemplate, database, name, diagnostics))
  {
    return false;
  }
  Motion columns;
  columns.SourcePath = name;
  columns.FrameRate = TraceRate;
  columns.FrameCount = motionTemplate.Columns;
  std::vector<FeatureMatrix> matrices;
  TemplateAsExample(motionTemplate, matrices);
  const FeatureTrace trace = motionTemplate.AsTrace();
  QueryOptions searched = options;
  searched.AutomaticFeatures = false;
  if (options.AutomaticFeatures || searched.Features.empty())
  {
    searched.Features = motionTemplate.SearchFeatures;
  }
  std::vector<PreparedQuery> searches;
  if (!PrepareSearches(database, columns, 0, motionTemplate.Columns - 1, searched,
        searched.Features, &matrices, &trace, searches, diagnostics))
  {
    return false;
  }
  RankOnTemplate(motionTemplate, options.ActivityWeighting, searches.front());
  Describe(searches, result);
  result.Features = searched.Features;
  SearchAndRank(database, searches, searched, motionTemplate.Seconds(), true, result);
  return true;
}

namespace
{
bool RunOneQuery(const MotionDatabase& database, const Motion& example, int first, int last,
  const QueryOptions& options, QueryResult& result, Diagnostics& diagnostics);
}

bool RunQuery(const MotionDatabase& database, const Motion& example, int first, int last,
  const QueryOptions& options, QueryResult& result, Diagnostics& diagnostics)
{
  if (!options.Mirror)
  {
    return RunOneQuery(database, example, first, last, options, result, diagnostics);
  }
  // The example and its mirror image, every hit of each ranked against its own example, then
  // ranked together; the examples' further examples are mirrored with it.
  QueryOptions each = options;
  each.Mirror = false;
  each.Top = 0;
  QueryResult mirrored;
  const Motion mirror = MirroredMotion(example);
  std::vector<Motion> mirrorMore;
  mirrorMore.reserve(options.MoreExamples.size());
  QueryOptions mirrorOptions = each;
  for (QueryOptions::Example& more : mirrorOptions.MoreExamples)
  {
    mirrorMore.push_back(MirroredMotion(*more.Clip));
    more.Clip = &mirrorMore.back();
  }
  if (!RunOneQuery(database, example, first, last, each, result, diagnostics) ||
    !RunOneQuery(database, mirror, first, last, mirrorOptions, mirrored, diagnostics))
  {
    return false;
  }
  std::vector<FrameHit> hits = result.Hits;
  for (FrameHit hit : mirrored.Hits)
  {
    hit.Mirrored = true;
    hits.push_back(hit);
  }
  std::stable_sort(hits.begin(), hits.end(),
    [](const FrameHit& a, const FrameHit& b) { return a.Score < b.Score; });
  DropOverlappingHits(hits, options.Top, result.Hits);
  result.MirroredFeatures = mirrored.Features;
  result.Statistics.Candidates += mirrored.Statistics.Candidates;
  result.Statistics.Milliseconds += mirrored.Statistics.Milliseconds;
  return true;
}

namespace
{
bool RunOneQuery(const MotionDatabase& database, const Motion& example, int first, int last,
  const QueryOptions& options, QueryResult& result, Diagnostics& diagnostics)
{
  result = QueryResult();
  result.Features = options.Features;
  result.Mismatches = options.Mismatches;
  if (!ResolveExampleFrames(example, first, last, diagnostics))
  {
    return false;
  }
  const double exampleSeconds = (last - first + 1) / example.FrameRate;
  std::vector<PreparedQuery> searches;
  if (!options.AutomaticFeatures)
  {
    ExampleFeatures described;
    if (!DescribeExample(database, example, first, last, described, diagnostics) ||
      !PrepareSearches(database, example, first, last, options, options.Features,
        &described.Matrices, &described.Trace, searches, diagnostics) ||
      (options.RefuseExcessMismatches &&
        !CheckMismatches(
          searches.front(), options.Mismatches, options.FixedPositions, example, diagnostics)))
    {
      return false;
    }
    WeighFeatures(searches.front(), described.TraceActivity, options.ActivityWeighting);
    Describe(searches, result);
    SearchAndRank(database, searches, options, exampleSeconds, false, result);
    return true;
  }

  // Every example's features of every group, computed once for the choice; the main example's
  // (first) serve the searches too.
  std::vector<ExampleFeatures> examples(1 + options.MoreExamples.size());
  if (!DescribeExample(database, example, first, last, examples[0], diagnostics))
  {
    return false;
  }
  for (std::size_t e = 0; e < options.MoreExamples.size(); ++e)
  {
    const QueryOptions::Example& more = options.MoreExamples[e];
    if (!DescribeExample(database, *more.Clip, more.First, more.Last, examples[e + 1], diagnostics))
    {
      return false;
    }
  }
  FeatureChoice choice = ChooseSearches(examples, options.Choice, options.Searches);
  if (!PrepareSearches(database, example, first, last, options, choice.Features,
        &examples.front().Matrices, &examples.front().Trace, searches, diagnostics) ||
    (options.RefuseExcessMismatches &&
      !CheckMismatches(
        searches.front(), options.Mismatches, options.FixedPositions, example, diagnostics)))
  {
    return false;
  }
  Describe(searches, result);
  result.Features = choice.Features;
  result.Choice = std::move(choice.Reasons);

  // Several examples: ranked against what they have in common, their template.
  double seconds = exampleSeconds;
  if (examples.size() > 1 && searches.front().RankOnTraces)
  {
    MotionTemplate learnt;
    LearnTemplateOf(database, examples, TemplateOptions(), learnt);
    RankOnTemplate(learnt, options.ActivityWeighting, searches.front());
    seconds = learnt.Seconds();
  }
  else
  {
    WeighFeatures(searches.front(), examples.front().TraceActivity, options.ActivityWeighting);
  }
  SearchAndRank(database, searches, options, seconds, true, result);
  return true;
}

}

} // namespace mocap
