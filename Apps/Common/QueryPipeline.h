// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file QueryPipeline.h
 * @brief The VTK query pipeline of a command's query arguments: the example's reader (read as
 * indexed), the --also examples' and vtkMocapQueryFilter, as `mocap gallery` and `mocap view`
 * run it.
 */
#ifndef mocap_apps_QueryPipeline_h
#define mocap_apps_QueryPipeline_h

#include "vtkNew.h"
#include "vtkSmartPointer.h"

#include <iosfwd>
#include <string>
#include <vector>

class vtkAlgorithm;
class vtkMocapIndex;
class vtkMocapQueryFilter;
class vtkMocapReader;

namespace mocap
{
class MotionDatabase;

namespace apps
{
struct QueryArguments;
struct MotionInput;

class QueryPipeline
{
public:
  /// Sets up the readers and the query filter (nothing runs but what a cut in seconds needs:
  /// the recording's rate); throws CommandError on a bad cut.
  QueryPipeline(
    const QueryArguments& query, const MotionInput& input, vtkMocapIndex* index, std::ostream& err);
  ~QueryPipeline();

  vtkNew<vtkMocapReader> Reader;
  vtkNew<vtkMocapQueryFilter> Query;
  std::vector<vtkSmartPointer<vtkMocapReader>> MoreReaders;
  /// The example's frames, inclusive (-1: the last).
  int First = 0;
  int Last = -1;

  /// The algorithms whose errors the command reports: the readers and the query.
  std::vector<vtkAlgorithm*> Watched() const;

  /// Runs the query (errors as UpdatePipeline throws them) and warns on `err` of hits in
  /// recordings changed since `indexPath` was built; returns the hits found.
  long long Run(const MotionDatabase& database, const std::string& indexPath, std::ostream& err);
};

} // namespace apps
} // namespace mocap

#endif
