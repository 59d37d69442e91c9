// SPDX-License-Identifier: BSD-3-Clause
#include "Query/QueryEngine.h"

#include "Core/Motion.h"
#include "Features/RelationalFeatures.h"
#include "Query/AutomaticFeatures.h"
#include "Query/HitSearch.h"
#include "Query/MotionTemplate.h"
#include "Query/RunDtw.h"
#include "Query/TraceDtw.h"

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <limits>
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
  // When ranking on traces: the example's trace columns of its frames as 0-1 values, and each
  // cell's weight (1 for an example, a template's reliability).
  int TraceColumns = 0;
  std::vector<float> TraceValues, TraceWeights;
};

// Working memory of ranking, reused across hits.
struct RankingBuffers
{
  std::vector<Segment> HitRuns;
  RunDtwBuffers Runs;
  TraceDtwBuffers Traces;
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
};

// Masks, segment queries and fixed positions from the options' features. `matrices`, when
// given, are the example's features per index group, computed once for several searches;
// `first` and `last` are resolved frames.
bool PrepareQuery(const MotionDatabase& database, const Motion& example, int first, int last,
  const QueryOptions& options, const std::vector<FeatureMatrix>* matrices,
  const std::vector<FeatureTrace>* traces, PreparedQuery& prepared, Diagnostics& diagnostics)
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
  std::vector<FeatureTrace> computedTraces;
  if (!matrices && rankAll)
  {
    if (!database.ComputeGroupFeatures(example, computed, diagnostics, &computedTraces))
    {
      return false;
    }
    matrices = &computed;
    traces = &computedTraces;
  }
  // The example's trace columns of frames [first, last], every cell weighing 1.
  const auto rankOnTrace = [&](RankingTerm& term, const FeatureTrace& trace)
  {
    const int from = TraceColumn(first, example.FrameRate);
    const int to = std::min(TraceColumn(last, example.FrameRate), trace.Columns - 1);
    term.TraceColumns = std::max(0, to - from + 1);
    const std::size_t cells = static_cast<std::size_t>(term.TraceColumns) * trace.Features;
    term.TraceValues.resize(cells);
    for (std::size_t i = 0; i < cells; ++i)
    {
      term.TraceValues[i] = trace.Column(from)[i] / 255.0f;
    }
    term.TraceWeights.assign(cells, 1.0f);
  };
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
      if (prepared.RankOnTraces && traces && g < traces->size() && (*traces)[g].Columns > 0)
      {
        rankOnTrace(prepared.Ranking.back(), (*traces)[g]);
      }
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

// The cost of a hit, group by group weighted by their numbers of features: a DTW over the traces
// of the terms' features where both sides have them (TraceDtw.h), else over their runs of
// codes (RunDtw.h).
double HitCost(const MotionDatabase& database, const std::vector<RankingTerm>& terms,
  const FrameHit& hit, RankingBuffers& buffers)
{
  double cost = 0;
  int bits = 0;
  for (const RankingTerm& term : terms)
  {
    const FeatureGroupIndex& group = database.Groups[term.Group];
    if (term.TraceColumns > 0 && hit.Document < group.Traces.size() &&
      group.Traces[hit.Document].Columns > 0)
    {
      const FeatureTrace& trace = group.Traces[hit.Document];
      const double rate = database.Documents[hit.Document].FrameRate;
      const int from = std::min(TraceColumn(hit.StartFrame, rate), trace.Columns - 1);
      const int to = std::min(TraceColumn(hit.EndFrame, rate), trace.Columns - 1);
      const TraceSpan example{ nullptr, term.TraceValues.data(), term.TraceWeights.data(),
        term.TraceColumns, trace.Features };
      const TraceSpan found{ trace.Column(from), nullptr, nullptr, to - from + 1, trace.Features };
      cost += TraceDtw(example, found, buffers.Traces) * term.Bits;
    }
    else
    {
      buffers.HitRuns.clear();
      database.SpanRuns(
        term.Group, hit.Document, hit.StartFrame, hit.EndFrame, term.Mask, buffers.HitRuns);
      cost += RunDtw(term.ExampleRuns, buffers.HitRuns, term.Mask, buffers.Runs) * term.Bits;
    }
    bits += term.Bits;
  }
  return bits > 0 ? cost / bits : 0;
}

// Ranks candidates best first (features.md §6.8), drops overlapping duplicates and keeps `top`.
// With every feature to rank on, the distinct hits are ordered by it, so no duplicate costs a
// full DTW.
void RankCandidates(const MotionDatabase& database, const PreparedQuery& prepared,
  double exampleSeconds, double lengthPenalty, std::vector<FrameHit>& candidates, int top,
  std::vector<FrameHit>& hits)
{
  // Ranked on the chosen features, their cost orders the candidates; ranked on every feature,
  // overlapping candidates are told apart by mismatches and length alone (every chosen cost is
  // close to 0 when few features are chosen), and only the survivors cost a DTW.
  RankingBuffers buffers;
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
      : HitCost(database, prepared.Ranking, hit, buffers) + lengthPenalty * lengthRatio(hit);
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
    DropOverlappingHits(candidates, top, hits);
    return;
  }
  DropOverlappingHits(candidates, 0, hits);
  for (FrameHit& hit : hits)
  {
    hit.Score =
      HitCost(database, prepared.Ranking, hit, buffers) + lengthPenalty * lengthRatio(hit);
  }
  sortHits(hits);
  if (top > 0 && static_cast<int>(hits.size()) > top)
  {
    hits.resize(top);
  }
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

void Describe(const PreparedQuery& prepared, QueryResult& result)
{
  result.Groups = prepared.Groups;
  result.Statistics.QuerySegments = prepared.QuerySegments;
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
// Searches the prepared query and ranks its candidates into `result`. With `widen`, one more
// mismatch at a time, up to two more, while too few distinct hits are found; the last search's
// candidates are ranked.
void SearchAndRank(const MotionDatabase& database, const PreparedQuery& prepared,
  const QueryOptions& options, double exampleSeconds, bool widen, QueryResult& result)
{
  const auto started = std::chrono::steady_clock::now();
  const int segments = prepared.QuerySegments.empty()
    ? 0
    : *std::max_element(prepared.QuerySegments.begin(), prepared.QuerySegments.end());
  int mismatches = options.Mismatches;
  std::vector<FrameHit> candidates;
  for (int extra = 0;; ++extra, ++mismatches)
  {
    candidates =
      SearchCandidates(database, prepared, options.Mode, mismatches, options.CombineOverlap);
    if (!widen || static_cast<int>(DistinctCount(candidates)) >= options.MinimumHits ||
      extra == 2 || mismatches + 1 > segments - 2)
    {
      break;
    }
  }
  result.Mismatches = mismatches;
  result.Statistics.Candidates = candidates.size();
  RankCandidates(database, prepared, exampleSeconds, options.LengthPenalty, candidates, options.Top,
    result.Hits);
  result.Statistics.Milliseconds = MillisecondsSince(started);
}

// Ranks on the template's values and weights instead of the example's trace.
void RankOnTemplate(const MotionTemplate& motionTemplate, PreparedQuery& prepared)
{
  const int features = motionTemplate.FeatureCount();
  for (RankingTerm& term : prepared.Ranking)
  {
    int offset = 0;
    for (std::size_t g = 0; g < term.Group; ++g)
    {
      offset += static_cast<int>(motionTemplate.GroupFeatures[g].size());
    }
    const int count = static_cast<int>(motionTemplate.GroupFeatures[term.Group].size());
    term.TraceColumns = motionTemplate.Columns;
    term.TraceValues.resize(static_cast<std::size_t>(term.TraceColumns) * count);
    term.TraceWeights.resize(term.TraceValues.size());
    for (int c = 0; c < term.TraceColumns; ++c)
    {
      for (int f = 0; f < count; ++f)
      {
        const std::size_t from = static_cast<std::size_t>(c) * features + offset + f;
        term.TraceValues[static_cast<std::size_t>(c) * count + f] = motionTemplate.Values[from];
        term.TraceWeights[static_cast<std::size_t>(c) * count + f] = motionTemplate.Weights[from];
      }
    }
  }
}

// A template read as an example at the trace rate: per group, its codes (a feature holds where
// its value is at least 0.5) and its values as a trace.
void TemplateAsExample(const MotionTemplate& motionTemplate, std::vector<FeatureMatrix>& matrices,
  std::vector<FeatureTrace>& traces)
{
  const int features = motionTemplate.FeatureCount();
  matrices.assign(motionTemplate.Groups.size(), FeatureMatrix());
  traces.assign(motionTemplate.Groups.size(), FeatureTrace());
  int offset = 0;
  for (std::size_t g = 0; g < motionTemplate.Groups.size(); ++g)
  {
    const int count = static_cast<int>(motionTemplate.GroupFeatures[g].size());
    FeatureMatrix& matrix = matrices[g];
    FeatureTrace& trace = traces[g];
    matrix.Ids = motionTemplate.GroupFeatures[g];
    matrix.FrameCount = motionTemplate.Columns;
    matrix.Bits.assign(static_cast<std::size_t>(motionTemplate.Columns) * count, 0);
    matrix.Codes.assign(motionTemplate.Columns, 0);
    trace.Features = count;
    trace.Columns = motionTemplate.Columns;
    trace.Values.resize(matrix.Bits.size());
    for (int c = 0; c < motionTemplate.Columns; ++c)
    {
      for (int f = 0; f < count; ++f)
      {
        const float value =
          motionTemplate.Values[static_cast<std::size_t>(c) * features + offset + f];
        const bool on = value >= 0.5f;
        matrix.Bits[static_cast<std::size_t>(c) * count + f] = on;
        matrix.Codes[c] |= on ? std::uint64_t(1) << f : 0;
        trace.Values[static_cast<std::size_t>(c) * count + f] =
          static_cast<std::uint8_t>(std::lround(value * 255.0f));
      }
    }
    offset += count;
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
  std::vector<FeatureTrace> traces;
  TemplateAsExample(motionTemplate, matrices, traces);
  QueryOptions searched = options;
  searched.AutomaticFeatures = false;
  if (options.AutomaticFeatures || searched.Features.empty())
  {
    searched.Features = motionTemplate.SearchFeatures;
  }
  PreparedQuery prepared;
  if (!PrepareQuery(database, columns, 0, motionTemplate.Columns - 1, searched, &matrices, &traces,
        prepared, diagnostics))
  {
    return false;
  }
  if (prepared.RankOnTraces)
  {
    RankOnTemplate(motionTemplate, prepared);
  }
  Describe(prepared, result);
  result.Features = searched.Features;
  SearchAndRank(database, prepared, searched, motionTemplate.Seconds(), true, result);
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
  PreparedQuery prepared;
  if (!options.AutomaticFeatures)
  {
    if (!PrepareQuery(
          database, example, first, last, options, nullptr, nullptr, prepared, diagnostics) ||
      (options.RefuseExcessMismatches &&
        !CheckMismatches(
          prepared, options.Mismatches, options.FixedPositions, example, diagnostics)))
    {
      return false;
    }
    Describe(prepared, result);
    SearchAndRank(
      database, prepared, options, (last - first + 1) / example.FrameRate, false, result);
    return true;
  }

  // Every example's features of every group, computed once for the choice; the main example's
  // (first) serve the search too.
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
  QueryOptions chosen = options;
  FeatureChoice choice = ChooseFeatures(examples, options.Choice);
  chosen.Features = choice.Features;
  if (!PrepareQuery(database, example, first, last, chosen, &examples.front().Matrices,
        &examples.front().Traces, prepared, diagnostics) ||
    (options.RefuseExcessMismatches &&
      !CheckMismatches(prepared, options.Mismatches, options.FixedPositions, example, diagnostics)))
  {
    return false;
  }
  Describe(prepared, result);
  result.Features = chosen.Features;
  result.Choice = std::move(choice.Reasons);

  // Several examples: ranked against what they have in common, their template.
  double exampleSeconds = (last - first + 1) / example.FrameRate;
  if (examples.size() > 1 && prepared.RankOnTraces)
  {
    MotionTemplate learnt;
    LearnTemplateOf(database, examples, TemplateOptions(), learnt);
    RankOnTemplate(learnt, prepared);
    exampleSeconds = learnt.Seconds();
  }
  SearchAndRank(database, prepared, options, exampleSeconds, true, result);
  return true;
}

}

} // namespace mocap
