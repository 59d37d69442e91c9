// SPDX-License-Identifier: BSD-3-Clause
#include "Query/QueryByExample.h"

#include "Core/Motion.h"
#include "Features/RelationalFeatures.h"
#include "Query/AutomaticFeatures.h"
#include "Query/HitRanking.h"
#include "Query/HitSearch.h"
#include "Query/MotionTemplate.h"
#include "Query/QueryParameters.h"
#include "Query/RunDtw.h"

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <limits>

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

// Frames two hits of one document share; negative: minus the gap between them.
int CommonFrames(const FrameHit& a, const FrameHit& b)
{
  return std::min(a.EndFrame, b.EndFrame) - std::max(a.StartFrame, b.StartFrame) + 1;
}

double Overlap(const FrameHit& a, const FrameHit& b)
{
  return a.Document != b.Document ? 0 : std::max(0, CommonFrames(a, b));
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

bool ParseFixedPositions(std::string_view text, std::vector<int>& positions)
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
      return false;
    }
    positions.push_back(position);
    text = comma == std::string_view::npos ? std::string_view() : text.substr(comma + 1);
  }
  return true;
}

namespace
{

// A query with fixed features, ready to search: one segment query per involved group, and what
// ranks the hits (HitRanking.h).
struct PreparedQuery
{
  std::vector<GroupQuery> Queries;
  std::vector<std::string> Groups;
  std::vector<int> QuerySegments;
  HitRanking Ranking;
};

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
  prepared.Ranking.OnAll = rankAll;
  prepared.Ranking.OnTraces = options.Ranking == QueryRanking::Traces;
  const auto rankOn = [&](std::size_t g, std::uint64_t mask,
                        const std::vector<std::uint64_t>& codes) {
    prepared.Ranking.Terms.push_back({ g, mask, CountBits(mask), MaskedRuns(codes, mask) });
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
  if (prepared.Ranking.OnTraces && trace && trace->Columns > 0)
  {
    const int from = std::min(TraceColumn(first, example.FrameRate), trace->Columns - 1);
    const int to = std::min(TraceColumn(last, example.FrameRate), trace->Columns - 1);
    prepared.Ranking.Trace = FeatureTrace::Zero(trace->Features, to - from + 1);
    std::copy(trace->Column(from), trace->Column(from) + prepared.Ranking.Trace.Values.size(),
      prepared.Ranking.Trace.Values.begin());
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
    // Frame-domain intersection with the hits of the groups before (the paper, section 4.1), each
    // hit against those of its own document.
    std::sort(hits.begin(), hits.end(), DatabaseOrder{});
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

// How many candidates are distinct (no two overlapping by more than half of the shorter), up to
// `enough` (0: all).
std::size_t DistinctCount(std::vector<FrameHit> candidates, int enough)
{
  std::sort(candidates.begin(), candidates.end(), DatabaseOrder{});
  std::vector<FrameHit> distinct;
  DropOverlappingHits(candidates, enough, distinct);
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

void DropOverlappingHits(
  const std::vector<FrameHit>& hits, int top, std::vector<FrameHit>& kept, double fraction)
{
  kept.clear();
  // Only hits of one document can overlap: each is compared with the kept ones of its document.
  std::uint32_t documents = 0;
  for (const FrameHit& hit : hits)
  {
    documents = std::max(documents, hit.Document + 1);
  }
  std::vector<std::vector<std::size_t>> keptOfDocument(documents);
  for (const FrameHit& hit : hits)
  {
    std::vector<std::size_t>& same = keptOfDocument[hit.Document];
    const bool duplicate = std::any_of(same.begin(), same.end(),
      [&](std::size_t k)
      {
        const FrameHit& other = kept[k];
        const int shorter =
          std::min(other.EndFrame - other.StartFrame, hit.EndFrame - hit.StartFrame) + 1;
        return CommonFrames(other, hit) > fraction * shorter;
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

void DropTrivialMatches(const std::vector<FrameHit>& ranked, int top, std::vector<FrameHit>& kept)
{
  DropOverlappingHits(ranked, top, kept, -TrivialMatchZone);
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

namespace
{
// Searches each prepared query and ranks the union of their candidates into `result`, by the
// first one's ranking. With `widen`, each search takes one more mismatch at a time, up to two
// more, while it finds too few distinct hits.
bool SearchAndRank(const MotionDatabase& database, const std::vector<PreparedQuery>& searches,
  const QueryOptions& options, double exampleSeconds, bool widen, QueryResult& result,
  Diagnostics& diagnostics)
{
  const auto started = std::chrono::steady_clock::now();
  // An index opened lazily is checked as far as this query reads it (IndexFile.h).
  for (const PreparedQuery& search : searches)
  {
    for (const GroupQuery& query : search.Queries)
    {
      if (!database.CheckGroup(query.Group, diagnostics))
      {
        return false;
      }
    }
  }
  std::vector<FrameHit> candidates;
  result.Mismatches = options.Mismatches; // the most any search widened to
  result.SearchMismatches.clear();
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
      if (!widen ||
        static_cast<int>(DistinctCount(found, options.MinimumHits)) >= options.MinimumHits ||
        extra == 2 || mismatches + 1 > segments - 2)
      {
        break;
      }
    }
    result.Mismatches = std::max(result.Mismatches, mismatches);
    result.SearchMismatches.push_back(mismatches);
    candidates.insert(candidates.end(), found.begin(), found.end());
  }
  if (searches.size() > 1)
  {
    std::sort(candidates.begin(), candidates.end(), DatabaseOrder{});
  }
  result.Statistics.Candidates = candidates.size();
  std::vector<std::uint32_t> documents;
  for (const FrameHit& hit : candidates)
  {
    if (documents.empty() || documents.back() != hit.Document)
    {
      documents.push_back(hit.Document);
    }
  }
  // The candidates' envelopes bound them; a trace is checked when the ranking reads it.
  if (!database.CheckEnvelopes(documents, diagnostics))
  {
    return false;
  }
  for (std::size_t g = 0; !searches.front().Ranking.OnTraces && g < database.Groups.size(); ++g)
  {
    if (!database.CheckGroup(g, diagnostics)) // ranked on the codes of every group
    {
      return false;
    }
  }
  RankingCounters counters;
  if (!RankHits(database, searches.front().Ranking, exampleSeconds, options.LengthPenalty,
        options.MinimumRelevance, candidates, options.Top, result.Hits, diagnostics, &counters))
  {
    return false;
  }
  result.Statistics.Ranked = counters.Ranked;
  result.Statistics.Costed = counters.Costed;
  result.Statistics.Milliseconds = MillisecondsSince(started);
  return true;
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

}

bool RunTemplateQuery(const MotionDatabase& database, const MotionTemplate& motionTemplate,
  const QueryOptions& options, QueryResult& result, Diagnostics& diagnostics)
{
  result = QueryResult();
  if (!CheckQueryOptions(options, ParameterSpelling::Property, diagnostics))
  {
    return false;
  }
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
  searched.Features = options.Features.empty() ? motionTemplate.SearchFeatures
    : options.Features == EveryFeature         ? std::string()
                                               : options.Features;
  std::vector<PreparedQuery> searches;
  if (!PrepareSearches(database, columns, 0, motionTemplate.Columns - 1, searched,
        searched.Features, &matrices, &trace, searches, diagnostics))
  {
    return false;
  }
  RankOnTemplate(motionTemplate, database.TraceFeatures, options.ActivityWeighting,
    options.VariationWeighting, searches.front().Ranking);
  Describe(searches, result);
  result.Features = searched.Features;
  return SearchAndRank(
    database, searches, searched, motionTemplate.Seconds(), true, result, diagnostics);
}

namespace
{
bool RunOneQuery(const MotionDatabase& database, const Motion& example, int first, int last,
  const QueryOptions& options, QueryResult& result, Diagnostics& diagnostics);
}

namespace
{
// The automatic choice's searches plus one on the travel the example holds throughout (set C,
// where the index has a group of it): the limbs' features find what moves like the example, the
// travel search what travels like it, and the ranking orders the union (TravelSearchShare).
void AddTravelSearch(const ExampleFeatures& example, FeatureChoice& choice)
{
  std::string travel;
  std::vector<ChosenFeature> held;
  for (const FeatureMatrix& matrix : example.Matrices)
  {
    for (std::size_t f = 0; f < matrix.Ids.size() && matrix.FrameCount > 0; ++f)
    {
      if (!IsTravelFeature(matrix.Ids[f]))
      {
        continue;
      }
      const std::vector<std::uint8_t> column = matrix.Column(static_cast<int>(f));
      const auto on = std::count(column.begin(), column.end(), std::uint8_t(1));
      if (on >= TravelSearchShare * matrix.FrameCount)
      {
        travel += (travel.empty() ? "" : ",") + matrix.Ids[f];
        ChosenFeature reason;
        reason.Id = matrix.Ids[f];
        reason.TravelShare = static_cast<double>(on) / matrix.FrameCount;
        held.push_back(reason);
      }
    }
  }
  if (!travel.empty() && !choice.Features.empty())
  {
    choice.Features += ";" + travel;
    choice.Reasons.insert(choice.Reasons.end(), held.begin(), held.end());
  }
}
}

bool CheckQueryOptions(
  const QueryOptions& options, ParameterSpelling spelling, Diagnostics& diagnostics)
{
  return CheckParameters(QueryParameters(), options, spelling, diagnostics);
}

bool RunQuery(const MotionDatabase& database, const Motion& example, int first, int last,
  const QueryOptions& options, QueryResult& result, Diagnostics& diagnostics)
{
  if (!CheckQueryOptions(options, ParameterSpelling::Property, diagnostics))
  {
    return false;
  }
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
  DropTrivialMatches(hits, options.Top, result.Hits);
  result.MirroredFeatures = mirrored.Features;
  result.Statistics.Candidates += mirrored.Statistics.Candidates;
  result.Statistics.Ranked += mirrored.Statistics.Ranked;
  result.Statistics.Costed += mirrored.Statistics.Costed;
  result.Statistics.Milliseconds += mirrored.Statistics.Milliseconds;
  return true;
}

namespace
{
bool RunOneQuery(const MotionDatabase& database, const Motion& example, int first, int last,
  const QueryOptions& options, QueryResult& result, Diagnostics& diagnostics)
{
  result = QueryResult();
  const bool automatic = options.Features.empty();
  const std::string named = options.Features == EveryFeature ? std::string() : options.Features;
  result.Features = named;
  result.Mismatches = options.Mismatches;
  if (!ResolveExampleFrames(example, first, last, diagnostics))
  {
    return false;
  }
  const double exampleSeconds = (last - first + 1) / example.FrameRate;
  std::vector<PreparedQuery> searches;
  if (!automatic)
  {
    if (!options.MoreExamples.empty())
    {
      diagnostics.Expected("Features", 0,
        "none with further examples (they only guide the automatic feature choice)",
        "'" + options.Features + "'");
      return false;
    }
    ExampleFeatures described;
    if (!DescribeExample(database, example, first, last, described, diagnostics) ||
      !PrepareSearches(database, example, first, last, options, named, &described.Matrices,
        &described.Trace, searches, diagnostics) ||
      (options.RefuseExcessMismatches &&
        !CheckMismatches(
          searches.front(), options.Mismatches, options.FixedPositions, example, diagnostics)))
    {
      return false;
    }
    WeighFeatures(searches.front().Ranking, database.TraceFeatures, described.TraceActivity,
      options.ActivityWeighting, options.VariationWeighting);
    Describe(searches, result);
    return SearchAndRank(database, searches, options, exampleSeconds, false, result, diagnostics);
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
  AddTravelSearch(examples.front(), choice);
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
  if (examples.size() > 1 && searches.front().Ranking.OnTraces)
  {
    MotionTemplate learnt;
    LearnTemplateOf(database, examples, TemplateOptions(), learnt);
    RankOnTemplate(learnt, database.TraceFeatures, options.ActivityWeighting,
      options.VariationWeighting, searches.front().Ranking);
    seconds = learnt.Seconds();
  }
  else
  {
    WeighFeatures(searches.front().Ranking, database.TraceFeatures, examples.front().TraceActivity,
      options.ActivityWeighting, options.VariationWeighting);
  }
  return SearchAndRank(database, searches, options, seconds, true, result, diagnostics);
}

}

} // namespace mocap
