// SPDX-License-Identifier: BSD-3-Clause
#include "Query/HitRanking.h"

#include "Core/Motion.h"
#include "Query/MotionTemplate.h"
#include "Query/QueryByExample.h"
#include "Query/RunDtw.h"
#include "Query/ScoreCalibration.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <tuple>
#include <utility>

namespace mocap
{

namespace
{
// Working memory of ranking, reused across hits.
struct RankingBuffers
{
  std::vector<Segment> HitRuns;
  RunDtwBuffers Runs;
  TraceDtwBuffers Traces;
  std::unique_ptr<TraceColumnCosts> Columns; // with a trace to rank on
  std::uint32_t Document = ~0u;              // whose columns Columns holds
  std::vector<std::uint8_t> Low, High;       // a hit's envelope (HitBound)
  // A query checks what it reads (Reliability.md, "Index integrity"): each document's trace
  // when its first hit is costed; the first failure stops the ranking.
  std::vector<std::uint8_t> Checked;
  Diagnostics* Problems = nullptr;
  bool Failed = false;
};

// True when the trace of `document` passed its checks (now or before).
bool TraceChecked(const MotionDatabase& database, std::uint32_t document, RankingBuffers& buffers)
{
  if (buffers.Checked.size() < database.Traces.size())
  {
    buffers.Checked.resize(database.Traces.size(), 0);
  }
  if (!buffers.Checked[document])
  {
    Diagnostics ignored;
    buffers.Failed = buffers.Failed ||
      !database.CheckTraces({ document }, buffers.Problems ? *buffers.Problems : ignored);
    buffers.Checked[document] = 1;
  }
  return !buffers.Failed;
}

// A long example (or template) is compared at a coarser rate, at most this many columns, so that
// a hit costs at most this squared, whatever the example's length.
constexpr int MaximumRankingColumns = 40;

// Coarsens the ranking trace (and its mask: a coarse cell is reliable when all its cells are)
// to at most MaximumRankingColumns columns.
void CoarsenRanking(HitRanking& ranking)
{
  const int factor = (ranking.Trace.Columns + MaximumRankingColumns - 1) / MaximumRankingColumns;
  if (factor <= 1)
  {
    return;
  }
  ranking.TraceFactor = factor;
  ranking.Trace = CoarserTrace(ranking.Trace, factor);
  if (!ranking.Mask.empty())
  {
    FeatureTrace mask;
    mask.Features = ranking.Trace.Features;
    mask.Stride = ranking.Trace.Stride;
    mask.Columns = static_cast<int>(ranking.Mask.size()) / mask.Stride;
    mask.Values = ranking.Mask;
    const FeatureTrace coarse = CoarserTrace(mask, factor);
    ranking.Mask.assign(coarse.Values.size(), 0);
    for (std::size_t k = 0; k < coarse.Values.size(); ++k)
    {
      ranking.Mask[k] = coarse.Values[k] == 255 ? 255 : 0;
    }
  }
}

// True when `hit` is ranked on its document's trace, not on codes.
bool RankedOnTrace(
  const MotionDatabase& database, const FrameHit& hit, const RankingBuffers& buffers)
{
  return buffers.Columns && hit.Document < database.Traces.size() &&
    database.Traces[hit.Document].Columns > 0;
}

// The hit's first and last trace column at the compared rate (`factor` times coarser).
std::pair<int, int> HitColumns(const MotionDatabase& database, const FrameHit& hit, int factor)
{
  const int columns = (database.Traces[hit.Document].Columns + factor - 1) / factor;
  const double rate = database.Documents.FrameRate(hit.Document);
  return { std::min(TraceColumn(hit.StartFrame, rate) / factor, columns - 1),
    std::min(TraceColumn(hit.EndFrame, rate) / factor, columns - 1) };
}

// The cost of a hit: a DTW over the traces of every feature where both sides have them
// (TraceDtw.h), else over the runs of the terms' codes (RunDtw.h), group by group weighted by
// their numbers of features. Hits of one document in a row share the costs of its columns.
double HitCost(const MotionDatabase& database, const HitRanking& ranking, const FrameHit& hit,
  RankingBuffers& buffers)
{
  if (RankedOnTrace(database, hit, buffers))
  {
    if (buffers.Document != hit.Document)
    {
      if (!TraceChecked(database, hit.Document, buffers))
      {
        return 1.0; // not read: the ranking fails
      }
      const FeatureTrace& trace = database.Traces[hit.Document];
      buffers.Columns->SetDocument(
        { trace.Data(), nullptr, trace.Columns, trace.Stride, trace.Features },
        ranking.TraceFactor);
      buffers.Document = hit.Document;
    }
    const auto [from, to] = HitColumns(database, hit, ranking.TraceFactor);
    return TraceDtw(*buffers.Columns, from, to, buffers.Traces);
  }
  double cost = 0;
  int bits = 0;
  for (const RankingTerm& term : ranking.Terms)
  {
    buffers.HitRuns.clear();
    database.SpanRuns(
      term.Group, hit.Document, hit.StartFrame, hit.EndFrame, term.Mask, buffers.HitRuns);
    cost += RunDtw(term.ExampleRuns, buffers.HitRuns, term.Mask, buffers.Runs) * term.Bits;
    bits += term.Bits;
  }
  return bits > 0 ? cost / bits : 0;
}

// A lower bound of HitCost without its DTW, from the stored envelopes of the blocks the hit's
// trace columns lie in (TraceColumnCosts::LowerBound): the trace stays unread. 0 where the hit is
// ranked on codes.
double HitBound(const MotionDatabase& database, const HitRanking& ranking, const FrameHit& hit,
  RankingBuffers& buffers)
{
  if (!RankedOnTrace(database, hit, buffers))
  {
    return 0.0;
  }
  const int factor = ranking.TraceFactor;
  const auto [from, to] = HitColumns(database, hit, factor);
  const FeatureTrace& trace = database.Traces[hit.Document];
  const int last = std::min(trace.Columns - 1, to * factor + factor - 1);
  const FeatureTrace& stored = database.Envelopes[hit.Document];
  buffers.Low.resize(stored.Stride);
  buffers.High.resize(stored.Stride);
  EnvelopeOfBlocks({ stored.Data(), nullptr, stored.Columns, stored.Stride, stored.Features },
    from * factor / EnvelopeColumns, last / EnvelopeColumns, ranking.Weights, buffers.Low.data(),
    buffers.High.data());
  return buffers.Columns->LowerBound(buffers.Low.data(), buffers.High.data(), to - from + 1);
}

// What stretches of the database of the example's duration cost, whatever the search found: of
// BackgroundStretches stretches spread evenly over all frames, the median and the mean of the
// cheapest eighth.
constexpr int BackgroundStretches = 64;
BackgroundCost BackgroundOf(const MotionDatabase& database, const HitRanking& ranking,
  double exampleSeconds, RankingBuffers& buffers)
{
  const long frames = database.FrameCount();
  std::vector<double> costs;
  if (frames <= 0)
  {
    return {};
  }
  std::uint32_t document = 0;
  long before = 0; // frames of the documents before `document`
  for (int k = 0; k < BackgroundStretches; ++k)
  {
    const long at = (2 * k + 1) * frames / (2 * BackgroundStretches);
    while (document + 1 < database.Documents.size() &&
      at >= before + database.Documents.FrameCount(document))
    {
      before += database.Documents.FrameCount(document);
      ++document;
    }
    const int frameCount = database.Documents.FrameCount(document);
    const int length =
      std::max(1, static_cast<int>(exampleSeconds * database.Documents.FrameRate(document)));
    FrameHit stretch;
    stretch.Document = document;
    stretch.StartFrame = std::max(0, std::min(static_cast<int>(at - before), frameCount - length));
    stretch.EndFrame = std::min(frameCount - 1, stretch.StartFrame + length - 1);
    costs.push_back(HitCost(database, ranking, stretch, buffers));
  }
  std::sort(costs.begin(), costs.end());
  BackgroundCost background;
  background.Median = costs[costs.size() / 2];
  const std::size_t cheapest = std::max<std::size_t>(1, costs.size() / 8);
  double sum = 0;
  for (std::size_t k = 0; k < cheapest; ++k)
  {
    sum += costs[k];
  }
  background.Nearest = sum / cheapest;
  return background;
}

// Calibrates the ranked hits against the background (ScoreCalibration.h), then keeps those at
// least `minimumRelevance` likely relevant, at most `top` (0: all).
void KeepLikelyAndTop(
  std::vector<FrameHit>& hits, const BackgroundCost& background, double minimumRelevance, int top)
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

}

namespace
{
// What ranks one query's candidates: their costs, their order and what is kept of them.
class Ranker
{
public:
  Ranker(const MotionDatabase& database, HitRanking& ranking, double exampleSeconds,
    double lengthPenalty, Diagnostics& diagnostics)
    : Database(database)
    , Ranking(ranking)
    , ExampleSeconds(exampleSeconds)
    , LengthPenalty(lengthPenalty)
  {
    this->Buffers.Problems = &diagnostics;
    if (ranking.Trace.Columns > 0 && database.HasTraces())
    {
      this->Buffers.Columns = std::make_unique<TraceColumnCosts>(
        TraceSpan{ ranking.Trace.Values.data(),
          ranking.Mask.empty() ? nullptr : ranking.Mask.data(), ranking.Trace.Columns,
          ranking.Trace.Stride, ranking.Trace.Features },
        ranking.Weights);
    }
  }

  // How far a hit's length is from the query's: part of the cost (LengthPenalty per unit of
  // log ratio: a snippet a third of the example's length pays 0.044 at 0.04), and the
  // tie-breaker of equal costs. Durations, not frames: documents may be recorded at other rates
  // than the example.
  double LengthRatio(const FrameHit& hit) const
  {
    const double seconds =
      (hit.EndFrame - hit.StartFrame + 1) / this->Database.Documents.FrameRate(hit.Document);
    return std::abs(std::log(seconds / this->ExampleSeconds));
  }

  double Cost(const FrameHit& hit)
  {
    return HitCost(this->Database, this->Ranking, hit, this->Buffers) +
      this->LengthPenalty * this->LengthRatio(hit);
  }

  // Never above Cost(hit), the same sum with a lower bound of the DTW.
  double Bound(const FrameHit& hit)
  {
    return HitBound(this->Database, this->Ranking, hit, this->Buffers) +
      this->LengthPenalty * this->LengthRatio(hit);
  }

  // True when a trace failed its checks: the hits are not to be trusted.
  bool Failed() const { return this->Buffers.Failed; }

  BackgroundCost Background()
  {
    return BackgroundOf(this->Database, this->Ranking, this->ExampleSeconds, this->Buffers);
  }

  // Sorted by cost, then mismatches, length ratio and database order: the keys apart from the
  // hits, so that the sort moves small records (thousands of candidates a query).
  void Sort(std::vector<FrameHit>& ranked)
  {
    this->Keys.clear();
    for (std::size_t k = 0; k < ranked.size(); ++k)
    {
      const FrameHit& hit = ranked[k];
      this->Keys.push_back({ hit.Score, hit.Mismatches, this->LengthRatio(hit), hit.Document,
        hit.StartFrame, static_cast<std::uint32_t>(k) });
    }
    std::sort(this->Keys.begin(), this->Keys.end(),
      [](const Key& a, const Key& b)
      {
        return std::tie(a.Score, a.Mismatches, a.Ratio, a.Document, a.StartFrame) <
          std::tie(b.Score, b.Mismatches, b.Ratio, b.Document, b.StartFrame);
      });
    this->Sorted.clear();
    for (const Key& key : this->Keys)
    {
      this->Sorted.push_back(ranked[key.Hit]);
    }
    ranked.swap(this->Sorted);
  }

  // Costs `pool` (document by document, so each document's columns are compared once), ranks
  // it, drops trivial matches and keeps the likely and the top (KeepLikelyAndTop), as `hits`.
  void RankEvery(std::vector<FrameHit>& pool, double minimumRelevance, int top,
    std::vector<FrameHit>& hits, RankingCounters& counters)
  {
    std::vector<std::size_t> order(pool.size());
    for (std::size_t k = 0; k < order.size(); ++k)
    {
      order[k] = k;
    }
    std::sort(order.begin(), order.end(),
      [&](std::size_t a, std::size_t b) { return InDatabaseOrder(pool[a], pool[b]); });
    for (std::size_t k : order)
    {
      pool[k].Score = this->Cost(pool[k]);
    }
    counters.Costed += pool.size();
    this->Sort(pool);
    DropTrivialMatches(pool, 0, hits);
    KeepLikelyAndTop(hits, this->Background(), minimumRelevance, top);
  }

  // RankEvery's hits, costing only what can reach them: the candidates in the order of their
  // bounds (Bound), a batch at a time, until the ones costed below every bound left, ranked,
  // hold `top` likely hits, or no bound left is likely enough (Retrieval.md, "Ranking").
  void RankBest(std::vector<FrameHit>& pool, double minimumRelevance, int top,
    std::vector<FrameHit>& hits, RankingCounters& counters)
  {
    const BackgroundCost background = this->Background();
    std::vector<double> bounds(pool.size());
    std::vector<std::size_t> order(pool.size());
    for (std::size_t k = 0; k < pool.size(); ++k)
    {
      bounds[k] = this->Bound(pool[k]);
      order[k] = k;
    }
    std::sort(order.begin(), order.end(),
      [&](std::size_t a, std::size_t b) { return bounds[a] < bounds[b]; });
    std::vector<FrameHit> costed, prefix;
    std::size_t next = 0;
    for (std::size_t batch = std::max<std::size_t>(64, 4 * static_cast<std::size_t>(top));;
         batch *= 2)
    {
      const std::size_t end = std::min(pool.size(), next + batch);
      std::sort(order.begin() + static_cast<std::ptrdiff_t>(next),
        order.begin() + static_cast<std::ptrdiff_t>(end),
        [&](std::size_t a, std::size_t b) { return InDatabaseOrder(pool[a], pool[b]); });
      for (std::size_t k = next; k < end; ++k)
      {
        FrameHit hit = pool[order[k]];
        hit.Score = this->Cost(hit);
        costed.push_back(hit);
      }
      counters.Costed += end - next;
      // The costs below every bound left begin the exhaustive order: no other can come first.
      // (Sorting the batch by document left the bounds after it in their order.)
      const double reach =
        end < pool.size() ? bounds[order[end]] : std::numeric_limits<double>::infinity();
      prefix.clear();
      for (const FrameHit& hit : costed)
      {
        if (hit.Score < reach)
        {
          prefix.push_back(hit);
        }
      }
      this->Sort(prefix);
      DropTrivialMatches(prefix, 0, hits);
      KeepLikelyAndTop(hits, background, minimumRelevance, top);
      next = end;
      if (this->Failed() || next == pool.size() || static_cast<int>(hits.size()) >= top ||
        HitRelevance(reach, background) < minimumRelevance - 1e-12)
      {
        return;
      }
    }
  }

private:
  struct Key
  {
    double Score;
    int Mismatches;
    double Ratio;
    std::uint32_t Document;
    int StartFrame;
    std::uint32_t Hit;
  };
  const MotionDatabase& Database;
  const HitRanking& Ranking;
  double ExampleSeconds;
  double LengthPenalty;
  RankingBuffers Buffers;
  std::vector<Key> Keys;
  std::vector<FrameHit> Sorted;
};
}

bool RankHits(const MotionDatabase& database, HitRanking ranking, double exampleSeconds,
  double lengthPenalty, double minimumRelevance, std::vector<FrameHit>& candidates, int top,
  std::vector<FrameHit>& hits, Diagnostics& diagnostics, RankingCounters* counters)
{
  RankingCounters counted;
  CoarsenRanking(ranking);
  Ranker ranker(database, ranking, exampleSeconds, lengthPenalty, diagnostics);
  std::vector<FrameHit> pool;
  if (ranking.OnAll)
  {
    // Ranked on the chosen features, their cost orders the candidates; ranked on every feature,
    // overlapping candidates are told apart by mismatches and length alone (every chosen cost
    // is close to 0 when few features are chosen), and only the survivors cost a DTW. Of trivial
    // matches, the one with fewer mismatches and a closer length (a better guide than the DTW
    // alone: costing every candidate lost on both protocols), then again by the DTW's cost.
    for (FrameHit& hit : candidates)
    {
      hit.Score = 0;
    }
    ranker.Sort(candidates);
    DropTrivialMatches(candidates, 0, pool);
  }
  else
  {
    pool = candidates;
  }
  counted.Ranked = pool.size();
  // With a cut, bounded (RankBest); every figure of `mocap eval` ranks every candidate.
  if (top > 0)
  {
    ranker.RankBest(pool, minimumRelevance, top, hits, counted);
  }
  else
  {
    ranker.RankEvery(pool, minimumRelevance, top, hits, counted);
  }
  if (counters)
  {
    *counters = counted;
  }
  return !ranker.Failed();
}

// Ranks on the template's values and mask instead of the example's trace, its features weighed
// by their activity in its examples and the variation of its values.
void RankOnTemplate(const MotionTemplate& motionTemplate, const FeatureSelection& features,
  double activityExponent, double variationExponent, HitRanking& ranking)
{
  if (ranking.OnTraces)
  {
    ranking.Trace = motionTemplate.AsTrace();
    ranking.Mask = motionTemplate.Mask();
    WeighFeatures(ranking, features, motionTemplate.Activity, activityExponent, variationExponent);
  }
}

namespace
{
// The standard deviation of each feature's values (0 to 1) over the columns of a trace (at
// least one).
std::vector<double> FeatureVariation(const FeatureTrace& trace)
{
  std::vector<double> variation(trace.Features, 0.0);
  for (int f = 0; f < trace.Features; ++f)
  {
    double sum = 0, squares = 0;
    for (int c = 0; c < trace.Columns; ++c)
    {
      const double value = trace.Column(c)[f] / 255.0;
      sum += value;
      squares += value * value;
    }
    const double mean = sum / trace.Columns;
    variation[f] = std::sqrt(std::max(0.0, squares / trace.Columns - mean * mean));
  }
  return variation;
}

// The mean value (0 to 1) of feature `f` over the columns of a trace (at least one).
double MeanValue(const FeatureTrace& trace, int f)
{
  double sum = 0;
  for (int c = 0; c < trace.Columns; ++c)
  {
    sum += trace.Column(c)[f];
  }
  return sum / (255.0 * trace.Columns);
}

// (value / the highest)^exponent for every value; all 1 for exponent 0 or no positive value.
std::vector<double> RelativePowers(const std::vector<double>& values, double exponent)
{
  std::vector<double> powers(values.size(), 1.0);
  const double top = values.empty() ? 0 : *std::max_element(values.begin(), values.end());
  if (exponent <= 0 || !(top > 0))
  {
    return powers;
  }
  for (std::size_t k = 0; k < values.size(); ++k)
  {
    powers[k] = std::pow(std::max(0.0, values[k]) / top, exponent);
  }
  return powers;
}
}

// Weighs the ranking's features by how much their body parts move in the examples and how much
// their values vary over the ranking's trace. The variation tells motion from posture: a kick's
// arms move, but an elbow that stays bent throughout is how this performer holds it, not the
// kick, and other actors' kicks differ there most (Retrieval.md, "Distractors").
void WeighFeatures(HitRanking& ranking, const FeatureSelection& features,
  const std::vector<double>& activity, double activityExponent, double variationExponent)
{
  const int count = ranking.Trace.Features;
  if ((activityExponent <= 0 && variationExponent <= 0) || ranking.Trace.Columns == 0 ||
    static_cast<int>(activity.size()) != count)
  {
    return;
  }
  const std::vector<double> byActivity = RelativePowers(activity, activityExponent);
  const std::vector<double> byVariation =
    RelativePowers(FeatureVariation(ranking.Trace), variationExponent);
  ranking.Weights.assign(ranking.Trace.Stride, 0);
  for (int f = 0; f < count; ++f)
  {
    const bool travel =
      f < static_cast<int>(features.Features.size()) && IsTravelFeature(*features.Features[f]);
    const double weight = travel ? TravelWeight * MeanValue(ranking.Trace, f)
                                 : std::max(MinimumFeatureWeight, byActivity[f] * byVariation[f]);
    ranking.Weights[f] = static_cast<std::uint16_t>(std::lround(256.0 * weight));
  }
  WeighColumns(ranking.Trace.Values.data(), ranking.Trace.Columns, ranking.Trace.Stride,
    ranking.Weights, ranking.Trace.Values.data());
}

} // namespace mocap
