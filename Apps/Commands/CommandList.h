// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file CommandList.h
 * @brief Every `mocap` subcommand, in the order `mocap --help` lists them.
 */
#ifndef mocap_apps_CommandList_h
#define mocap_apps_CommandList_h

#include "Common/Command.h"

#include <memory>
#include <vector>

namespace mocap
{
namespace apps
{

std::vector<std::unique_ptr<Command>> MakeCommands();

} // namespace apps
} // namespace mocap

#endif
