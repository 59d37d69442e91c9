// SPDX-License-Identifier: BSD-3-Clause
#include "Features/RelationalFeatures.h"

#include "Core/Motion.h"
#include "Core/VectorClones.h"
#include "Features/Primitives.h"
#include "Features/TermEvaluator.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace mocap
{
namespace
{
constexpr double Infinity = std::numeric_limits<double>::infinity();

// holds[t] = test(s[t]) ^ flip for every frame. Restricted pointers let the loop vectorize: a
// byte stored through a vector's operator[] may alias anything, the scalars included.
template <typename Test>
mocap_VectorClones void Decide(const double* __restrict s, std::size_t frames, std::uint8_t flip,
  std::uint8_t* __restrict holds, const Test& test)
{
  for (std::size_t t = 0; t < frames; ++t)
  {
    holds[t] = static_cast<std::uint8_t>(test(s[t]) ^ flip);
  }
}

// Threshold::HoldsAt of a feature's angle (one, or the least or greatest of several) whose
// cosines are given, without acos where each cosine is clear of the limit's: the angle falls as
// the cosine rises, and a cosine more than 1e-9 from the limit's puts the angle more than 5.7e-8
// degrees from the limit (|d acos / dc| >= 1), far beyond the rounding of either side. The
// greatest angle is at most the limit where every angle is, above it where any is (the least
// the other way round). Where a cosine is within that band (or not a number), the angles are
// computed and combined as the scalar path does it, so the result is bit for bit the same.
void AnglesHoldAt(const Threshold& threshold, const std::vector<std::vector<double>>& cosines,
  std::size_t terms, Combine how, double limit, bool fails, std::vector<std::uint8_t>& holds)
{
  constexpr double Band = 1e-9;
  const double limitCosine = std::cos(limit * (M_PI / 180.0));
  const bool above = threshold.Op == Compare::Greater || threshold.Op == Compare::GreaterEqual;
  const std::size_t frames = cosines[0].size();
  const auto decide = [&](const double* c, std::uint8_t flip, std::uint8_t* out)
  {
    if (above)
    {
      Decide(c, frames, flip, out, [limitCosine](double v) { return v < limitCosine; });
    }
    else
    {
      Decide(c, frames, flip, out, [limitCosine](double v) { return v > limitCosine; });
    }
  };
  const std::uint8_t flip = fails ? 1 : 0;
  const bool every = (how == Combine::Max) != above;
  decide(cosines[0].data(), terms == 1 ? flip : 0, holds.data());
  std::vector<std::uint8_t> term(terms > 1 ? frames : 0);
  for (std::size_t k = 1; k < terms; ++k)
  {
    decide(cosines[k].data(), 0, term.data());
    for (std::size_t t = 0; t < frames; ++t)
    {
      holds[t] = static_cast<std::uint8_t>(
        (every ? holds[t] & term[t] : holds[t] | term[t]) ^ (k + 1 == terms ? flip : 0));
    }
  }
  // A NaN is looked at closer too: the least or greatest of angles passes it over or not by its
  // place among the terms.
  for (std::size_t t = 0; t < frames; ++t)
  {
    bool near = false;
    for (std::size_t k = 0; k < terms; ++k)
    {
      near |= !(std::abs(cosines[k][t] - limitCosine) > Band);
    }
    if (near)
    {
      double angle = AngleOfCosine(cosines[0][t]);
      for (std::size_t k = 1; k < terms; ++k)
      {
        const double next = AngleOfCosine(cosines[k][t]);
        angle = how == Combine::Min ? std::min(angle, next) : std::max(angle, next);
      }
      holds[t] = static_cast<std::uint8_t>(threshold.HoldsAt(angle, limit) ^ flip);
    }
  }
}

// The largest squared ratio whose square root passes `< limit` (strict) or `<= limit`; -1 when
// none does. A correctly rounded square root is monotone, so the ratios that pass are exactly those
// up to this one. `limit` is finite.
double LargestPassingSquare(double limit, bool strict)
{
  const auto passes = [limit, strict](double squared)
  {
    const double root = std::sqrt(squared);
    return strict ? root < limit : root <= limit;
  };
  if (limit < 0)
  {
    return -1.0;
  }
  double squared = limit * limit;
  while (!passes(squared))
  {
    if (squared == 0)
    {
      return -1.0;
    }
    squared = std::nextafter(squared, 0.0);
  }
  while (passes(std::nextafter(squared, Infinity)))
  {
    squared = std::nextafter(squared, Infinity);
  }
  return squared;
}

// Threshold::HoldsAt of a lone touch feature's scalar (the square root of the least squared
// capsule ratio), decided on the squared ratios without a division (TermEvaluator::
// CapsulesWithin): `> limit` holds where `<= limit` fails, `>= limit` where `< limit` fails.
void CapsuleHoldsAt(const TermEvaluator& evaluator, const ScalarTerm& term,
  const Threshold& threshold, double limit, bool fails, std::vector<std::uint8_t>& holds)
{
  const bool below = threshold.Op == Compare::Less || threshold.Op == Compare::LessEqual;
  const bool strict = threshold.Op == Compare::Less || threshold.Op == Compare::GreaterEqual;
  evaluator.CapsulesWithin(term, LargestPassingSquare(limit, strict), holds.data());
  const std::uint8_t flip = (below ? 0 : 1) ^ (fails ? 1 : 0);
  for (std::uint8_t& value : holds)
  {
    value ^= flip;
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
  const std::uint8_t flip = fails ? 1 : 0;
  const std::size_t frames = s.size();
  std::uint8_t* out = holds.data();
  switch (threshold.Op)
  {
    case Compare::Greater:
      Decide(s.data(), frames, flip, out, [limit](double v) { return v > limit; });
      break;
    case Compare::GreaterEqual:
      Decide(s.data(), frames, flip, out, [limit](double v) { return v >= limit; });
      break;
    case Compare::Less:
      Decide(s.data(), frames, flip, out, [limit](double v) { return v < limit; });
      break;
    case Compare::LessEqual:
      Decide(s.data(), frames, flip, out, [limit](double v) { return v <= limit; });
      break;
  }
}

// HysteresisStep of 0/1 values, without branches, into feature i's bits (a row of `count` per
// frame) and codes, which hold the first 64 features (a selection of all 70 is evaluated for
// traces). Restricted pointers: the byte stores would otherwise reload every other pointer.
void Switch(const std::uint8_t* __restrict strict, const std::uint8_t* __restrict stays, int frames,
  int count, int i, std::uint8_t* __restrict bits, std::uint64_t* __restrict codes)
{
  std::uint8_t state = 0;
  const int shift = i < 64 ? i : 0;
  const std::uint64_t inCode = i < 64 ? 1 : 0;
  for (int t = 0; t < frames; ++t)
  {
    state = static_cast<std::uint8_t>(strict[t] | (stays[t] & state));
    bits[static_cast<std::size_t>(t) * count + i] = state;
    codes[t] |= (std::uint64_t(state) & inCode) << shift;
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
  std::vector<std::vector<double>> cosines;
  for (int i = 0; i < count; ++i)
  {
    const FeatureDefinition& feature = *selection.Features[i];
    const Rule& rule = feature.RuleFor(selection.Variant);
    const double onLimit = rule.On.Limit(measures), offLimit = rule.Off.Limit(measures);
    // Angles (one, the least or the greatest) are thresholded on their cosines (no acos but near
    // the limits), a lone touch on squared distances (no division but near the limits); traces
    // need the scalars themselves.
    const std::size_t terms = feature.Terms.size();
    const bool lone = !trace && terms == 1 && !feature.Absolute;
    const ScalarKind kind = feature.Terms[0].Kind;
    const bool inCosines = !trace && !feature.Absolute &&
      (terms == 1 || feature.How == Combine::Min || feature.How == Combine::Max) &&
      std::all_of(feature.Terms.begin(), feature.Terms.end(),
        [](const ScalarTerm& term) { return IsAngle(term.Kind); });
    const bool inSquares = lone && kind == ScalarKind::Capsules && std::isfinite(onLimit) &&
      (!rule.Hysteresis || std::isfinite(offLimit));
    if (inCosines)
    {
      cosines.resize(std::max(cosines.size(), terms));
      for (std::size_t k = 0; k < terms; ++k)
      {
        evaluator.Evaluate(feature.Terms[k], rule.WindowMs, true, cosines[k]);
      }
    }
    else if (!inSquares)
    {
      ScalarOf(evaluator, feature, rule, s, other);
    }
    // Thresholds resolved once, then the hysteresis machine (Primitives.h) in one pass: on where
    // the on test holds, staying where the off test fails (without hysteresis, only the on test).
    const auto decide =
      [&](const Threshold& threshold, double limit, bool fails, std::vector<std::uint8_t>& holds)
    {
      if (inSquares)
      {
        CapsuleHoldsAt(evaluator, feature.Terms[0], threshold, limit, fails, holds);
      }
      else if (inCosines)
      {
        AnglesHoldAt(threshold, cosines, terms, feature.How, limit, fails, holds);
      }
      else
      {
        HoldsAt(threshold, s, limit, fails, holds);
      }
    };
    decide(rule.On, onLimit, false, strict);
    if (rule.Hysteresis)
    {
      decide(rule.Off, offLimit, true, stays);
    }
    else
    {
      std::fill(stays.begin(), stays.end(), 0);
    }
    Switch(strict.data(), stays.data(), frames, count, i, matrix.Bits.data(), matrix.Codes.data());
    if (trace)
    {
      AddToTrace(feature, rule, s, measures, columnOfFrame, i, *trace);
    }
  }
  return true;
}

} // namespace mocap
