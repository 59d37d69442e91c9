// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file QueryCommand.h
 * @brief `mocap query`: query by example against an index; ranked hits as a table, JSON or CSV.
 */
#ifndef mocap_apps_QueryCommand_h
#define mocap_apps_QueryCommand_h

#include "Common/Command.h"
#include "Common/MotionInput.h"

namespace mocap
{
namespace apps
{

class QueryCommand : public Command
{
public:
  std::string Name() const override { return "query"; }
  std::string Summary() const override;
  std::string Usage() const override;
  void AddOptions(
    po::options_description& options, po::positional_options_description& positional) override;
  void Validate(const po::variables_map& variables) override;
  int Execute(std::ostream& out, std::ostream& err) override;

  /// Splits "FILE[:START-END]" (0-based, inclusive; END may be empty for the last frame).
  static void ParseExample(const std::string& text, std::string& path, int& first, int& last);

private:
  std::string IndexPath;
  std::string Example;
  std::string Features;
  std::string Mode;
  int Mismatches = 0;
  std::string FixedPositions;
  int Top = 20;
  std::string Format;
  MotionInput Input;
};

} // namespace apps
} // namespace mocap

#endif
