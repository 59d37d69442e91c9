// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file IndexCommand.h
 * @brief `mocap index`: builds or extends a persistent inverted-list index of motion files.
 */
#ifndef mocap_apps_IndexCommand_h
#define mocap_apps_IndexCommand_h

#include "Common/Command.h"
#include "Common/MotionInput.h"

#include <vector>

namespace mocap
{
namespace apps
{

class IndexCommand : public Command
{
public:
  std::string Name() const override { return "index"; }
  mocapCommandOverrides();
  void Validate(const po::variables_map& variables) override;

private:
  std::vector<std::string> Paths;
  std::string OutputPath;
  std::string Set;
  std::string Groups;
  std::string Quirks;
  bool Append = false;
  bool Quiet = false;
  int Threads = 0;
  MotionInput Input;
};

} // namespace apps
} // namespace mocap

#endif
