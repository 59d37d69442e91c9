// SPDX-License-Identifier: BSD-3-Clause
#include "Common/QueryArguments.h"

#include "Common/Json.h"

#include <cstdio>

namespace mocap
{
namespace apps
{
namespace
{
[[noreturn]] void Fail(const std::string& message)
{
  throw CommandError(message, QueryErrorExit);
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
  options.add_options()("features,f", po::value(&this->Features),
    "groups or feature identifiers to match on, comma-separated, or 'all' for every feature of "
    "every index group [Default: chosen from the example, widening to more mismatches while "
    "fewer than 20 hits are found; see Retrieval.md]")("mode,m",
    po::value(&this->Mode)->default_value("adaptive"),
    "exact (every feature of the involved groups fixed), fuzzy (others masked) or adaptive "
    "(fuzzy, database segments merged to the query)")("mismatches",
    po::value(&this->Mismatches)->default_value(0),
    "query segments that may disagree completely (at most segments - 2)")("fixed-positions",
    po::value(&this->FixedPositions),
    "query segment positions that may not mismatch, comma-separated; negative from the end "
    "(0,-1: first and last) [Default: none]")("top,k",
    po::value(&this->Top)->default_value(this->Top), "hits to keep; 0 keeps all")("min-relevance",
    po::value(&this->MinimumRelevance)->default_value(this->MinimumRelevance),
    "keep hits at least this likely relevant, 0 to 1 (the calibrated relevance, Retrieval.md "
    "\"Calibrated scores\"); 0 keeps every candidate")("auto-features",
    po::value(&this->AutoFeatures)->default_value(this->AutoFeatures),
    "without --features: the automatic choice keeps at most this many features a search (they "
    "find the candidates; ranking on every feature orders them)")("searches",
    po::value(&this->Searches)->default_value(this->Searches),
    "without --features: this many searches, each on the next --auto-features features of the "
    "automatic choice; the union of their candidates is ranked (more find more, and cost more)")(
    "activity-weighting",
    po::value(&this->ActivityWeighting)->default_value(this->ActivityWeighting),
    "ranking on traces: each feature counts (activity / the highest)^this, its activity how fast "
    "its body parts move in the example, times the --variation-weighting factor")(
    "variation-weighting",
    po::value(&this->VariationWeighting)->default_value(this->VariationWeighting),
    "ranking on traces: each feature counts (variation / the highest)^this too, its variation "
    "the standard deviation of its trace over the example (a posture held throughout counts "
    "little); both 0 count every feature alike")("rank",
    po::value(&this->Rank)->default_value(this->Rank),
    "traces (rank hits by a DTW against the example on how decisively every feature of every "
    "index group holds, the index's traces; on their codes for an index without traces), all "
    "(the DTW on every feature's codes) or chosen (on the matched features' codes only)");
  options.add_options()("auto-order", po::value(&this->AutoOrder)->default_value(this->AutoOrder),
    "without --features: which decisive features the automatic choice keeps first: activity "
    "(those whose body parts move most in the example) or steadiness (the longest shortest run, "
    "the choice before 2026-12-15)");
  options.add_options()("mirror", po::bool_switch(&this->Mirror),
    "also query with the example mirrored left to right, so a left kick finds right kicks too; "
    "hits of both are ranked together [Default: off]");
  char penalty[32];
  std::snprintf(penalty, sizeof(penalty), "%g", this->LengthPenalty);
  options.add_options()("length-penalty",
    po::value(&this->LengthPenalty)->default_value(this->LengthPenalty, penalty),
    "added to a hit's ranking cost per unit of |log(hit length / example length)|, 0 to 1: "
    "snippets far shorter or longer than the example rank lower; 0 turns it off (Retrieval.md, "
    "\"Distractors\")");
}

void QueryArguments::Validate() const
{
  if (!this->MoreExamples.empty() && !this->Features.empty())
  {
    Fail("--also: expected no --features (further examples only guide the automatic choice)");
  }
  if (this->TakesExample && this->Example.empty())
  {
    Fail("expected --example FILE[:START-END]");
  }
  if (this->Mode != "exact" && this->Mode != "fuzzy" && this->Mode != "adaptive")
  {
    Fail("--mode: expected exact, fuzzy or adaptive, found '" + this->Mode + "'");
  }
  Diagnostics outOfRange; // the core's ranges, which the filters meet too
  if (!CheckQueryOptions(this->ToQueryOptions(), ParameterSpelling::Option, outOfRange))
  {
    Fail(outOfRange.FirstError());
  }
  if (this->AutoOrder != "activity" && this->AutoOrder != "steadiness")
  {
    Fail("--auto-order: expected activity or steadiness, found '" + this->AutoOrder + "'");
  }
  if (this->Rank != "traces" && this->Rank != "all" && this->Rank != "chosen")
  {
    Fail("--rank: expected traces, all or chosen, found '" + this->Rank + "'");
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
  if (!this->Features.empty())
  {
    return "";
  }
  return this->MoreExamples.empty()
    ? " (chosen from the example)"
    : " (chosen from " + std::to_string(this->MoreExamples.size() + 1) + " examples)";
}

QueryOptions QueryArguments::ToQueryOptions() const
{
  QueryOptions options;
  options.Mode = this->Mode == "exact" ? QueryMode::Exact
    : this->Mode == "fuzzy"            ? QueryMode::Fuzzy
                                       : QueryMode::Adaptive;
  options.AutomaticFeatures = this->Features.empty();
  options.Features = this->Features == "all" ? std::string() : this->Features;
  options.Mismatches = this->Mismatches;
  options.Top = this->Top;
  options.MinimumRelevance = this->MinimumRelevance;
  options.Choice.MaximumFeatures = this->AutoFeatures;
  options.Searches = this->Searches;
  options.ActivityWeighting = this->ActivityWeighting;
  options.VariationWeighting = this->VariationWeighting;
  options.Ranking = this->Rank == "chosen" ? QueryRanking::ChosenFeatures
    : this->Rank == "all"                  ? QueryRanking::AllFeatures
                                           : QueryRanking::Traces;
  options.LengthPenalty = this->LengthPenalty;
  options.Mirror = this->Mirror;
  options.Choice.Order =
    this->AutoOrder == "steadiness" ? FeatureOrder::Steadiness : FeatureOrder::Activity;
  Diagnostics diagnostics;
  if (!ParseFixedPositions(this->FixedPositions, options.FixedPositions, diagnostics))
  {
    Fail("--fixed-positions: " + diagnostics.Entries().front().Message);
  }
  return options;
}

std::string QueryArguments::CommandLine(const std::string& example) const
{
  std::string line;
  const auto add = [&line](const std::string& option, const std::string& value)
  { line += " " + option + (value.empty() ? "" : " " + ShellWord(value)); };
  const auto number = [](double value) { return FormatNumber("%.10g", value); };
  if (!example.empty())
  {
    add("--example", example);
  }
  if (!this->MoreExamples.empty())
  {
    line += " --also";
    for (const std::string& more : this->MoreExamples)
    {
      line += " " + ShellWord(more);
    }
  }
  if (!this->Features.empty())
  {
    add("--features", this->Features);
  }
  else
  {
    add("--searches", std::to_string(this->Searches));
    add("--auto-features", std::to_string(this->AutoFeatures));
    add("--auto-order", this->AutoOrder);
  }
  add("--mode", this->Mode);
  add("--mismatches", std::to_string(this->Mismatches));
  if (!this->FixedPositions.empty())
  {
    add("--fixed-positions", this->FixedPositions);
  }
  add("--rank", this->Rank);
  add("--activity-weighting", number(this->ActivityWeighting));
  add("--variation-weighting", number(this->VariationWeighting));
  add("--length-penalty", number(this->LengthPenalty));
  add("--min-relevance", number(this->MinimumRelevance));
  add("--top", std::to_string(this->Top));
  if (this->Mirror)
  {
    add("--mirror", "");
  }
  return line;
}

ExampleCut QueryArguments::ExampleClip() const
{
  return Clip(this->Example, "--example");
}

ExampleCut QueryArguments::Clip(const std::string& text, const char* option)
{
  return ExampleCut::Parse(text, option, QueryErrorExit);
}

} // namespace apps
} // namespace mocap
