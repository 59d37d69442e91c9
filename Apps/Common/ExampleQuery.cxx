// SPDX-License-Identifier: BSD-3-Clause
#include "Common/ExampleQuery.h"

#include "Common/Csv.h"
#include "Common/Json.h"
#include "Common/MotionInput.h"
#include "Common/QueryArguments.h"
#include "Core/Motion.h"
#include "Index/MotionDatabase.h"
#include "Readers/MotionLoader.h"

#include <ostream>

namespace mocap
{
namespace apps
{
namespace
{
// Reads the recording of `cut` as `input` says (as indexed, when it is) and resolves its frames.
void ReadExample(const MotionDatabase& database, const MotionInput& input, const ExampleCut& cut,
  Motion& motion, int& first, int& last, std::ostream& err)
{
  Diagnostics diagnostics;
  LoadOptions load;
  if (!input.MakeLoadOptions(cut.Path, load, diagnostics, &database) ||
    !LoadMotion(load, motion, diagnostics))
  {
    throw CommandError(diagnostics.FirstError());
  }
  PrintWarnings(diagnostics, err);
  cut.Frames(motion.FrameRate, first, last);
}
}

ExampleQuery RunExampleQuery(const MotionDatabase& database, const QueryArguments& arguments,
  const MotionInput& input, std::ostream& err)
{
  ExampleQuery run;
  const ExampleCut cut = arguments.ExampleClip();
  run.Path = cut.Path;
  Motion example;
  ReadExample(database, input, cut, example, run.First, run.Last, err);
  run.Rate = example.FrameRate;
  QueryOptions options = arguments.ToQueryOptions();
  options.RefuseExcessMismatches = true;
  std::vector<Motion> more(arguments.MoreExamples.size());
  for (std::size_t e = 0; e < more.size(); ++e)
  {
    int moreFirst = 0, moreLast = -1;
    ReadExample(database, input, QueryArguments::Clip(arguments.MoreExamples[e], "--also"), more[e],
      moreFirst, moreLast, err);
    options.MoreExamples.push_back({ &more[e], moreFirst, moreLast });
  }
  Diagnostics diagnostics;
  if (!RunQuery(database, example, run.First, run.Last, options, run.Result, diagnostics))
  {
    throw CommandError(diagnostics.FirstError());
  }
  if (run.Last < 0)
  {
    run.Last = example.FrameCount - 1;
  }
  return run;
}

void WriteHitsCsv(
  const MotionDatabase& database, const std::vector<FrameHit>& hits, std::ostream& out)
{
  out << "rank,document,start_frame,end_frame,start_time,end_time,segments,mismatches,score,"
         "relevance\n";
  for (std::size_t r = 0; r < hits.size(); ++r)
  {
    const FrameHit& hit = hits[r];
    const double rate = database.Documents[hit.Document].FrameRate;
    out << r + 1 << ',' << CsvField(database.Documents[hit.Document].Path) << ',' << hit.StartFrame
        << ',' << hit.EndFrame << ',' << FormatNumber("%.4f", hit.StartFrame / rate) << ','
        << FormatNumber("%.4f", hit.EndFrame / rate) << ',' << hit.Segments << ',' << hit.Mismatches
        << ',' << FormatNumber("%.4f", hit.Score) << ',' << FormatNumber("%.3f", hit.Relevance)
        << '\n';
  }
}

} // namespace apps
} // namespace mocap
