// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file QueryArguments.h
 * @brief The query-by-example options `mocap query`, `mocap gallery`, `mocap eval` and `mocap
 *   template` share, declared once.
 */
#ifndef mocap_apps_QueryArguments_h
#define mocap_apps_QueryArguments_h

#include "Common/Command.h"
#include "Common/ExampleCut.h"
#include "Query/QueryByExample.h"

#include <string>
#include <vector>

namespace mocap
{
namespace apps
{

struct QueryArguments
{
  /// False for commands whose examples come from elsewhere (mocap eval): no --example option.
  bool TakesExample = true;
  /// True for mocap query and gallery: --also, further examples for the automatic choice.
  bool TakesMoreExamples = false;
  /// True for mocap gallery and view: --hits, the hits drawn as CSV.
  bool WritesHits = false;
  std::string Example;
  std::vector<std::string> MoreExamples;
  std::string HitsPath;
  /// Every parameter of QueryParameters(): the command's defaults (QueryOptions' own, unless
  /// the command's constructor overrides one, as eval does), then the values given.
  QueryOptions Options;

  /// --example, --also and an option per entry of QueryParameters().
  void AddOptions(po::options_description& options);
  /// Checks what the table cannot (an example given, its cut, feature names); throws UsageError.
  void Validate() const;
  /// `paths` and the files of --example and --also (without their frame ranges).
  std::vector<std::string> ExamplePaths(std::vector<std::string> paths) const;
  /// The engine's options from the arguments.
  QueryOptions ToQueryOptions() const { return this->Options; }
  /// A parameter's value as text, by its key ("rank": "traces").
  std::string Text(const std::string& key) const;
  /// What a report adds after the matched features: where they were chosen from, or nothing
  /// when --features gave them.
  std::string ChoiceNote() const;
  /// The options as a command line would give them, every one that decides the hits, with
  /// `example` for --example (frames resolved): " --example 'a.amc:0-139' --mode adaptive ...".
  std::string CommandLine(const std::string& example) const;
  /// --example as a cut (ExampleCut.h: frames 0-based and inclusive, or seconds).
  ExampleCut ExampleClip() const;
  /// Any "FILE[:START-END]" of `option`, refused with UsageExit.
  static ExampleCut Clip(const std::string& text, const char* option);
};

} // namespace apps
} // namespace mocap

#endif
