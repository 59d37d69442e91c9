// SPDX-License-Identifier: BSD-3-Clause
#include "Core/InputLimits.h"

#include <cmath>
#include <cstdio>

namespace mocap
{

std::string InputLimits::NameOf(const ParameterRange& range) const
{
  return this->Naming == ParameterSpelling::Property ? std::string(range.Property)
                                                     : this->KeyPrefix + range.Key;
}

std::string InputLimits::Describe(
  std::int64_t limit, const std::string& what, const std::string& name)
{
  return "at most " + std::to_string(limit) + " " + what + " (raise with " + name + ")";
}

std::string InputLimits::CheckFrames(
  std::int64_t frames, int joints, std::int64_t frameBytes, std::uint64_t fileBytes) const
{
  if (frames > this->MaximumFrames)
  {
    return this->Describe(this->MaximumFrames, "frames", InputRanges::Frames);
  }
  if (frames * joints > this->MaximumJointFrames)
  {
    return this->Describe(this->MaximumJointFrames,
      "joint-frames (" + std::to_string(joints) + " joints times the frames)",
      InputRanges::JointFrames);
  }
  // Compared in long double: frames * frameBytes stays far below its range.
  if (fileBytes > 0 &&
    static_cast<long double>(frames) * frameBytes >
      static_cast<long double>(this->MaximumExpansion) * fileBytes + this->ExpansionAllowance)
  {
    return this->Describe(this->MaximumExpansion,
      "bytes of motion per byte of a " + std::to_string(fileBytes) + "-byte file, past the first " +
        std::to_string(this->ExpansionAllowance >> 20) + " MiB (" + std::to_string(frameBytes) +
        " bytes a frame)",
      InputRanges::Expansion);
  }
  return std::string();
}

std::string InputLimits::CheckFrameRate(double rate, const std::string& what) const
{
  if (std::isfinite(rate) && rate >= MinimumFrameRate && rate <= this->MaximumFrameRate)
  {
    return std::string();
  }
  char range[96];
  std::snprintf(
    range, sizeof(range), "%g to %g frames per second", MinimumFrameRate, this->MaximumFrameRate);
  return what + " giving " + range + " (raise the upper bound with " +
    this->NameOf(InputRanges::FrameRate) + ")";
}

} // namespace mocap
