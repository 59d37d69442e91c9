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

std::uint8_t TraceValue(const FeatureDefinition& feature, const Rule& rule, double scalar,
  double limit, const BodyMeasures& measures)
{
  if (std::isnan(scalar))
  {
    return 0;
  }
  // The unit of the margin: the threshold's body measure, 30 degrees for angles, else 1.
  const double unit = rule.On.Of != Measure::None ? measures[rule.On.Of]
    : feature.Type == "angle"                     ? 30.0
                                                  : 1.0;
  const bool above = rule.On.Op == Compare::Greater || rule.On.Op == Compare::GreaterEqual;
  const double margin = (above ? scalar - limit : limit - scalar) / (unit > 0 ? unit : 1.0);
  const double value = 1.0 / (1.0 + std::exp(-2.0 * margin));
  return static_cast<std::uint8_t>(std::lround(std::clamp(value, 0.0, 1.0) * 255.0));
}

void AddToTrace(const FeatureDefinition& feature, const Rule& rule,
  const std::vector<double>& scalar, const BodyMeasures& measures, double frameRate, int index,
  FeatureTrace& trace)
{
  const double limit = rule.On.Limit(measures);
  std::vector<double> sum(trace.Columns, 0.0);
  std::vector<int> count(trace.Columns, 0);
  for (std::size_t t = 0; t < scalar.size(); ++t)
  {
    const int column = std::min(TraceColumn(static_cast<int>(t), frameRate), trace.Columns - 1);
    sum[column] += TraceValue(feature, rule, scalar[t], limit, measures);
    ++count[column];
  }
  for (int c = 0; c < trace.Columns; ++c)
  {
    trace.Values[static_cast<std::size_t>(c) * trace.Features + index] =
      count[c] > 0 ? static_cast<std::uint8_t>(std::lround(sum[c] / count[c])) : 0;
  }
}

} // namespace mocap
