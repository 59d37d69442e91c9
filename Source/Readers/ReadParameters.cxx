// SPDX-License-Identifier: BSD-3-Clause
#include "Readers/ReadParameters.h"

namespace mocap
{
namespace
{
namespace p = parameters;
using O = LoadOptions;

// 0 keeps the file's rate; any other value is a rate (its upper bound, the max-rate limit, is
// checked when the file is read).
Parameter<O> FrameRateParameter()
{
  Parameter<O> entry = p::Real<O>("frame-rate", "FrameRate", 'r',
    "frame rate override in Hz: 0 keeps the BVH Frame Time, or 120 Hz for AMC; any other rate "
    "lies from 1 to the max-rate limit",
    0, InputRanges::FrameRate.High, [](O& o) -> double& { return o.FrameRate; });
  const auto setRate = entry.Set;
  entry.Set = [setRate](O& options, const std::string& text, const std::string& name,
                Diagnostics& diagnostics)
  {
    if (!setRate(options, text, name, diagnostics))
    {
      return false;
    }
    if (options.FrameRate != 0 && options.FrameRate < InputLimits::MinimumFrameRate)
    {
      diagnostics.Expected(name, 0,
        "0 or a rate of " + RangeNumber(InputLimits::MinimumFrameRate) + " Hz or more",
        "'" + text + "'");
      return false;
    }
    return true;
  };
  return entry;
}

ParameterTable<O> MakeTable()
{
  return {
    p::Text<O>("skeleton", "SkeletonFileName", 's', "ASF skeleton for AMC files",
      "the ASF found beside each AMC by subject prefix, e.g. HDM_bd.asf for HDM_bd_*.amc, "
      "07-*.asf for 07_01*.amc",
      [](O& o) -> std::string& { return o.SkeletonPath; }),
    FrameRateParameter(),
    p::Number<O>(ParameterKind::Integer, InputRanges::SkeletonIndex, 0,
      "which character to read of a scene (FBX, glTF, Collada) that holds several, numbered from "
      "0 in the order the warning lists them",
      [](O& o) -> int& { return o.SkeletonIndex; }),
    p::Text<O>("role-map", "RoleMapFileName", 0,
      "role map applied over the automatic roles: 'role joint name' per line, '#' comments, "
      "[pattern] sections for some files (DataModel.md, \"Role maps\")",
      "none; roles are found on any humanoid rig, then a mocap.roles beside the files applies; "
      "an indexed file keeps the roles it was indexed with",
      [](O& o) -> std::string& { return o.RoleMapPath; }),
  };
}
}

const ParameterTable<LoadOptions>& ReadParameters()
{
  static const ParameterTable<LoadOptions> table = MakeTable();
  return table;
}

} // namespace mocap
