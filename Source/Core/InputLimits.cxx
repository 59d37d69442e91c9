// SPDX-License-Identifier: BSD-3-Clause
#include "Core/InputLimits.h"

namespace mocap
{

std::string InputLimits::Describe(std::int64_t limit, const std::string& what, const char* option)
{
  return "at most " + std::to_string(limit) + " " + what + " (raise with " + option + ")";
}

std::string InputLimits::CheckFrames(std::int64_t frames, int joints) const
{
  if (frames > this->MaximumFrames)
  {
    return Describe(this->MaximumFrames, "frames", "--max-frames");
  }
  if (frames * joints > this->MaximumJointFrames)
  {
    return Describe(this->MaximumJointFrames,
      "joint-frames (" + std::to_string(joints) + " joints times the frames)",
      "--max-joint-frames");
  }
  return std::string();
}

} // namespace mocap
