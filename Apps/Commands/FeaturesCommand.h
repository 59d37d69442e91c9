// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file FeaturesCommand.h
 * @brief `mocap features`: the boolean relational features of every frame, as CSV.
 */
#ifndef mocap_apps_FeaturesCommand_h
#define mocap_apps_FeaturesCommand_h

#include "Commands/FeatureCsvCommand.h"

namespace mocap
{
namespace apps
{

class FeaturesCommand : public FeatureCsvCommand
{
public:
  std::string Name() const override { return "features"; }
  mocapCommandOverrides();
  void Validate(const po::variables_map& variables) override;

private:
  bool List = false;
  bool Values = false;
};

} // namespace apps
} // namespace mocap

#endif
