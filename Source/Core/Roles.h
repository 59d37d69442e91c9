// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file Roles.h
 * @brief The 24 canonical body roles of DataModel.md, "Canonical roles" and how skeleton joints map
 * onto them.
 *
 * Features never name file joints; they name roles. A skeleton carries, per role, the index of the
 * joint whose position plays it (or -1). Built-in conventions cover CMU/HDM05 ASF, CMU cgspeed BVH
 * and Bandai Namco BVH; any other skeleton takes a role-map text file.
 */
#ifndef mocap_Roles_h
#define mocap_Roles_h

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace mocap
{

class Diagnostics;
struct Skeleton;

enum class Role : int
{
  Root,
  LHip,
  LKnee,
  LAnkle,
  LToes,
  RHip,
  RKnee,
  RAnkle,
  RToes,
  Belly,
  Chest,
  Neck,
  Head,
  HeadTop,
  LClavicle,
  LShoulder,
  LElbow,
  LWrist,
  LFingers,
  RClavicle,
  RShoulder,
  RElbow,
  RWrist,
  RFingers,
};

constexpr int RoleCount = 24;

/// Per role, the joint index that plays it, or -1.
using RoleTable = std::array<int, RoleCount>;

/// The role's standard name, as the toolbox spells it ("root", "lhip", ..., "rfingers").
std::string_view RoleName(Role role);
std::optional<Role> RoleFromName(std::string_view name);
std::vector<Role> AllRoles();

/// A named joint-naming convention: for each role, the joint name that plays it ('|' separates
/// alternatives, the first one present wins).
struct RoleConvention
{
  std::string_view Name;
  std::array<std::string_view, RoleCount> JointNames;
};

/// The built-in conventions: "asf" (CMU/HDM05), "cmu-bvh" (cgspeed), "bandai-bvh",
/// "motionbuilder-bvh" (Hips/Ab/Chest/LeftCollar/LeftHip... naming).
const std::vector<RoleConvention>& BuiltInRoleConventions();

/// The built-in convention that names the most joints of the skeleton (its root among them), and
/// how many roles it maps; nullptr (0) when none names the root.
const RoleConvention* MatchBuiltInConvention(const Skeleton& skeleton, int& matchedRoles);

/// Maps every role the convention names a joint of the skeleton for, the others unmapped.
void ApplyRoleConvention(const RoleConvention& convention, Skeleton& skeleton);

/// Maps roles with the built-in convention that matches the most joint names (at least half of the
/// roles); leaves every role unmapped when none does. Returns the convention name or "none".
std::string ApplyBuiltInRoles(Skeleton& skeleton);

/// Reads a role map and applies it over the skeleton's current roles: each `role joint name` line
/// (the joint name is the rest of the line, '#' starts a comment) maps that role; roles the map
/// does not name keep their mapping. A `[pattern]` line (shell-style, `*` and `?`) starts a
/// section that applies only to files whose name matches it; lines before any section apply to
/// every file. With an empty `fileName` every line applies. Unknown roles and joints absent from
/// the skeleton are errors (in sections that apply); a failed map leaves the skeleton as it was.
bool ApplyRoleMapString(std::string_view text, std::string_view path, Skeleton& skeleton,
  Diagnostics& diagnostics, std::string_view fileName = {});
bool ApplyRoleMapFile(const std::string& path, Skeleton& skeleton, Diagnostics& diagnostics,
  std::string_view fileName = {});

/// A skeleton's mapping by joint name, as an index stores it per document: it survives
/// re-reading the file, whatever mapped it first (convention, inference, role map).
struct RoleAssignment
{
  /// The skeleton's RoleConventionName when it was mapped.
  std::string Convention;
  /// Per role, the joint's name; empty when unmapped.
  std::array<std::string, RoleCount> Joints;

  bool Empty() const { return this->Convention.empty(); }
  bool operator==(const RoleAssignment& other) const
  {
    return this->Convention == other.Convention && this->Joints == other.Joints;
  }
};

RoleAssignment DescribeRoles(const Skeleton& skeleton);

/// Maps the skeleton's roles to the assignment's joints. A joint the skeleton lacks is an error
/// naming `path` (the file changed since it was indexed); the skeleton is then left as it was.
bool ApplyRoleAssignment(const RoleAssignment& assignment, std::string_view path,
  Skeleton& skeleton, Diagnostics& diagnostics);

/// Roles of `needed` that the skeleton leaves unmapped.
std::vector<Role> MissingRoles(const Skeleton& skeleton, const std::vector<Role>& needed);

/// True when every role in `needed` is mapped; otherwise reports one error listing the missing
/// roles and the joint names the skeleton offers.
bool RequireRoles(const Skeleton& skeleton, const std::vector<Role>& needed, std::string_view path,
  Diagnostics& diagnostics);

} // namespace mocap

#endif
