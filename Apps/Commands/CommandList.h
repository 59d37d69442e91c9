// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file CommandList.h
 * @brief Every `mocap` subcommand, in the order `mocap --help` lists them: those that compute,
 * which `mocap` runs itself, and those that draw (DrawingCommands.cxx), which `mocap-draw` runs.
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

/// Every command, in order (`mocap-draw`, the tests).
std::vector<std::unique_ptr<Command>> MakeCommands();

/// The commands `mocap` runs itself, none of which links VTK, in order.
std::vector<std::unique_ptr<Command>> MakeComputingCommands();

/// The names of the commands that draw whatever they are given: `mocap` hands them to
/// `mocap-draw`.
const std::vector<std::string>& DrawingCommandNames();

} // namespace apps
} // namespace mocap

#endif
