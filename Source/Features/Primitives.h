// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file Primitives.h
 * @brief Temporal primitives of the relational features: the velocity estimator of the authors'
 * toolbox and the hysteresis that switches a feature on past one threshold and off past another.
 */
#ifndef mocap_Primitives_h
#define mocap_Primitives_h

#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace mocap
{

/// Window length in frames for a smoothing window of `windowMs` at `frameRate`:
/// max(1, ceil(windowMs * frameRate / 1000)). A window of 0 ms is a plain forward difference.
int VelocityWindowFrames(double windowMs, double frameRate);

/// Smoothed velocity per second of a trajectory, exactly as the toolbox estimates it: forward
/// differences (the last duplicated), averaged over w = VelocityWindowFrames samples aligned
/// t+1-h .. t+w-h with h = ceil(w/2), borders reflected including the edge sample, times the
/// frame rate. Trajectories of fewer than two frames have zero velocity.
std::vector<Eigen::Vector3d> SmoothedVelocity(
  const std::vector<Eigen::Vector3d>& trajectory, double frameRate, double windowMs);
/// The same for `count` coordinates of a trajectory at once (the feature loops work on a column
/// per coordinate), `size` values each, into velocities[k].
void SmoothedVelocity(const double* const* trajectories, int count, long size, double frameRate,
  double windowMs, double* const* velocities);

/// One step of the hysteresis machine: on where the strict test holds, off where the lenient
/// one fails, otherwise unchanged.
inline std::uint8_t HysteresisStep(std::uint8_t state, bool strict, bool lenient)
{
  return strict ? 1 : (lenient ? state : 0);
}

/// Hysteresis over a strict track (switch on) and a lenient track (stay on), state 0 initially.
void ApplyHysteresis(const std::vector<std::uint8_t>& strict,
  const std::vector<std::uint8_t>& lenient, std::vector<std::uint8_t>& out);

} // namespace mocap

#endif
