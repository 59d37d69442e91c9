// SPDX-License-Identifier: BSD-3-Clause
#include "Commands/CommandList.h"

#include "Commands/BenchCommand.h"
#include "Commands/EvalCommand.h"
#include "Commands/ExportCommand.h"
#include "Commands/FeaturesCommand.h"
#include "Commands/IndexCommand.h"
#include "Commands/InfoCommand.h"
#include "Commands/QueryCommand.h"
#include "Commands/SegmentCommand.h"
#include "Commands/TemplateCommand.h"

namespace mocap
{
namespace apps
{

std::vector<std::unique_ptr<Command>> MakeComputingCommands()
{
  std::vector<std::unique_ptr<Command>> commands;
  commands.push_back(std::make_unique<InfoCommand>());
  commands.push_back(std::make_unique<ExportCommand>());
  commands.push_back(std::make_unique<FeaturesCommand>());
  commands.push_back(std::make_unique<SegmentCommand>());
  commands.push_back(std::make_unique<IndexCommand>());
  commands.push_back(std::make_unique<QueryCommand>());
  commands.push_back(std::make_unique<TemplateCommand>());
  commands.push_back(std::make_unique<EvalCommand>());
  commands.push_back(std::make_unique<BenchCommand>());
  return commands;
}

const std::vector<std::string>& DrawingCommandNames()
{
  static const std::vector<std::string> names = { "plot", "render", "gallery", "view" };
  return names;
}

} // namespace apps
} // namespace mocap
