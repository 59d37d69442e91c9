// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file AutomaticFeatures.h
 * @brief Chooses what a query by example matches on from the example alone, so users need not
 * know the feature names (Documentation/Retrieval.md, "Automatic feature selection").
 *
 * Each feature of the index groups is read over the example clip as runs of equal values. Runs
 * shorter than a tenth of a second inside the clip are flicker. A feature is kept when it does
 * not flicker and either switches (it changes decisively) or is on throughout (it stays
 * decisively on); features that flicker or stay off are masked. At most MaximumFeatures are kept,
 * those that switch first: among them those whose body parts move most in the example (the
 * fastest root-relative mean speed of the roles a feature reads), the steadiest (longest
 * shortest run) first among equals.
 */
#ifndef mocap_AutomaticFeatures_h
#define mocap_AutomaticFeatures_h

#include "Core/Diagnostics.h"
#include "Features/RelationalFeatures.h"
#include "Index/MotionDatabase.h"

#include <string>
#include <vector>

namespace mocap
{
struct Motion;

/// Why a feature was kept: what the choice saw of it in the example(s).
struct ChosenFeature
{
  std::string Id;
  int Switches = 0;               ///< changes of value inside the clip (0: on throughout)
  double ShortestRunSeconds = 0;  ///< its shortest interior run, the clip when there is none
  double Activity = 0;            ///< FeatureActivity: how fast its body parts move
  std::size_t RankOfActivity = 0; ///< 1 for the fastest of the qualifying features
  std::size_t Qualifying = 0;     ///< features that qualified (did not flicker, not off)
  /// Set C's travel, searched apart for what travels like the example (QueryByExample.h,
  /// TravelSearchShare): the share of the example's frames it holds in; 0 for the others.
  double TravelShare = 0;
};

struct FeatureChoice
{
  /// One entry per kept feature, in the order of Features.
  std::vector<ChosenFeature> Reasons;
  /// The kept features, comma-separated (QueryOptions::Features); empty when none qualifies.
  std::string Features;
  std::vector<std::string> Switching; ///< kept: change decisively
  std::vector<std::string> SteadyOn;  ///< kept: on throughout
  std::vector<std::string> Masked;    ///< flicker, stay off, or beyond MaximumFeatures
};

/// Which qualifying switching features the choice keeps first.
enum class FeatureOrder
{
  Activity,  ///< those whose body parts move fastest in the example (FeatureActivity)
  Steadiness ///< those with the longest shortest interior run (the choice before 2026-12-15)
};

struct FeatureChoiceOptions
{
  FeatureOrder Order = FeatureOrder::Activity;
  /// Runs shorter than this inside the clip are flicker.
  double MinimumRunSeconds = 0.1;
  /// The kept features only find the candidates, which ranking on every feature orders: more
  /// make the search stricter. On HDM05 one gave the best mean AP of 1 to 5 (Retrieval.md).
  int MaximumFeatures = 1;
};

/// How many searches an automatic query makes by default (QueryOptions::Searches, and a
/// template's, TemplateOptions::Searches): 4 measured best on HDM05 with distractors
/// (Retrieval.md, "Distractors"); with set C's lean and sharper travel 5 gained on both shared
/// protocols ("Set C, sharper").
constexpr int DefaultSearches = 5;

/// One example clip's features: a matrix per index group, the clip's frames (inclusive), its rate.
struct ExampleFeatures
{
  std::vector<FeatureMatrix> Matrices;
  int First = 0;
  int Last = 0;
  double FrameRate = 120.0;
  /// Per feature, in the matrices' order: how much the body parts it reads move in the clip
  /// (FeatureActivity); empty when unknown.
  std::vector<double> Activity;
  FeatureTrace Trace;                ///< the database's trace features; empty when not computed
  std::vector<double> TraceActivity; ///< FeatureActivity of the trace features
};

/// Resolves `last` -1 to the clip's end; reports frames outside the clip.
bool ResolveExampleFrames(const Motion& clip, int first, int& last, Diagnostics& diagnostics);

/// Frames [first, last] (-1: the end) of a clip described on the database's groups: features and
/// traces of the whole clip, the frames resolved, the activity of each feature over them.
bool DescribeExample(const MotionDatabase& database, const Motion& clip, int first, int last,
  ExampleFeatures& features, Diagnostics& diagnostics);

/// Per feature of the database's groups (in their order): the fastest root-relative mean speed,
/// over frames [first, last] of `motion`, of the roles the feature reads, in units of the
/// motion per second.
std::vector<double> FeatureActivity(
  const MotionDatabase& database, const Motion& motion, int first, int last);
/// The same for any features, in their order.
std::vector<double> FeatureActivity(
  const std::vector<const FeatureDefinition*>& features, const Motion& motion, int first, int last);

/// The choice for several examples of one class: a feature is kept only when it qualifies in
/// every example; it counts as switching when it switches in any, and its steadiness is its
/// shortest interior run over all of them.
FeatureChoice ChooseFeatures(
  const std::vector<ExampleFeatures>& examples, const FeatureChoiceOptions& options);

/// `searches` choices of options.MaximumFeatures features each, in the order ChooseFeatures
/// keeps them: Features lists them ';' between searches, ',' within one (QueryOptions::Searches).
FeatureChoice ChooseSearches(
  const std::vector<ExampleFeatures>& examples, const FeatureChoiceOptions& options, int searches);

/// The choice over frames [first, last] of feature matrices (one per index group) of a motion
/// recorded at `frameRate`.
FeatureChoice ChooseFeatures(const std::vector<FeatureMatrix>& matrices, int first, int last,
  double frameRate, const FeatureChoiceOptions& options);

/// Chooses the features of frames [first, last] of `example` among the index's groups.
bool ChooseQueryFeatures(const MotionDatabase& database, const Motion& example, int first, int last,
  const FeatureChoiceOptions& options, FeatureChoice& choice, Diagnostics& diagnostics);

} // namespace mocap

#endif
