// SPDX-License-Identifier: BSD-3-Clause
#include "Core/ParameterRange.h"

#include <cmath>
#include <cstdio>

namespace mocap
{

std::string RangeNumber(double value)
{
  char buffer[40];
  if (std::isfinite(value) && value == std::floor(value) && std::abs(value) < 1e15)
  {
    std::snprintf(buffer, sizeof(buffer), "%.0f", value);
  }
  else
  {
    std::snprintf(buffer, sizeof(buffer), "%g", value);
  }
  return buffer;
}

bool ParameterRange::Check(double value, ParameterSpelling spelling, Diagnostics& diagnostics) const
{
  if (value >= this->Low && value <= this->High)
  {
    return true;
  }
  diagnostics.Expected(this->Name(spelling), 0,
    RangeNumber(this->Low) + " to " + RangeNumber(this->High), RangeNumber(value));
  return false;
}

} // namespace mocap
