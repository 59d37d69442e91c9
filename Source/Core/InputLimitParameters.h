// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file InputLimitParameters.h
 * @brief The input limits (InputLimits.h) as user parameters, declared once (ParameterTable.h):
 * every command that reads recordings declares its `--max-*` options from this table and
 * vtkMocapReader prints and checks its `Maximum*` properties over it, so a default, a range or a
 * meaning is written here alone.
 */
#ifndef mocap_InputLimitParameters_h
#define mocap_InputLimitParameters_h

#include "Core/InputLimits.h"
#include "Core/ParameterTable.h"

namespace mocap
{

/// The limits, in the order --help lists them; keys and properties are InputRanges' (the file
/// size in MiB). The defaults are InputLimits' own.
const ParameterTable<InputLimits>& InputLimitParameters();

/// True when every limit lies in its range (the table's); otherwise false with the first that
/// does not, named as `spelling` says.
bool CheckInputLimits(
  const InputLimits& limits, ParameterSpelling spelling, Diagnostics& diagnostics);

} // namespace mocap

#endif
