// SPDX-License-Identifier: BSD-3-Clause
#include "Features/Primitives.h"

#include "Core/VectorClones.h"

#include <algorithm>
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

mocap_VectorClones void SmoothedVelocity(
  const double* trajectory, long size, double frameRate, double windowMs, double* velocity)
{
  if (size < 2)
  {
    std::fill(velocity, velocity + std::max(size, 0L), 0.0);
    return;
  }
  const long w = VelocityWindowFrames(windowMs, frameRate);
  const long h = (w + 1) / 2;
  // Differences padded by w reflected samples on each side, then prefix sums, so every output is
  // one subtraction.
  const long padded = size + 2 * w;
  std::vector<double> prefix(padded + 1);
  prefix[0] = 0;
  const auto difference = [&](long k)
  {
    const long i = Reflect(k - w, size);
    return i + 1 < size ? trajectory[i + 1] - trajectory[i]
                        : trajectory[size - 1] - trajectory[size - 2];
  };
  // Inside the recording (padded indices w .. w + size - 2) no index needs reflecting.
  const long inside = w + size - 1;
  for (long k = 0; k < w; ++k)
  {
    prefix[k + 1] = prefix[k] + difference(k);
  }
  for (long k = w; k < inside; ++k)
  {
    prefix[k + 1] = prefix[k] + (trajectory[k - w + 1] - trajectory[k - w]);
  }
  for (long k = inside; k < padded; ++k)
  {
    prefix[k + 1] = prefix[k] + difference(k);
  }
  const double scale = frameRate / static_cast<double>(w);
  for (long t = 0; t < size; ++t)
  {
    const long first = t + 1 - h + w; // padded index of the window's first difference
    velocity[t] = (prefix[first + w] - prefix[first]) * scale;
  }
}

std::vector<Eigen::Vector3d> SmoothedVelocity(
  const std::vector<Eigen::Vector3d>& trajectory, double frameRate, double windowMs)
{
  const long size = static_cast<long>(trajectory.size());
  std::vector<double> coordinate(trajectory.size()), velocity(trajectory.size());
  std::vector<Eigen::Vector3d> result(trajectory.size());
  for (int axis = 0; axis < 3; ++axis)
  {
    for (long t = 0; t < size; ++t)
    {
      coordinate[t] = trajectory[t][axis];
    }
    SmoothedVelocity(coordinate.data(), size, frameRate, windowMs, velocity.data());
    for (long t = 0; t < size; ++t)
    {
      result[t][axis] = velocity[t];
    }
  }
  return result;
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
