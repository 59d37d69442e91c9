// SPDX-License-Identifier: BSD-3-Clause
#include "Features/FeatureTrace.h"

#include <algorithm>
#include <cmath>

namespace mocap
{

int TraceColumn(int frame, double frameRate)
{
  return frameRate > 0 ? static_cast<int>(frame * TraceRate / frameRate) : 0;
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

FeatureTrace CoarserTrace(const FeatureTrace& trace, int factor)
{
  if (factor <= 1)
  {
    return trace;
  }
  FeatureTrace coarse = FeatureTrace::Zero(trace.Features, (trace.Columns + factor - 1) / factor);
  for (int c = 0; c < coarse.Columns; ++c)
  {
    MeanOfColumns(trace.Values.data(), c * factor, std::min(trace.Columns, (c + 1) * factor),
      trace.Stride, coarse.Column(c));
  }
  return coarse;
}

namespace
{
// The logistic 255 / (1 + exp(-2 m)) of a margin m, tabulated over [-MarginRange, MarginRange]
// (beyond it the byte is 0 or 255): a trace costs a table lookup per frame and feature.
constexpr double MarginRange = 4.0;
constexpr int MarginSteps = 4096;

std::uint8_t Logistic(double margin)
{
  static const std::vector<std::uint8_t> table = []
  {
    std::vector<std::uint8_t> bytes(MarginSteps + 1);
    for (int k = 0; k <= MarginSteps; ++k)
    {
      const double m = -MarginRange + 2 * MarginRange * k / MarginSteps;
      bytes[k] = static_cast<std::uint8_t>(std::lround(255.0 / (1.0 + std::exp(-2.0 * m))));
    }
    return bytes;
  }();
  const double position = (margin + MarginRange) * (MarginSteps / (2 * MarginRange));
  return table[static_cast<int>(std::lround(std::clamp(position, 0.0, double(MarginSteps))))];
}

// The unit of a feature's margin: the threshold's body measure, 30 degrees for angles, else 1.
double MarginUnit(const FeatureDefinition& feature, const Rule& rule, const BodyMeasures& measures)
{
  const double unit = rule.On.Of != Measure::None ? measures[rule.On.Of]
    : feature.Type == "angle"                     ? 30.0
                                                  : 1.0;
  return unit > 0 ? unit : 1.0;
}
}

void MeanOfColumns(const std::uint8_t* bytes, int first, int end, int stride, std::uint8_t* mean)
{
  const int count = end - first;
  for (int k = 0; k < stride; ++k)
  {
    int sum = 0;
    for (int c = first; c < end; ++c)
    {
      sum += bytes[static_cast<std::size_t>(c) * stride + k];
    }
    mean[k] = static_cast<std::uint8_t>((sum + count / 2) / count);
  }
}

void AddToTrace(const FeatureDefinition& feature, const Rule& rule,
  const std::vector<double>& scalar, const BodyMeasures& measures, double frameRate, int index,
  FeatureTrace& trace)
{
  // The margin's limit, direction and unit once; a table lookup per frame.
  const double limit = rule.On.Limit(measures);
  const double toUnits =
    (rule.On.Op == Compare::Greater || rule.On.Op == Compare::GreaterEqual ? 1.0 : -1.0) /
    MarginUnit(feature, rule, measures);
  std::vector<double> sum(trace.Columns, 0.0);
  std::vector<int> count(trace.Columns, 0);
  for (std::size_t t = 0; t < scalar.size(); ++t)
  {
    const int column = std::min(TraceColumn(static_cast<int>(t), frameRate), trace.Columns - 1);
    sum[column] += std::isnan(scalar[t]) ? 0 : Logistic((scalar[t] - limit) * toUnits);
    ++count[column];
  }
  for (int c = 0; c < trace.Columns; ++c)
  {
    trace.Column(c)[index] =
      count[c] > 0 ? static_cast<std::uint8_t>(std::lround(sum[c] / count[c])) : 0;
  }
}

} // namespace mocap
