// SPDX-License-Identifier: BSD-3-Clause
#include "Commands/QueryCommand.h"

#include "Common/ChangedRecordings.h"
#include "Common/Csv.h"
#include "Common/ExampleQuery.h"
#include "Common/Json.h"
#include "Core/Motion.h"
#include "Index/IndexFile.h"
#include "Query/QueryByExample.h"

#include <cstdio>
#include <ostream>

namespace mocap
{
namespace apps
{
namespace
{
[[noreturn]] void Fail(const std::string& message)
{
  throw CommandError(message);
}

// "", "2nd ", "3rd ", "4th ", ...: the fastest, the 2nd fastest, ...
std::string OrdinalOf(std::size_t rank)
{
  if (rank <= 1)
  {
    return "";
  }
  const std::size_t tens = rank % 100;
  const char* suffix = tens >= 11 && tens <= 13 ? "th"
    : rank % 10 == 1                            ? "st"
    : rank % 10 == 2                            ? "nd"
    : rank % 10 == 3                            ? "rd"
                                                : "th";
  return std::to_string(rank) + suffix + " ";
}

}

std::string QueryCommand::Summary() const
{
  return "query by example: ranked hits of a motion clip in an index";
}

std::string QueryCommand::Usage() const
{
  return "mocap query DB.mocapidx --example FILE[:START-END] [--features GROUPS|NAMES]\n"
         "            [--mode exact|fuzzy|adaptive] [--mismatches M] [--top K] [--format "
         "table|json|csv]\n\n"
         "The example's features are computed on its whole motion, then cropped to START-END\n"
         "(0-based frames, inclusive, or seconds: 1.5s-3.2s). --features chooses what must match\n"
         "(groups or feature identifiers of the index); the other features are masked. Hits\n"
         "are ranked by a DTW against the example on every feature (--rank); overlapping\n"
         "duplicates are dropped.\n\n"
         "Example: mocap query hdm05.mocapidx --example "
         "../shared/data/hdm05/squat1Reps/HDM_bd_squat1Reps_001_120.amc:20-120 --features A.lower";
}

void QueryCommand::AddOptions(
  po::options_description& options, po::positional_options_description& positional)
{
  options.add_options()("index", po::value(&this->IndexPath), "the index file (mocap index -o)");
  options.add_options()("template", po::value(&this->TemplatePath),
    "query by a motion template (mocap template learn) instead of --example: candidates from "
    "its search features, ranked by the masked DTW against it [Default: none]");
  this->Query.AddOptions(options);
  options.add_options()(
    "format", po::value(&this->Format)->default_value("table"), "table, json or csv");
  this->Input.AddOptions(options);
  positional.add("index", 1);
}

void QueryCommand::Validate(const po::variables_map&)
{
  if (this->IndexPath.empty())
  {
    throw UsageError("expected an index and --example FILE[:START-END]");
  }
  if (!this->TemplatePath.empty())
  {
    if (!this->Query.Example.empty() || !this->Query.MoreExamples.empty() ||
      this->Query.Options.Mirror)
    {
      throw UsageError(
        "--template: expected no --example, --also or --mirror (the template is the example)");
    }
    this->Query.TakesExample = false;
  }
  this->Query.Validate();
  this->Input.Validate();
  if (this->Format != "table" && this->Format != "json" && this->Format != "csv")
  {
    throw UsageError("--format: expected table, json or csv, found '" + this->Format + "'");
  }
}

int QueryCommand::Execute(std::ostream& out, std::ostream& err)
{
  Diagnostics diagnostics;
  MotionDatabase database;
  // Lazily: a query checks the parts of the index it reads (IndexFile.h), so that it starts as
  // fast on a large index as on a small one.
  if (!LoadDatabase(this->IndexPath, database, diagnostics, IndexLocking::Take,
        this->Input.BaseLoadOptions().Limits, IndexOpening::Lazy))
  {
    Fail(diagnostics.FirstError());
  }
  std::string path;
  int first = 0, last = -1;
  double rate = 0;
  QueryOptions options = this->Query.ToQueryOptions();
  options.RefuseExcessMismatches = true;
  QueryResult result;
  MotionTemplate motionTemplate;
  const bool byTemplate = !this->TemplatePath.empty();
  if (byTemplate)
  {
    path = this->TemplatePath;
    if (!LoadTemplate(path, motionTemplate, diagnostics) ||
      !RunTemplateQuery(database, motionTemplate, options, result, diagnostics))
    {
      Fail(diagnostics.FirstError());
    }
    last = motionTemplate.Columns - 1;
  }
  else
  {
    ExampleQuery run = RunExampleQuery(database, this->Query, this->Input, err);
    path = run.Path;
    first = run.First;
    last = run.Last;
    rate = run.Rate;
    result = std::move(run.Result);
  }
  std::vector<std::size_t> hitDocuments;
  for (const FrameHit& hit : result.Hits)
  {
    hitDocuments.push_back(hit.Document);
  }
  if (!database.CheckDocuments(hitDocuments, diagnostics))
  {
    Fail(diagnostics.FirstError());
  }
  WarnOfChangedRecordings(database, hitDocuments, this->IndexPath, err);
  this->Report(
    database, path, first, last, rate, byTemplate ? &motionTemplate : nullptr, result, out);
  return 0;
}

void QueryCommand::Report(const MotionDatabase& database, const std::string& path, int first,
  int last, double rate, const MotionTemplate* motionTemplate, const QueryResult& result,
  std::ostream& out) const
{
  const auto time = [&](const FrameHit& hit, int frame)
  { return frame / database.Documents[hit.Document].FrameRate; };
  if (this->Format == "json")
  {
    std::string rerun = "mocap query " + ShellWord(this->IndexPath);
    rerun += motionTemplate
      ? " --template " + ShellWord(path)
      : this->Query.CommandLine(path + ":" + std::to_string(first) + "-" + std::to_string(last));
    if (!this->Input.Load.SkeletonPath.empty())
    {
      rerun += " --skeleton " + ShellWord(this->Input.Load.SkeletonPath);
    }
    if (this->Input.Load.FrameRate > 0)
    {
      rerun += " --frame-rate " + FormatNumber("%.10g", this->Input.Load.FrameRate);
    }
    if (!this->Input.Load.RoleMapPath.empty())
    {
      rerun += " --role-map " + ShellWord(this->Input.Load.RoleMapPath);
    }
    rerun += " --format json";
    char checksum[24];
    std::snprintf(checksum, sizeof(checksum), "%016llx",
      static_cast<unsigned long long>(database.FileChecksum));
    out << "{\"query\": {\"" << (motionTemplate ? "template" : "example")
        << "\": " << JsonString(path) << ", \"start_frame\": " << first
        << ", \"end_frame\": " << last;
    if (rate > 0)
    {
      out << ", \"start_time\": " << JsonNumber(first / rate)
          << ", \"end_time\": " << JsonNumber(last / rate);
    }
    out << ", \"index\": " << JsonString(this->IndexPath)
        << ", \"index_checksum\": " << JsonString(checksum)
        << ", \"documents\": " << database.Documents.size()
        << ", \"mode\": " << JsonString(this->Query.Text("mode"))
        << ", \"features\": " << JsonString(result.Features)
        << ", \"features_given\": " << JsonString(this->Query.Options.Features)
        << ", \"automatic_features\": " << (this->Query.Options.Features.empty() ? "true" : "false")
        << ", \"mismatches\": " << result.Mismatches
        << ", \"mismatches_given\": " << this->Query.Options.Mismatches << ", \"searches\": [";
    const std::vector<std::string> searched = SplitSearches(result.Features);
    for (std::size_t k = 0; k < searched.size(); ++k)
    {
      out << (k ? ", " : "") << "{\"features\": " << JsonString(searched[k]) << ", \"mismatches\": "
          << (k < result.SearchMismatches.size() ? result.SearchMismatches[k] : result.Mismatches)
          << "}";
    }
    out << "], \"rank\": " << JsonString(this->Query.Text("rank"))
        << ", \"activity_weighting\": " << JsonNumber(this->Query.Options.ActivityWeighting)
        << ", \"variation_weighting\": " << JsonNumber(this->Query.Options.VariationWeighting)
        << ", \"length_penalty\": " << JsonNumber(this->Query.Options.LengthPenalty)
        << ", \"min_relevance\": " << JsonNumber(this->Query.Options.MinimumRelevance)
        << ", \"top\": " << this->Query.Options.Top
        << ", \"mirror\": " << (this->Query.Options.Mirror ? "true" : "false")
        << ", \"mirrored_features\": " << JsonString(result.MirroredFeatures)
        << ", \"command\": " << JsonString(rerun) << ", \"chosen\": [";
    for (std::size_t c = 0; c < result.Choice.size(); ++c)
    {
      const ChosenFeature& reason = result.Choice[c];
      out << (c ? ", " : "") << "{\"feature\": " << JsonString(reason.Id)
          << ", \"switches\": " << reason.Switches
          << ", \"shortest_run_s\": " << JsonNumber(reason.ShortestRunSeconds)
          << ", \"activity\": " << JsonNumber(reason.Activity)
          << ", \"rank_of_activity\": " << reason.RankOfActivity
          << ", \"decisive_features\": " << reason.Qualifying
          << ", \"travel_share\": " << JsonNumber(reason.TravelShare) << "}";
    }
    out << "], \"groups\": [";
    for (std::size_t g = 0; g < result.Groups.size(); ++g)
    {
      out << (g ? ", " : "") << "{\"name\": " << JsonString(result.Groups[g])
          << ", \"segments\": " << result.Statistics.QuerySegments[g] << "}";
    }
    out << "]},\n \"hits\": [";
    for (std::size_t r = 0; r < result.Hits.size(); ++r)
    {
      const FrameHit& hit = result.Hits[r];
      out << (r ? ",\n  " : "\n  ") << "{\"rank\": " << r + 1
          << ", \"document\": " << JsonString(database.Documents[hit.Document].Path)
          << ", \"start_frame\": " << hit.StartFrame << ", \"end_frame\": " << hit.EndFrame
          << ", \"start_time\": " << JsonNumber(time(hit, hit.StartFrame))
          << ", \"end_time\": " << JsonNumber(time(hit, hit.EndFrame))
          << ", \"segments\": " << hit.Segments << ", \"mismatches\": " << hit.Mismatches
          << ", \"score\": " << JsonNumber(hit.Score)
          << ", \"relevance\": " << JsonNumber(hit.Relevance)
          << ", \"mirrored\": " << (hit.Mirrored ? "true" : "false") << "}";
    }
    out << "],\n \"stats\": {\"time_ms\": " << JsonNumber(result.Statistics.Milliseconds)
        << ", \"candidates\": " << result.Statistics.Candidates
        << ", \"ranked\": " << result.Statistics.Ranked
        << ", \"costed\": " << result.Statistics.Costed
        << ", \"documents\": " << database.Documents.size()
        << ", \"frames\": " << database.FrameCount() << "}}\n";
    return;
  }
  if (this->Format == "csv")
  {
    WriteHitsCsv(database, result.Hits, out);
    return;
  }
  if (motionTemplate)
  {
    out << "query by template " << path << " ("
        << (motionTemplate->Label.empty() ? std::string("unlabelled") : motionTemplate->Label)
        << ", " << motionTemplate->Examples
        << (motionTemplate->Examples == 1 ? " example, " : " examples, ")
        << FormatNumber("%.1f s", motionTemplate->Seconds()) << ", "
        << FormatNumber("%.0f%%", 100 * motionTemplate->MaskedFraction()) << " of cells masked), "
        << this->Query.Text("mode");
  }
  else
  {
    out << "query " << path << " frames " << first << "-" << last;
    if (rate > 0)
    {
      out << " (" << FormatNumber("%.3f", first / rate) << "-"
          << FormatNumber("%.3f s", last / rate) << ")";
    }
    out << ", " << this->Query.Text("mode");
  }
  for (std::size_t g = 0; g < result.Groups.size(); ++g)
  {
    out << (g ? ", " : "; ") << result.Groups[g] << " "
        << Counted(result.Statistics.QuerySegments[g], "segment");
  }
  // Searches apart by "; ": each found candidates on its own.
  const auto searches = [](const std::string& features)
  {
    if (features.empty())
    {
      return std::string("every feature");
    }
    std::string text;
    for (char c : features)
    {
      text += c == ';' ? std::string("; ") : std::string(1, c);
    }
    return text;
  };
  out << "\nmatching on " << searches(result.Features)
      << (motionTemplate ? std::string(" (the template's searches)") : this->Query.ChoiceNote())
      << (this->Query.Options.Mirror ? ", mirrored on " + searches(result.MirroredFeatures)
                                     : std::string())
      << ", " << Counted(result.Mismatches, "mismatch") << "\n";
  for (const ChosenFeature& reason : result.Choice)
  {
    if (reason.TravelShare > 0)
    {
      out << "  why " << reason.Id << ": the example holds it in "
          << FormatNumber("%.0f", 100 * reason.TravelShare)
          << " % of its frames; a search of its own finds what travels alike\n";
      continue;
    }
    out << "  why " << reason.Id << ": "
        << (reason.Switches > 0 ? "switches " + std::to_string(reason.Switches) +
                 (reason.Switches == 1 ? " time" : " times") + ", its shortest run " +
                 FormatNumber("%.2f s", reason.ShortestRunSeconds)
                                : std::string("on throughout"))
        << "; its body parts move at " << FormatNumber("%.2f", reason.Activity) << " units/s, the "
        << OrdinalOf(reason.RankOfActivity) << "fastest of " << reason.Qualifying
        << " decisive features\n";
  }
  out << Counted(static_cast<long long>(result.Statistics.Candidates), "candidate hit") << ", "
      << result.Hits.size() << " shown, " << FormatNumber("%.2f", result.Statistics.Milliseconds)
      << " ms\n";
  out << "rank  score   relev  frames        seconds          segs  mm  document\n";
  for (std::size_t r = 0; r < result.Hits.size(); ++r)
  {
    const FrameHit& hit = result.Hits[r];
    char line[256];
    std::snprintf(line, sizeof(line), "%4zu  %.4f  %.3f  %5d-%-6d  %7.3f-%-7.3f  %4d  %2d  ", r + 1,
      hit.Score, hit.Relevance, hit.StartFrame, hit.EndFrame, time(hit, hit.StartFrame),
      time(hit, hit.EndFrame), hit.Segments, hit.Mismatches);
    out << line << database.Documents[hit.Document].Path << (hit.Mirrored ? "  (mirrored)" : "")
        << '\n';
  }
  out << "score: ranking cost, 0 = alike; relev: probability the hit is relevant (calibrated); "
         "frames, seconds: first-last, inclusive; segs: database segments the hit spans, summed "
         "over groups; mm: query segments that mismatch\n";
}

} // namespace apps
} // namespace mocap
