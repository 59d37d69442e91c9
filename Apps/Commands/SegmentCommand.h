// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file SegmentCommand.h
 * @brief `mocap segment`: the adaptive segmentation of a motion (maximal runs of equal codes).
 */
#ifndef mocap_apps_SegmentCommand_h
#define mocap_apps_SegmentCommand_h

#include "Common/Command.h"
#include "Common/FeatureOptions.h"
#include "Common/MotionBatch.h"
#include "Common/MotionInput.h"

namespace mocap
{
namespace apps
{

class SegmentCommand : public Command
{
public:
  std::string Name() const override { return "segment"; }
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
  FeatureOptions Selection;
  MotionInput Input;
};

} // namespace apps
} // namespace mocap

#endif
