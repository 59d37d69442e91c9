// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file MotionInput.h
 * @brief The options every command that reads motions shares: --skeleton, --frame-rate,
 * --role-map and the input limits (--max-*), declared once.
 */
#ifndef mocap_apps_MotionInput_h
#define mocap_apps_MotionInput_h

#include "Common/Command.h"
#include "Readers/MotionLoader.h"

#include <string>

namespace mocap
{
namespace apps
{

/// The shared real-data folder configured at build time (MOCAP_DATA_DIR); may not exist.
std::string DefaultDataDirectory();

struct MotionInput
{
  std::string SkeletonPath;
  double FrameRate = 0.0;
  std::string RoleMapPath;
  InputLimits Limits;
  std::uint64_t MaximumFileMiB = InputLimits().MaximumFileBytes >> 20;

  void AddOptions(po::options_description& options);
  /// Load options of these settings, without a path.
  LoadOptions BaseLoadOptions() const;
  /// Load options for one file. For an AMC without --skeleton the ASF is searched here, so the
  /// caller can tell "no skeleton" apart from a malformed file: returns false (with the error in
  /// `diagnostics`) when no skeleton was found.
  bool MakeLoadOptions(
    const std::string& path, LoadOptions& options, Diagnostics& diagnostics) const;
};

} // namespace apps
} // namespace mocap

#endif
