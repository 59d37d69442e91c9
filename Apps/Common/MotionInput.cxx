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
  // Input limits: corrupt headers and hostile files get an error naming the limit, never an
  // allocation the machine cannot make (Documentation/Readers.md, "Input limits").
  options.add_options()("max-file-mib",
    po::value(&this->MaximumFileMiB)->default_value(this->MaximumFileMiB),
    "largest motion or skeleton file read, in MiB")("max-joints",
    po::value(&this->Limits.MaximumJoints)->default_value(this->Limits.MaximumJoints),
    "most joints a skeleton may have")("max-depth",
    po::value(&this->Limits.MaximumNestingDepth)->default_value(this->Limits.MaximumNestingDepth),
    "deepest BVH joint nesting")("max-frames",
    po::value(&this->Limits.MaximumFrames)->default_value(this->Limits.MaximumFrames),
    "most frames a motion may have or a BVH header may declare")("max-joint-frames",
    po::value(&this->Limits.MaximumJointFrames)->default_value(this->Limits.MaximumJointFrames),
    "most joints times frames of one motion (each costs 24 bytes of positions)");
}

LoadOptions MotionInput::BaseLoadOptions() const
{
  LoadOptions options;
  options.FrameRate = this->FrameRate;
  options.RoleMapPath = this->RoleMapPath;
  options.SkeletonPath = this->SkeletonPath;
  options.Limits = this->Limits;
  options.Limits.MaximumFileBytes = this->MaximumFileMiB << 20;
  return options;
}

bool MotionInput::MakeLoadOptions(
  const std::string& path, LoadOptions& options, Diagnostics& diagnostics) const
{
  options = this->BaseLoadOptions();
  options.Path = path;
  return ResolveSkeletonPath(options, diagnostics);
}

} // namespace apps
} // namespace mocap
