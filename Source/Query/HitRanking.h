// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file HitRanking.h
 * @brief What orders the candidates of a query (features.md §6.8): a DTW against the example,
 * or its motion template, on every feature's trace (TraceDtw.h) or on codes (RunDtw.h), the
 * length penalty, de-duplication, calibration (ScoreCalibration.h) and the cut.
 */
#ifndef mocap_HitRanking_h
#define mocap_HitRanking_h

#include "Features/FeatureTrace.h"
#include "Index/MotionDatabase.h"
#include "Query/QueryEngine.h"
#include "Query/TraceDtw.h"
#include "Segmentation/AdaptiveSegmenter.h"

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
/// x (variation / the highest)^variationExponent, so that the features a motion is about count
/// most; 0 and 0 weigh all alike. Set C's travel (`features`, the trace features) weighs
/// TravelWeight whatever its activity and variation: it holds steady through a walk, which is
/// what tells a walk to the left from a walk.
void WeighFeatures(HitRanking& ranking, const FeatureSelection& features,
  const std::vector<double>& activity, double activityExponent, double variationExponent);

/// The weight of set C's travel features in the ranking on traces, as a fraction of the
/// strongest A or B feature's: 0.5 raised the class-mean AP on both the HDM05 distractor protocol
/// (0.838 to 0.854) and Bandai across styles (0.302 to 0.324); 0.25 to 0.75 both, 2 and more lost
/// on both (Retrieval.md, "Bandai Namco dataset 1 across styles").
constexpr double TravelWeight = 0.5;

/// Ranks on the template's values and mask instead of the example's trace, its features weighed
/// by their activity in its examples and the variation of its values (WeighFeatures).
void RankOnTemplate(const MotionTemplate& motionTemplate, const FeatureSelection& features,
  double activityExponent, double variationExponent, HitRanking& ranking);

/// Ranks candidates best first, drops overlapping duplicates, calibrates the rest and keeps
/// those at least `minimumRelevance` likely relevant, at most `top` (0: all). Ranked on every
/// feature, only the distinct candidates cost a DTW.
void RankHits(const MotionDatabase& database, HitRanking ranking, double exampleSeconds,
  double lengthPenalty, double minimumRelevance, std::vector<FrameHit>& candidates, int top,
  std::vector<FrameHit>& hits);

} // namespace mocap

#endif
