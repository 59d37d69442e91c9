// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file QueryCommand.h
 * @brief `mocap query`: query by example against an index; ranked hits as a table, JSON or CSV.
 */
#ifndef mocap_apps_QueryCommand_h
#define mocap_apps_QueryCommand_h

#include "Common/Command.h"
#include "Common/MotionInput.h"
#include "Common/QueryArguments.h"
#include "Index/MotionDatabase.h"
#include "Query/MotionTemplate.h"
#include "Query/QueryByExample.h"

namespace mocap
{
namespace apps
{

class QueryCommand : public Command
{
public:
  QueryCommand() { this->Query.TakesMoreExamples = true; }
  std::string Name() const override { return "query"; }
  mocapCommandOverrides();
  void Validate(const po::variables_map& variables) override;

private:
  /// Writes the hits in the --format; `motionTemplate` when the query was by one.
  /// `rate` is the example's frame rate (0 for a template).
  void Report(const MotionDatabase& database, const std::string& path, int first, int last,
    double rate, const MotionTemplate* motionTemplate, const QueryResult& result,
    std::ostream& out) const;

  std::string IndexPath;
  std::string TemplatePath; ///< --template: query by a motion template instead of --example
  QueryArguments Query;
  std::string Format;
  MotionInput Input;
};

} // namespace apps
} // namespace mocap

#endif
