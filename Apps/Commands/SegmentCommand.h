// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file SegmentCommand.h
 * @brief `mocap segment`: the adaptive segmentation of a motion (maximal runs of equal codes).
 */
#ifndef mocap_apps_SegmentCommand_h
#define mocap_apps_SegmentCommand_h

#include "Commands/FeatureCsvCommand.h"

namespace mocap
{
namespace apps
{

class SegmentCommand : public FeatureCsvCommand
{
public:
  std::string Name() const override { return "segment"; }
  mocapCommandOverrides();
  void Validate(const po::variables_map& variables) override;
};

} // namespace apps
} // namespace mocap

#endif
