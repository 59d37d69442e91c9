// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file AmcReader.h
 * @brief Acclaim motion (AMC) parser over a skeleton read from ASF.
 *
 * Tolerates `:FULLY-SPECIFIED`, `:DEGREES`/`:RADIANS`, bones in any order, bones absent from a
 * frame (they take their rest pose), CRLF or mixed line endings and non-UTF-8 comment bytes.
 * Frame numbers must count up by one. AMC carries no frame rate.
 */
#ifndef mocap_AmcReader_h
#define mocap_AmcReader_h

#include "Core/Diagnostics.h"
#include "Core/InputLimits.h"
#include "Core/Motion.h"

#include <string>
#include <string_view>

namespace mocap
{

/// AMC files carry no rate; HDM05 and CMU record at 120 Hz.
constexpr double DefaultAmcFrameRate = 120.0;

/// Parses AMC text into motion.ChannelValues and computes positions. `motion.Skel` must hold the
/// ASF skeleton; `frameRate` <= 0 means DefaultAmcFrameRate.
bool ParseAmcString(std::string_view text, std::string_view path, Motion& motion,
  Diagnostics& diagnostics, double frameRate = 0.0, const InputLimits& limits = InputLimits());
bool ReadAmcFile(const std::string& path, Motion& motion, Diagnostics& diagnostics,
  double frameRate = 0.0, const InputLimits& limits = InputLimits());

} // namespace mocap

#endif
