// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file ReadParameters.h
 * @brief How a recording is read (LoadOptions) as user parameters, declared once
 * (ParameterTable.h): the skeleton of an AMC, the frame-rate override, a scene's character and
 * the role map. Every command that reads recordings declares its options from this table and
 * from InputLimitParameters(); vtkMocapReader's properties carry the same names and defaults.
 */
#ifndef mocap_ReadParameters_h
#define mocap_ReadParameters_h

#include "Core/ParameterTable.h"
#include "Readers/MotionLoader.h"

namespace mocap
{

/// The table of LoadOptions' user parameters, in the order --help lists them (the input limits,
/// LoadOptions::Limits, have InputLimitParameters()). The defaults are LoadOptions' own.
const ParameterTable<LoadOptions>& ReadParameters();

} // namespace mocap

#endif
