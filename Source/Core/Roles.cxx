// SPDX-License-Identifier: BSD-3-Clause
#include "Core/Roles.h"

#include "Core/Diagnostics.h"
#include "Core/FileText.h"
#include "Core/Skeleton.h"
#include "Core/TextCursor.h"

#include <algorithm>

namespace mocap
{
namespace
{
constexpr std::array<std::string_view, RoleCount> RoleNames = { "root", "lhip", "lknee", "lankle",
  "ltoes", "rhip", "rknee", "rankle", "rtoes", "belly", "chest", "neck", "head", "headtop",
  "lclavicle", "lshoulder", "lelbow", "lwrist", "lfingers", "rclavicle", "rshoulder", "relbow",
  "rwrist", "rfingers" };

// clang-format off
// Columns follow the Role order. ASF points are bone far ends (DataModel.md, "Canonical roles"); BVH points are
// joint origins, so each BVH name is the joint that sits at the end of the matching ASF bone.
const std::vector<RoleConvention> Conventions = {
  { "asf",
    { "root", "lhipjoint", "lfemur", "ltibia", "ltoes", "rhipjoint", "rfemur", "rtibia", "rtoes",
      "lowerback", "upperback", "thorax", "upperneck", "head", "thorax", "lclavicle", "lhumerus",
      "lwrist", "lfingers", "thorax", "rclavicle", "rhumerus", "rwrist", "rfingers" } },
  // cgspeed has no thorax and no wrist bones: its Neck joint sits at the end of upperback (where
  // Spine1, the ASF chest, is too), the wrist is the end of the radius (LeftHand), the fingers are
  // the index finger's end site. With chest = Spine1 the chest->neck axis would vanish, so chest
  // is Spine (end of lowerback, = belly), and chest->neck spans upperback, about the ASF thorax.
  { "cmu-bvh",
    { "Hips", "LeftUpLeg", "LeftLeg", "LeftFoot", "LeftToeBase_Nub", "RightUpLeg", "RightLeg",
      "RightFoot", "RightToeBase_Nub", "Spine", "Spine", "Neck", "Head", "Head_Nub",
      "LeftShoulder", "LeftArm", "LeftForeArm", "LeftHand", "LeftHandIndex1_Nub|LFingers_Nub", "RightShoulder",
      "RightArm", "RightForeArm", "RightHand", "RightHandIndex1_Nub|RFingers_Nub" } },
  // Bandai's end sites have zero offsets, so headtop, toes and fingers coincide with their joints.
  { "bandai-bvh",
    { "Hips", "UpperLeg_L", "LowerLeg_L", "Foot_L", "Toes_L", "UpperLeg_R", "LowerLeg_R",
      "Foot_R", "Toes_R", "Spine", "Chest", "Neck", "Head", "Head_Nub", "Shoulder_L",
      "UpperArm_L", "LowerArm_L", "Hand_L", "Hand_L_Nub", "Shoulder_R", "UpperArm_R",
      "LowerArm_R", "Hand_R", "Hand_R_Nub" } },
  // The MotionBuilder-style naming of many BVH exports (e.g. assimp's Boxing_Toes.bvh).
  { "motionbuilder-bvh",
    { "Hips", "LeftHip", "LeftKnee", "LeftAnkle", "LeftToes_Nub|LeftToes", "RightHip",
      "RightKnee", "RightAnkle", "RightToes_Nub|RightToes", "Ab", "Chest", "Neck", "Head",
      "Head_Nub", "LeftCollar", "LeftShoulder", "LeftElbow", "LeftWrist", "LeftWrist_Nub",
      "RightCollar", "RightShoulder", "RightElbow", "RightWrist", "RightWrist_Nub" } },
};

// The first of the '|'-separated alternatives present in the skeleton, or -1.
int FindAlternative(const Skeleton& skeleton, std::string_view alternatives)
{
  while (!alternatives.empty())
  {
    const std::size_t bar = alternatives.find('|');
    const int joint = skeleton.FindJoint(alternatives.substr(0, bar));
    if (joint >= 0 || bar == std::string_view::npos)
    {
      return joint;
    }
    alternatives.remove_prefix(bar + 1);
  }
  return -1;
}
// clang-format on
}

std::string_view RoleName(Role role)
{
  return RoleNames[static_cast<int>(role)];
}

std::optional<Role> RoleFromName(std::string_view name)
{
  for (int i = 0; i < RoleCount; ++i)
  {
    if (RoleNames[i] == name)
    {
      return static_cast<Role>(i);
    }
  }
  return std::nullopt;
}

std::vector<Role> AllRoles()
{
  std::vector<Role> roles;
  for (int i = 0; i < RoleCount; ++i)
  {
    roles.push_back(static_cast<Role>(i));
  }
  return roles;
}

const std::vector<RoleConvention>& BuiltInRoleConventions()
{
  return Conventions;
}

const RoleConvention* MatchBuiltInConvention(const Skeleton& skeleton, int& matchedRoles)
{
  const RoleConvention* best = nullptr;
  matchedRoles = 0;
  for (const RoleConvention& convention : Conventions)
  {
    // A convention without its root is no match; most rigs fail here, at one lookup.
    if (FindAlternative(skeleton, convention.JointNames[static_cast<int>(Role::Root)]) < 0)
    {
      continue;
    }
    int matches = 0;
    for (std::string_view jointName : convention.JointNames)
    {
      matches += FindAlternative(skeleton, jointName) >= 0 ? 1 : 0;
    }
    if (matches > matchedRoles)
    {
      best = &convention;
      matchedRoles = matches;
    }
  }
  return best;
}

void ApplyRoleConvention(const RoleConvention& convention, Skeleton& skeleton)
{
  skeleton.RoleConventionName = std::string(convention.Name);
  for (int role = 0; role < RoleCount; ++role)
  {
    skeleton.Roles[role] = FindAlternative(skeleton, convention.JointNames[role]);
    skeleton.RoleRules[role] = "convention " + skeleton.RoleConventionName +
      (skeleton.Roles[role] >= 0 ? ""
                                 : ": no joint named " + std::string(convention.JointNames[role]));
  }
}

std::string ApplyBuiltInRoles(Skeleton& skeleton)
{
  int matches = 0;
  const RoleConvention* best = MatchBuiltInConvention(skeleton, matches);
  if (!best || matches * 2 < RoleCount)
  {
    skeleton.Roles.fill(-1);
    skeleton.RoleConventionName = "none";
    skeleton.RoleRules.fill("no built-in convention names half the roles");
    return skeleton.RoleConventionName;
  }
  ApplyRoleConvention(*best, skeleton);
  return skeleton.RoleConventionName;
}

namespace
{
// Shell-style match of a file name: '*' any run, '?' one character.
bool MatchesPattern(std::string_view pattern, std::string_view name)
{
  std::size_t p = 0, n = 0, starP = std::string_view::npos, starN = 0;
  while (n < name.size())
  {
    if (p < pattern.size() && (pattern[p] == '?' || pattern[p] == name[n]))
    {
      ++p;
      ++n;
    }
    else if (p < pattern.size() && pattern[p] == '*')
    {
      starP = p++;
      starN = n;
    }
    else if (starP != std::string_view::npos)
    {
      p = starP + 1;
      n = ++starN;
    }
    else
    {
      return false;
    }
  }
  while (p < pattern.size() && pattern[p] == '*')
  {
    ++p;
  }
  return p == pattern.size();
}
}

bool ApplyRoleMapString(std::string_view text, std::string_view path, Skeleton& skeleton,
  Diagnostics& diagnostics, std::string_view fileName)
{
  TextCursor cursor(text, path, diagnostics);
  RoleTable roles = skeleton.Roles;
  std::array<std::string, RoleCount> rules = skeleton.RoleRules;
  bool applies = true; // lines before any [pattern] apply to every file
  bool changed = false;
  for (cursor.SkipBlankAndCommentLines('#'); !cursor.AtEnd(); cursor.SkipBlankAndCommentLines('#'))
  {
    if (cursor.PeekWord()[0] == '[')
    {
      const std::string_view line = cursor.RestOfLine();
      const std::string_view section = line.substr(0, line.find('#'));
      const std::size_t close = section.find_last_not_of(" \t");
      if (section.size() < 3 || section[close] != ']')
      {
        diagnostics.Expected(path, cursor.Line() - 1, "a file pattern in brackets ([*.bvh])",
          Quote(std::string(line)));
        return false;
      }
      applies = fileName.empty() || MatchesPattern(section.substr(1, close - 1), fileName);
      continue;
    }
    const std::string_view roleWord = cursor.Word();
    const std::optional<Role> role = RoleFromName(roleWord);
    if (!role)
    {
      cursor.Fail("a role name (root, lhip, ..., rfingers)", Quote(roleWord));
      return false;
    }
    // The joint name is the rest of the line, so `Bip01 L Calf` needs no quotes.
    const std::size_t line = cursor.Line();
    std::string_view jointName = cursor.RestOfLine();
    jointName = jointName.substr(0, jointName.find('#'));
    jointName = jointName.substr(0, jointName.find_last_not_of(" \t") + 1);
    if (!applies)
    {
      continue;
    }
    const int joint = skeleton.FindJoint(jointName);
    if (joint < 0)
    {
      diagnostics.Expected(path, line,
        "a joint name of the skeleton (" + skeleton.JointNameList() + ")",
        jointName.empty() ? "end of line" : Quote(std::string(jointName)));
      return false;
    }
    roles[static_cast<int>(*role)] = joint;
    rules[static_cast<int>(*role)] = "role map " + std::string(path) + ":" + std::to_string(line);
    changed = true;
  }
  if (changed)
  {
    skeleton.Roles = roles;
    skeleton.RoleRules = std::move(rules);
    skeleton.RoleConventionName = "role-map";
  }
  return true;
}

bool ApplyRoleMapFile(
  const std::string& path, Skeleton& skeleton, Diagnostics& diagnostics, std::string_view fileName)
{
  std::string text;
  if (!ReadFileText(path, text, diagnostics))
  {
    return false;
  }
  return ApplyRoleMapString(text, path, skeleton, diagnostics, fileName);
}

RoleAssignment DescribeRoles(const Skeleton& skeleton)
{
  RoleAssignment assignment;
  assignment.Convention = skeleton.RoleConventionName;
  for (int role = 0; role < RoleCount; ++role)
  {
    const int joint = skeleton.Roles[role];
    assignment.Joints[role] = joint >= 0 ? skeleton.Joints[joint].Name : std::string();
  }
  return assignment;
}

bool ApplyRoleAssignment(const RoleAssignment& assignment, std::string_view path,
  Skeleton& skeleton, Diagnostics& diagnostics)
{
  RoleTable roles = Skeleton::MakeUnmappedRoles();
  for (int role = 0; role < RoleCount; ++role)
  {
    const std::string& name = assignment.Joints[role];
    if (name.empty())
    {
      continue;
    }
    roles[role] = skeleton.FindJoint(name);
    if (roles[role] < 0)
    {
      diagnostics.Expected(path, 0,
        "the joint " + Quote(name) + " the index maps " +
          std::string(RoleName(static_cast<Role>(role))) +
          " to (the file changed since it was indexed: index it again)",
        "a skeleton without it");
      return false;
    }
  }
  skeleton.Roles = roles;
  skeleton.RoleConventionName = assignment.Convention;
  for (int role = 0; role < RoleCount; ++role)
  {
    skeleton.RoleRules[role] = roles[role] >= 0
      ? "stored in the index (" + assignment.Convention + ")"
      : "unmapped in the index (" + assignment.Convention + ")";
  }
  return true;
}

std::vector<Role> MissingRoles(const Skeleton& skeleton, const std::vector<Role>& needed)
{
  std::vector<Role> missing;
  for (Role role : needed)
  {
    if (skeleton.Roles[static_cast<int>(role)] < 0)
    {
      missing.push_back(role);
    }
  }
  return missing;
}

bool RequireRoles(const Skeleton& skeleton, const std::vector<Role>& needed, std::string_view path,
  Diagnostics& diagnostics)
{
  const std::vector<Role> missing = MissingRoles(skeleton, needed);
  if (missing.empty())
  {
    return true;
  }
  // Missing roles that share a reason are listed together: "lknee, rknee: no knees: ...".
  const std::array<std::string, RoleCount>& rules = skeleton.RoleRules;
  std::vector<std::pair<std::string, std::string>> reasons;
  for (Role role : missing)
  {
    const std::string& rule = rules[static_cast<int>(role)];
    auto same = std::find_if(reasons.begin(), reasons.end(),
      [&](const std::pair<std::string, std::string>& entry) { return entry.second == rule; });
    if (same == reasons.end())
    {
      reasons.emplace_back(std::string(RoleName(role)), rule);
    }
    else
    {
      same->first += ", " + std::string(RoleName(role));
    }
  }
  std::string names;
  for (const auto& [roles, rule] : reasons)
  {
    names += (names.empty() ? "" : "; ") + roles + " (" + rule + ")";
  }
  diagnostics.Error(path, 0,
    "expected joints for the roles " + names + ", found them unmapped; joints available: " +
      skeleton.JointNameList() + " (map them with a role-map file)");
  return false;
}

} // namespace mocap
