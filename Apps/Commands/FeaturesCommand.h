// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file FeaturesCommand.h
 * @brief `mocap features`: the boolean relational features of every frame, as CSV.
 */
#ifndef mocap_apps_FeaturesCommand_h
#define mocap_apps_FeaturesCommand_h

#include "Common/Command.h"
#include "Common/FeatureOptions.h"
#include "Common/MotionBatch.h"
#include "Common/MotionInput.h"

namespace mocap
{
struct FeatureMatrix;
struct Motion;

namespace apps
{

class FeaturesCommand : public Command
{
public:
  std::string Name() const override { return "features"; }
  mocapCommandOverrides();
  void Validate(const po::variables_map& variables) override;
  std::vector<std::string> InputPaths() const override
  {
    return this->Input.With(ClipFiles(this->Paths)); // a clip FILE:START-END reads FILE
  }
  std::vector<NamedOutput> OutputPaths() const override { return { { "--csv", this->CsvPath } }; }

private:
  std::vector<std::string> Paths;
  std::string CsvPath;
  int Threads = 0;
  bool List = false;
  bool Values = false;
  FeatureOptions Selection;
  MotionInput Input;
};

} // namespace apps
} // namespace mocap

#endif
