// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file QueryByExample.h
 * @brief Query by example over a MotionDatabase: the example's features on its whole motion,
 * cropped to the chosen frames (the paper, section 3), one segment query per involved feature group
 * (unchosen features masked, §6.3), hits per group combined in the frame domain (§6.7), the
 * candidates of several searches united, then ranked by a DTW over every feature's trace
 * (TraceDtw.h; or the codes of every feature or the chosen ones, RunDtw.h), de-duplicated,
 * calibrated (ScoreCalibration.h) and cut to the likely relevant and the top K (§6.8).
 */
#ifndef mocap_QueryByExample_h
#define mocap_QueryByExample_h

#include "Core/Diagnostics.h"
#include "Core/ParameterRange.h"
#include "Index/MotionDatabase.h"
#include "Query/AutomaticFeatures.h"
#include "Query/FrameHit.h"

#include <string>
#include <vector>

namespace mocap
{
struct Motion;
struct MotionTemplate;

enum class QueryMode
{
  Exact,    ///< every feature of the involved groups fixed, segment for segment (the paper, eq. 4)
  Fuzzy,    ///< unchosen features masked, segment for segment (the paper, eq. 7)
  Adaptive, ///< unchosen features masked, database segments merged to the query (the paper, §3.4)
};

/// What orders the hits found.
enum class QueryRanking
{
  /// Every feature of every index group, on their traces (how decisively each holds,
  /// FeatureTrace.h) where the index has them, else on their codes.
  Traces,
  AllFeatures,    ///< every feature of every index group, on their codes
  ChosenFeatures, ///< only the features matched on, on their codes
};

struct QueryOptions
{
  QueryMode Mode = QueryMode::Adaptive;
  /// Feature groups or identifiers to match on (comma-separated); ';' separates searches, whose
  /// candidates are ranked together ("A.footLeftLift;A.kneeLeftAngle"). EveryFeature matches on
  /// every feature of every index group. Empty: the features are chosen from the example
  /// (AutomaticFeatures.h), the search widened one more mismatch at a time, up to two more, while
  /// it finds fewer than `MinimumHits` hits.
  std::string Features;
  /// m of the m-mismatch search: query segments that may disagree completely; each group's
  /// search spends at most its query segments - 2.
  int Mismatches = 0;
  /// True: more Mismatches than the example's longest query can spend (segments - 2), or a
  /// fixed position outside it, is an error, for one query by hand; false: they are clamped and
  /// ignored, for evaluations over many examples.
  bool RefuseExcessMismatches = false;
  /// Query segment positions that may not mismatch; negative counts from the end (-1 = last).
  std::vector<int> FixedPositions;
  /// Hits kept after ranking; 0 keeps all.
  int Top = 20;
  /// Hits less likely relevant than this (FrameHit::Relevance) are dropped; 0 keeps all. Every
  /// command that shows hits shows those likely relevant by default.
  double MinimumRelevance = 0.5;
  /// The chosen features decide which hits are found; this decides their order.
  QueryRanking Ranking = QueryRanking::Traces;
  /// Added to a hit's ranking cost per unit of |log(hit length / example length)|, so that a
  /// snippet far shorter (or a stretch far longer) than the example ranks below a hit of the
  /// example's length. 0.02 to 0.05 raised every protocol measured, 0.1 and more lowered them;
  /// 0.04 is the default (Retrieval.md, "Distractors").
  double LengthPenalty = 0.04;
  /// Also query with the example mirrored left to right (MirroredMotion), so one left kick
  /// finds right kicks too; the hits of both are ranked together, overlapping ones dropped.
  bool Mirror = false;
  /// Hits of several groups combine when they overlap by this fraction of the shorter one.
  double CombineOverlap = 0.5;
  FeatureChoiceOptions Choice; ///< the automatic choice's rule (empty Features)
  /// The automatic choice's best Choice.MaximumFeatures features search, then the next ones, up
  /// to this many searches; the union of their candidates is ranked. Several searches find what
  /// one feature's candidates miss (DefaultSearches).
  int Searches = DefaultSearches;
  int MinimumHits = 20;
  /// Features weigh (activity / the highest activity)^ActivityWeighting x (variation / the
  /// highest variation)^VariationWeighting in the ranking on traces (WeighFeatures): the
  /// features of the body parts that move most count most, and of those the ones that change
  /// during the example; 0 and 0 weigh all alike (Retrieval.md, "Distractors", measured 2.5, 0.5).
  double ActivityWeighting = 2.5;
  double VariationWeighting = 0.5;
  /// Further examples of the same class the automatic choice must agree with (the search itself
  /// uses the main example); frames inclusive, Last -1 for the end. Not owned.
  struct Example
  {
    const Motion* Clip = nullptr;
    int First = 0;
    int Last = -1;
  };
  std::vector<Example> MoreExamples;
};

struct QueryStatistics
{
  std::vector<int> QuerySegments; ///< per involved group
  std::size_t Candidates = 0;     ///< hits before ranking and de-duplication
  /// Of them, those ranked (distinct), and of those the ones whose DTW was computed: the rest
  /// were bounded out (RankingCounters).
  std::size_t Ranked = 0;
  std::size_t Costed = 0;
  double Milliseconds = 0; ///< search, combination and ranking (not the example's features)
};

struct QueryResult
{
  /// What was matched on: the chosen features (';' between searches), or "" for every feature.
  std::string Features;
  int Mismatches = 0; ///< the mismatches allowed in the end
  /// Per search of Features (';' apart), the mismatches it searched with, widened or not.
  std::vector<int> SearchMismatches;
  std::vector<std::string> Groups; ///< the groups involved, in order
  std::vector<FrameHit> Hits;      ///< best first
  QueryStatistics Statistics;
  /// With automatic features: why each matched feature was chosen; empty otherwise.
  std::vector<ChosenFeature> Choice;
  /// With Mirror: what the mirrored example matched on ("" for every feature).
  std::string MirroredFeatures;
};

/// QueryOptions::Features that matches on every feature of every index group.
inline constexpr const char* EveryFeature = "all";

/// With automatic features, an index holding set C's travel (a `C.travel` group, by default) adds
/// a search on the travel features the example holds in at least this share of its frames: a
/// walk to the left finds what travels left, beside what moves its feet alike. 0.9 and 0.7 gave
/// Bandai across styles 0.436 and 0.433 (from 0.325) and the HDM05 distractor protocol 0.855
/// (from 0.854; Retrieval.md, "Set C in the search").
constexpr double TravelSearchShare = 0.9;

/// True when every parameter of `options` is one its entry of QueryParameters() accepts;
/// otherwise false with the first that is not, named as `spelling` says. RunQuery and
/// RunTemplateQuery check it too.
bool CheckQueryOptions(
  const QueryOptions& options, ParameterSpelling spelling, Diagnostics& diagnostics);

/// The searches of a feature list: ';' separates searches, ',' the features of one; empty
/// searches are dropped.
std::vector<std::string> SplitSearches(const std::string& features);

/// Runs a query by example. `first`/`last` are 0-based inclusive frames of `example`; -1 for
/// last means the end. Errors: frames out of range, unknown features, features outside every
/// index group, skeleton roles missing.
bool RunQuery(const MotionDatabase& database, const Motion& example, int first, int last,
  const QueryOptions& options, QueryResult& result, Diagnostics& diagnostics);

/// Query by a motion template (MotionTemplate.h): candidates from its search features (or
/// options.Features) on its codes, ranked by the masked DTW against it. Errors: a template of
/// other feature groups than the index's.
bool RunTemplateQuery(const MotionDatabase& database, const MotionTemplate& motionTemplate,
  const QueryOptions& options, QueryResult& result, Diagnostics& diagnostics);

/// Keeps `hits` (best first) but those overlapping a kept one of their document by more than
/// `fraction` of the shorter, at most `top` (0: all). A negative fraction also drops those apart
/// from a kept one by a gap of less than -fraction of the shorter.
void DropOverlappingHits(
  const std::vector<FrameHit>& hits, int top, std::vector<FrameHit>& kept, double fraction = 0.5);

/// A ranked hit that lies within this fraction of the shorter's length of a better hit of its
/// document (overlapping it, or apart by a smaller gap) is a trivial match of it: the same
/// occurrence seen a little earlier or later, as the exclusion zone of subsequence search has it
/// (half the query's length in the matrix profile, Yeh et al., ICDM 2016). Dropped among the
/// candidates (by mismatches and length) and again once ranked, they raised Bandai across styles
/// 0.512 to 0.540 and the HDM05 distractor protocol 0.862 to 0.880; once ranked only, 0.535 and
/// 0.872 (Retrieval.md, "Trivial matches").
constexpr double TrivialMatchZone = 0.5;

/// DropOverlappingHits of ranked hits with the TrivialMatchZone: each occurrence once.
void DropTrivialMatches(const std::vector<FrameHit>& ranked, int top, std::vector<FrameHit>& kept);

/// How the command line and the query's parameter table spell a mode or a ranking.
std::string_view QueryModeName(QueryMode mode);
std::string_view QueryRankingName(QueryRanking ranking);

/// Parses "0,-1"-style positions for QueryOptions::FixedPositions; false for anything else (the
/// parameter table reports it, naming the parameter).
bool ParseFixedPositions(std::string_view text, std::vector<int>& positions);

} // namespace mocap

#endif
