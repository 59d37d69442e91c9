// SPDX-License-Identifier: BSD-3-Clause
#include "Query/TraceDtw.h"

#include "Features/FeatureTrace.h"

#include <algorithm>
#include <cmath>
#include <limits>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace mocap
{
namespace
{
// Sum over a column of |a - b| on the cells `mask` keeps (all without a mask).
int ColumnDistance(
  const std::uint8_t* a, const std::uint8_t* mask, const std::uint8_t* b, int stride)
{
#if defined(__SSE2__)
  __m128i sum = _mm_setzero_si128();
  for (int k = 0; k < stride; k += 16)
  {
    __m128i x = _mm_loadu_si128(reinterpret_cast<const __m128i*>(a + k));
    __m128i y = _mm_loadu_si128(reinterpret_cast<const __m128i*>(b + k));
    if (mask)
    {
      const __m128i keep = _mm_loadu_si128(reinterpret_cast<const __m128i*>(mask + k));
      x = _mm_and_si128(x, keep);
      y = _mm_and_si128(y, keep);
    }
    sum = _mm_add_epi64(sum, _mm_sad_epu8(x, y));
  }
  return _mm_cvtsi128_si32(sum) + _mm_cvtsi128_si32(_mm_srli_si128(sum, 8));
#else
  int sum = 0;
  for (int k = 0; k < stride; ++k)
  {
    const int keep = mask ? mask[k] : 255;
    sum += std::abs((a[k] & keep) - (b[k] & keep));
  }
  return sum;
#endif
}

bool Comparable(const TraceSpan& a, const TraceSpan& b)
{
  return a.Columns > 0 && b.Columns > 0 && a.Features > 0 && a.Stride == b.Stride &&
    a.Stride % 16 == 0;
}

// Accumulated DTW of the cost columns (each `n` long, one per column of the second sequence),
// divided by the length of the cheapest path; of equally cheap steps the diagonal is taken.
template <typename ColumnOf>
double Accumulate(int n, int m, ColumnOf column, TraceDtwBuffers& buffers)
{
  constexpr float infinity = std::numeric_limits<float>::infinity();
  buffers.Previous.assign(n, infinity);
  buffers.Current.assign(n, infinity);
  buffers.PreviousLength.assign(n, 0);
  buffers.CurrentLength.assign(n, 0);
  // Wide enough that consecutive columns' bands overlap however steep the diagonal.
  const double slope = m > 1 ? double(n - 1) / (m - 1) : n;
  const int radius = std::max({ 2, static_cast<int>(std::ceil(TraceDtwBand * std::max(n, m))),
    static_cast<int>(std::ceil(slope)) + 1 });
  float* previous = buffers.Previous.data();
  float* current = buffers.Current.data();
  int* previousLength = buffers.PreviousLength.data();
  int* currentLength = buffers.CurrentLength.data();
  for (int j = 0; j < m; ++j)
  {
    const float* cost = column(j);
    const int centre = m > 1 ? static_cast<int>(std::lround(j * slope)) : 0;
    const int low = std::max(0, centre - radius), high = std::min(n - 1, centre + radius);
    // Bands only move down: the cells just outside this one are all the next column can read
    // besides it (older cells are behind its band).
    if (low > 0)
    {
      current[low - 1] = infinity;
    }
    if (high + 1 < n)
    {
      current[high + 1] = infinity;
    }
    int i = low;
    if (i == 0)
    {
      // The first row: from the left only (or the start).
      current[0] = (j == 0 ? 0.0f : previous[0]) + cost[0];
      currentLength[0] = (j == 0 ? 0 : previousLength[0]) + 1;
      i = 1;
    }
    for (; i <= high; ++i)
    {
      // Of equally cheap steps the diagonal, then the one from the left.
      float best = previous[i - 1];
      int length = previousLength[i - 1];
      if (previous[i] < best)
      {
        best = previous[i];
        length = previousLength[i];
      }
      if (current[i - 1] < best)
      {
        best = current[i - 1];
        length = currentLength[i - 1];
      }
      current[i] = best + cost[i];
      currentLength[i] = length + 1;
    }
    std::swap(previous, current);
    std::swap(previousLength, currentLength);
  }
  return previous[n - 1] / previousLength[n - 1];
}
}

void WeighColumns(const std::uint8_t* bytes, int columns, int stride, const TraceWeights& weights,
  std::uint8_t* out)
{
  const std::size_t total = static_cast<std::size_t>(columns) * stride;
#if defined(__SSE2__)
  const __m128i zero = _mm_setzero_si128();
  for (std::size_t k = 0; k < total; k += 16)
  {
    const std::size_t f = k % stride;
    const __m128i v = _mm_loadu_si128(reinterpret_cast<const __m128i*>(bytes + k));
    const __m128i low = _mm_mullo_epi16(_mm_unpacklo_epi8(v, zero),
      _mm_loadu_si128(reinterpret_cast<const __m128i*>(weights.data() + f)));
    const __m128i high = _mm_mullo_epi16(_mm_unpackhi_epi8(v, zero),
      _mm_loadu_si128(reinterpret_cast<const __m128i*>(weights.data() + f + 8)));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(out + k),
      _mm_packus_epi16(_mm_srli_epi16(low, 8), _mm_srli_epi16(high, 8)));
  }
#else
  for (std::size_t k = 0; k < total; ++k)
  {
    out[k] = static_cast<std::uint8_t>((bytes[k] * weights[k % stride]) >> 8);
  }
#endif
}

TraceColumnCosts::TraceColumnCosts(const TraceSpan& example, TraceWeights weights)
  : Example(example)
  , Weights(std::move(weights))
{
  this->Scales.resize(example.Columns);
  for (int i = 0; i < example.Columns; ++i)
  {
    // The weight of the column's reliable cells, in 1/256; a column with every cell masked
    // agrees with anything.
    const std::uint8_t* keep =
      example.Mask ? example.Mask + static_cast<std::size_t>(i) * example.Stride : nullptr;
    long reliable = 0;
    for (int f = 0; f < example.Features; ++f)
    {
      reliable += (keep ? keep[f] == 255 : 1) * (this->Weights.empty() ? 256 : this->Weights[f]);
    }
    this->Scales[i] = reliable > 0 ? 256.0f / (255.0f * reliable) : 0.0f;
  }
}

void TraceColumnCosts::SetDocument(const TraceSpan& document, int factor)
{
  this->Document = document;
  this->Factor = std::max(1, factor);
  const int columns = (document.Columns + this->Factor - 1) / this->Factor;
  this->Done.assign(columns, 0);
  this->Costs.resize(static_cast<std::size_t>(columns) * this->Example.Columns);
}

const float* TraceColumnCosts::Column(int column)
{
  float* costs = &this->Costs[static_cast<std::size_t>(column) * this->Example.Columns];
  if (this->Done[column])
  {
    return costs;
  }
  const int stride = this->Example.Stride;
  const std::uint8_t* bytes = nullptr;
  if (this->Factor > 1)
  {
    const int from = column * this->Factor;
    this->Coarse.resize(stride);
    MeanOfColumns(this->Document.Bytes, from, std::min(this->Document.Columns, from + this->Factor),
      stride, this->Coarse.data());
    bytes = this->Coarse.data();
  }
  else
  {
    bytes = this->Document.Bytes + static_cast<std::size_t>(column) * stride;
  }
  if (!this->Weights.empty())
  {
    this->Weighed.resize(stride);
    WeighColumns(bytes, 1, stride, this->Weights, this->Weighed.data());
    bytes = this->Weighed.data();
  }
  for (int i = 0; i < this->Example.Columns; ++i)
  {
    const std::size_t at = static_cast<std::size_t>(i) * stride;
    costs[i] = ColumnDistance(this->Example.Bytes + at,
                 this->Example.Mask ? this->Example.Mask + at : nullptr, bytes, stride) *
      this->Scales[i];
  }
  this->Done[column] = 1;
  return costs;
}

double TraceDtw(TraceColumnCosts& costs, int first, int last, TraceDtwBuffers& buffers)
{
  const int n = costs.ExampleColumns(), m = last - first + 1;
  if (n == 0 || m <= 0)
  {
    return 1.0;
  }
  return Accumulate(
    n, m, [&](int j) { return costs.Column(first + j); }, buffers);
}

double TraceDtw(const TraceSpan& a, const TraceSpan& b, const TraceWeights& weights)
{
  if (!Comparable(a, b))
  {
    return 1.0;
  }
  TraceColumnCosts costs(a, weights);
  costs.SetDocument(b);
  TraceDtwBuffers buffers;
  return TraceDtw(costs, 0, b.Columns - 1, buffers);
}

std::vector<std::pair<int, int>> TracePath(const TraceSpan& a, const TraceSpan& b)
{
  if (!Comparable(a, b))
  {
    return {};
  }
  const int n = a.Columns, m = b.Columns;
  TraceColumnCosts costs(a, {});
  costs.SetDocument(b);
  // The whole accumulated table, for the way back.
  std::vector<float> total(static_cast<std::size_t>(n) * m);
  const auto at = [m](int i, int j) { return static_cast<std::size_t>(i) * m + j; };
  constexpr float infinity = std::numeric_limits<float>::infinity();
  for (int j = 0; j < m; ++j)
  {
    const float* cost = costs.Column(j);
    for (int i = 0; i < n; ++i)
    {
      float best = i == 0 && j == 0 ? 0.0f : infinity;
      best = i > 0 && j > 0 ? std::min(best, total[at(i - 1, j - 1)]) : best;
      best = j > 0 ? std::min(best, total[at(i, j - 1)]) : best;
      best = i > 0 ? std::min(best, total[at(i - 1, j)]) : best;
      total[at(i, j)] = best + cost[i];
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
