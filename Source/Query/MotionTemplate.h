// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file MotionTemplate.h
 * @brief Motion templates (Müller and Röder, "Motion templates for automatic classification and
 * retrieval of motion capture data", SCA 2006): what several examples of one motion class have
 * in common, as a feature-by-time matrix.
 *
 * Learning aligns the examples' feature traces (FeatureTrace.h, 10 Hz) to a reference by DTW,
 * averages them column by column, and masks the cells the examples disagree on: those whose
 * values spread (standard deviation) by MaskDeviation or more. Matching is a DTW of the template
 * against a stretch of a database trace whose cost of a column pair is the mean absolute
 * difference over the reliable cells (TraceDtw.h); the index finds the candidate stretches from
 * the template's search features (QueryByExample.h).
 */
#ifndef mocap_MotionTemplate_h
#define mocap_MotionTemplate_h

#include "Core/Diagnostics.h"
#include "Index/MotionDatabase.h"
#include "Query/AutomaticFeatures.h"

#include <string>
#include <vector>

namespace mocap
{
struct Motion;

struct MotionTemplate
{
  std::string Label; ///< what the template is of ("kickLFront1Reps"); may be empty
  /// The index groups the features come from and their features, in the database's order: a
  /// template matches an index with the same groups.
  std::vector<std::string> Groups;
  std::vector<std::vector<std::string>> GroupFeatures;
  /// The features of the values: the index's trace features (MotionDatabase::TraceFeatures).
  std::vector<std::string> Features;
  /// What finds the candidates: the automatic choice over the examples (ChooseSearches, ';'
  /// between searches).
  std::string SearchFeatures;
  int Examples = 0;
  int Columns = 0; ///< at TraceRate
  /// Columns x Features, column-major: the mean value, 0 to 1, and
  /// whether the cell is reliable (1: the examples agree) or masked (0).
  std::vector<float> Values;
  std::vector<std::uint8_t> Reliable;
  /// Per feature, how fast its body parts move in the examples (their mean FeatureActivity), for
  /// weighing the features in matching (QueryOptions::ActivityWeighting).
  std::vector<double> Activity;

  int FeatureCount() const;
  double Seconds() const;
  /// The fraction of cells masked.
  double MaskedFraction() const;
  /// The values as a trace, and the mask beside it (255 reliable, 0 masked), for TraceDtw.
  FeatureTrace AsTrace() const;
  std::vector<std::uint8_t> Mask() const;
};

/// One example of a template: frames [First, Last] (inclusive, -1 for the end) of a clip.
struct TemplateExample
{
  const Motion* Clip = nullptr;
  int First = 0;
  int Last = -1;
};

struct TemplateOptions
{
  /// A cell whose examples' values spread (standard deviation) by this much or more is masked.
  double MaskDeviation = 0.25;
  /// Rounds of aligning every example to the current template and averaging again.
  int Iterations = 2;
  FeatureChoiceOptions Choice;    ///< how the search features are chosen from the examples
  int Searches = DefaultSearches; ///< as QueryOptions::Searches
};

/// Learns a template of the examples on the database's groups. Errors: no example, frames out of
/// range, skeleton roles missing.
bool LearnTemplate(const MotionDatabase& database, const std::vector<TemplateExample>& examples,
  const TemplateOptions& options, MotionTemplate& learnt, Diagnostics& diagnostics);

/// LearnTemplate of examples already described (DescribeExample), at least one.
void LearnTemplateOf(const MotionDatabase& database, const std::vector<ExampleFeatures>& examples,
  const TemplateOptions& options, MotionTemplate& learnt);

/// Reports, naming `path`, a template learnt on other groups or features than the database's.
bool CheckTemplateMatches(const MotionTemplate& motionTemplate, const MotionDatabase& database,
  const std::string& path, Diagnostics& diagnostics);

/// The template as text (".mocaptpl": a versioned header, the matrices, an FNV-1a checksum).
std::string SerializeTemplate(const MotionTemplate& motionTemplate);
/// Parses SerializeTemplate's text; errors name the path and line.
bool ParseTemplate(std::string_view text, const std::string& path, MotionTemplate& motionTemplate,
  Diagnostics& diagnostics);
/// Writes the template to `path` through a temporary file renamed into place.
bool SaveTemplate(
  const MotionTemplate& motionTemplate, const std::string& path, Diagnostics& diagnostics);
bool LoadTemplate(
  const std::string& path, MotionTemplate& motionTemplate, Diagnostics& diagnostics);

} // namespace mocap

#endif
