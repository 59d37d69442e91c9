// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file ForwardKinematics.h
 * @brief Joint world positions from channel values, for BVH and ASF/AMC joint models alike.
 */
#ifndef mocap_ForwardKinematics_h
#define mocap_ForwardKinematics_h

#include "Core/Skeleton.h"

#include <Eigen/Core>

#include <cstddef>
#include <vector>

namespace mocap
{
struct Motion;

/// Euler rotation R(order[0], angles[0]) * R(order[1], angles[1]) * R(order[2], angles[2]),
/// angles in radians, axes 0 = X, 1 = Y, 2 = Z.
Eigen::Matrix3d EulerRotation(const std::array<int, 3>& order, const std::array<double, 3>& angles);

/// Evaluates a skeleton's joint positions frame by frame. Build it once per skeleton; it holds the
/// per-joint channel lookup so the frame loop touches only contiguous arrays.
class ForwardKinematics
{
public:
  explicit ForwardKinematics(const Skeleton& skeleton);

  /// Writes frameCount x JointCount x 3 positions for frameCount rows of channel values.
  void Compute(const double* channelValues, std::size_t frameCount, double* positions);

  /// Frames evaluated together, joint by joint: each step is then a short loop over frames that
  /// the compiler turns into vector instructions, and each joint's branches are taken once.
  static constexpr std::size_t FrameBlock = 8;

private:
  void ComputeBlock(const double* values, std::size_t frames, double* positions);

  struct JointPlan
  {
    int Parent;
    JointModel Model;
    Eigen::Vector3d Offset;
    std::array<int, 3> RotationAxes;       // multiplication order
    std::array<int, 3> RotationChannel;    // value index per entry of RotationAxes, -1 when absent
    std::array<int, 3> TranslationChannel; // value index per axis X, Y, Z, -1 when absent
    bool HasRotation;
    bool HasTranslation;
    bool Rootless; // an ASF root or a joint without parent: its frame starts from the world's
    // A joint's world rotation is W = S K: S evaluated per frame, K constant. A bone turning in
    // its axis frame C has S = S(parent) (K(parent) C) R(angles) and K = C^-1, one 3x3 product a
    // frame where W(parent) C R C^-1 takes two; a joint that does not turn shares its parent's.
    Eigen::Matrix3d Turn;     // K(parent) C (or C for a rootless joint), applied before R
    bool Turns;               // Turn is not the identity
    Eigen::Matrix3d Constant; // K
    bool ConstantIsIdentity;
    Eigen::Vector3d ConstantOffset; // K * Offset, for bones without translation channels
  };
  std::vector<JointPlan> Plans;
  int ValuesPerFrame = 0;
  // S and the position of each joint for the block's frames (ForwardKinematics.cxx lays them out).
  std::vector<double> Rotations;
  std::vector<double> Positions;
  std::vector<double> Padded; // the last, partial block of channel values
};

/// Recomputes motion.Positions from motion.ChannelValues.
void ComputePositions(Motion& motion);

} // namespace mocap

#endif
