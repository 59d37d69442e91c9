// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file Motion.h
 * @brief A recorded motion: skeleton, per-frame channel values and joint world positions.
 *
 * Positions are one contiguous array, frame-major: the position of joint j in frame f starts at
 * Positions[3 * (f * JointCount + j)]. Units and axes are the file's (no rescaling, no axis swap).
 */
#ifndef mocap_Motion_h
#define mocap_Motion_h

#include "Core/Skeleton.h"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace mocap
{

struct Motion
{
  Skeleton Skel;
  std::string SourcePath;
  double FrameRate = 120.0;
  int FrameCount = 0;
  /// FrameCount x Skel.ChannelCount() values, rotations in radians. Empty for motions built from
  /// positions only (e.g. converted back from VTK polydata).
  std::vector<double> ChannelValues;
  /// FrameCount x JointCount x 3 world positions.
  std::vector<double> Positions;

  int JointCount() const { return this->Skel.JointCount(); }
  double Duration() const { return this->FrameRate > 0 ? this->FrameCount / this->FrameRate : 0; }

  Eigen::Map<const Eigen::Vector3d> Position(int frame, int joint) const
  {
    return Eigen::Map<const Eigen::Vector3d>(
      this->Positions.data() + 3 * (static_cast<std::size_t>(frame) * this->JointCount() + joint));
  }
  /// Position of the joint playing `role`; the role must be mapped.
  Eigen::Map<const Eigen::Vector3d> Position(int frame, Role role) const
  {
    return this->Position(frame, this->Skel.RoleJoint(role));
  }

  /// Axis-aligned bounds over all joints and frames: {xmin, xmax, ymin, ymax, zmin, zmax}.
  std::array<double, 6> Bounds() const;
};

/// The motion mirrored left to right: positions reflected in the plane x = 0 and every left
/// role swapped with its right one, so a left kick becomes a right kick that every relational
/// feature reads as such (reflection alone would turn the body's handedness; the swap turns it
/// back). Channel values are dropped: they would describe the unmirrored motion.
Motion MirroredMotion(const Motion& motion);

} // namespace mocap

#endif
