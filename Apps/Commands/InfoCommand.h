// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file InfoCommand.h
 * @brief `mocap info`: what each motion file holds (skeleton, roles, frames, rate, bounds).
 */
#ifndef mocap_apps_InfoCommand_h
#define mocap_apps_InfoCommand_h

#include "Common/Command.h"
#include "Common/MotionInput.h"

#include <vector>

namespace mocap
{
namespace apps
{

class InfoCommand : public Command
{
public:
  std::string Name() const override { return "info"; }
  mocapCommandOverrides();
  void Validate(const po::variables_map&) override { this->Input.Validate(); }

private:
  std::vector<std::string> Paths;
  bool Json = false;
  bool RoleTable = false;
  MotionInput Input;
};

} // namespace apps
} // namespace mocap

#endif
