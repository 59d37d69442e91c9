// SPDX-License-Identifier: BSD-3-Clause
#include "Commands/CommandList.h"

#include "Commands/BenchCommand.h"
#include "Commands/EvalCommand.h"
#include "Commands/ExportCommand.h"
#include "Commands/FeaturesCommand.h"
#include "Commands/GalleryCommand.h"
#include "Commands/IndexCommand.h"
#include "Commands/InfoCommand.h"
#include "Commands/PlotCommand.h"
#include "Commands/QueryCommand.h"
#include "Commands/SegmentCommand.h"
#include "Commands/TemplateCommand.h"
#include "Commands/ViewCommand.h"

namespace mocap
{
namespace apps
{

std::vector<std::unique_ptr<Command>> MakeCommands()
{
  std::vector<std::unique_ptr<Command>> commands;
  commands.push_back(std::make_unique<InfoCommand>());
  commands.push_back(std::make_unique<ExportCommand>());
  commands.push_back(std::make_unique<FeaturesCommand>());
  commands.push_back(std::make_unique<SegmentCommand>());
  commands.push_back(std::make_unique<PlotCommand>());
  commands.push_back(std::make_unique<PlotCommand>("render", "trajectories"));
  commands.push_back(std::make_unique<IndexCommand>());
  commands.push_back(std::make_unique<QueryCommand>());
  commands.push_back(std::make_unique<GalleryCommand>());
  commands.push_back(std::make_unique<ViewCommand>());
  commands.push_back(std::make_unique<TemplateCommand>());
  commands.push_back(std::make_unique<EvalCommand>());
  commands.push_back(std::make_unique<BenchCommand>());
  return commands;
}

} // namespace apps
} // namespace mocap
