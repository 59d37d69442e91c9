// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file HitRanking.h
 * @brief What orders the candidates of a query (Retrieval.md, "Ranking"): a DTW against the
 * example, or its motion template, on every feature's trace (TraceDtw.h) or on codes (RunDtw.h),
 * the length penalty, de-duplication, calibration (ScoreCalibration.h) and the cut.
 */
#ifndef mocap_HitRanking_h
#define mocap_HitRanking_h

#include "Features/FeatureTrace.h"
#include "Index/MotionDatabase.h"
#include "Query/FrameHit.h"
#include "Query/TraceDtw.h"
#include "Segmentation/Segment.h"

#include <cstdint>
#include <vector>

namespace mocap
{
struct MotionTemplate;

/// What a hit is compared on in the codes: one group's features of `Mask`, and the example's
/// runs of them.
struct RankingTerm
{
  std::size_t Group;
  std::uint64_t Mask;
  int Bits; ///< features in Mask
  std::vector<Segment> ExampleRuns;
};

struct HitRanking
{
  bool OnAll = false;    ///< every feature of every group, not only the chosen ones
  bool OnTraces = false; ///< their traces where the database has them, else their codes
  std::vector<RankingTerm> Terms;
  /// With OnTraces: the example's trace columns of its frames, and which cells are reliable
  /// (empty: all; a template's mask otherwise).
  FeatureTrace Trace;
  std::vector<std::uint8_t> Mask;
  /// Per feature of Trace (applied to it already); empty: all count alike.
  TraceWeights Weights;
  /// Trace is this many times coarser than TraceRate (a long example's).
  int TraceFactor = 1;
};

/// Documents in order, hits of one document by start.
inline bool InDatabaseOrder(const FrameHit& a, const FrameHit& b)
{
  return a.Document != b.Document ? a.Document < b.Document : a.StartFrame < b.StartFrame;
}
/// InDatabaseOrder for std::sort, inlined there (a function pointer is not).
struct DatabaseOrder
{
  bool operator()(const FrameHit& a, const FrameHit& b) const { return InDatabaseOrder(a, b); }
};

/// Weighs the ranking's features by how much their body parts move in the examples (`activity`,
/// one per trace feature, FeatureActivity) and by how much their values vary over the ranking's
/// trace (the standard deviation of each feature's row): (activity / the highest)^activityExponent
/// x (variation / the highest)^variationExponent, at least MinimumFeatureWeight, so that the
/// features a motion is about count most; 0 and 0 weigh all alike. Set C's travel (`features`,
/// the trace features; IsTravelFeature) weighs TravelWeight x its mean value over the ranking's
/// trace, whatever its activity and variation: it holds steady through a walk, and what the
/// example travels tells a walk to the left from a walk, where what it does not travel would
/// only punish an actor who steps where others stand.
void WeighFeatures(HitRanking& ranking, const FeatureSelection& features,
  const std::vector<double>& activity, double activityExponent, double variationExponent);

/// The weight of a travel feature the example holds throughout, as a fraction of the strongest
/// A or B feature's (weights cannot exceed it). Scaled by the example's travel, on sharp travel
/// traces, 1 gave Bandai across styles 0.488 and the HDM05 distractor protocol 0.856, 0.5 gave
/// 0.463 and 0.856 (Retrieval.md, "Set C, sharper").
constexpr double TravelWeight = 1.0;

/// The least weight of any A, B or lean feature: a wave's idle hand still tells a wave from a
/// wave of both hands, where (activity x variation) gives it nothing. 0.1 raised Bandai across
/// styles 0.436 to 0.451 and the HDM05 distractor protocol 0.855 to 0.860; 0.2, 0.452 and 0.854
/// (Retrieval.md, "Set C, sharper").
constexpr double MinimumFeatureWeight = 0.1;

/// Ranks on the template's values and mask instead of the example's trace, its features weighed
/// by their activity in its examples and the variation of its values (WeighFeatures).
void RankOnTemplate(const MotionTemplate& motionTemplate, const FeatureSelection& features,
  double activityExponent, double variationExponent, HitRanking& ranking);

/// What a ranking did: of the candidates it was given, those left to rank once trivial matches
/// of equal cost were dropped, and of them those whose DTW it computed (the rest were bounded
/// out: they could not reach the hits kept).
struct RankingCounters
{
  std::size_t Ranked = 0;
  std::size_t Costed = 0;
};

/// Ranks candidates best first, drops trivial matches (DropTrivialMatches), calibrates the rest
/// and keeps those at least `minimumRelevance` likely relevant, at most `top` (0: all). Ranked on
/// every feature, only the distinct candidates cost a DTW. With `top` above 0 only what can reach
/// the hits kept is costed, in the order of a lower bound of the cost; the hits, their scores and
/// their order are those of costing every candidate (HitRankingTest). Each document's trace is
/// checked when the ranking first reads it (its envelopes, which bound the others, must have been
/// checked: MotionDatabase::CheckEnvelopes); false with the error when one fails.
bool RankHits(const MotionDatabase& database, HitRanking ranking, double exampleSeconds,
  double lengthPenalty, double minimumRelevance, std::vector<FrameHit>& candidates, int top,
  std::vector<FrameHit>& hits, Diagnostics& diagnostics, RankingCounters* counters = nullptr);

} // namespace mocap

#endif
