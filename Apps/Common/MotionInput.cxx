// SPDX-License-Identifier: BSD-3-Clause
#include "Common/MotionInput.h"

#ifndef MOCAP_DEFAULT_DATA_DIR
#define MOCAP_DEFAULT_DATA_DIR ""
#endif

namespace mocap
{
namespace apps
{

std::string DefaultDataDirectory()
{
  return MOCAP_DEFAULT_DATA_DIR;
}

void MotionInput::AddOptions(po::options_description& options)
{
  options.add_options()("skeleton,s", po::value(&this->SkeletonPath),
    "ASF skeleton for AMC files [Default: the ASF found beside each AMC by subject prefix, e.g. "
    "HDM_bd.asf for HDM_bd_*.amc, 07-*.asf for 07_01*.amc]")("frame-rate,r",
    po::value(&this->FrameRate)->default_value(0.0),
    "frame rate override in Hz; 0 keeps the BVH Frame Time, or 120 Hz for AMC")("role-map",
    po::value(&this->RoleMapPath),
    "role-map file ('role joint_name' per line, '#' comments) replacing the built-in role "
    "conventions [Default: built-in: CMU/HDM05 ASF, CMU cgspeed BVH, Bandai Namco BVH]");
}

bool MotionInput::MakeLoadOptions(
  const std::string& path, LoadOptions& options, Diagnostics& diagnostics) const
{
  options = LoadOptions();
  options.Path = path;
  options.FrameRate = this->FrameRate;
  options.RoleMapPath = this->RoleMapPath;
  options.SkeletonPath = this->SkeletonPath;
  return ResolveSkeletonPath(options, diagnostics);
}

} // namespace apps
} // namespace mocap
