// SPDX-License-Identifier: BSD-3-Clause
#include "Features/RelationalFeatures.h"

#include "Core/Motion.h"
#include "Features/Primitives.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <memory>
#include <utility>

namespace mocap
{
namespace
{
using Vector = Eigen::Vector3d;
constexpr double RadiansToDegrees = 180.0 / M_PI;
constexpr double Infinity = std::numeric_limits<double>::infinity();

double AngleOfCosine(double cosine)
{
  return std::acos(cosine) * RadiansToDegrees;
}

// Threshold::HoldsAt of the angles whose cosines are given, without acos where the cosine is
// clear of the limit's: the angle falls as the cosine rises, and a cosine more than 1e-9 from
// the limit's puts the angle more than 5.7e-8 degrees from the limit (|d acos / dc| >= 1), far
// beyond the rounding of either side. Within that band the angle is computed as the scalar path
// computes it, so the result is bit for bit the same.
void AngleHoldsAt(const Threshold& threshold, const std::vector<double>& cosines, double limit,
  std::vector<std::uint8_t>& holds)
{
  constexpr double Band = 1e-9;
  const double limitCosine = std::cos(limit / RadiansToDegrees);
  const bool above = threshold.Op == Compare::Greater || threshold.Op == Compare::GreaterEqual;
  const std::size_t frames = cosines.size();
  int nearLimit = 0;
  for (std::size_t t = 0; t < frames; ++t)
  {
    holds[t] = above ? cosines[t] < limitCosine : cosines[t] > limitCosine;
    nearLimit += std::abs(cosines[t] - limitCosine) <= Band ? 1 : 0;
  }
  for (std::size_t t = 0; t < frames && nearLimit > 0; ++t)
  {
    if (std::abs(cosines[t] - limitCosine) <= Band)
    {
      holds[t] = threshold.HoldsAt(AngleOfCosine(cosines[t]), limit);
    }
  }
}

// Eigen's norm() and normalized() of (x, y, z): the sum left to right, a zero vector unchanged.
// The square root is taken of a safe value rather than under a condition, so loops vectorize.
inline double Norm(double x, double y, double z)
{
  return std::sqrt(x * x + y * y + z * z);
}
inline void Normalize(double& x, double& y, double& z)
{
  const double squared = x * x + y * y + z * z;
  const double norm = std::sqrt(squared > 0 ? squared : 1.0);
  x /= norm;
  y /= norm;
  z /= norm;
}

// One role's positions over the frames, a column per coordinate.
struct PointColumns
{
  const double* X;
  const double* Y;
  const double* Z;
};

// The terms' scalars, frame after frame, from the positions of the motion's roles laid out a
// column per coordinate: every loop below reads contiguous arrays, keeps its branches as selects
// and so compiles to vector instructions. The arithmetic is Eigen's, operation for operation
// (sums left to right, normalizing divides by the square root), so the bits are those of the
// per-frame vector code this replaced (FeatureDigestTest).
class TermEvaluator
{
public:
  /// Lays out the positions of `roles` (the rest on first use).
  TermEvaluator(const Motion& motion, const std::vector<Role>& roles)
    : M(motion)
    , Frames(motion.FrameCount)
    // Not value-initialized: every column a term reads is written first.
    , Columns(new double[static_cast<std::size_t>(RoleCount) * 3 * motion.FrameCount])
  {
    this->Transpose(roles);
  }

  /// The term's scalar per frame; angles as their cosines when `cosines` is set.
  std::vector<double> Evaluate(
    const ScalarTerm& term, double windowOverrideMs, bool cosines = false) const;

private:
  PointColumns P(Role role) const
  {
    if (!this->Laid[static_cast<int>(role)])
    {
      this->Transpose({ role });
    }
    const std::size_t frames = static_cast<std::size_t>(this->Frames);
    const double* column = this->Columns.get() + static_cast<std::size_t>(role) * 3 * frames;
    return { column, column + frames, column + 2 * frames };
  }
  void Transpose(const std::vector<Role>& roles) const;
  double Window(const ScalarTerm& term, double windowOverrideMs) const
  {
    if (windowOverrideMs == MisScaledWindowMs)
    {
      return std::ceil(this->M.FrameRate / 10.0);
    }
    return windowOverrideMs != 0 ? windowOverrideMs : term.WindowMs;
  }
  // Smoothed velocity of q - c (c may be absent: the velocity of q), a column per coordinate.
  std::vector<double> Velocity(Role q, const Role* c, double windowMs) const;
  void Plane(const ScalarTerm& term, double windowMs, double* s) const;
  void Angle(
    PointColumns a, PointColumns b, PointColumns c, PointColumns d, bool cosines, double* s) const;
  void Capsules(const ScalarTerm& term, double* s) const;

  const Motion& M;
  int Frames;
  // Positions by role, coordinate and frame; filled for a role when it is first read.
  std::unique_ptr<double[]> Columns;
  mutable std::array<bool, RoleCount> Laid{};
};

void TermEvaluator::Transpose(const std::vector<Role>& roles) const
{
  const std::size_t frames = static_cast<std::size_t>(this->Frames);
  const std::size_t stride = 3 * static_cast<std::size_t>(this->M.JointCount());
  std::vector<std::pair<std::size_t, double*>> copies; // joint offset, role's first column
  for (Role role : roles)
  {
    const int joint = this->M.Skel.Roles[static_cast<int>(role)];
    if (joint >= 0 && !this->Laid[static_cast<int>(role)])
    {
      this->Laid[static_cast<int>(role)] = true;
      copies.emplace_back(3 * static_cast<std::size_t>(joint),
        this->Columns.get() + static_cast<std::size_t>(role) * 3 * frames);
    }
  }
  // Frame after frame, so the positions stream in order; the columns' current lines stay in the
  // first-level cache.
  const double* positions = this->M.Positions.data();
  for (std::size_t t = 0; t < frames; ++t)
  {
    const double* frame = positions + t * stride;
    for (const auto& [offset, column] : copies)
    {
      column[t] = frame[offset];
      column[frames + t] = frame[offset + 1];
      column[2 * frames + t] = frame[offset + 2];
    }
  }
}

std::vector<double> TermEvaluator::Velocity(Role q, const Role* c, double windowMs) const
{
  const std::size_t frames = static_cast<std::size_t>(this->Frames);
  std::vector<double> trajectory(frames), velocity(3 * frames);
  const PointColumns point = this->P(q);
  const PointColumns centre = c ? this->P(*c) : point;
  const double* coordinates[3][2] = { { point.X, centre.X }, { point.Y, centre.Y },
    { point.Z, centre.Z } };
  for (int axis = 0; axis < 3; ++axis)
  {
    const double* x = coordinates[axis][0];
    const double* y = coordinates[axis][1];
    for (std::size_t t = 0; t < frames; ++t)
    {
      trajectory[t] = c ? x[t] - y[t] : x[t];
    }
    SmoothedVelocity(trajectory.data(), this->Frames, this->M.FrameRate, windowMs,
      velocity.data() + axis * frames);
  }
  return velocity;
}

// s = n . (d - c), or n . v with a velocity v (three columns), n the unit normal `normal` gives
// for the frame. Two loops rather than a test per frame: each compiles to vector instructions.
template <typename Normal>
void Project(const Normal& normal, PointColumns c, PointColumns d,
  const std::vector<double>& velocity, std::size_t frames, double* __restrict s)
{
  if (!velocity.empty())
  {
    const double* v = velocity.data();
    for (std::size_t t = 0; t < frames; ++t)
    {
      double nx, ny, nz;
      normal(t, nx, ny, nz);
      s[t] = nx * v[t] + ny * v[frames + t] + nz * v[2 * frames + t];
    }
    return;
  }
  for (std::size_t t = 0; t < frames; ++t)
  {
    double nx, ny, nz;
    normal(t, nx, ny, nz);
    s[t] = nx * (d.X[t] - c.X[t]) + ny * (d.Y[t] - c.Y[t]) + nz * (d.Z[t] - c.Z[t]);
  }
}

// Plane through a, b, c (normal (a - c) x (b - c)) or normal plane of a -> b (normal b - a),
// normalized; signed distance of d from the plane through c, or with a velocity term the velocity
// of d - c along the normal.
void TermEvaluator::Plane(const ScalarTerm& term, double windowMs, double* s) const
{
  const std::vector<Role>& r = term.Points;
  const PointColumns a = this->P(r[0]), b = this->P(r[1]), c = this->P(r[2]), d = this->P(r[3]);
  std::vector<double> velocity;
  if (term.Kind == ScalarKind::PlaneVelocity || term.Kind == ScalarKind::NormalVelocity)
  {
    velocity = this->Velocity(r[3], &r[2], windowMs);
  }
  const std::size_t frames = static_cast<std::size_t>(this->Frames);
  if (term.Kind == ScalarKind::NormalPlane || term.Kind == ScalarKind::NormalVelocity)
  {
    Project(
      [a, b](std::size_t t, double& nx, double& ny, double& nz)
      {
        nx = b.X[t] - a.X[t];
        ny = b.Y[t] - a.Y[t];
        nz = b.Z[t] - a.Z[t];
        Normalize(nx, ny, nz);
      },
      c, d, velocity, frames, s);
    return;
  }
  Project(
    [a, b, c](std::size_t t, double& nx, double& ny, double& nz)
    {
      const double ux = a.X[t] - c.X[t], uy = a.Y[t] - c.Y[t], uz = a.Z[t] - c.Z[t];
      const double vx = b.X[t] - c.X[t], vy = b.Y[t] - c.Y[t], vz = b.Z[t] - c.Z[t];
      nx = uy * vz - uz * vy;
      ny = uz * vx - ux * vz;
      nz = ux * vy - uy * vx;
      Normalize(nx, ny, nz);
    },
    c, d, velocity, frames, s);
}

// Angle in degrees between a - b and c - d.
void TermEvaluator::Angle(PointColumns a, PointColumns b, PointColumns c, PointColumns d,
  bool cosines, double* __restrict s) const
{
  const std::size_t frames = static_cast<std::size_t>(this->Frames);
  for (std::size_t t = 0; t < frames; ++t)
  {
    const double ux = a.X[t] - b.X[t], uy = a.Y[t] - b.Y[t], uz = a.Z[t] - b.Z[t];
    const double vx = c.X[t] - d.X[t], vy = c.Y[t] - d.Y[t], vz = c.Z[t] - d.Z[t];
    const double norms = Norm(ux, uy, uz) * Norm(vx, vy, vz);
    const double ratio = (ux * vx + uy * vy + uz * vz) / (norms > 0 ? norms : 1.0);
    s[t] = norms > 0 ? (ratio < -1.0 ? -1.0 : (1.0 < ratio ? 1.0 : ratio)) : 1.0;
  }
  for (std::size_t t = 0; t < frames && !cosines; ++t)
  {
    s[t] = AngleOfCosine(s[t]);
  }
}

// min over capsules of (distance(q, axis a-b) / (k |b - a|))^2, infinite past an open end, then
// its square root.
void TermEvaluator::Capsules(const ScalarTerm& term, double* __restrict s) const
{
  const std::size_t frames = static_cast<std::size_t>(this->Frames);
  std::fill(s, s + frames, Infinity);
  for (const Capsule& capsule : term.Capsules)
  {
    const PointColumns a = this->P(capsule.A), b = this->P(capsule.B), q = this->P(capsule.Q);
    const double kSquared = capsule.K * capsule.K;
    // An open end as infinity added to the squared distance past it (exact: adding 0 changes
    // nothing): a select on the flag would keep the loop from vectorizing.
    const double openA = capsule.CapA ? 0.0 : Infinity, openB = capsule.CapB ? 0.0 : Infinity;
    for (std::size_t t = 0; t < frames; ++t)
    {
      // Every candidate computed, then selected: a loop without branches.
      const double ax = b.X[t] - a.X[t], ay = b.Y[t] - a.Y[t], az = b.Z[t] - a.Z[t];
      const double lengthSquared = ax * ax + ay * ay + az * az;
      const double safeLengthSquared = lengthSquared == 0 ? 1.0 : lengthSquared;
      const double fx = q.X[t] - a.X[t], fy = q.Y[t] - a.Y[t], fz = q.Z[t] - a.Z[t];
      const double along = (fx * ax + fy * ay + fz * az) / safeLengthSquared;
      const double ex = fx - along * ax, ey = fy - along * ay, ez = fz - along * az;
      const double bx = q.X[t] - b.X[t], by = q.Y[t] - b.Y[t], bz = q.Z[t] - b.Z[t];
      const double toA = (fx * fx + fy * fy + fz * fz) + openA;
      const double toB = (bx * bx + by * by + bz * bz) + openB;
      const double toAxis = ex * ex + ey * ey + ez * ez;
      const double distanceSquared = along < 0 ? toA : along > 1 ? toB : toAxis;
      const double scaled = distanceSquared / (kSquared * safeLengthSquared);
      const double ratio = lengthSquared == 0 ? Infinity : scaled;
      s[t] = ratio < s[t] ? ratio : s[t];
    }
  }
  for (std::size_t t = 0; t < frames; ++t)
  {
    s[t] = std::sqrt(s[t]);
  }
}

std::vector<double> TermEvaluator::Evaluate(
  const ScalarTerm& term, double windowOverrideMs, bool cosines) const
{
  const std::size_t frames = static_cast<std::size_t>(this->Frames);
  std::vector<double> values(frames);
  double* s = values.data();
  const std::vector<Role>& r = term.Points;
  switch (term.Kind)
  {
    case ScalarKind::Plane:
    case ScalarKind::PlaneVelocity:
    case ScalarKind::NormalPlane:
    case ScalarKind::NormalVelocity:
      this->Plane(term, this->Window(term, windowOverrideMs), s);
      break;
    case ScalarKind::HeightDifference:
    {
      const double* y0 = this->P(r[0]).Y;
      const double* y1 = this->P(r[1]).Y;
      for (std::size_t t = 0; t < frames; ++t)
      {
        s[t] = y0[t] - y1[t];
      }
      break;
    }
    case ScalarKind::HeightAboveLowest:
    case ScalarKind::VerticalExtent:
    {
      std::vector<double> lowest(frames, Infinity), highest(frames, -Infinity);
      for (Role role : AllRoles())
      {
        if (std::find(term.Excluded.begin(), term.Excluded.end(), role) != term.Excluded.end())
        {
          continue;
        }
        const double* y = this->P(role).Y;
        for (std::size_t t = 0; t < frames; ++t)
        {
          lowest[t] = y[t] < lowest[t] ? y[t] : lowest[t];
          highest[t] = highest[t] < y[t] ? y[t] : highest[t];
        }
      }
      const double* y0 = term.Kind == ScalarKind::VerticalExtent ? nullptr : this->P(r[0]).Y;
      for (std::size_t t = 0; t < frames; ++t)
      {
        s[t] = y0 ? y0[t] - lowest[t] : highest[t] - lowest[t];
      }
      break;
    }
    case ScalarKind::JointAngle:
      this->Angle(this->P(r[0]), this->P(r[2]), this->P(r[1]), this->P(r[2]), cosines, s);
      break;
    case ScalarKind::SegmentAngle:
      this->Angle(this->P(r[0]), this->P(r[1]), this->P(r[2]), this->P(r[3]), cosines, s);
      break;
    case ScalarKind::AngleToUp:
    {
      // The up vector as a point one unit above the origin, and the origin.
      const std::vector<double> zero(frames, 0.0), one(frames, 1.0);
      const PointColumns up{ zero.data(), one.data(), zero.data() };
      const PointColumns origin{ zero.data(), zero.data(), zero.data() };
      this->Angle(this->P(r[1]), this->P(r[0]), up, origin, cosines, s);
      break;
    }
    case ScalarKind::Capsules:
      this->Capsules(term, s);
      break;
    case ScalarKind::Speed:
    {
      const std::vector<double> v =
        this->Velocity(r[0], nullptr, this->Window(term, windowOverrideMs));
      for (std::size_t t = 0; t < frames; ++t)
      {
        s[t] = Norm(v[t], v[frames + t], v[2 * frames + t]);
      }
      break;
    }
    case ScalarKind::HorizontalDiameter:
    {
      std::fill(s, s + frames, 0.0);
      for (std::size_t i = 0; i < r.size(); ++i)
      {
        for (std::size_t j = i + 1; j < r.size(); ++j)
        {
          const PointColumns p = this->P(r[i]), q = this->P(r[j]);
          for (std::size_t t = 0; t < frames; ++t)
          {
            const double dx = p.X[t] - q.X[t], dz = p.Z[t] - q.Z[t];
            const double squared = dx * dx + dz * dz;
            s[t] = s[t] < squared ? squared : s[t];
          }
        }
      }
      for (std::size_t t = 0; t < frames; ++t)
      {
        s[t] = std::sqrt(s[t]);
      }
      break;
    }
  }
  return values;
}

bool IsAngle(ScalarKind kind)
{
  return kind == ScalarKind::JointAngle || kind == ScalarKind::SegmentAngle ||
    kind == ScalarKind::AngleToUp;
}

// Threshold::HoldsAt for every frame, the comparison chosen once.
void HoldsAt(const Threshold& threshold, const std::vector<double>& s, double limit,
  std::vector<std::uint8_t>& holds)
{
  const std::size_t frames = s.size();
  switch (threshold.Op)
  {
    case Compare::Greater:
      for (std::size_t t = 0; t < frames; ++t)
      {
        holds[t] = s[t] > limit;
      }
      break;
    case Compare::GreaterEqual:
      for (std::size_t t = 0; t < frames; ++t)
      {
        holds[t] = s[t] >= limit;
      }
      break;
    case Compare::Less:
      for (std::size_t t = 0; t < frames; ++t)
      {
        holds[t] = s[t] < limit;
      }
      break;
    case Compare::LessEqual:
      for (std::size_t t = 0; t < frames; ++t)
      {
        holds[t] = s[t] <= limit;
      }
      break;
  }
}

std::vector<double> ScalarOf(
  const TermEvaluator& evaluator, const FeatureDefinition& feature, const Rule& rule)
{
  std::vector<double> s = evaluator.Evaluate(feature.Terms[0], rule.WindowMs);
  for (std::size_t k = 1; k < feature.Terms.size(); ++k)
  {
    const std::vector<double> other = evaluator.Evaluate(feature.Terms[k], rule.WindowMs);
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
  return ScalarOf(TermEvaluator(motion, feature.RolesUsed()), feature, feature.RuleFor(variant));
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
  const TermEvaluator evaluator(motion, selection.RolesUsed());
  std::vector<std::uint8_t> strict(frames), stays(frames);
  for (int i = 0; i < count; ++i)
  {
    const FeatureDefinition& feature = *selection.Features[i];
    const Rule& rule = feature.RuleFor(selection.Variant);
    // A lone angle is thresholded on its cosine (no acos but near the limits); traces need the
    // angles themselves.
    const bool inCosines =
      !trace && feature.Terms.size() == 1 && !feature.Absolute && IsAngle(feature.Terms[0].Kind);
    const std::vector<double> s = inCosines
      ? evaluator.Evaluate(feature.Terms[0], rule.WindowMs, true)
      : ScalarOf(evaluator, feature, rule);
    const auto holdsAt = inCosines ? AngleHoldsAt : HoldsAt;
    // Thresholds resolved once, then the hysteresis machine of features.md §2.2 in one pass.
    const double onLimit = rule.On.Limit(measures);
    const double offLimit = rule.Off.Limit(measures);
    // Codes hold the first 64 features (a selection of all 70 is evaluated for traces).
    holdsAt(rule.On, s, onLimit, strict);
    // Where the off test fails the state stays; without hysteresis nothing but the on test holds
    // it (HysteresisStep with both tests the same).
    std::fill(stays.begin(), stays.end(), 0);
    if (rule.Hysteresis)
    {
      holdsAt(rule.Off, s, offLimit, stays);
      for (std::uint8_t& stay : stays)
      {
        stay ^= 1;
      }
    }
    // HysteresisStep of 0/1 values, without branches.
    std::uint8_t state = 0;
    std::uint8_t* bits = matrix.Bits.data() + i;
    std::uint64_t* codes = matrix.Codes.data();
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
