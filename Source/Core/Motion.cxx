// SPDX-License-Identifier: BSD-3-Clause
#include "Core/Motion.h"

#include <algorithm>
#include <limits>
#include <utility>

namespace mocap
{

std::array<double, 6> Motion::Bounds() const
{
  constexpr double inf = std::numeric_limits<double>::infinity();
  std::array<double, 6> bounds = { inf, -inf, inf, -inf, inf, -inf };
  for (std::size_t i = 0; i + 2 < this->Positions.size(); i += 3)
  {
    for (int axis = 0; axis < 3; ++axis)
    {
      const double value = this->Positions[i + axis];
      bounds[2 * axis] = std::min(bounds[2 * axis], value);
      bounds[2 * axis + 1] = std::max(bounds[2 * axis + 1], value);
    }
  }
  return bounds;
}

Motion MirroredMotion(const Motion& motion)
{
  Motion mirrored = motion;
  mirrored.ChannelValues.clear();
  for (std::size_t i = 0; i < mirrored.Positions.size(); i += 3)
  {
    mirrored.Positions[i] = -mirrored.Positions[i];
  }
  const std::pair<Role, Role> sides[] = { { Role::LHip, Role::RHip }, { Role::LKnee, Role::RKnee },
    { Role::LAnkle, Role::RAnkle }, { Role::LToes, Role::RToes },
    { Role::LClavicle, Role::RClavicle }, { Role::LShoulder, Role::RShoulder },
    { Role::LElbow, Role::RElbow }, { Role::LWrist, Role::RWrist },
    { Role::LFingers, Role::RFingers } };
  for (const auto& [left, right] : sides)
  {
    std::swap(
      mirrored.Skel.Roles[static_cast<int>(left)], mirrored.Skel.Roles[static_cast<int>(right)]);
  }
  return mirrored;
}

} // namespace mocap
