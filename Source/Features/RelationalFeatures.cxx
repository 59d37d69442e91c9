// SPDX-License-Identifier: BSD-3-Clause
#include "Features/RelationalFeatures.h"

#include "Core/Motion.h"
#include "Features/Primitives.h"
#include "Features/TermEvaluator.h"

#include <algorithm>
#include <cmath>

namespace mocap
{
namespace
{
// Threshold::HoldsAt of the angles whose cosines are given, without acos where the cosine is
// clear of the limit's: the angle falls as the cosine rises, and a cosine more than 1e-9 from
// the limit's puts the angle more than 5.7e-8 degrees from the limit (|d acos / dc| >= 1), far
// beyond the rounding of either side. Within that band the angle is computed as the scalar path
// computes it, so the result is bit for bit the same.
void AngleHoldsAt(const Threshold& threshold, const std::vector<double>& cosines, double limit,
  bool fails, std::vector<std::uint8_t>& holds)
{
  const std::uint8_t flip = fails ? 1 : 0;
  constexpr double Band = 1e-9;
  const double limitCosine = std::cos(limit * (M_PI / 180.0));
  const bool above = threshold.Op == Compare::Greater || threshold.Op == Compare::GreaterEqual;
  const std::size_t frames = cosines.size();
  int nearLimit = 0;
  for (std::size_t t = 0; t < frames; ++t)
  {
    holds[t] = static_cast<std::uint8_t>(
      (above ? cosines[t] < limitCosine : cosines[t] > limitCosine) ^ flip);
    nearLimit += std::abs(cosines[t] - limitCosine) <= Band ? 1 : 0;
  }
  for (std::size_t t = 0; t < frames && nearLimit > 0; ++t)
  {
    if (std::abs(cosines[t] - limitCosine) <= Band)
    {
      holds[t] =
        static_cast<std::uint8_t>(threshold.HoldsAt(AngleOfCosine(cosines[t]), limit) ^ flip);
    }
  }
}

bool IsAngle(ScalarKind kind)
{
  return kind == ScalarKind::JointAngle || kind == ScalarKind::SegmentAngle ||
    kind == ScalarKind::AngleToUp;
}

// Threshold::HoldsAt for every frame, the comparison chosen once; with `fails`, where it fails.
void HoldsAt(const Threshold& threshold, const std::vector<double>& s, double limit, bool fails,
  std::vector<std::uint8_t>& holds)
{
  const std::size_t frames = s.size();
  const std::uint8_t flip = fails ? 1 : 0;
  switch (threshold.Op)
  {
    case Compare::Greater:
      for (std::size_t t = 0; t < frames; ++t)
      {
        holds[t] = static_cast<std::uint8_t>((s[t] > limit) ^ flip);
      }
      break;
    case Compare::GreaterEqual:
      for (std::size_t t = 0; t < frames; ++t)
      {
        holds[t] = static_cast<std::uint8_t>((s[t] >= limit) ^ flip);
      }
      break;
    case Compare::Less:
      for (std::size_t t = 0; t < frames; ++t)
      {
        holds[t] = static_cast<std::uint8_t>((s[t] < limit) ^ flip);
      }
      break;
    case Compare::LessEqual:
      for (std::size_t t = 0; t < frames; ++t)
      {
        holds[t] = static_cast<std::uint8_t>((s[t] <= limit) ^ flip);
      }
      break;
  }
}

// The feature's scalar per frame into `s` (`other` holds further terms).
void ScalarOf(const TermEvaluator& evaluator, const FeatureDefinition& feature, const Rule& rule,
  std::vector<double>& s, std::vector<double>& other)
{
  evaluator.Evaluate(feature.Terms[0], rule.WindowMs, false, s);
  for (std::size_t k = 1; k < feature.Terms.size(); ++k)
  {
    evaluator.Evaluate(feature.Terms[k], rule.WindowMs, false, other);
    for (std::size_t t = 0; t < s.size(); ++t)
    {
      switch (feature.How)
      {
        case Combine::Min:
          s[t] = std::min(s[t], other[t]);
          break;
        case Combine::Max:
          s[t] = std::max(s[t], other[t]);
          break;
        case Combine::Difference:
          s[t] -= other[t];
          break;
        case Combine::Single:
          break;
      }
    }
  }
  if (feature.Absolute)
  {
    for (double& value : s)
    {
      value = std::abs(value - feature.Offset);
    }
  }
}
}

std::vector<std::uint8_t> FeatureMatrix::Column(int feature) const
{
  std::vector<std::uint8_t> column(this->FrameCount);
  for (int t = 0; t < this->FrameCount; ++t)
  {
    column[t] = this->Bit(t, feature);
  }
  return column;
}

int FeatureMatrix::Find(const std::string& id) const
{
  const auto found = std::find(this->Ids.begin(), this->Ids.end(), id);
  return found == this->Ids.end() ? -1 : static_cast<int>(found - this->Ids.begin());
}

std::vector<double> FeatureScalar(
  const Motion& motion, const FeatureDefinition& feature, QuirkVariant variant)
{
  const std::vector<Role> roles = feature.RolesUsed();
  if (!MissingRoles(motion.Skel, roles).empty())
  {
    return {};
  }
  std::vector<double> s, other;
  ScalarOf(TermEvaluator(motion, roles), feature, feature.RuleFor(variant), s, other);
  return s;
}

bool ComputeFeatures(const Motion& motion, const FeatureSelection& selection, FeatureMatrix& matrix,
  Diagnostics& diagnostics, FeatureTrace* trace)
{
  const std::vector<Role> roles = selection.RolesUsed();
  if (!RequireRoles(motion.Skel, roles, motion.SourcePath, diagnostics))
  {
    return false;
  }
  const int frames = motion.FrameCount;
  const int count = static_cast<int>(selection.Features.size());
  matrix.Ids = selection.Ids();
  matrix.FrameCount = frames;
  matrix.Bits.assign(static_cast<std::size_t>(frames) * count, 0);
  matrix.Codes.assign(frames, 0);
  if (trace)
  {
    *trace = FeatureTrace::Zero(count, TraceColumns(frames, motion.FrameRate));
  }
  if (frames == 0)
  {
    return true;
  }
  const BodyMeasures measures = BodyMeasures::FromFirstFrame(motion);
  const std::vector<int> columnOfFrame =
    trace ? TraceColumnOfFrames(frames, motion.FrameRate, trace->Columns) : std::vector<int>();
  const TermEvaluator evaluator(motion, roles);
  std::vector<std::uint8_t> strict(frames), stays(frames);
  // Reused from feature to feature: the terms write every frame.
  std::vector<double> s, other;
  for (int i = 0; i < count; ++i)
  {
    const FeatureDefinition& feature = *selection.Features[i];
    const Rule& rule = feature.RuleFor(selection.Variant);
    // A lone angle is thresholded on its cosine (no acos but near the limits); traces need the
    // angles themselves.
    const bool inCosines =
      !trace && feature.Terms.size() == 1 && !feature.Absolute && IsAngle(feature.Terms[0].Kind);
    if (inCosines)
    {
      evaluator.Evaluate(feature.Terms[0], rule.WindowMs, true, s);
    }
    else
    {
      ScalarOf(evaluator, feature, rule, s, other);
    }
    const auto holdsAt = inCosines ? AngleHoldsAt : HoldsAt;
    // Thresholds resolved once, then the hysteresis machine (Primitives.h) in one pass: on where
    // the on test holds, staying where the off test fails (without hysteresis, only the on test).
    holdsAt(rule.On, s, rule.On.Limit(measures), false, strict);
    if (rule.Hysteresis)
    {
      holdsAt(rule.Off, s, rule.Off.Limit(measures), true, stays);
    }
    else
    {
      std::fill(stays.begin(), stays.end(), 0);
    }
    // HysteresisStep of 0/1 values, without branches.
    std::uint8_t state = 0;
    std::uint8_t* bits = matrix.Bits.data() + i;
    std::uint64_t* codes = matrix.Codes.data();
    // Codes hold the first 64 features (a selection of all 70 is evaluated for traces).
    const int shift = i < 64 ? i : 0;
    const std::uint64_t inCode = i < 64 ? 1 : 0;
    for (int t = 0; t < frames; ++t)
    {
      state = static_cast<std::uint8_t>(strict[t] | (stays[t] & state));
      bits[static_cast<std::size_t>(t) * count] = state;
      codes[t] |= (std::uint64_t(state) & inCode) << shift;
    }
    if (trace)
    {
      AddToTrace(feature, rule, s, measures, columnOfFrame, i, *trace);
    }
  }
  return true;
}

} // namespace mocap
