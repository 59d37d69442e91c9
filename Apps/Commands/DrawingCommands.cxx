// SPDX-License-Identifier: BSD-3-Clause
// Every command, the drawing ones among those that compute in the order `mocap --help` lists
// them: what `mocap-draw` runs (CommandList.h).
#include "Commands/CommandList.h"

#include "Commands/GalleryCommand.h"
#include "Commands/PlotCommand.h"
#include "Commands/ViewCommand.h"

namespace mocap
{
namespace apps
{

std::vector<std::unique_ptr<Command>> MakeCommands()
{
  std::vector<std::unique_ptr<Command>> computing = MakeComputingCommands();
  std::vector<std::unique_ptr<Command>> commands;
  for (auto& command : computing)
  {
    const std::string name = command->Name();
    commands.push_back(std::move(command));
    if (name == "segment")
    {
      commands.push_back(std::make_unique<PlotCommand>());
      commands.push_back(std::make_unique<PlotCommand>("render", "trajectories"));
    }
    else if (name == "query")
    {
      commands.push_back(std::make_unique<GalleryCommand>());
      commands.push_back(std::make_unique<ViewCommand>());
    }
  }
  return commands;
}

} // namespace apps
} // namespace mocap
