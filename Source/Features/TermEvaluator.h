// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file TermEvaluator.h
 * @brief The scalars of the relational features' terms (plane distances, angles, capsule
 * ratios, speeds ...) for every frame of a motion, from its role positions laid out a column per
 * coordinate, in loops that compile to vector instructions.
 */
#ifndef mocap_TermEvaluator_h
#define mocap_TermEvaluator_h

#include "Core/Motion.h"
#include "Features/FeatureTable.h"

#include <array>
#include <cmath>
#include <cstdint>
#include <memory>
#include <vector>

namespace mocap
{

/// An angle in degrees from its cosine, as every angle feature computes it.
double AngleOfCosine(double cosine);

/// One role's positions over the frames, a column per coordinate.
struct PointColumns
{
  const double* X;
  const double* Y;
  const double* Z;
};

/// The terms' scalars, frame after frame, from the positions of the motion's roles laid out a
/// column per coordinate: every loop over frames reads contiguous arrays, keeps its branches as
/// selects and so compiles to vector instructions. The arithmetic is Eigen's, operation for
/// operation (sums left to right, normalizing divides by the square root), so the bits are those
/// of the per-frame vector code this replaced (FeatureDigestTest).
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

  /// The term's scalar per frame into `values` (resized to the frames, every one written);
  /// angles as their cosines when `cosines` is set.
  void Evaluate(const ScalarTerm& term, double windowOverrideMs, bool cosines,
    std::vector<double>& values) const;

  /// For a Capsules term: per frame 1 where the least squared capsule ratio (Evaluate's scalar
  /// before its square root) is at most `bound`, else 0, bit for bit as thresholding Evaluate's
  /// ratios would decide, but without a division: each capsule is compared as distance squared
  /// against bound times length squared, and only a frame within 1e-7 of a decision (or of a
  /// capsule's end) is computed as Evaluate computes it.
  void CapsulesWithin(const ScalarTerm& term, double bound, std::uint8_t* within) const;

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
  // The travel kinds (set C): horizontal velocity in the hips' frame, and the turn rate.
  void Travel(const ScalarTerm& term, double windowMs, double* s) const;
  // ForwardLean (set C): how far b - a leans towards the hips' forward, in degrees.
  void Lean(const ScalarTerm& term, double* s) const;
  // The unit horizontal line from rhip to lhip per frame: x in [0, frames), z in [frames, 2
  // frames).
  std::vector<double> HipsLeft(Role lhip, Role rhip) const;

  const Motion& M;
  int Frames;
  // Positions by role, coordinate and frame; filled for a role when it is first read.
  std::unique_ptr<double[]> Columns;
  mutable std::array<bool, RoleCount> Laid{};
};

} // namespace mocap

#endif
