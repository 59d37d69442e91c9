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
  std::string IndexPath;
  QueryArguments Query;
  std::string Format;
  MotionInput Input;
};

} // namespace apps
} // namespace mocap

#endif
