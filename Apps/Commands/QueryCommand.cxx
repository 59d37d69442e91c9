// SPDX-License-Identifier: BSD-3-Clause
#include "Commands/QueryCommand.h"

#include "Common/Json.h"
#include "Core/Motion.h"
#include "Index/IndexFile.h"
#include "Query/QueryEngine.h"

#include <charconv>
#include <cstdio>
#include <ostream>
#include <sstream>

namespace mocap
{
namespace apps
{
namespace
{
constexpr int QueryErrorExit = 2;

[[noreturn]] void Fail(const std::string& message)
{
  throw CommandError(message, QueryErrorExit);
}

bool ParseInt(const std::string& text, int& value)
{
  const auto result = std::from_chars(text.data(), text.data() + text.size(), value);
  return !text.empty() && result.ec == std::errc() && result.ptr == text.data() + text.size();
}

std::string Number(const char* format, double value)
{
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), format, value);
  return buffer;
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
         "The example's features are computed on its whole motion, then cropped to frames\n"
         "START-END (0-based, inclusive). --features chooses what must match (groups or feature\n"
         "identifiers of the index); the index's other features are masked. Hits are ranked by a\n"
         "frame-level DTW on the chosen features; overlapping duplicates are dropped. Errors exit "
         "2.\n\n"
         "Example: mocap query hdm05.mocapidx --example squat.amc:20-120 --features A.lower";
}

void QueryCommand::AddOptions(
  po::options_description& options, po::positional_options_description& positional)
{
  options.add_options()("index", po::value(&this->IndexPath), "the index file (mocap index -o)")(
    "example,e", po::value(&this->Example), "the query motion, FILE or FILE:START-END")(
    "features,f", po::value(&this->Features),
    "groups or feature identifiers to match on, comma-separated [Default: every feature of every "
    "index group]")("mode,m", po::value(&this->Mode)->default_value("adaptive"),
    "exact (every feature of the involved groups fixed), fuzzy (others masked) or adaptive "
    "(fuzzy, database segments merged to the query)")("mismatches",
    po::value(&this->Mismatches)->default_value(0),
    "query segments that may disagree completely (at most segments - 2)")("fixed-positions",
    po::value(&this->FixedPositions),
    "query segment positions that may not mismatch, comma-separated; negative from the end "
    "(0,-1: first and last) [Default: none]")(
    "top,k", po::value(&this->Top)->default_value(20), "hits to print; 0 prints all")(
    "format", po::value(&this->Format)->default_value("table"), "table, json or csv");
  this->Input.AddOptions(options);
  positional.add("index", 1);
}

void QueryCommand::Validate(const po::variables_map&)
{
  if (this->IndexPath.empty() || this->Example.empty())
  {
    Fail("expected an index and --example FILE[:START-END] (see 'mocap query --help')");
  }
  if (this->Mode != "exact" && this->Mode != "fuzzy" && this->Mode != "adaptive")
  {
    Fail("--mode: expected exact, fuzzy or adaptive, found '" + this->Mode + "'");
  }
  if (this->Format != "table" && this->Format != "json" && this->Format != "csv")
  {
    Fail("--format: expected table, json or csv, found '" + this->Format + "'");
  }
  if (this->Mismatches < 0 || this->Top < 0)
  {
    Fail("--mismatches and --top: expected 0 or more");
  }
}

void QueryCommand::ParseExample(const std::string& text, std::string& path, int& first, int& last)
{
  path = text;
  first = 0;
  last = -1;
  const std::size_t colon = text.rfind(':');
  if (colon == std::string::npos)
  {
    return;
  }
  const std::string range = text.substr(colon + 1);
  const std::size_t dash = range.find('-');
  if (dash == std::string::npos || !ParseInt(range.substr(0, dash), first))
  {
    return; // a ':' that belongs to the path
  }
  const std::string end = range.substr(dash + 1);
  if (!end.empty() && !ParseInt(end, last))
  {
    Fail("--example: expected FILE:START-END with frame numbers, found '" + text + "'");
  }
  path = text.substr(0, colon);
}

int QueryCommand::Execute(std::ostream& out, std::ostream& err)
{
  Diagnostics diagnostics;
  MotionDatabase database;
  if (!LoadDatabase(this->IndexPath, database, diagnostics))
  {
    Fail(diagnostics.FirstError());
  }
  std::string path;
  int first = 0, last = -1;
  ParseExample(this->Example, path, first, last);

  LoadOptions load;
  MotionInput input = this->Input;
  const int indexed = database.FindDocument(path);
  if (input.SkeletonPath.empty() && indexed >= 0)
  {
    input.SkeletonPath = database.Documents[indexed].SkeletonPath;
  }
  Motion example;
  if (!input.MakeLoadOptions(path, load, diagnostics) || !LoadMotion(load, example, diagnostics))
  {
    Fail(diagnostics.FirstError());
  }
  PrintWarnings(diagnostics, err);

  QueryOptions options;
  options.Mode = this->Mode == "exact" ? QueryMode::Exact
    : this->Mode == "fuzzy"            ? QueryMode::Fuzzy
                                       : QueryMode::Adaptive;
  options.Features = this->Features;
  options.Mismatches = this->Mismatches;
  options.Top = this->Top;
  std::stringstream positions(this->FixedPositions);
  std::string item;
  while (std::getline(positions, item, ','))
  {
    int position = 0;
    if (!ParseInt(item, position))
    {
      Fail("--fixed-positions: expected integers such as 0,-1, found '" + item + "'");
    }
    options.FixedPositions.push_back(position);
  }
  QueryResult result;
  if (!RunQuery(database, example, first, last, options, result, diagnostics))
  {
    Fail(diagnostics.FirstError());
  }
  if (last < 0)
  {
    last = example.FrameCount - 1;
  }

  const auto time = [&](const FrameHit& hit, int frame)
  { return frame / database.Documents[hit.Document].FrameRate; };
  if (this->Format == "json")
  {
    out << "{\"query\": {\"example\": " << JsonString(path) << ", \"start_frame\": " << first
        << ", \"end_frame\": " << last << ", \"mode\": " << JsonString(this->Mode)
        << ", \"features\": " << JsonString(this->Features)
        << ", \"mismatches\": " << this->Mismatches << ", \"groups\": [";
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
          << ", \"score\": " << JsonNumber(hit.Score) << "}";
    }
    out << "],\n \"stats\": {\"time_ms\": " << JsonNumber(result.Statistics.Milliseconds)
        << ", \"candidates\": " << result.Statistics.Candidates
        << ", \"documents\": " << database.Documents.size()
        << ", \"frames\": " << database.FrameCount() << "}}\n";
    return 0;
  }
  if (this->Format == "csv")
  {
    out << "rank,document,start_frame,end_frame,start_time,end_time,segments,mismatches,score\n";
    for (std::size_t r = 0; r < result.Hits.size(); ++r)
    {
      const FrameHit& hit = result.Hits[r];
      out << r + 1 << ',' << database.Documents[hit.Document].Path << ',' << hit.StartFrame << ','
          << hit.EndFrame << ',' << Number("%.4f", time(hit, hit.StartFrame)) << ','
          << Number("%.4f", time(hit, hit.EndFrame)) << ',' << hit.Segments << ',' << hit.Mismatches
          << ',' << Number("%.4f", hit.Score) << '\n';
    }
    return 0;
  }
  out << "query " << path << " frames " << first << "-" << last << ", " << this->Mode;
  for (std::size_t g = 0; g < result.Groups.size(); ++g)
  {
    out << (g ? ", " : "; ") << result.Groups[g] << " " << result.Statistics.QuerySegments[g]
        << " segments";
  }
  out << "\n"
      << result.Statistics.Candidates << " candidate hits, " << result.Hits.size() << " shown, "
      << Number("%.2f", result.Statistics.Milliseconds) << " ms\n";
  out << "rank  score   frames        seconds          segs  mm  document\n";
  for (std::size_t r = 0; r < result.Hits.size(); ++r)
  {
    const FrameHit& hit = result.Hits[r];
    char line[256];
    std::snprintf(line, sizeof(line), "%4zu  %.4f  %5d-%-6d  %7.3f-%-7.3f  %4d  %2d  ", r + 1,
      hit.Score, hit.StartFrame, hit.EndFrame, time(hit, hit.StartFrame), time(hit, hit.EndFrame),
      hit.Segments, hit.Mismatches);
    out << line << database.Documents[hit.Document].Path << '\n';
  }
  return 0;
}

} // namespace apps
} // namespace mocap
