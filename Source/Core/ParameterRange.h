// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file ParameterRange.h
 * @brief The allowed range of a numeric parameter, declared once in the core and spelled as each
 * caller names it: its neutral key (`top`, the command line's option without its dashes) or the
 * VTK filters' property (`Top`), so the CLI, the filters and Python refuse the same values with
 * the same words.
 */
#ifndef mocap_ParameterRange_h
#define mocap_ParameterRange_h

#include "Core/Diagnostics.h"

#include <string>

namespace mocap
{

/// How a message names a parameter.
enum class ParameterSpelling
{
  Key,     ///< `top` (the command line says `--top`)
  Property ///< `Top`
};

struct ParameterRange
{
  const char* Key;
  const char* Property;
  double Low;
  double High;

  const char* Name(ParameterSpelling spelling) const
  {
    return spelling == ParameterSpelling::Key ? this->Key : this->Property;
  }
  /// True when `value` lies from Low to High (NaN never does); otherwise false with the error
  /// "<name>: expected <Low> to <High>, found <value>".
  bool Check(double value, ParameterSpelling spelling, Diagnostics& diagnostics) const;
};

/// A number as the range messages print it: integers in full, others as "%g" does.
std::string RangeNumber(double value);

} // namespace mocap

#endif
