// SPDX-License-Identifier: BSD-3-Clause
#include "Features/FeatureTrace.h"

#include "Core/VectorClones.h"

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include <algorithm>
#include <cmath>

namespace mocap
{

int TraceColumn(int frame, double frameRate)
{
  return frameRate > 0 ? static_cast<int>(frame * TraceRate / frameRate) : 0;
}

std::vector<int> TraceColumnOfFrames(int frames, double frameRate, int columns)
{
  std::vector<int> column(std::max(0, frames));
  for (int t = 0; t < frames; ++t)
  {
    column[t] = std::min(TraceColumn(t, frameRate), columns - 1);
  }
  return column;
}

int TraceColumns(int frames, double frameRate)
{
  return frames > 0 ? TraceColumn(frames - 1, frameRate) + 1 : 0;
}

FeatureTrace FeatureTrace::Zero(int features, int columns)
{
  FeatureTrace trace;
  trace.Features = features;
  trace.Columns = columns;
  trace.Stride = StrideOf(features);
  trace.Values.assign(static_cast<std::size_t>(columns) * trace.Stride, 0);
  return trace;
}

FeatureTrace FeatureTrace::Owned() const
{
  FeatureTrace owned = *this;
  if (this->Viewed)
  {
    owned.Values.assign(this->Viewed, this->Viewed + std::size_t(this->Columns) * this->Stride);
    owned.Viewed = nullptr;
  }
  return owned;
}

void WidenEnvelope(const std::uint8_t* lows, const std::uint8_t* highs, int stride,
  std::uint8_t* low, std::uint8_t* high)
{
#if defined(__SSE2__)
  for (int f = 0; f < stride; f += 16)
  {
    const __m128i* least = reinterpret_cast<const __m128i*>(lows + f);
    const __m128i* greatest = reinterpret_cast<const __m128i*>(highs + f);
    __m128i* into = reinterpret_cast<__m128i*>(low + f);
    __m128i* over = reinterpret_cast<__m128i*>(high + f);
    _mm_storeu_si128(into, _mm_min_epu8(_mm_loadu_si128(into), _mm_loadu_si128(least)));
    _mm_storeu_si128(over, _mm_max_epu8(_mm_loadu_si128(over), _mm_loadu_si128(greatest)));
  }
#else
  for (int f = 0; f < stride; ++f)
  {
    low[f] = std::min(low[f], lows[f]);
    high[f] = std::max(high[f], highs[f]);
  }
#endif
}

FeatureTrace TraceEnvelopes(const FeatureTrace& trace)
{
  FeatureTrace envelopes;
  envelopes.Features = trace.Features;
  envelopes.Stride = trace.Stride;
  envelopes.Columns = 2 * EnvelopeBlocks(trace.Columns);
  envelopes.Values.assign(static_cast<std::size_t>(envelopes.Columns) * trace.Stride, 0);
  for (int b = 0; 2 * b < envelopes.Columns; ++b)
  {
    std::uint8_t* low = envelopes.Column(2 * b);
    std::fill_n(low, trace.Stride, std::uint8_t(255));
    const int end = std::min(trace.Columns, (b + 1) * EnvelopeColumns);
    for (int c = b * EnvelopeColumns; c < end; ++c)
    {
      WidenEnvelope(
        trace.Column(c), trace.Column(c), trace.Stride, low, envelopes.Column(2 * b + 1));
    }
  }
  return envelopes;
}

FeatureTrace CoarserTrace(const FeatureTrace& trace, int factor)
{
  if (factor <= 1)
  {
    return trace;
  }
  FeatureTrace coarse = FeatureTrace::Zero(trace.Features, (trace.Columns + factor - 1) / factor);
  for (int c = 0; c < coarse.Columns; ++c)
  {
    MeanOfColumns(trace.Data(), c * factor, std::min(trace.Columns, (c + 1) * factor), trace.Stride,
      coarse.Column(c));
  }
  return coarse;
}

namespace
{
// The logistic 255 / (1 + exp(-2 m)) of a margin m, tabulated over [-MarginRange, MarginRange]
// (beyond it the byte is 0 or 255), and 0 for no margin (NaN) in the entry after: a trace costs
// a table lookup per frame and feature.
constexpr double MarginRange = 4.0;
constexpr int MarginSteps = 4096;
constexpr int NoMargin = MarginSteps + 1;

const std::uint8_t* LogisticTable()
{
  static const std::vector<std::uint8_t> table = []
  {
    std::vector<std::uint8_t> bytes(NoMargin + 1, 0);
    for (int k = 0; k <= MarginSteps; ++k)
    {
      const double m = -MarginRange + 2 * MarginRange * k / MarginSteps;
      bytes[k] = static_cast<std::uint8_t>(std::lround(255.0 / (1.0 + std::exp(-2.0 * m))));
    }
    return bytes;
  }();
  return table.data();
}

// The table entries of (s - limit) * toUnits for every frame, in a loop without branches (the
// clamp as minimum and maximum, NaN by a select), so that it vectorizes; rounded by truncation of
// the clamped, non-negative position plus 0.5 (std::lround, without its call).
mocap_VectorClones void MarginEntries(const double* __restrict s, std::size_t frames, double limit,
  double toUnits, std::int32_t* __restrict entries)
{
  for (std::size_t t = 0; t < frames; ++t)
  {
    const double position =
      ((s[t] - limit) * toUnits + MarginRange) * (MarginSteps / (2 * MarginRange));
    const double clamped = std::min(std::max(position, 0.0), double(MarginSteps));
    const std::int32_t entry = static_cast<std::int32_t>(clamped + 0.5);
    entries[t] = s[t] != s[t] ? NoMargin : entry;
  }
}

// The unit of a feature's margin: the threshold's body measure, 30 degrees for angles, else 1;
// a sharp feature's (FeatureDefinition::SharpTrace) its on-threshold itself.
double MarginUnit(const FeatureDefinition& feature, const Rule& rule, const BodyMeasures& measures)
{
  if (feature.SharpTrace)
  {
    const double limit = std::abs(rule.On.Limit(measures));
    return limit > 0 ? limit : 1.0;
  }
  const double unit = rule.On.Of != Measure::None ? measures[rule.On.Of]
    : feature.Type == "angle"                     ? 30.0
                                                  : 1.0;
  return unit > 0 ? unit : 1.0;
}
}

void MeanOfColumns(const std::uint8_t* bytes, int first, int end, int stride, std::uint8_t* mean)
{
  const std::uint32_t count = end - first;
  // Column after column, 16 bytes at a time in 16-bit sums (which hold 257 columns of 255), so
  // that the sums vectorise; the rest in 32 bits. The rounded quotient by a multiplication: a
  // division per byte took more time than the sums (exact for sums below 2^17 and counts below
  // 2^15, Granlund and Montgomery; others divide).
  const std::uint64_t reciprocal = ((std::uint64_t(1) << 32) + count - 1) / count;
  const auto quotient = [&](std::uint32_t sum)
  {
    const std::uint32_t rounded = sum + count / 2;
    return static_cast<std::uint8_t>(
      rounded < (1u << 17) && count < (1u << 15) ? (rounded * reciprocal) >> 32 : rounded / count);
  };
  constexpr int Lanes = 16;
  const int vectorised = count <= 257 ? stride / Lanes * Lanes : 0;
  for (int from = 0; from < vectorised; from += Lanes)
  {
    std::uint16_t sum[Lanes] = {};
    for (int c = first; c < end; ++c)
    {
      const std::uint8_t* column = bytes + static_cast<std::size_t>(c) * stride + from;
      for (int k = 0; k < Lanes; ++k)
      {
        sum[k] = static_cast<std::uint16_t>(sum[k] + column[k]);
      }
    }
    for (int k = 0; k < Lanes; ++k)
    {
      mean[from + k] = quotient(sum[k]);
    }
  }
  for (int k = vectorised; k < stride; ++k)
  {
    std::uint32_t sum = 0;
    for (int c = first; c < end; ++c)
    {
      sum += bytes[static_cast<std::size_t>(c) * stride + k];
    }
    mean[k] = quotient(sum);
  }
}

void AddToTrace(const FeatureDefinition& feature, const Rule& rule,
  const std::vector<double>& scalar, const BodyMeasures& measures,
  const std::vector<int>& columnOfFrame, int index, FeatureTrace& trace)
{
  // The margin's limit, direction and unit once; a table lookup per frame.
  const double limit = rule.On.Limit(measures);
  const double toUnits =
    (rule.On.Op == Compare::Greater || rule.On.Op == Compare::GreaterEqual ? 1.0 : -1.0) /
    MarginUnit(feature, rule, measures);
  std::vector<std::int32_t> entries(scalar.size());
  MarginEntries(scalar.data(), scalar.size(), limit, toUnits, entries.data());
  const std::uint8_t* logistic = LogisticTable();
  std::vector<double> sum(trace.Columns, 0.0);
  std::vector<int> count(trace.Columns, 0);
  for (std::size_t t = 0; t < scalar.size(); ++t)
  {
    const int column = columnOfFrame[t];
    sum[column] += logistic[entries[t]];
    ++count[column];
  }
  for (int c = 0; c < trace.Columns; ++c)
  {
    trace.Column(c)[index] =
      count[c] > 0 ? static_cast<std::uint8_t>(std::lround(sum[c] / count[c])) : 0;
  }
}

} // namespace mocap
