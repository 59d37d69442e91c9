// SPDX-License-Identifier: BSD-3-Clause
#include "Query/TraceDtw.h"

#include "Features/FeatureTrace.h"

#include <algorithm>
#include <cmath>
#include <limits>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif
#if defined(__x86_64__) && defined(__GNUC__)
#include <immintrin.h>
#endif

namespace mocap
{
namespace
{
#if defined(__SSE2__)
// The sum of the two 64-bit halves of psadbw sums.
int HalvesSum(__m128i sum)
{
  return _mm_cvtsi128_si32(sum) + _mm_cvtsi128_si32(_mm_srli_si128(sum, 8));
}
#endif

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
  return HalvesSum(sum);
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

// Column costs are distances times a per-column scale in fixed point of this many bits.
constexpr int ScaleBits = 16;

std::uint32_t ScaledCost(std::uint64_t distance, std::uint64_t scale)
{
  return static_cast<std::uint32_t>((distance * scale) >> ScaleBits);
}

using DistanceKernel = TraceColumnCosts::DistanceKernel;

// SSE2: b's chunks stay in registers across the example's columns.
template <int Chunks>
void UnmaskedDistances(const std::uint8_t* example, int columns, const std::uint8_t* b,
  const std::uint64_t* scales, std::uint32_t* out)
{
#if defined(__SSE2__)
  __m128i y[Chunks];
  for (int k = 0; k < Chunks; ++k)
  {
    y[k] = _mm_loadu_si128(reinterpret_cast<const __m128i*>(b + 16 * k));
  }
  for (int i = 0; i < columns; ++i)
  {
    const std::uint8_t* a = example + static_cast<std::size_t>(i) * Chunks * 16;
    __m128i sum = _mm_setzero_si128();
    for (int k = 0; k < Chunks; ++k)
    {
      sum = _mm_add_epi64(
        sum, _mm_sad_epu8(_mm_loadu_si128(reinterpret_cast<const __m128i*>(a + 16 * k)), y[k]));
    }
    out[i] = ScaledCost(HalvesSum(sum), scales[i]);
  }
#else
  for (int i = 0; i < columns; ++i)
  {
    out[i] = ScaledCost(
      ColumnDistance(example + static_cast<std::size_t>(i) * Chunks * 16, nullptr, b, Chunks * 16),
      scales[i]);
  }
#endif
}

#if defined(__x86_64__) && defined(__GNUC__)
#define MOCAP_HAVE_AVX2_KERNELS
// AVX2, where the processor has it (chosen at run time): 32 bytes a step, the same sums.
template <int Chunks>
__attribute__((target("avx2"))) void UnmaskedDistancesAvx2(const std::uint8_t* example, int columns,
  const std::uint8_t* b, const std::uint64_t* scales, std::uint32_t* out)
{
  constexpr int Wide = Chunks / 2;
  __m256i y[Wide > 0 ? Wide : 1];
  for (int k = 0; k < Wide; ++k)
  {
    y[k] = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(b + 32 * k));
  }
  const __m128i last = Chunks % 2 ? _mm_loadu_si128(reinterpret_cast<const __m128i*>(b + 32 * Wide))
                                  : _mm_setzero_si128();
  for (int i = 0; i < columns; ++i)
  {
    const std::uint8_t* a = example + static_cast<std::size_t>(i) * Chunks * 16;
    __m256i wide = _mm256_setzero_si256();
    for (int k = 0; k < Wide; ++k)
    {
      wide = _mm256_add_epi64(wide,
        _mm256_sad_epu8(_mm256_loadu_si256(reinterpret_cast<const __m256i*>(a + 32 * k)), y[k]));
    }
    __m128i sum = _mm_add_epi64(_mm256_castsi256_si128(wide), _mm256_extracti128_si256(wide, 1));
    if (Chunks % 2)
    {
      sum = _mm_add_epi64(
        sum, _mm_sad_epu8(_mm_loadu_si128(reinterpret_cast<const __m128i*>(a + 32 * Wide)), last));
    }
    out[i] = ScaledCost(HalvesSum(sum), scales[i]);
  }
}
#endif

// The kernel for columns of `stride` bytes; null beyond 128 (the generic loop serves).
DistanceKernel KernelFor(int stride)
{
  static const DistanceKernel sse2[] = { UnmaskedDistances<1>, UnmaskedDistances<2>,
    UnmaskedDistances<3>, UnmaskedDistances<4>, UnmaskedDistances<5>, UnmaskedDistances<6>,
    UnmaskedDistances<7>, UnmaskedDistances<8> };
  const int chunks = stride / 16;
  if (chunks < 1 || chunks > 8)
  {
    return nullptr;
  }
#if defined(MOCAP_HAVE_AVX2_KERNELS)
  static const DistanceKernel avx2[] = { UnmaskedDistancesAvx2<1>, UnmaskedDistancesAvx2<2>,
    UnmaskedDistancesAvx2<3>, UnmaskedDistancesAvx2<4>, UnmaskedDistancesAvx2<5>,
    UnmaskedDistancesAvx2<6>, UnmaskedDistancesAvx2<7>, UnmaskedDistancesAvx2<8> };
  static const bool hasAvx2 = __builtin_cpu_supports("avx2");
  if (hasAvx2)
  {
    return avx2[chunks - 1];
  }
#endif
  return sse2[chunks - 1];
}

bool Comparable(const TraceSpan& a, const TraceSpan& b)
{
  return a.Columns > 0 && b.Columns > 0 && a.Features > 0 && a.Stride == b.Stride &&
    a.Stride % 16 == 0;
}

// A partial path packed in one integer: its cost in TraceCostOne units above PathLengthBits bits
// of its length in steps. The cheapest of two is the smaller number (of equal costs the shorter
// path), so each cell of the DTW costs an integer minimum and an addition: a short dependency
// chain from cell to cell, where floats and a separate length took three times as long.
constexpr int PathLengthBits = 20;
constexpr std::int64_t Unreached = std::int64_t(1) << 62;

// Accumulated DTW of the cost columns (each `n` long, one per column of the second sequence,
// `column(j, low, high)` giving column j with at least its rows low to high), divided by the
// length of the cheapest path.
template <typename ColumnOf>
double Accumulate(int n, int m, ColumnOf column, TraceDtwBuffers& buffers)
{
  buffers.Previous.assign(n, Unreached);
  buffers.Current.assign(n, Unreached);
  // Wide enough that consecutive columns' bands overlap however steep the diagonal.
  const double slope = m > 1 ? double(n - 1) / (m - 1) : n;
  const int radius = std::max({ 2, static_cast<int>(std::ceil(TraceDtwBand * std::max(n, m))),
    static_cast<int>(std::ceil(slope)) + 1 });
  std::int64_t* previous = buffers.Previous.data();
  std::int64_t* current = buffers.Current.data();
  const auto step = [](std::uint32_t cost)
  { return (static_cast<std::int64_t>(cost) << PathLengthBits) + 1; };
  for (int j = 0; j < m; ++j)
  {
    const int centre = m > 1 ? static_cast<int>(std::lround(j * slope)) : 0;
    const int low = std::max(0, centre - radius), high = std::min(n - 1, centre + radius);
    const std::uint32_t* cost = column(j, low, high);
    // Bands only move down: the cells just outside this one are all the next column can read
    // besides it (older cells are behind its band).
    if (low > 0)
    {
      current[low - 1] = Unreached;
    }
    if (high + 1 < n)
    {
      current[high + 1] = Unreached;
    }
    int i = low;
    std::int64_t above = Unreached; // current[i - 1], just reset above the band
    if (i == 0)
    {
      // The first row: from the left only (or the start).
      above = (j == 0 ? 0 : previous[0]) + step(cost[0]);
      current[0] = above;
      i = 1;
    }
    // Every cell of the band has a reached predecessor (the bands of consecutive columns
    // overlap), so an unreached one is never the minimum and nothing grows past Unreached.
    for (; i <= high; ++i)
    {
      const std::int64_t before = std::min(previous[i - 1], previous[i]);
      above = std::min(before, above) + step(cost[i]);
      current[i] = above;
    }
    std::swap(previous, current);
  }
  const std::int64_t path = previous[n - 1];
  const std::int64_t length = path & ((std::int64_t(1) << PathLengthBits) - 1);
  return length > 0 && path < Unreached
    ? static_cast<double>(path >> PathLengthBits) / (double(TraceCostOne) * double(length))
    : 1.0;
}
}

void WeighColumns(const std::uint8_t* bytes, int columns, int stride, const TraceWeights& weights,
  std::uint8_t* out)
{
  for (int c = 0; c < columns; ++c)
  {
    const std::uint8_t* column = bytes + static_cast<std::size_t>(c) * stride;
    std::uint8_t* weighed = out + static_cast<std::size_t>(c) * stride;
#if defined(__SSE2__)
    const __m128i zero = _mm_setzero_si128();
    for (int f = 0; f < stride; f += 16)
    {
      const __m128i v = _mm_loadu_si128(reinterpret_cast<const __m128i*>(column + f));
      const __m128i low = _mm_mullo_epi16(_mm_unpacklo_epi8(v, zero),
        _mm_loadu_si128(reinterpret_cast<const __m128i*>(weights.data() + f)));
      const __m128i high = _mm_mullo_epi16(_mm_unpackhi_epi8(v, zero),
        _mm_loadu_si128(reinterpret_cast<const __m128i*>(weights.data() + f + 8)));
      _mm_storeu_si128(reinterpret_cast<__m128i*>(weighed + f),
        _mm_packus_epi16(_mm_srli_epi16(low, 8), _mm_srli_epi16(high, 8)));
    }
#else
    for (int f = 0; f < stride; ++f)
    {
      weighed[f] = static_cast<std::uint8_t>((column[f] * weights[f]) >> 8);
    }
#endif
  }
}

TraceColumnCosts::TraceColumnCosts(const TraceSpan& example, TraceWeights weights)
  : Example(example)
  , Weights(std::move(weights))
  , Kernel(example.Mask ? nullptr : KernelFor(example.Stride))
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
    this->Scales[i] = reliable > 0
      ? static_cast<std::uint64_t>(
          std::llround(256.0 * TraceCostOne * (1 << ScaleBits) / (255.0 * reliable)))
      : 0;
  }
}

void TraceColumnCosts::SetDocument(const TraceSpan& document, int factor)
{
  this->Document = document;
  this->Factor = std::max(1, factor);
  const int columns = (document.Columns + this->Factor - 1) / this->Factor;
  this->Done.assign(columns, Computed());
  this->Costs.resize(static_cast<std::size_t>(columns) * this->Example.Columns);
  this->Prepared.resize(static_cast<std::size_t>(columns) * this->Example.Stride);
}

const std::uint32_t* TraceColumnCosts::Column(int column, int low, int high)
{
  std::uint32_t* costs = &this->Costs[static_cast<std::size_t>(column) * this->Example.Columns];
  Computed& done = this->Done[column];
  if (low >= done.From && high < done.To)
  {
    return costs;
  }
  const int stride = this->Example.Stride;
  std::uint8_t* bytes = &this->Prepared[static_cast<std::size_t>(column) * stride];
  if (done.From == done.To)
  {
    // The column as compared: the mean of `Factor` columns, weighed.
    if (this->Factor > 1)
    {
      const int from = column * this->Factor;
      MeanOfColumns(this->Document.Bytes, from,
        std::min(this->Document.Columns, from + this->Factor), stride, bytes);
    }
    else
    {
      std::copy_n(this->Document.Bytes + static_cast<std::size_t>(column) * stride, stride, bytes);
    }
    if (!this->Weights.empty())
    {
      WeighColumns(bytes, 1, stride, this->Weights, bytes);
    }
    this->Compute(column, bytes, low, high + 1);
    done = { low, high + 1 };
    return costs;
  }
  // The computed rows stay one stretch: a request reaches past either end by what it adds.
  if (low < done.From)
  {
    this->Compute(column, bytes, low, done.From);
    done.From = low;
  }
  if (high + 1 > done.To)
  {
    this->Compute(column, bytes, done.To, high + 1);
    done.To = high + 1;
  }
  return costs;
}

void TraceColumnCosts::Compute(int column, const std::uint8_t* bytes, int from, int to)
{
  std::uint32_t* costs =
    &this->Costs[static_cast<std::size_t>(column) * this->Example.Columns] + from;
  const int stride = this->Example.Stride;
  const std::uint64_t* scales = this->Scales.data() + from;
  const std::size_t first = static_cast<std::size_t>(from) * stride;
  if (this->Kernel)
  {
    this->Kernel(this->Example.Bytes + first, to - from, bytes, scales, costs);
    return;
  }
  for (int i = 0; i < to - from; ++i)
  {
    const std::size_t at = first + static_cast<std::size_t>(i) * stride;
    costs[i] = ScaledCost(ColumnDistance(this->Example.Bytes + at,
                            this->Example.Mask ? this->Example.Mask + at : nullptr, bytes, stride),
      scales[i]);
  }
}

double TraceColumnCosts::LowerBound(
  const std::uint8_t* low, const std::uint8_t* high, int columns) const
{
  const int n = this->Example.Columns, stride = this->Example.Stride;
  if (n == 0 || columns <= 0)
  {
    return 0.0;
  }
  std::vector<std::uint8_t> nearest(stride);
  std::uint64_t sum = 0, least = ~std::uint64_t(0);
  for (int i = 0; i < n; ++i)
  {
    const std::size_t at = static_cast<std::size_t>(i) * stride;
    const std::uint8_t* example = this->Example.Bytes + at;
    for (int f = 0; f < stride; ++f)
    {
      nearest[f] = std::min(std::max(example[f], low[f]), high[f]);
    }
    // As Compute costs a cell, with the envelope's nearest values for the column's.
    const std::uint64_t cell =
      ScaledCost(ColumnDistance(example, this->Example.Mask ? this->Example.Mask + at : nullptr,
                   nearest.data(), stride),
        this->Scales[i]);
    sum += cell;
    least = std::min(least, cell);
  }
  const std::uint64_t path = sum + static_cast<std::uint64_t>(columns - 1) * least;
  return static_cast<double>(path) / (double(TraceCostOne) * double(n + columns - 1));
}

void EnvelopeOfBlocks(const TraceSpan& envelopes, int firstBlock, int lastBlock,
  const TraceWeights& weights, std::uint8_t* low, std::uint8_t* high)
{
  std::fill_n(low, envelopes.Stride, std::uint8_t(255));
  std::fill_n(high, envelopes.Stride, std::uint8_t(0));
  for (int b = std::max(0, firstBlock); b <= lastBlock && 2 * b + 1 < envelopes.Columns; ++b)
  {
    const std::uint8_t* lows = envelopes.Bytes + static_cast<std::size_t>(2 * b) * envelopes.Stride;
    WidenEnvelope(lows, lows + envelopes.Stride, envelopes.Stride, low, high);
  }
  if (!weights.empty())
  {
    WeighColumns(low, 1, envelopes.Stride, weights, low);
    WeighColumns(high, 1, envelopes.Stride, weights, high);
  }
}

double TraceDtw(TraceColumnCosts& costs, int first, int last, TraceDtwBuffers& buffers)
{
  const int n = costs.ExampleColumns(), m = last - first + 1;
  if (n == 0 || m <= 0)
  {
    return 1.0;
  }
  return Accumulate(
    n, m, [&](int j, int low, int high) { return costs.Column(first + j, low, high); }, buffers);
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
  std::vector<std::int64_t> total(static_cast<std::size_t>(n) * m);
  const auto at = [m](int i, int j) { return static_cast<std::size_t>(i) * m + j; };
  for (int j = 0; j < m; ++j)
  {
    const std::uint32_t* cost = costs.Column(j);
    for (int i = 0; i < n; ++i)
    {
      std::int64_t best = i == 0 && j == 0 ? 0 : Unreached;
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
