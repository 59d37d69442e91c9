// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file ExampleQuery.h
 * @brief The one route of a query by example on the command line: `mocap query`, `gallery` and
 * `view` read the example and the --also examples (an indexed recording as it was indexed) and
 * call the core's RunQuery; the drawing commands hand its hits to the drawing filters.
 */
#ifndef mocap_apps_ExampleQuery_h
#define mocap_apps_ExampleQuery_h

#include "Query/QueryByExample.h"

#include <iosfwd>
#include <string>
#include <vector>

namespace mocap
{
class MotionDatabase;

namespace apps
{
struct MotionInput;
struct QueryArguments;

/// A query's example, its frames as resolved, and what the core found.
struct ExampleQuery
{
  std::string Path;
  int First = 0;
  int Last = 0; ///< inclusive, resolved
  double Rate = 0;
  QueryResult Result;
};

/// Reads the examples as `input` says and runs the query of `arguments` on `database`, more
/// mismatches than the example can spend refused (a query by hand); warnings go to `err`.
/// Throws CommandError.
ExampleQuery RunExampleQuery(const MotionDatabase& database, const QueryArguments& arguments,
  const MotionInput& input, std::ostream& err);

/// The hits as `mocap query --format csv` writes them: a header, then rank, document,
/// start_frame, end_frame, start_time, end_time, segments, mismatches, score, relevance.
void WriteHitsCsv(
  const MotionDatabase& database, const std::vector<FrameHit>& hits, std::ostream& out);

} // namespace apps
} // namespace mocap

#endif
