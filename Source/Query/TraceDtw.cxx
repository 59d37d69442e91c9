// SPDX-License-Identifier: BSD-3-Clause
#include "Query/TraceDtw.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace mocap
{
namespace
{
// Column c of a span as 0-1 values into `out`.
void ColumnValues(const TraceSpan& span, int c, float* out)
{
  const std::size_t at = static_cast<std::size_t>(c) * span.Features;
  for (int f = 0; f < span.Features; ++f)
  {
    out[f] = span.Values ? span.Values[at + f] : span.Bytes[at + f] * (1.0f / 255.0f);
  }
}

// Every column pair's weighted mean absolute difference into buffers.Costs (n x m, row-major).
void LocalCosts(const TraceSpan& a, const TraceSpan& b, TraceDtwBuffers& buffers)
{
  const int n = a.Columns, m = b.Columns, features = a.Features;

  std::vector<float>& left = buffers.Left;
  std::vector<float>& weights = buffers.Weights;
  std::vector<float>& weightSums = buffers.WeightSums;
  std::vector<float>& right = buffers.Right;
  left.resize(static_cast<std::size_t>(n) * features);
  weights.assign(static_cast<std::size_t>(n) * features, 1.0f);
  weightSums.assign(n, static_cast<float>(features));
  right.resize(static_cast<std::size_t>(m) * features);
  for (int i = 0; i < n; ++i)
  {
    ColumnValues(a, i, &left[static_cast<std::size_t>(i) * features]);
    if (a.Weights)
    {
      float sum = 0;
      for (int f = 0; f < features; ++f)
      {
        weights[static_cast<std::size_t>(i) * features + f] =
          a.Weights[static_cast<std::size_t>(i) * features + f];
        sum += a.Weights[static_cast<std::size_t>(i) * features + f];
      }
      weightSums[i] = sum;
    }
  }
  for (int j = 0; j < m; ++j)
  {
    ColumnValues(b, j, &right[static_cast<std::size_t>(j) * features]);
  }
  std::vector<float>& costs = buffers.Costs;
  costs.resize(static_cast<std::size_t>(n) * m);
  for (int i = 0; i < n; ++i)
  {
    const float* x = &left[static_cast<std::size_t>(i) * features];
    const float* w = &weights[static_cast<std::size_t>(i) * features];
    const float norm = weightSums[i] > 0 ? 1.0f / weightSums[i] : 0.0f;
    for (int j = 0; j < m; ++j)
    {
      const float* y = &right[static_cast<std::size_t>(j) * features];
      float sum = 0;
      for (int f = 0; f < features; ++f)
      {
        sum += w[f] * std::fabs(x[f] - y[f]);
      }
      costs[static_cast<std::size_t>(i) * m + j] = sum * norm;
    }
  }
}
}

double TraceDtw(const TraceSpan& a, const TraceSpan& b, TraceDtwBuffers& buffers)
{
  const int n = a.Columns, m = b.Columns, features = a.Features;
  if (n == 0 || m == 0 || features == 0 || b.Features != features)
  {
    return 1.0;
  }
  LocalCosts(a, b, buffers);
  const std::vector<float>& costs = buffers.Costs;
  // Accumulated costs row by row, with the length of the path that reached each cell.
  constexpr float infinity = std::numeric_limits<float>::infinity();
  buffers.Previous.assign(m, infinity);
  buffers.Current.assign(m, infinity);
  buffers.PreviousLength.assign(m, 0);
  buffers.CurrentLength.assign(m, 0);
  for (int i = 0; i < n; ++i)
  {
    for (int j = 0; j < m; ++j)
    {
      const float local = costs[static_cast<std::size_t>(i) * m + j];
      if (i == 0 && j == 0)
      {
        buffers.Current[0] = local;
        buffers.CurrentLength[0] = 1;
        continue;
      }
      float best = infinity;
      int length = 0;
      const auto consider = [&](float cost, int steps)
      {
        if (cost < best)
        {
          best = cost;
          length = steps;
        }
      };
      if (i > 0 && j > 0)
      {
        consider(buffers.Previous[j - 1], buffers.PreviousLength[j - 1]);
      }
      if (i > 0)
      {
        consider(buffers.Previous[j], buffers.PreviousLength[j]);
      }
      if (j > 0)
      {
        consider(buffers.Current[j - 1], buffers.CurrentLength[j - 1]);
      }
      buffers.Current[j] = best + local;
      buffers.CurrentLength[j] = length + 1;
    }
    std::swap(buffers.Previous, buffers.Current);
    std::swap(buffers.PreviousLength, buffers.CurrentLength);
  }
  return buffers.Previous[m - 1] / buffers.PreviousLength[m - 1];
}

std::vector<std::pair<int, int>> TracePath(const TraceSpan& a, const TraceSpan& b)
{
  const int n = a.Columns, m = b.Columns;
  if (n == 0 || m == 0 || a.Features == 0 || b.Features != a.Features)
  {
    return {};
  }
  TraceDtwBuffers buffers;
  LocalCosts(a, b, buffers);
  // The whole accumulated table, for the way back.
  std::vector<float> total(static_cast<std::size_t>(n) * m);
  const auto at = [m](int i, int j) { return static_cast<std::size_t>(i) * m + j; };
  constexpr float infinity = std::numeric_limits<float>::infinity();
  for (int i = 0; i < n; ++i)
  {
    for (int j = 0; j < m; ++j)
    {
      float best = i == 0 && j == 0 ? 0.0f : infinity;
      best = i > 0 && j > 0 ? std::min(best, total[at(i - 1, j - 1)]) : best;
      best = i > 0 ? std::min(best, total[at(i - 1, j)]) : best;
      best = j > 0 ? std::min(best, total[at(i, j - 1)]) : best;
      total[at(i, j)] = best + buffers.Costs[at(i, j)];
    }
  }
  std::vector<std::pair<int, int>> path{ { n - 1, m - 1 } };
  int i = n - 1, j = m - 1;
  while (i > 0 || j > 0)
  {
    // The diagonal first among equally cheap predecessors.
    if (i > 0 && j > 0 && total[at(i - 1, j - 1)] <= total[at(i - 1, j)] &&
      total[at(i - 1, j - 1)] <= total[at(i, j - 1)])
    {
      --i;
      --j;
    }
    else if (i > 0 && (j == 0 || total[at(i - 1, j)] <= total[at(i, j - 1)]))
    {
      --i;
    }
    else
    {
      --j;
    }
    path.emplace_back(i, j);
  }
  std::reverse(path.begin(), path.end());
  return path;
}

} // namespace mocap
