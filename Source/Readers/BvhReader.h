// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file BvhReader.h
 * @brief Biovision hierarchy (BVH) parser with forward kinematics.
 *
 * Tolerates any channel order per joint (the rotation order is the order of the rotation
 * channels), position channels on non-root joints (they replace the OFFSET, as Bandai Namco's
 * files need), CRLF, tabs, and a row count that differs from `Frames:` (every row present is read
 * and a warning names both counts). End Sites become joints named `<Parent>_Nub`.
 */
#ifndef mocap_BvhReader_h
#define mocap_BvhReader_h

#include "Core/Diagnostics.h"
#include "Core/InputLimits.h"
#include "Core/Motion.h"

#include <string>
#include <string_view>

namespace mocap
{

/// Parses BVH text into a motion. `frameRate` > 0 overrides the file's `Frame Time`.
bool ParseBvhString(std::string_view text, std::string_view path, Motion& motion,
  Diagnostics& diagnostics, double frameRate = 0.0, const InputLimits& limits = InputLimits());
bool ReadBvhFile(const std::string& path, Motion& motion, Diagnostics& diagnostics,
  double frameRate = 0.0, const InputLimits& limits = InputLimits());

/// 1 / frameTime, snapped to the nearest integer rate when within 0.05 % of it: BVH writers
/// round the frame time (0.0083333 s), and an unsnapped 120.0005 Hz would shift velocity windows.
double FrameRateFromFrameTime(double frameTime);

} // namespace mocap

#endif
