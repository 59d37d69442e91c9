// SPDX-License-Identifier: BSD-3-Clause
#include "Features/Primitives.h"

#include <cmath>

namespace mocap
{
namespace
{
// Reflects an out-of-range index into [0, size), including the edge sample: -1 -> 0, -2 -> 1,
// size -> size - 1. Repeats for windows longer than the sequence.
long Reflect(long index, long size)
{
  while (index < 0 || index >= size)
  {
    index = index < 0 ? -index - 1 : 2 * size - 1 - index;
  }
  return index;
}
}

int VelocityWindowFrames(double windowMs, double frameRate)
{
  const double frames = std::ceil(windowMs * frameRate / 1000.0 - 1e-9);
  return frames < 1 ? 1 : static_cast<int>(frames);
}

std::vector<Eigen::Vector3d> SmoothedVelocity(
  const std::vector<Eigen::Vector3d>& trajectory, double frameRate, double windowMs)
{
  const long size = static_cast<long>(trajectory.size());
  std::vector<Eigen::Vector3d> velocity(trajectory.size(), Eigen::Vector3d::Zero());
  if (size < 2)
  {
    return velocity;
  }
  const long w = VelocityWindowFrames(windowMs, frameRate);
  const long h = (w + 1) / 2;
  // Differences padded by w reflected samples on each side, then prefix sums, so every output is
  // one subtraction.
  const long padded = size + 2 * w;
  std::vector<Eigen::Vector3d> prefix(padded + 1);
  prefix[0].setZero();
  for (long k = 0; k < padded; ++k)
  {
    const long i = Reflect(k - w, size);
    const Eigen::Vector3d delta = i + 1 < size
      ? Eigen::Vector3d(trajectory[i + 1] - trajectory[i])
      : Eigen::Vector3d(trajectory[size - 1] - trajectory[size - 2]);
    prefix[k + 1] = prefix[k] + delta;
  }
  const double scale = frameRate / static_cast<double>(w);
  for (long t = 0; t < size; ++t)
  {
    const long first = t + 1 - h + w; // padded index of the window's first difference
    velocity[t] = (prefix[first + w] - prefix[first]) * scale;
  }
  return velocity;
}

void ApplyHysteresis(const std::vector<std::uint8_t>& strict,
  const std::vector<std::uint8_t>& lenient, std::vector<std::uint8_t>& out)
{
  out.resize(strict.size());
  std::uint8_t state = 0;
  for (std::size_t t = 0; t < strict.size(); ++t)
  {
    state = HysteresisStep(state, strict[t] != 0, lenient[t] != 0);
    out[t] = state;
  }
}

} // namespace mocap
