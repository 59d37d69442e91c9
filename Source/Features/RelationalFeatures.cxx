// SPDX-License-Identifier: BSD-3-Clause
#include "Features/RelationalFeatures.h"

#include "Core/Motion.h"
#include "Features/Primitives.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>

namespace mocap
{
namespace
{
using Vector = Eigen::Vector3d;
constexpr double RadiansToDegrees = 180.0 / M_PI;
constexpr double Infinity = std::numeric_limits<double>::infinity();

double AngleDegrees(const Vector& u, const Vector& v)
{
  const double norms = u.norm() * v.norm();
  const double cosine = norms > 0 ? std::clamp(u.dot(v) / norms, -1.0, 1.0) : 1.0;
  return std::acos(cosine) * RadiansToDegrees;
}

Vector PlaneNormal(const Vector& a, const Vector& b, const Vector& c)
{
  return (a - c).cross(b - c).normalized();
}

// (distance(q, capsule axis) / (k |b - a|))^2, infinite past an open end. Squared, so the
// minimum over many capsules costs one square root instead of two per capsule.
double SquaredCapsuleRatio(
  const Vector& a, const Vector& b, const Vector& q, const Capsule& capsule)
{
  const Vector axis = b - a;
  const double lengthSquared = axis.squaredNorm();
  if (lengthSquared == 0)
  {
    return Infinity;
  }
  const Vector fromA = q - a;
  const double t = fromA.dot(axis) / lengthSquared;
  double distanceSquared = 0;
  if (t < 0)
  {
    distanceSquared = capsule.CapA ? fromA.squaredNorm() : Infinity;
  }
  else if (t > 1)
  {
    distanceSquared = capsule.CapB ? (q - b).squaredNorm() : Infinity;
  }
  else
  {
    distanceSquared = (fromA - t * axis).squaredNorm();
  }
  return distanceSquared / (capsule.K * capsule.K * lengthSquared);
}

class TermEvaluator
{
public:
  TermEvaluator(const Motion& motion, double windowOverrideMs)
    : M(motion)
    , WindowOverrideMs(windowOverrideMs)
    , Stride(3 * static_cast<std::size_t>(motion.JointCount()))
  {
    for (int role = 0; role < RoleCount; ++role)
    {
      const int joint = motion.Skel.Roles[role];
      this->RoleBase[role] = joint < 0 ? nullptr : motion.Positions.data() + 3 * joint;
    }
  }

  std::vector<double> Evaluate(const ScalarTerm& term) const;

private:
  // Position of a role in a frame: the role's joint column of the frame-major position array.
  Vector P(int frame, Role role) const
  {
    return Eigen::Map<const Vector>(this->RoleBase[static_cast<int>(role)] + frame * this->Stride);
  }
  double Window(const ScalarTerm& term) const
  {
    if (this->WindowOverrideMs == MisScaledWindowMs)
    {
      return std::ceil(this->M.FrameRate / 10.0);
    }
    return this->WindowOverrideMs != 0 ? this->WindowOverrideMs : term.WindowMs;
  }
  // Smoothed velocity of q - c (c may be absent: the velocity of q).
  std::vector<Vector> Velocity(Role q, const Role* c, double windowMs) const
  {
    std::vector<Vector> trajectory(this->M.FrameCount);
    for (int t = 0; t < this->M.FrameCount; ++t)
    {
      trajectory[t] = c ? Vector(this->P(t, q) - this->P(t, *c)) : this->P(t, q);
    }
    return SmoothedVelocity(trajectory, this->M.FrameRate, windowMs);
  }

  const Motion& M;
  double WindowOverrideMs;
  std::size_t Stride;
  std::array<const double*, RoleCount> RoleBase{};
};

std::vector<double> TermEvaluator::Evaluate(const ScalarTerm& term) const
{
  const int frames = this->M.FrameCount;
  std::vector<double> s(frames);
  const std::vector<Role>& r = term.Points;
  switch (term.Kind)
  {
    case ScalarKind::Plane:
      for (int t = 0; t < frames; ++t)
      {
        const Vector c = this->P(t, r[2]);
        s[t] = PlaneNormal(this->P(t, r[0]), this->P(t, r[1]), c).dot(this->P(t, r[3]) - c);
      }
      break;
    case ScalarKind::NormalPlane:
      for (int t = 0; t < frames; ++t)
      {
        const Vector n = (this->P(t, r[1]) - this->P(t, r[0])).normalized();
        s[t] = n.dot(this->P(t, r[3]) - this->P(t, r[2]));
      }
      break;
    case ScalarKind::HeightDifference:
      for (int t = 0; t < frames; ++t)
      {
        s[t] = this->P(t, r[0]).y() - this->P(t, r[1]).y();
      }
      break;
    case ScalarKind::HeightAboveLowest:
    case ScalarKind::VerticalExtent:
    {
      std::vector<Role> counted;
      for (Role role : AllRoles())
      {
        if (std::find(term.Excluded.begin(), term.Excluded.end(), role) == term.Excluded.end())
        {
          counted.push_back(role);
        }
      }
      for (int t = 0; t < frames; ++t)
      {
        double lowest = Infinity, highest = -Infinity;
        for (Role role : counted)
        {
          const double y = this->P(t, role).y();
          lowest = std::min(lowest, y);
          highest = std::max(highest, y);
        }
        s[t] = term.Kind == ScalarKind::VerticalExtent ? highest - lowest
                                                       : this->P(t, r[0]).y() - lowest;
      }
      break;
    }
    case ScalarKind::JointAngle:
      for (int t = 0; t < frames; ++t)
      {
        const Vector c = this->P(t, r[2]);
        s[t] = AngleDegrees(this->P(t, r[0]) - c, this->P(t, r[1]) - c);
      }
      break;
    case ScalarKind::SegmentAngle:
      for (int t = 0; t < frames; ++t)
      {
        s[t] =
          AngleDegrees(this->P(t, r[0]) - this->P(t, r[1]), this->P(t, r[2]) - this->P(t, r[3]));
      }
      break;
    case ScalarKind::AngleToUp:
      for (int t = 0; t < frames; ++t)
      {
        s[t] = AngleDegrees(this->P(t, r[1]) - this->P(t, r[0]), Vector::UnitY());
      }
      break;
    case ScalarKind::Capsules:
      for (int t = 0; t < frames; ++t)
      {
        double ratio = Infinity;
        for (const Capsule& capsule : term.Capsules)
        {
          ratio = std::min(ratio,
            SquaredCapsuleRatio(
              this->P(t, capsule.A), this->P(t, capsule.B), this->P(t, capsule.Q), capsule));
        }
        s[t] = std::sqrt(ratio);
      }
      break;
    case ScalarKind::Speed:
    {
      const std::vector<Vector> v = this->Velocity(r[0], nullptr, this->Window(term));
      for (int t = 0; t < frames; ++t)
      {
        s[t] = v[t].norm();
      }
      break;
    }
    case ScalarKind::PlaneVelocity:
    {
      const std::vector<Vector> v = this->Velocity(r[3], &r[2], this->Window(term));
      for (int t = 0; t < frames; ++t)
      {
        s[t] = PlaneNormal(this->P(t, r[0]), this->P(t, r[1]), this->P(t, r[2])).dot(v[t]);
      }
      break;
    }
    case ScalarKind::NormalVelocity:
    {
      const std::vector<Vector> v = this->Velocity(r[3], &r[2], this->Window(term));
      for (int t = 0; t < frames; ++t)
      {
        s[t] = (this->P(t, r[1]) - this->P(t, r[0])).normalized().dot(v[t]);
      }
      break;
    }
    case ScalarKind::HorizontalDiameter:
      for (int t = 0; t < frames; ++t)
      {
        double widest = 0;
        for (std::size_t i = 0; i < r.size(); ++i)
        {
          for (std::size_t j = i + 1; j < r.size(); ++j)
          {
            const Vector d = this->P(t, r[i]) - this->P(t, r[j]);
            widest = std::max(widest, d.x() * d.x() + d.z() * d.z());
          }
        }
        s[t] = std::sqrt(widest);
      }
      break;
  }
  return s;
}

std::vector<double> ScalarOf(
  const Motion& motion, const FeatureDefinition& feature, const Rule& rule)
{
  const TermEvaluator evaluator(motion, rule.WindowMs);
  std::vector<double> s = evaluator.Evaluate(feature.Terms[0]);
  for (std::size_t k = 1; k < feature.Terms.size(); ++k)
  {
    const std::vector<double> other = evaluator.Evaluate(feature.Terms[k]);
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
  return s;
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
  if (!MissingRoles(motion.Skel, feature.RolesUsed()).empty())
  {
    return {};
  }
  return ScalarOf(motion, feature, feature.RuleFor(variant));
}

bool ComputeFeatures(const Motion& motion, const FeatureSelection& selection, FeatureMatrix& matrix,
  Diagnostics& diagnostics, FeatureTrace* trace)
{
  if (!RequireRoles(motion.Skel, selection.RolesUsed(), motion.SourcePath, diagnostics))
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
  for (int i = 0; i < count; ++i)
  {
    const FeatureDefinition& feature = *selection.Features[i];
    const Rule& rule = feature.RuleFor(selection.Variant);
    const std::vector<double> s = ScalarOf(motion, feature, rule);
    // Thresholds resolved once, then the hysteresis machine of features.md §2.2 in one pass.
    const double onLimit = rule.On.Limit(measures);
    const double offLimit = rule.Off.Limit(measures);
    // Codes hold the first 64 features (a selection of all 70 is evaluated for traces).
    const std::uint64_t bit = i < 64 ? std::uint64_t(1) << i : 0;
    std::uint8_t state = 0;
    for (int t = 0; t < frames; ++t)
    {
      const bool strict = rule.On.HoldsAt(s[t], onLimit);
      state =
        HysteresisStep(state, strict, rule.Hysteresis ? !rule.Off.HoldsAt(s[t], offLimit) : strict);
      matrix.Bits[static_cast<std::size_t>(t) * count + i] = state;
      matrix.Codes[t] |= state ? bit : 0;
    }
    if (trace)
    {
      AddToTrace(feature, rule, s, measures, columnOfFrame, i, *trace);
    }
  }
  return true;
}

} // namespace mocap
