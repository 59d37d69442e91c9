// SPDX-License-Identifier: BSD-3-Clause
#include "Features/TermEvaluator.h"

#include "Core/VectorClones.h"
#include "Features/Primitives.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace mocap
{
namespace
{
constexpr double RadiansToDegrees = 180.0 / M_PI;
constexpr double Infinity = std::numeric_limits<double>::infinity();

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

// s = n . (d - c), or n . v with a velocity v (three columns), n the unit normal `normal` gives
// for the frame. Two loops rather than a test per frame: each compiles to vector instructions.
template <typename Normal>
mocap_VectorClones void Project(const Normal& normal, PointColumns c, PointColumns d,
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

// (distance(q, axis a-b) / (k |b - a|))^2 of one capsule at frame t, infinite past an open end
// or for a bone of no length. Every candidate computed, then selected: loops over frames of it
// have no branches.
inline double CapsuleRatio(PointColumns a, PointColumns b, PointColumns q, double kSquared,
  double openA, double openB, std::size_t t)
{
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
  return lengthSquared == 0 ? Infinity : scaled;
}

// An open end as infinity added to the squared distance past it (exact: adding 0 changes
// nothing): a select on the flag would keep the loops from vectorizing.
inline double OpenEnd(bool capped)
{
  return capped ? 0.0 : Infinity;
}

// Adds 1 to in[t] where the capsule is surely within `bound` (its squared ratio at most it), 1 to
// near[t] where it is too near a decision to tell (CapsulesWithin). The pointers are restricted
// parameters so that the loop vectorizes without tests for overlap.
mocap_VectorClones void CompareCapsule(PointColumns a, PointColumns b, PointColumns q,
  double kSquared, double openA, double openB, double bound, std::size_t frames,
  double* __restrict in, double* __restrict near)
{
  // The comparisons below err by a few units in the last place (the distance to the axis as
  // |f x a|^2 / |a|^2 instead of |f - (f.a / |a|^2) a|^2, products for quotients); a relative band
  // of 1e-7 leaves them eight orders of magnitude to spare.
  constexpr double Band = 1e-7;
  // Lengths so short that bound times length^4 could underflow are left to the exact path.
  constexpr double ShortestLengthSquared = 1e-60;
  // Near the axis the distance to it cancels (|f|^2 against its part along the axis); its error
  // relative to a distance at the bound stays below 1e-11 while bound k^2 is at least 1e-4.
  constexpr double SmallestScaledBound = 1e-4;
  const bool exactOnly = !(bound * kSquared >= SmallestScaledBound);
  for (std::size_t t = 0; t < frames; ++t)
  {
    const double ax = b.X[t] - a.X[t], ay = b.Y[t] - a.Y[t], az = b.Z[t] - a.Z[t];
    const double lengthSquared = ax * ax + ay * ay + az * az;
    const double fx = q.X[t] - a.X[t], fy = q.Y[t] - a.Y[t], fz = q.Z[t] - a.Z[t];
    const double dot = fx * ax + fy * ay + fz * az;
    const double bx = q.X[t] - b.X[t], by = q.Y[t] - b.Y[t], bz = q.Z[t] - b.Z[t];
    const double toA = (fx * fx + fy * fy + fz * fz) + openA;
    const double toB = (bx * bx + by * by + bz * bz) + openB;
    const double cx = fy * az - fz * ay, cy = fz * ax - fx * az, cz = fx * ay - fy * ax;
    // Past an end the squared distance against bound k^2 |a|^2, along the axis the squared
    // distance times |a|^2 against bound k^2 |a|^4.
    const double allowed = bound * (kSquared * lengthSquared);
    // Tests combined with | and & rather than || and &&, which would branch.
    const bool beforeA = dot < 0;
    const bool pastB = dot > lengthSquared;
    const double distance = beforeA ? toA : pastB ? toB : cx * cx + cy * cy + cz * cz;
    const double limit = (beforeA | pastB) ? allowed : allowed * lengthSquared;
    const double endBand = Band * lengthSquared;
    const bool doubtful = exactOnly | (lengthSquared < ShortestLengthSquared) |
      (std::abs(dot) <= endBand) | (std::abs(dot - lengthSquared) <= endBand) |
      (std::abs(distance - limit) <= Band * limit);
    const bool inside = (lengthSquared != 0) & (distance <= limit) & !doubtful;
    in[t] += inside ? 1.0 : 0.0;
    near[t] += (doubtful & (lengthSquared != 0)) ? 1.0 : 0.0;
  }
}

}

double AngleOfCosine(double cosine)
{
  return std::acos(cosine) * RadiansToDegrees;
}

void TermEvaluator::Transpose(const std::vector<Role>& roles) const
{
  const std::size_t frames = static_cast<std::size_t>(this->Frames);
  const std::size_t stride = 3 * static_cast<std::size_t>(this->M.JointCount());
  std::vector<std::pair<std::size_t, double*>> copies; // joint offset, role's first column
  for (Role role : roles)
  {
    const int joint = this->M.Skel.Roles[static_cast<int>(role)];
    double* column = this->Columns.get() + static_cast<std::size_t>(role) * 3 * frames;
    if (this->Laid[static_cast<int>(role)])
    {
      continue;
    }
    this->Laid[static_cast<int>(role)] = true;
    if (joint < 0)
    {
      // Callers check the roles first; should one be missing, its terms are NaN (never on).
      std::fill(column, column + 3 * frames, std::numeric_limits<double>::quiet_NaN());
      continue;
    }
    copies.emplace_back(3 * static_cast<std::size_t>(joint), column);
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
  std::vector<double> trajectory(c ? 3 * frames : 0), velocity(3 * frames);
  const PointColumns point = this->P(q);
  const double* coordinates[3] = { point.X, point.Y, point.Z };
  if (c)
  {
    const PointColumns centre = this->P(*c);
    const double* centres[3] = { centre.X, centre.Y, centre.Z };
    for (int axis = 0; axis < 3; ++axis)
    {
      double* relative = trajectory.data() + axis * frames;
      for (std::size_t t = 0; t < frames; ++t)
      {
        relative[t] = coordinates[axis][t] - centres[axis][t];
      }
      coordinates[axis] = relative;
    }
  }
  double* velocities[3] = { velocity.data(), velocity.data() + frames,
    velocity.data() + 2 * frames };
  SmoothedVelocity(coordinates, 3, this->Frames, this->M.FrameRate, windowMs, velocities);
  return velocity;
}

// Plane through a, b, c (normal (a - c) x (b - c)) or normal plane of a -> b (normal b - a),
// normalized; signed distance of d from the plane through c, or with a velocity term the velocity
// of d - c along the normal.
mocap_VectorClones void TermEvaluator::Plane(
  const ScalarTerm& term, double windowMs, double* s) const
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
mocap_VectorClones void TermEvaluator::Angle(PointColumns a, PointColumns b, PointColumns c,
  PointColumns d, bool cosines, double* __restrict s) const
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

// min over capsules of (distance(q, axis a-b) / (k |b - a|))^2, then its square root.
mocap_VectorClones void TermEvaluator::Capsules(const ScalarTerm& term, double* __restrict s) const
{
  const std::size_t frames = static_cast<std::size_t>(this->Frames);
  std::fill(s, s + frames, Infinity);
  for (const Capsule& capsule : term.Capsules)
  {
    const PointColumns a = this->P(capsule.A), b = this->P(capsule.B), q = this->P(capsule.Q);
    const double kSquared = capsule.K * capsule.K;
    const double openA = OpenEnd(capsule.CapA), openB = OpenEnd(capsule.CapB);
    for (std::size_t t = 0; t < frames; ++t)
    {
      const double ratio = CapsuleRatio(a, b, q, kSquared, openA, openB, t);
      s[t] = ratio < s[t] ? ratio : s[t];
    }
  }
  for (std::size_t t = 0; t < frames; ++t)
  {
    s[t] = std::sqrt(s[t]);
  }
}

void TermEvaluator::CapsulesWithin(
  const ScalarTerm& term, double bound, std::uint8_t* __restrict within) const
{
  const std::size_t frames = static_cast<std::size_t>(this->Frames);
  // Per frame: the capsules surely within, and those too near a decision to tell.
  std::vector<double> sure(frames, 0.0), unsure(frames, 0.0);
  for (const Capsule& capsule : term.Capsules)
  {
    CompareCapsule(this->P(capsule.A), this->P(capsule.B), this->P(capsule.Q),
      capsule.K * capsule.K, OpenEnd(capsule.CapA), OpenEnd(capsule.CapB), bound, frames,
      sure.data(), unsure.data());
  }
  for (std::size_t t = 0; t < frames; ++t)
  {
    within[t] = sure[t] != 0 ? 1 : 0;
  }
  for (std::size_t t = 0; t < frames; ++t)
  {
    if (unsure[t] != 0 && sure[t] == 0)
    {
      double least = Infinity;
      for (const Capsule& capsule : term.Capsules)
      {
        const double ratio =
          CapsuleRatio(this->P(capsule.A), this->P(capsule.B), this->P(capsule.Q),
            capsule.K * capsule.K, OpenEnd(capsule.CapA), OpenEnd(capsule.CapB), t);
        least = ratio < least ? ratio : least;
      }
      within[t] = least <= bound ? 1 : 0;
    }
  }
}

namespace
{
// The unit horizontal directions (x in [0, n), z in [n, 2n)) averaged over the frames a smoothed
// velocity of `w` frames reads (t+1-h .. t+w-h, h = ceil(w/2), cut at the ends), then normalised:
// the hips sway with every stride, and travel read in their frame of the moment would swing from
// side to side in a straight walk (Bandai's walks: a deviation of 0.078 body lengths a second
// over their frames, the median over the walks; 0.05 averaged).
std::vector<double> MeanDirections(const std::vector<double>& directions, long n, long w)
{
  const long h = (w + 1) / 2;
  std::vector<double> sums(2 * (n + 1), 0.0), mean(2 * n);
  for (long t = 0; t < n; ++t)
  {
    sums[t + 1] = sums[t] + directions[t];
    sums[n + 1 + t + 1] = sums[n + 1 + t] + directions[n + t];
  }
  for (long t = 0; t < n; ++t)
  {
    const long from = std::max(0L, t + 1 - h), to = std::min(n, t + 1 - h + w);
    const double x = sums[to] - sums[from], z = sums[n + 1 + to] - sums[n + 1 + from];
    const double norm = std::sqrt(x * x + z * z);
    mean[t] = norm > 0 ? x / norm : directions[t];
    mean[n + t] = norm > 0 ? z / norm : directions[n + t];
  }
  return mean;
}
}

std::vector<double> TermEvaluator::HipsLeft(Role lhip, Role rhip) const
{
  const std::size_t frames = static_cast<std::size_t>(this->Frames);
  const PointColumns l = this->P(lhip), r = this->P(rhip);
  std::vector<double> left(2 * frames);
  for (std::size_t t = 0; t < frames; ++t)
  {
    const double x = l.X[t] - r.X[t], z = l.Z[t] - r.Z[t];
    const double norm = std::sqrt(x * x + z * z);
    left[t] = norm > 0 ? x / norm : 0.0;
    left[frames + t] = norm > 0 ? z / norm : 0.0;
  }
  return left;
}

void TermEvaluator::Lean(const ScalarTerm& term, double* s) const
{
  constexpr double DegreesPerRadian = 57.29577951308232;
  const std::size_t frames = static_cast<std::size_t>(this->Frames);
  const std::vector<Role>& r = term.Points;
  const std::vector<double> left = this->HipsLeft(r[2], r[3]);
  const PointColumns from = this->P(r[0]), to = this->P(r[1]);
  for (std::size_t t = 0; t < frames; ++t)
  {
    // Along forward = (-left z, 0, left x).
    const double ahead =
      -(to.X[t] - from.X[t]) * left[frames + t] + (to.Z[t] - from.Z[t]) * left[t];
    s[t] = std::atan2(ahead, to.Y[t] - from.Y[t]) * DegreesPerRadian;
  }
}

void TermEvaluator::Travel(const ScalarTerm& term, double windowMs, double* s) const
{
  constexpr double DegreesPerRadian = 57.29577951308232;
  const std::size_t frames = static_cast<std::size_t>(this->Frames);
  const std::vector<Role>& r = term.Points;
  if (term.Kind == ScalarKind::HorizontalSpeed)
  {
    const std::vector<double> v = this->Velocity(r[0], nullptr, windowMs);
    for (std::size_t t = 0; t < frames; ++t)
    {
      s[t] = std::sqrt(v[t] * v[t] + v[2 * frames + t] * v[2 * frames + t]);
    }
    return;
  }
  // Forward = left x up = (-left z, 0, left x).
  const std::size_t hips = term.Kind == ScalarKind::TurnRate ? 0 : 1;
  std::vector<double> left = this->HipsLeft(r[hips], r[hips + 1]);
  if (term.Kind == ScalarKind::TurnRate)
  {
    // d forward / dt along left, in radians per second, is how fast forward turns to the left.
    std::vector<double> forward(2 * frames), turn(2 * frames);
    for (std::size_t t = 0; t < frames; ++t)
    {
      forward[t] = -left[frames + t];
      forward[frames + t] = left[t];
    }
    const double* in[2] = { forward.data(), forward.data() + frames };
    double* out[2] = { turn.data(), turn.data() + frames };
    SmoothedVelocity(in, 2, this->Frames, this->M.FrameRate, windowMs, out);
    for (std::size_t t = 0; t < frames; ++t)
    {
      s[t] = (turn[t] * left[t] + turn[frames + t] * left[frames + t]) * DegreesPerRadian;
    }
    return;
  }
  left = MeanDirections(
    left, static_cast<long>(frames), VelocityWindowFrames(windowMs, this->M.FrameRate));
  const std::vector<double> v = this->Velocity(r[0], nullptr, windowMs);
  const bool forward = term.Kind == ScalarKind::ForwardVelocity;
  for (std::size_t t = 0; t < frames; ++t)
  {
    const double vx = v[t], vz = v[2 * frames + t], lx = left[t], lz = left[frames + t];
    s[t] = forward ? -vx * lz + vz * lx : vx * lx + vz * lz;
  }
}

mocap_VectorClones void TermEvaluator::Evaluate(
  const ScalarTerm& term, double windowOverrideMs, bool cosines, std::vector<double>& values) const
{
  const std::size_t frames = static_cast<std::size_t>(this->Frames);
  values.resize(frames);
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
    case ScalarKind::ForwardVelocity:
    case ScalarKind::LeftwardVelocity:
    case ScalarKind::HorizontalSpeed:
    case ScalarKind::TurnRate:
      this->Travel(term, this->Window(term, windowOverrideMs), s);
      break;
    case ScalarKind::ForwardLean:
      this->Lean(term, s);
      break;
  }
}

} // namespace mocap
