// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file TraceDtw.h
 * @brief DTW between two stretches of feature traces (FeatureTrace.h): the cost of two columns
 * is the mean absolute difference of their features' values (0 to 1), weighted per feature of
 * the first when weights are given (a motion template's reliable cells); steps (1,0), (0,1),
 * (1,1); the cost of the cheapest path divided by its length in steps.
 */
#ifndef mocap_TraceDtw_h
#define mocap_TraceDtw_h

#include <cstdint>
#include <utility>
#include <vector>

namespace mocap
{

/// A stretch of columns of a trace-like matrix: Columns x Features values, column-major.
struct TraceSpan
{
  const std::uint8_t* Bytes = nullptr; ///< 0-255 values, or
  const float* Values = nullptr;       ///< 0-1 values
  const float* Weights = nullptr;      ///< optional per-cell weights beside Values
  int Columns = 0;
  int Features = 0;
};

/// Working memory of TraceDtw, reused across calls.
struct TraceDtwBuffers
{
  std::vector<float> Left, Weights, WeightSums, Right, Costs, Previous, Current;
  std::vector<int> PreviousLength, CurrentLength;
};

/// DTW cost of a against b, 0 (alike) to 1. Features must agree; empty spans cost 1.
double TraceDtw(const TraceSpan& a, const TraceSpan& b, TraceDtwBuffers& buffers);

/// The cheapest warping path of TraceDtw: (column of a, column of b) pairs from (0, 0) to both
/// ends, for aligning examples; empty for empty spans.
std::vector<std::pair<int, int>> TracePath(const TraceSpan& a, const TraceSpan& b);

} // namespace mocap

#endif
