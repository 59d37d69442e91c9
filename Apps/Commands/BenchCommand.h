// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file BenchCommand.h
 * @brief `mocap bench read`: read + forward-kinematics throughput beside two baselines measured
 * in the same run (a from_chars tokenizer pass over the same bytes, and Debian's `assimp info`).
 */
#ifndef mocap_apps_BenchCommand_h
#define mocap_apps_BenchCommand_h

#include "Common/Command.h"
#include "Common/MotionInput.h"

#include <vector>

namespace mocap
{
namespace apps
{

class BenchCommand : public Command
{
public:
  std::string Name() const override { return "bench"; }
  std::string Summary() const override;
  std::string Usage() const override;
  void AddOptions(
    po::options_description& options, po::positional_options_description& positional) override;
  void Validate(const po::variables_map& variables) override;
  int Execute(std::ostream& out, std::ostream& err) override;

private:
  std::string Stage;
  std::vector<std::string> Paths;
  int Repeat = 3;
  std::string Assimp;
  MotionInput Input;
};

} // namespace apps
} // namespace mocap

#endif
