// SPDX-License-Identifier: BSD-3-Clause
#include "Core/Motion.h"

#include <algorithm>
#include <limits>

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

} // namespace mocap
