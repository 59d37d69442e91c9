// SPDX-License-Identifier: BSD-3-Clause
#include "Query/QueryEngine.h"

#include "Core/Motion.h"
#include "Features/RelationalFeatures.h"
#include "Query/AutomaticFeatures.h"
#include "Query/HitSearch.h"
#include "Query/RunDtw.h"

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
  return ranking == QueryRanking::AllFeatures ? "all" : "chosen";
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

// A query with fixed features, ready to search: one segment query per involved group, and what
// ranks the hits: the chosen features, or every feature of every group.
struct PreparedQuery
{
  std::vector<GroupQuery> Queries;
  std::vector<std::string> Groups;
  std::vector<int> QuerySegments;
  bool RankOnAll = false;
  std::vector<RankingTerm> Ranking;
};

// Masks, segment queries and fixed positions from the options' features. `matrices`, when
// given, are the example's features per index group, computed once for several searches;
// `first` and `last` are resolved frames.
bool PrepareQuery(const MotionDatabase& database, const Motion& example, int first, int last,
  const QueryOptions& options, const std::vector<FeatureMatrix>* matrices, PreparedQuery& prepared,
  Diagnostics& diagnostics)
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
  const bool rankAll = options.Ranking == QueryRanking::AllFeatures;
  prepared.RankOnAll = rankAll;
  const auto rankOn = [&](std::size_t g, std::uint64_t mask,
                        const std::vector<std::uint64_t>& codes) {
    prepared.Ranking.push_back({ g, mask, CountBits(mask), MaskedRuns(codes, mask) });
  };
  std::vector<FeatureMatrix> computed;
  if (!matrices && rankAll)
  {
    if (!database.ComputeGroupFeatures(example, computed, diagnostics))
    {
      return false;
    }
    matrices = &computed;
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

// The DTW cost of a hit over the runs of the terms' features, group by group (RunDtw.h),
// weighted by their numbers of features.
double HitCost(const MotionDatabase& database, const std::vector<RankingTerm>& terms,
  const FrameHit& hit, std::vector<Segment>& hitRuns, RunDtwBuffers& buffers)
{
  double cost = 0;
  int bits = 0;
  for (const RankingTerm& term : terms)
  {
    hitRuns.clear();
    database.SpanRuns(term.Group, hit.Document, hit.StartFrame, hit.EndFrame, term.Mask, hitRuns);
    cost += RunDtw(term.ExampleRuns, hitRuns, term.Mask, buffers) * term.Bits;
    bits += term.Bits;
  }
  return bits > 0 ? cost / bits : 0;
}

// Ranks candidates best first (features.md §6.8), drops overlapping duplicates and keeps `top`.
// With every feature to rank on, the distinct hits are ordered by it, so no duplicate costs a
// full DTW.
void RankCandidates(const MotionDatabase& database, const PreparedQuery& prepared, int first,
  int last, double lengthPenalty, std::vector<FrameHit>& candidates, int top,
  std::vector<FrameHit>& hits)
{
  // Ranked on the chosen features, their cost orders the candidates; ranked on every feature,
  // overlapping candidates are told apart by mismatches and length alone (every chosen cost is
  // close to 0 when few features are chosen), and only the survivors cost a DTW.
  std::vector<Segment> hitRuns;
  RunDtwBuffers buffers;
  // How far a hit's length is from the query's: part of the cost (lengthPenalty per unit of
  // log ratio: a snippet a third of the example's length pays 0.044 at 0.04), and the
  // tie-breaker of equal costs.
  const double queryLength = last - first + 1;
  const auto lengthRatio = [&](const FrameHit& hit)
  { return std::abs(std::log((hit.EndFrame - hit.StartFrame + 1) / queryLength)); };
  for (FrameHit& hit : candidates)
  {
    hit.Score = prepared.RankOnAll ? 0
                                   : HitCost(database, prepared.Ranking, hit, hitRuns, buffers) +
        lengthPenalty * lengthRatio(hit);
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
      HitCost(database, prepared.Ranking, hit, hitRuns, buffers) + lengthPenalty * lengthRatio(hit);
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
    if (!PrepareQuery(database, example, first, last, options, nullptr, prepared, diagnostics) ||
      (options.RefuseExcessMismatches &&
        !CheckMismatches(
          prepared, options.Mismatches, options.FixedPositions, example, diagnostics)))
    {
      return false;
    }
    Describe(prepared, result);
    const auto started = std::chrono::steady_clock::now();
    std::vector<FrameHit> candidates = SearchCandidates(
      database, prepared, options.Mode, options.Mismatches, options.CombineOverlap);
    result.Statistics.Candidates = candidates.size();
    RankCandidates(
      database, prepared, first, last, options.LengthPenalty, candidates, options.Top, result.Hits);
    result.Statistics.Milliseconds = MillisecondsSince(started);
    return true;
  }

  // Every example's features of every group, computed once for the choice; the main example's
  // (first) serve the search too.
  const auto describe = [&](const Motion& clip, int from, int to, ExampleFeatures& features)
  {
    features.First = from;
    features.Last = to;
    features.FrameRate = clip.FrameRate;
    if (!ResolveExampleFrames(clip, features.First, features.Last, diagnostics) ||
      !database.ComputeGroupFeatures(clip, features.Matrices, diagnostics))
    {
      return false;
    }
    features.Activity = FeatureActivity(database, clip, features.First, features.Last);
    return true;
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
  QueryOptions chosen = options;
  FeatureChoice choice = ChooseFeatures(examples, options.Choice);
  chosen.Features = choice.Features;
  if (!PrepareQuery(database, example, first, last, chosen, &examples.front().Matrices, prepared,
        diagnostics) ||
    (options.RefuseExcessMismatches &&
      !CheckMismatches(prepared, options.Mismatches, options.FixedPositions, example, diagnostics)))
  {
    return false;
  }
  Describe(prepared, result);
  result.Features = chosen.Features;
  result.Choice = std::move(choice.Reasons);

  // Widen one mismatch at a time, up to two more, while too few distinct hits are found; the
  // last search's candidates are ranked.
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
    if (static_cast<int>(DistinctCount(candidates)) >= options.MinimumHits || extra == 2 ||
      mismatches + 1 > segments - 2)
    {
      break;
    }
  }
  result.Mismatches = mismatches;
  result.Statistics.Candidates = candidates.size();
  RankCandidates(
    database, prepared, first, last, options.LengthPenalty, candidates, options.Top, result.Hits);
  result.Statistics.Milliseconds = MillisecondsSince(started);
  return true;
}

}

} // namespace mocap
