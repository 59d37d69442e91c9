// SPDX-License-Identifier: BSD-3-Clause
// Canonical roles: built-in conventions on real skeletons, role-map files, and the error that
// lists missing roles with the joints a skeleton offers.
#include "TestData.h"

#include "Core/Diagnostics.h"
#include "Core/Roles.h"

#include <gtest/gtest.h>

namespace mocap
{

TEST(RolesTest, NamesRoundTrip)
{
  for (Role role : AllRoles())
  {
    EXPECT_EQ(RoleFromName(RoleName(role)), role);
  }
  EXPECT_EQ(RoleName(Role::HeadTop), "headtop");
  EXPECT_FALSE(RoleFromName("lfoot"));
}

TEST(RolesTest, AsfRolesAreBoneEndsOfFeaturesTable)
{
  const Motion motion = test::Load("hdm05/squat1Reps/HDM_bd_squat1Reps_001_120.amc");
  const Skeleton& s = motion.Skel;
  EXPECT_EQ(s.RoleConventionName, "asf");
  EXPECT_EQ(s.Joints[s.RoleJoint(Role::LHip)].Name, "lhipjoint");
  EXPECT_EQ(s.Joints[s.RoleJoint(Role::LToes)].Name, "ltoes");
  EXPECT_EQ(s.Joints[s.RoleJoint(Role::Neck)].Name, "thorax");
  EXPECT_EQ(s.RoleJoint(Role::LClavicle), s.RoleJoint(Role::Neck));
  EXPECT_EQ(s.Joints[s.RoleJoint(Role::RShoulder)].Name, "rclavicle");
  EXPECT_EQ(s.Joints[s.RoleJoint(Role::RWrist)].Name, "rwrist");
}

TEST(RolesTest, BvhConventionsMapEveryRole)
{
  const Motion cmu = test::Load("cmu-bvh/07/07_01.bvh");
  EXPECT_EQ(cmu.Skel.RoleConventionName, "cmu-bvh");
  EXPECT_EQ(cmu.Skel.Joints[cmu.Skel.RoleJoint(Role::LToes)].Name, "LeftToeBase_Nub");
  const Motion bandai = test::Load("bandai-ds1/data/dataset-1_walk_normal_001.bvh");
  EXPECT_EQ(bandai.Skel.RoleConventionName, "bandai-bvh");
  EXPECT_EQ(bandai.Skel.Joints[bandai.Skel.RoleJoint(Role::Root)].Name, "Hips");
  for (const Motion* motion : { &cmu, &bandai })
  {
    EXPECT_TRUE(MissingRoles(motion->Skel, AllRoles()).empty());
  }
}

TEST(RolesTest, RoleMapOverridesTheRolesItNames)
{
  Motion motion = test::Load("bandai-ds1/data/dataset-1_walk_normal_001.bvh");
  Diagnostics diagnostics;
  ASSERT_TRUE(ApplyRoleMapString("# my rig\nroot joint_Root\n\nlknee LowerLeg_L  # comment\n",
    "rig.roles", motion.Skel, diagnostics))
    << diagnostics.Report();
  EXPECT_EQ(motion.Skel.RoleConventionName, "role-map");
  EXPECT_EQ(motion.Skel.RoleJoint(Role::Root), motion.Skel.FindJoint("joint_Root"));
  EXPECT_EQ(motion.Skel.RoleJoint(Role::LKnee), motion.Skel.FindJoint("LowerLeg_L"));
  EXPECT_EQ(motion.Skel.RoleRules[static_cast<int>(Role::Root)], "role map rig.roles:2");
  // Roles the map leaves out keep the built-in convention's joints.
  EXPECT_EQ(motion.Skel.RoleJoint(Role::RKnee), motion.Skel.FindJoint("LowerLeg_R"));
  EXPECT_EQ(motion.Skel.RoleRules[static_cast<int>(Role::RKnee)], "convention bandai-bvh");
}

TEST(RolesTest, RoleMapSectionsApplyToTheFilesTheirPatternMatches)
{
  const std::string map = "root Hips\n[*_happy_*.bvh]  # happy walks only\nlknee Foot_L\n[other*]\n"
                          "lknee No Such Joint\n";
  Motion motion = test::Load("bandai-ds1/data/dataset-1_walk_normal_001.bvh");
  const int knee = motion.Skel.RoleJoint(Role::LKnee);
  Diagnostics diagnostics;
  ASSERT_TRUE(ApplyRoleMapString(
    map, "mocap.roles", motion.Skel, diagnostics, "dataset-1_walk_normal_001.bvh"))
    << diagnostics.Report();
  EXPECT_EQ(motion.Skel.RoleJoint(Role::LKnee), knee);
  ASSERT_TRUE(ApplyRoleMapString(
    map, "mocap.roles", motion.Skel, diagnostics, "dataset-1_walk_happy_001.bvh"))
    << diagnostics.Report();
  EXPECT_EQ(motion.Skel.RoleJoint(Role::LKnee), motion.Skel.FindJoint("Foot_L"));
  // Joint names run to the end of the line (3ds Max Biped's have spaces), so a missing one is
  // named whole.
  EXPECT_FALSE(ApplyRoleMapString(map, "mocap.roles", motion.Skel, diagnostics, "other.bvh"));
  EXPECT_EQ(diagnostics.FirstError().rfind(
              "mocap.roles:5: expected a joint name of the skeleton (joint_Root, Hips,", 0),
    0u)
    << diagnostics.FirstError();
  EXPECT_NE(diagnostics.FirstError().find("found 'No Such Joint'"), std::string::npos);
}

TEST(RolesTest, RoleMapErrorsNameLineAndWhatWasExpected)
{
  Motion motion = test::Load("bandai-ds1/data/dataset-1_walk_normal_001.bvh");
  Diagnostics unknownRole;
  EXPECT_FALSE(
    ApplyRoleMapString("root Hips\nlfoot Foot_L\n", "rig.roles", motion.Skel, unknownRole));
  EXPECT_EQ(unknownRole.FirstError(),
    "rig.roles:2: expected a role name (root, lhip, ..., rfingers), found 'lfoot'");
  Diagnostics unknownJoint;
  EXPECT_FALSE(ApplyRoleMapString("root Pelvis\n", "rig.roles", motion.Skel, unknownJoint));
  EXPECT_EQ(unknownJoint.FirstError().rfind("rig.roles:1: expected a joint name of the skeleton "
                                            "(joint_Root, Hips, Spine,",
              0),
    0u)
    << unknownJoint.FirstError();
  // A failed map leaves the built-in roles in place.
  EXPECT_EQ(motion.Skel.RoleConventionName, "bandai-bvh");
}

TEST(RolesTest, UnmappedRolesAreAnErrorListingThemWhyAndTheJoints)
{
  Motion motion = test::Load("bandai-ds1/data/dataset-1_walk_normal_001.bvh");
  Skeleton& skeleton = motion.Skel;
  for (Role role : { Role::LKnee, Role::RKnee })
  {
    skeleton.Roles[static_cast<int>(role)] = -1;
    skeleton.RoleRules[static_cast<int>(role)] = "not in the test's map";
  }
  Diagnostics diagnostics;
  EXPECT_TRUE(RequireRoles(skeleton, { Role::Root }, "walk.bvh", diagnostics));
  EXPECT_FALSE(
    RequireRoles(skeleton, { Role::Root, Role::LKnee, Role::RKnee }, "walk.bvh", diagnostics));
  const std::string error = diagnostics.FirstError();
  EXPECT_EQ(error.rfind("walk.bvh: expected joints for the roles lknee, rknee (not in the test's "
                        "map), found them unmapped; joints available: joint_Root, Hips,",
              0),
    0u)
    << error;
}

TEST(RolesTest, UnknownSkeletonStillLoadsWithoutRoles)
{
  Skeleton skeleton;
  Joint joint;
  joint.Name = "Pelvis";
  skeleton.Joints.push_back(joint);
  EXPECT_EQ(ApplyBuiltInRoles(skeleton), "none");
  EXPECT_EQ(MissingRoles(skeleton, AllRoles()).size(), static_cast<std::size_t>(RoleCount));
}
}
