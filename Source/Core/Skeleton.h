// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file Skeleton.h
 * @brief A joint hierarchy with its channel layout, in file units and file axes.
 *
 * One Joint per point whose position the motion tracks: for ASF the root and the far end of every
 * bone, for BVH every joint origin and every End Site (named `<Parent>_Nub`). Joints are stored so
 * that parents precede children, which lets forward kinematics run in one pass.
 */
#ifndef mocap_Skeleton_h
#define mocap_Skeleton_h

#include "Core/Roles.h"

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace mocap
{

/// What one motion value drives. Rotations are stored in radians, translations in file units.
enum class Channel : std::uint8_t
{
  XPosition,
  YPosition,
  ZPosition,
  XRotation,
  YRotation,
  ZRotation,
};

std::string_view ChannelName(Channel channel);

inline bool IsRotation(Channel channel)
{
  return channel == Channel::XRotation || channel == Channel::YRotation ||
    channel == Channel::ZRotation;
}

/// How a joint's own rotation and translation act, which is where ASF and BVH differ.
enum class JointModel : std::uint8_t
{
  /// BVH: position = parent position + parent world rotation * (offset, or translation channels
  /// when the joint has them, which replace the offset); the joint's rotation moves its children.
  Bvh,
  /// ASF bone: W = W(parent) * Axis * R(dofs) * Axis^-1; far end = parent's end + W * offset.
  AsfBone,
  /// ASF root: position = offset (:root position) + translation channels; W = Axis * R * Axis^-1.
  AsfRoot,
};

struct Joint
{
  std::string Name;
  int Parent = -1;
  /// Rest vector from the parent's point to this joint's point (ASF: direction * length).
  Eigen::Vector3d Offset = Eigen::Vector3d::Zero();
  /// Order of this joint's values within a frame of the motion data.
  std::vector<Channel> Channels;
  /// Axes (0 = X, 1 = Y, 2 = Z) of the Euler rotation, multiplied left to right: {2, 1, 0} is
  /// Rz * Ry * Rx. BVH takes it from the channel order, ASF from the `axis` order string.
  std::array<int, 3> RotationOrder = { 2, 1, 0 };
  /// ASF `axis` (or root `orientation`) as a matrix C; identity for BVH.
  Eigen::Matrix3d Axis = Eigen::Matrix3d::Identity();
  JointModel Model = JointModel::Bvh;
  bool IsEndSite = false;
  /// ASF dof limits in radians (translations in file units), one pair per channel; may be empty.
  std::vector<std::array<double, 2>> Limits;
};

struct Skeleton
{
  std::string Name;
  std::vector<Joint> Joints;
  /// Joint index per canonical role, -1 when unmapped.
  RoleTable Roles = MakeUnmappedRoles();
  /// "asf", "cmu-bvh", "bandai-bvh", "motionbuilder-bvh", "inferred (names)", "inferred
  /// (topology)", "inferred (names, topology)", "role-map", "polydata" or "none".
  std::string RoleConventionName = "none";
  /// Per role, how it got its joint or why it has none (RoleInference.h), for messages.
  std::array<std::string, RoleCount> RoleRules;
  /// ASF `:units`: kept for reference; positions stay in raw file units (length is not applied).
  double LengthUnit = 1.0;
  double MassUnit = 1.0;
  /// True for skeletons read from ASF (Acclaim lengths are inches times LengthUnit).
  bool IsAcclaim = false;

  int JointCount() const { return static_cast<int>(this->Joints.size()); }
  /// Index of the joint named `name`, or -1.
  int FindJoint(std::string_view name) const;
  /// Total number of motion values per frame.
  int ChannelCount() const;
  /// Index of each joint's first value within a frame.
  std::vector<int> ChannelStarts() const;
  /// Joint index playing `role`, or -1.
  int RoleJoint(Role role) const { return this->Roles[static_cast<int>(role)]; }
  /// Per joint, the roles it plays joined by commas ("neck,lclavicle,rclavicle"), or "".
  std::vector<std::string> JointRoleNames() const;
  /// "a, b, c" over all joint names, for messages.
  std::string JointNameList() const;

  static RoleTable MakeUnmappedRoles()
  {
    RoleTable roles;
    roles.fill(-1);
    return roles;
  }
};

} // namespace mocap

#endif
