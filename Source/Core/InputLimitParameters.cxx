// SPDX-License-Identifier: BSD-3-Clause
#include "Core/InputLimitParameters.h"

#include <cstdint>

namespace mocap
{
namespace
{
namespace p = parameters;
using L = InputLimits;

// The file size is held in bytes and given in MiB.
Parameter<L> FileMiBParameter()
{
  Parameter<L> entry = p::Number<L>(ParameterKind::Integer, InputRanges::FileMiB, 0,
    "largest motion or skeleton file read, in MiB",
    [](L& limits) -> std::uint64_t& { return limits.MaximumFileBytes; });
  const auto setBytes = entry.Set;
  entry.Get = [](const L& limits)
  { return ParameterInteger(static_cast<long long>(limits.MaximumFileBytes >> 20)); };
  entry.Set = [setBytes](
                L& limits, const std::string& text, const std::string& name, Diagnostics& found)
  {
    if (!setBytes(limits, text, name, found))
    {
      return false;
    }
    limits.MaximumFileBytes <<= 20; // at most 2^20 MiB: 2^40 bytes
    return true;
  };
  return entry;
}

ParameterTable<L> MakeTable()
{
  const ParameterKind whole = ParameterKind::Integer;
  const ParameterKind real = ParameterKind::Real;
  return {
    FileMiBParameter(),
    p::Number<L>(whole, InputRanges::Joints, 0, "most joints a skeleton may have",
      [](L& o) -> int& { return o.MaximumJoints; }),
    p::Number<L>(whole, InputRanges::Depth, 0, "deepest BVH joint nesting",
      [](L& o) -> int& { return o.MaximumNestingDepth; }),
    p::Number<L>(whole, InputRanges::Frames, 0,
      "most frames a motion may have or a BVH header may declare",
      [](L& o) -> std::int64_t& { return o.MaximumFrames; }),
    p::Number<L>(whole, InputRanges::JointFrames, 0,
      "most joints times frames of one motion, each costs 24 bytes of positions",
      [](L& o) -> std::int64_t& { return o.MaximumJointFrames; }),
    p::Number<L>(whole, InputRanges::Expansion, 0,
      "most bytes of motion (positions, channel values) per byte of file, past the first 64 MiB",
      [](L& o) -> int& { return o.MaximumExpansion; }),
    p::Number<L>(real, InputRanges::FrameRate, 0,
      "highest frame rate in Hz a recording may have or the frame-rate override may set",
      [](L& o) -> double& { return o.MaximumFrameRate; }),
    p::Number<L>(real, InputRanges::SceneSeconds, 0,
      "longest a scene (FBX, glTF, Collada) may take to read before it is refused, in seconds",
      [](L& o) -> double& { return o.MaximumSceneSeconds; }),
  };
}
}

const ParameterTable<InputLimits>& InputLimitParameters()
{
  static const ParameterTable<InputLimits> table = MakeTable();
  return table;
}

bool CheckInputLimits(
  const InputLimits& limits, ParameterSpelling spelling, Diagnostics& diagnostics)
{
  return CheckParameters(InputLimitParameters(), limits, spelling, diagnostics);
}

} // namespace mocap
