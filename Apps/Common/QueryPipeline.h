// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file QueryPipeline.h
 * @brief What `mocap gallery` and `mocap view` draw a query with: the example's reader (read as
 * indexed) and the core's hits (ExampleQuery.h, the route `mocap query` takes) as
 * vtkMocapQueryFilter's table, for the drawing filters.
 */
#ifndef mocap_apps_QueryPipeline_h
#define mocap_apps_QueryPipeline_h

#include "Common/ExampleQuery.h"

#include "vtkNew.h"

#include <iosfwd>
#include <string>
#include <vector>

class vtkAlgorithm;
class vtkMocapIndex;
class vtkMocapReader;
class vtkTable;

namespace mocap
{
namespace apps
{
struct QueryArguments;
struct MotionInput;

class QueryPipeline
{
public:
  /// Sets up the example's reader; nothing runs yet.
  QueryPipeline(const QueryArguments& query, const MotionInput& input, vtkMocapIndex* index);
  ~QueryPipeline();

  vtkNew<vtkMocapReader> Reader;
  /// The hits, once Run: vtkMocapQueryFilter's output table (FillHitTable).
  vtkNew<vtkTable> Hits;
  /// The example and the core's result, once Run.
  ExampleQuery Found;

  /// The algorithms whose errors the command reports: the reader.
  std::vector<vtkAlgorithm*> Watched() const;

  /// Runs the query through the core, fills Hits, writes them to --hits when given and warns on
  /// `err` of hits in recordings changed since `indexPath` was built; returns the hits found.
  /// Throws CommandError.
  long long Run(const MotionDatabase& database, const std::string& indexPath, std::ostream& err);
  /// What was matched on ("every feature" for all), and why (the choice's note).
  std::string MatchedText() const;

private:
  const QueryArguments& Arguments;
  const MotionInput& Input;
};

} // namespace apps
} // namespace mocap

#endif
