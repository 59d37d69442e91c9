// SPDX-License-Identifier: BSD-3-Clause
#include "Common/QueryArguments.h"

#include "Common/Json.h"
#include "Common/ParameterOptions.h"
#include "Features/FeatureSelection.h"
#include "Query/QueryParameters.h"

namespace mocap
{
namespace apps
{
namespace
{
[[noreturn]] void Fail(const std::string& message)
{
  throw UsageError(message);
}
}

void QueryArguments::AddOptions(po::options_description& options)
{
  if (this->TakesExample)
  {
    options.add_options()("example,e", po::value(&this->Example),
      "the query motion, FILE or FILE:START-END, each end a 0-based frame (120) or seconds "
      "(1.5s)");
  }
  if (this->TakesMoreExamples)
  {
    options.add_options()("also", po::value(&this->MoreExamples)->multitoken(),
      "further examples of the same class, FILE or FILE:START-END, that the automatic feature "
      "choice must agree with (only features decisive in every example are kept; the search "
      "uses --example) [Default: none]");
  }
  if (this->WritesHits)
  {
    options.add_options()("hits", po::value(&this->HitsPath),
      "also write the hits drawn as CSV, the columns of mocap query --format csv (temporary "
      "name, then renamed) [Default: none]");
  }
  AddParameterOptions(options, QueryParameters(), this->Options);
}

void QueryArguments::Validate() const
{
  if (!this->MoreExamples.empty() && !this->Options.Features.empty())
  {
    Fail("--also: expected no --features (further examples only guide the automatic choice)");
  }
  // An unknown feature name is the command line's fault; features the index lacks are found
  // once it is read. Names without a set prefix may be of either set's index.
  if (this->Options.Features != EveryFeature)
  {
    for (const std::string& search : SplitSearches(this->Options.Features))
    {
      FeatureSelection selection;
      Diagnostics asA, asB;
      if (!ParseFeatureSelection(search, 'A', selection, asA) &&
        !ParseFeatureSelection(search, 'B', selection, asB))
      {
        Fail("--" + asA.FirstError());
      }
    }
  }
  if (this->TakesExample && this->Example.empty())
  {
    Fail("expected --example FILE[:START-END]");
  }
  if (this->TakesExample)
  {
    this->ExampleClip();
  }
  for (const std::string& more : this->MoreExamples)
  {
    Clip(more, "--also");
  }
}

std::string QueryArguments::Text(const std::string& key) const
{
  const Parameter<QueryOptions>* entry =
    FindParameter(QueryParameters(), key, ParameterSpelling::Key);
  return entry ? entry->Get(this->Options) : std::string();
}

std::vector<std::string> QueryArguments::ExamplePaths(std::vector<std::string> paths) const
{
  if (this->TakesExample && !this->Example.empty())
  {
    paths.push_back(this->ExampleClip().Path);
  }
  for (const std::string& more : this->MoreExamples)
  {
    paths.push_back(Clip(more, "--also").Path);
  }
  return paths;
}

std::string QueryArguments::ChoiceNote() const
{
  if (!this->Options.Features.empty())
  {
    return "";
  }
  return this->MoreExamples.empty()
    ? " (chosen from the example)"
    : " (chosen from " + std::to_string(this->MoreExamples.size() + 1) + " examples)";
}

std::string QueryArguments::CommandLine(const std::string& example) const
{
  std::string line;
  if (!example.empty())
  {
    line += " --example " + ShellWord(example);
  }
  if (!this->MoreExamples.empty())
  {
    line += " --also";
    for (const std::string& more : this->MoreExamples)
    {
      line += " " + ShellWord(more);
    }
  }
  // Every parameter but those that do not apply: the automatic choice's with --features, and an
  // empty text or a switch off (their default, which an option cannot spell).
  const bool automatic = this->Options.Features.empty();
  for (const Parameter<QueryOptions>& entry : QueryParameters())
  {
    const std::string value = entry.Get(this->Options);
    const bool ofTheChoice =
      entry.Key == "searches" || entry.Key == "auto-features" || entry.Key == "auto-order";
    if (value.empty() || (ofTheChoice && !automatic) ||
      (entry.Kind == ParameterKind::Switch && value == ParameterSwitch(false)))
    {
      continue;
    }
    line += " " + OptionOf(entry.Key);
    if (entry.Kind != ParameterKind::Switch)
    {
      line += " " + ShellWord(value);
    }
  }
  return line;
}

ExampleCut QueryArguments::ExampleClip() const
{
  return Clip(this->Example, "--example");
}

ExampleCut QueryArguments::Clip(const std::string& text, const char* option)
{
  return ExampleCut::Parse(text, option, UsageExit);
}

} // namespace apps
} // namespace mocap
