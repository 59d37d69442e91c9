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

// SmoothedVelocity of Count coordinates, their prefix sums interleaved: each addition waits
// only for its own coordinate's last one, so the coordinates' sums run side by side.
template <int Count>
void SmoothedVelocities(const double* const* trajectories, long size, double frameRate,
  double windowMs, double* const* velocities)
{
  const long w = VelocityWindowFrames(windowMs, frameRate);
  const long h = (w + 1) / 2;
  // Differences padded by w reflected samples on each side, then prefix sums, so every output is
  // one subtraction.
  const long padded = size + 2 * w;
  std::vector<double> prefix((padded + 1) * Count, 0.0);
  double* sums = prefix.data();
  const auto border = [&](long k)
  {
    const long i = Reflect(k - w, size);
    for (int c = 0; c < Count; ++c)
    {
      const double* x = trajectories[c];
      sums[(k + 1) * Count + c] =
        sums[k * Count + c] + (i + 1 < size ? x[i + 1] - x[i] : x[size - 1] - x[size - 2]);
    }
  };
  // Inside the recording (padded indices w .. w + size - 2) no index needs reflecting.
  const long inside = w + size - 1;
  for (long k = 0; k < w; ++k)
  {
    border(k);
  }
  for (long k = w; k < inside; ++k)
  {
    for (int c = 0; c < Count; ++c)
    {
      const double* x = trajectories[c];
      sums[(k + 1) * Count + c] = sums[k * Count + c] + (x[k - w + 1] - x[k - w]);
    }
  }
  for (long k = inside; k < padded; ++k)
  {
    border(k);
  }
  const double scale = frameRate / static_cast<double>(w);
  for (int c = 0; c < Count; ++c)
  {
    double* velocity = velocities[c];
    for (long t = 0; t < size; ++t)
    {
      const long first = t + 1 - h + w; // padded index of the window's first difference
      velocity[t] = (sums[(first + w) * Count + c] - sums[first * Count + c]) * scale;
    }
  }
}
}

int VelocityWindowFrames(double windowMs, double frameRate)
{
  const double frames = std::ceil(windowMs * frameRate / 1000.0 - 1e-9);
  return frames < 1 ? 1 : static_cast<int>(frames);
}

mocap_VectorClones void SmoothedVelocity(const double* const* trajectories, int count, long size,
  double frameRate, double windowMs, double* const* velocities)
{
  if (size < 2)
  {
    for (int c = 0; c < count; ++c)
    {
      std::fill(velocities[c], velocities[c] + std::max(size, 0L), 0.0);
    }
    return;
  }
  // Three at once (a point's coordinates), the rest one by one.
  int c = 0;
  for (; c + 3 <= count; c += 3)
  {
    SmoothedVelocities<3>(trajectories + c, size, frameRate, windowMs, velocities + c);
  }
  for (; c < count; ++c)
  {
    SmoothedVelocities<1>(trajectories + c, size, frameRate, windowMs, velocities + c);
  }
}

std::vector<Eigen::Vector3d> SmoothedVelocity(
  const std::vector<Eigen::Vector3d>& trajectory, double frameRate, double windowMs)
{
  const long size = static_cast<long>(trajectory.size());
  std::vector<double> coordinates(3 * trajectory.size()), velocity(3 * trajectory.size());
  for (long t = 0; t < size; ++t)
  {
    for (int axis = 0; axis < 3; ++axis)
    {
      coordinates[axis * size + t] = trajectory[t][axis];
    }
  }
  const double* from[3] = { coordinates.data(), coordinates.data() + size,
    coordinates.data() + 2 * size };
  double* to[3] = { velocity.data(), velocity.data() + size, velocity.data() + 2 * size };
  SmoothedVelocity(from, 3, size, frameRate, windowMs, to);
  std::vector<Eigen::Vector3d> result(trajectory.size());
  for (long t = 0; t < size; ++t)
  {
    result[t] = { to[0][t], to[1][t], to[2][t] };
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
