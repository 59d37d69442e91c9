// SPDX-License-Identifier: BSD-3-Clause
// Roles inferred on real files of other rigs: by name per convention, by topology alone once the
// names are erased, and the errors that name each missing role and why.
#include "TestData.h"

#include "Core/Diagnostics.h"
#include "Core/JointNames.h"
#include "Core/RoleInference.h"
#include "Index/IndexBuilder.h"
#include "Readers/BvhReader.h"
#include "Readers/MotionLoader.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>

namespace mocap
{
namespace
{
// Per role in Role order, the joint name expected.
using RoleJointNames = std::array<std::string, RoleCount>;

void ExpectRoles(const Skeleton& skeleton, const RoleJointNames& expected, const std::string& file)
{
  for (int role = 0; role < RoleCount; ++role)
  {
    const int joint = skeleton.Roles[role];
    ASSERT_GE(joint, 0) << file << ": " << RoleName(static_cast<Role>(role)) << " unmapped";
    EXPECT_EQ(skeleton.Joints[joint].Name, expected[role])
      << file << ": " << RoleName(static_cast<Role>(role));
  }
}

// The same skeleton with every joint renamed `j<index>`: only topology and rest pose remain.
Skeleton Anonymous(Skeleton skeleton)
{
  for (int j = 0; j < skeleton.JointCount(); ++j)
  {
    skeleton.Joints[j].Name = "j" + std::to_string(j);
  }
  return skeleton;
}
}

TEST(JointNamesTest, WordsAndMeaningsAcrossConventions)
{
  EXPECT_EQ(NameWords("mixamorig:LeftUpLeg"), (std::vector<std::string>{ "left", "up", "leg" }));
  EXPECT_EQ(NameWords("Bip01 L Thigh"), (std::vector<std::string>{ "bip", "01", "l", "thigh" }));
  EXPECT_EQ(NameWords("LThigh"), (std::vector<std::string>{ "l", "thigh" }));
  EXPECT_EQ(NameWords("f_avg_L_Knee"), (std::vector<std::string>{ "f", "avg", "l", "knee" }));
  struct Case
  {
    const char* Name;
    BodySide Side;
    BodyPart Part;
  };
  for (const Case& c : { Case{ "mixamorig:LeftLeg", BodySide::Left, BodyPart::Knee },
         Case{ "mixamorig:LeftUpLeg", BodySide::Left, BodyPart::Other },
         Case{ "lShin", BodySide::Left, BodyPart::Knee },
         Case{ "rForeArm", BodySide::Right, BodyPart::Elbow },
         Case{ "f_avg_R_Elbow", BodySide::Right, BodyPart::Elbow },
         Case{ "calf_l", BodySide::Left, BodyPart::Knee },
         Case{ "calf_twist_01_l", BodySide::Left, BodyPart::Twist },
         Case{ "lowerarm_r", BodySide::Right, BodyPart::Elbow },
         Case{ "Bip01 L Calf", BodySide::Left, BodyPart::Knee },
         Case{ "Bip01 R Forearm", BodySide::Right, BodyPart::Elbow },
         Case{ "KneeLeft", BodySide::Left, BodyPart::Knee },
         Case{ "RightLowerLeg", BodySide::Right, BodyPart::Knee },
         Case{ "left_knee", BodySide::Left, BodyPart::Knee },
         Case{ "LowerLeg_L", BodySide::Left, BodyPart::Knee },
         Case{ "ltibia", BodySide::Left, BodyPart::Knee },
         Case{ "neckDummy", BodySide::None, BodyPart::Neck },
         Case{ "neck_01", BodySide::None, BodyPart::Neck },
         Case{ "mixamorig:Head", BodySide::None, BodyPart::Head },
         Case{ "leg_joint_L_1", BodySide::Left, BodyPart::Knee },
         Case{ "Skeleton_arm_joint_L__3_", BodySide::Left, BodyPart::Other },
         Case{ "root", BodySide::None, BodyPart::Other },
         Case{ "radius", BodySide::None, BodyPart::Elbow } })
  {
    const JointNameMeaning meaning = ReadJointName(c.Name);
    EXPECT_EQ(meaning.Side, c.Side) << c.Name;
    EXPECT_EQ(meaning.Part, c.Part) << c.Name << " read as " << meaning.PartWords;
  }
}

TEST(RoleInferenceTest, EveryConventionOfTheRigsFolderMapsEveryRoleByName)
{
  struct Rig
  {
    std::string File;
    RoleJointNames Expected;
  };
  const std::vector<Rig> rigs = {
    { "rigs/mixamo_freebvh.bvh",
      { "mixamorig:Hips", "mixamorig:LeftUpLeg", "mixamorig:LeftLeg", "mixamorig:LeftFoot",
        "mixamorig:LeftToeBase_Nub", "mixamorig:RightUpLeg", "mixamorig:RightLeg",
        "mixamorig:RightFoot", "mixamorig:RightToeBase_Nub", "mixamorig:Spine1", "mixamorig:Spine2",
        "mixamorig:Neck", "mixamorig:Head", "mixamorig:HeadTop_End_Nub", "mixamorig:LeftShoulder",
        "mixamorig:LeftArm", "mixamorig:LeftForeArm", "mixamorig:LeftHand",
        "mixamorig:LeftHandMiddle3_Nub", "mixamorig:RightShoulder", "mixamorig:RightArm",
        "mixamorig:RightForeArm", "mixamorig:RightHand", "mixamorig:RightHandMiddle3_Nub" } },
    { "rigs/poser_sl_angry_tantrum.bvh",
      { "hip", "lThigh", "lShin", "lFoot", "lFoot_Nub", "rThigh", "rShin", "rFoot", "rFoot_Nub",
        "abdomen", "chest", "neckDummy", "head", "figureHair_Nub", "lCollar", "lShldr", "lForeArm",
        "lHand", "lHand_Nub", "rCollar", "rShldr", "rForeArm", "rHand", "rHand_Nub" } },
    { "rigs/smpl_romp_dance2.bvh",
      { "f_avg_Pelvis", "f_avg_L_Hip", "f_avg_L_Knee", "f_avg_L_Ankle", "f_avg_L_Foot_Nub",
        "f_avg_R_Hip", "f_avg_R_Knee", "f_avg_R_Ankle", "f_avg_R_Foot_Nub", "f_avg_Spine1",
        "f_avg_Spine3", "f_avg_Neck", "f_avg_Head", "f_avg_Head_Nub", "f_avg_L_Collar",
        "f_avg_L_Shoulder", "f_avg_L_Elbow", "f_avg_L_Wrist", "f_avg_L_Hand_Nub", "f_avg_R_Collar",
        "f_avg_R_Shoulder", "f_avg_R_Elbow", "f_avg_R_Wrist", "f_avg_R_Hand_Nub" } },
    { "rigs/xsens_mvn_upperbody.bvh",
      { "Hips", "LeftHip", "LeftKnee", "LeftAnkle", "LeftToe_Nub", "RightHip", "RightKnee",
        "RightAnkle", "RightToe_Nub", "Chest2", "Chest3", "Neck", "Head", "Head_Nub", "LeftCollar",
        "LeftShoulder", "LeftElbow", "LeftWrist", "LeftWrist_Nub", "RightCollar", "RightShoulder",
        "RightElbow", "RightWrist", "RightWrist_Nub" } },
    // 3ds Max BVH naming has no toes: the ankle's end site is the toe tip.
    { "rigs/max_hips_chest_mocapbank.bvh",
      { "Hips", "LeftHip", "LeftKnee", "LeftAnkle", "LeftAnkle_Nub", "RightHip", "RightKnee",
        "RightAnkle", "RightAnkle_Nub", "Chest", "Chest2", "Neck", "Head", "Head_Nub", "LeftCollar",
        "LeftShoulder", "LeftElbow", "LeftWrist", "LeftWrist_Nub", "RightCollar", "RightShoulder",
        "RightElbow", "RightWrist", "RightWrist_Nub" } },
  };
  for (const Rig& rig : rigs)
  {
    const Motion motion = test::Load(rig.File);
    EXPECT_EQ(motion.Skel.RoleConventionName, "inferred (names)") << rig.File;
    ExpectRoles(motion.Skel, rig.Expected, rig.File);
  }
}

TEST(RoleInferenceTest, EveryCommonNamingConventionMapsByName)
{
  // The SMPL file's real skeleton renamed joint by joint into each convention (its end sites
  // keep their names): names alone must find the same 24 joints as SMPL's own names do.
  const std::vector<std::string> smpl = { "root", "Pelvis", "L_Hip", "L_Knee", "L_Ankle", "L_Foot",
    "R_Hip", "R_Knee", "R_Ankle", "R_Foot", "Spine1", "Spine2", "Spine3", "Neck", "Head",
    "L_Collar", "L_Shoulder", "L_Elbow", "L_Wrist", "L_Hand", "R_Collar", "R_Shoulder", "R_Elbow",
    "R_Wrist", "R_Hand" };
  const std::map<std::string, std::vector<std::string>> conventions = {
    { "SMPL-X",
      { "root", "pelvis", "left_hip", "left_knee", "left_ankle", "left_foot", "right_hip",
        "right_knee", "right_ankle", "right_foot", "spine1", "spine2", "spine3", "neck", "head",
        "left_collar", "left_shoulder", "left_elbow", "left_wrist", "left_middle1", "right_collar",
        "right_shoulder", "right_elbow", "right_wrist", "right_middle1" } },
    { "Unreal",
      { "root", "pelvis", "thigh_l", "calf_l", "foot_l", "ball_l", "thigh_r", "calf_r", "foot_r",
        "ball_r", "spine_01", "spine_02", "spine_03", "neck_01", "head", "clavicle_l", "upperarm_l",
        "lowerarm_l", "hand_l", "middle_01_l", "clavicle_r", "upperarm_r", "lowerarm_r", "hand_r",
        "middle_01_r" } },
    { "3ds Max Biped",
      { "Bip01", "Bip01 Pelvis", "Bip01 L Thigh", "Bip01 L Calf", "Bip01 L Foot", "Bip01 L Toe0",
        "Bip01 R Thigh", "Bip01 R Calf", "Bip01 R Foot", "Bip01 R Toe0", "Bip01 Spine",
        "Bip01 Spine1", "Bip01 Spine2", "Bip01 Neck", "Bip01 Head", "Bip01 L Clavicle",
        "Bip01 L UpperArm", "Bip01 L Forearm", "Bip01 L Hand", "Bip01 L Finger2",
        "Bip01 R Clavicle", "Bip01 R UpperArm", "Bip01 R Forearm", "Bip01 R Hand",
        "Bip01 R Finger2" } },
    { "Xsens MVN",
      { "Reference", "Pelvis", "LeftUpperLeg", "LeftLowerLeg", "LeftFoot", "LeftToe",
        "RightUpperLeg", "RightLowerLeg", "RightFoot", "RightToe", "L5", "T12", "T8", "Neck",
        "Head", "LeftShoulder", "LeftUpperArm", "LeftForeArm", "LeftHand", "LeftHandMiddle",
        "RightShoulder", "RightUpperArm", "RightForeArm", "RightHand", "RightHandMiddle" } },
    { "Kinect",
      { "Root", "SpineBase", "HipLeft", "KneeLeft", "AnkleLeft", "FootLeft", "HipRight",
        "KneeRight", "AnkleRight", "FootRight", "SpineMid", "SpineUpper", "SpineShoulder", "Neck",
        "Head", "CollarLeft", "ShoulderLeft", "ElbowLeft", "WristLeft", "HandLeft", "CollarRight",
        "ShoulderRight", "ElbowRight", "WristRight", "HandRight" } },
    { "LAFAN1 / HumanIK / Perception Neuron",
      { "Reference", "Hips", "LeftUpLeg", "LeftLeg", "LeftFoot", "LeftToe", "RightUpLeg",
        "RightLeg", "RightFoot", "RightToe", "Spine", "Spine1", "Spine2", "Neck", "Head",
        "LeftShoulder", "LeftArm", "LeftForeArm", "LeftHand", "LeftHandMiddle1", "RightShoulder",
        "RightArm", "RightForeArm", "RightHand", "RightHandMiddle1" } },
    { "Rokoko",
      { "Reference", "Hips", "LeftThigh", "LeftShin", "LeftFoot", "LeftToe", "RightThigh",
        "RightShin", "RightFoot", "RightToe", "Spine1", "Spine2", "Spine3", "Neck", "Head",
        "LeftShoulder", "LeftArm", "LeftForeArm", "LeftHand", "LeftFinger", "RightShoulder",
        "RightArm", "RightForeArm", "RightHand", "RightFinger" } },
  };
  const Motion motion = test::Load("rigs/smpl_romp_dance2.bvh");
  for (const auto& [convention, names] : conventions)
  {
    Skeleton renamed = motion.Skel;
    for (std::size_t i = 0; i < smpl.size(); ++i)
    {
      const int joint = renamed.FindJoint("f_avg_" + smpl[i]);
      ASSERT_GE(joint, 0) << smpl[i];
      renamed.Joints[joint].Name = names[i];
    }
    const RoleInference inferred = InferRoles(renamed, motion.Positions.data());
    EXPECT_EQ(inferred.Method, "names") << convention;
    for (int role = 0; role < RoleCount; ++role)
    {
      EXPECT_EQ(inferred.Roles[role], motion.Skel.Roles[role])
        << convention << ": " << RoleName(static_cast<Role>(role)) << " is "
        << (inferred.Roles[role] >= 0 ? renamed.Joints[inferred.Roles[role]].Name : "none") << " ("
        << inferred.Rules[role] << ")";
    }
  }
}

TEST(RoleInferenceTest, TopologyAloneFindsTheLimbsOfEveryRig)
{
  // The limb roles every rig agrees on; the spine's split into belly and chest and the neck may
  // differ by a joint between names and topology.
  const std::vector<Role> limbRoles = { Role::Root, Role::LHip, Role::LKnee, Role::LAnkle,
    Role::LToes, Role::RHip, Role::RKnee, Role::RAnkle, Role::RToes, Role::LShoulder, Role::LElbow,
    Role::RShoulder, Role::RElbow, Role::HeadTop };
  for (const std::string file :
    { "rigs/mixamo_freebvh.bvh", "rigs/poser_sl_angry_tantrum.bvh", "rigs/smpl_romp_dance2.bvh",
      "rigs/xsens_mvn_upperbody.bvh", "rigs/max_hips_chest_mocapbank.bvh", "cmu-bvh/07/07_01.bvh",
      "bandai-ds1/data/dataset-1_walk_normal_001.bvh",
      "hdm05/squat1Reps/HDM_bd_squat1Reps_001_120.amc" })
  {
    const Motion motion = test::Load(file);
    const RoleInference inferred = InferRoles(Anonymous(motion.Skel), motion.Positions.data());
    EXPECT_EQ(inferred.Method, "topology") << file;
    for (Role role : limbRoles)
    {
      // The same point: Bandai's toe end sites sit on the toe joints, either will do.
      const int r = static_cast<int>(role);
      ASSERT_GE(inferred.Roles[r], 0)
        << file << ": " << RoleName(role) << ": " << inferred.Rules[r];
      EXPECT_TRUE(motion.Position(0, inferred.Roles[r]).isApprox(motion.Position(0, role)))
        << file << ": " << RoleName(role) << " by topology is "
        << motion.Skel.Joints[inferred.Roles[r]].Name << " (" << inferred.Rules[r] << ")";
    }
    for (int r = 0; r < RoleCount; ++r)
    {
      EXPECT_GE(inferred.Roles[r], 0) << file << ": " << inferred.Rules[r];
    }
  }
}

TEST(RoleInferenceTest, BuiltInConventionsStayExact)
{
  // HDM05, CMU and Bandai keep their tables (the retrieval figures rest on them), and the
  // inference agrees with them on the legs and arms.
  for (const std::string file :
    { "cmu-bvh/07/07_01.bvh", "bandai-ds1/data/dataset-1_walk_normal_001.bvh",
      "hdm05/squat1Reps/HDM_bd_squat1Reps_001_120.amc" })
  {
    const Motion motion = test::Load(file);
    EXPECT_EQ(motion.Skel.RoleConventionName.rfind("inferred", 0), std::string::npos) << file;
  }
}

TEST(RoleInferenceTest, EverySharedRecordingIndexesWithEveryRole)
{
  // All of ../shared/data, rigs/ included: every file indexes but the seven CMU AMC files that
  // have no ASF beside them (they load with one given), and every document maps all 24 roles.
  IndexBuildReport report;
  const MotionDatabase database = test::IndexOf({ "" }, 0, &report);
  EXPECT_EQ(report.Skipped.size(), 7u);
  Diagnostics diagnostics;
  const std::size_t files = CollectMotionFiles({ test::DataPath("") }, diagnostics).size();
  EXPECT_EQ(report.Added, files - 7);
  EXPECT_EQ(database.Documents.size(), report.Added);
  std::size_t rigs = 0;
  for (const IndexedDocument& document : database.Documents)
  {
    rigs += document.Path.find("/rigs/") != std::string::npos ? 1 : 0;
    const Motion motion = test::LoadFile(document.Path, document.SkeletonPath);
    EXPECT_TRUE(MissingRoles(motion.Skel, AllRoles()).empty()) << document.Path;
  }
  EXPECT_EQ(rigs, 7u);
}

TEST(RoleInferenceTest, ANeckThatIsAnEndSiteIsItsOwnHead)
{
  // Legs and arms of like chains, and above the girdle only an End Site: the neck found by
  // topology has nothing above it.
  const std::string text = R"(HIERARCHY
ROOT p
{
 OFFSET 0 90 0
 CHANNELS 3 Xrotation Yrotation Zrotation
 JOINT a1
 {
  OFFSET 10 -5 0
  CHANNELS 3 Xrotation Yrotation Zrotation
  JOINT a2
  {
   OFFSET 0 -40 0
   CHANNELS 3 Xrotation Yrotation Zrotation
   JOINT a3
   {
    OFFSET 0 -40 0
    CHANNELS 3 Xrotation Yrotation Zrotation
    End Site
    {
     OFFSET 0 0 10
    }
   }
  }
 }
 JOINT b1
 {
  OFFSET -10 -5 0
  CHANNELS 3 Xrotation Yrotation Zrotation
  JOINT b2
  {
   OFFSET 0 -40 0
   CHANNELS 3 Xrotation Yrotation Zrotation
   JOINT b3
   {
    OFFSET 0 -40 0
    CHANNELS 3 Xrotation Yrotation Zrotation
    End Site
    {
     OFFSET 0 0 10
    }
   }
  }
 }
 JOINT g
 {
  OFFSET 0 50 0
  CHANNELS 3 Xrotation Yrotation Zrotation
  JOINT c1
  {
   OFFSET 15 0 0
   CHANNELS 3 Xrotation Yrotation Zrotation
   JOINT c2
   {
    OFFSET 30 0 0
    CHANNELS 3 Xrotation Yrotation Zrotation
    JOINT c3
    {
     OFFSET 25 0 0
     CHANNELS 3 Xrotation Yrotation Zrotation
     End Site
     {
      OFFSET 0 0 10
     }
    }
   }
  }
  JOINT d1
  {
   OFFSET -15 0 0
   CHANNELS 3 Xrotation Yrotation Zrotation
   JOINT d2
   {
    OFFSET -30 0 0
    CHANNELS 3 Xrotation Yrotation Zrotation
    JOINT d3
    {
     OFFSET -25 0 0
     CHANNELS 3 Xrotation Yrotation Zrotation
     End Site
     {
      OFFSET 0 0 10
     }
    }
   }
  }
  End Site
  {
   OFFSET 0 20 0
  }
 }
}
MOTION
Frames: 1
Frame Time: 0.01
0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0
)";
  Motion motion;
  Diagnostics diagnostics;
  ASSERT_TRUE(ParseBvhString(text, "endsite-neck.bvh", motion, diagnostics))
    << diagnostics.Report();
  const Skeleton& s = motion.Skel;
  ASSERT_EQ(s.RoleConventionName, "inferred (topology)") << s.RoleRules[0];
  EXPECT_EQ(s.Joints[s.RoleJoint(Role::Neck)].Name, "g_Nub");
  EXPECT_EQ(s.RoleJoint(Role::Head), s.RoleJoint(Role::Neck));
  EXPECT_EQ(s.RoleJoint(Role::HeadTop), s.RoleJoint(Role::Neck));
}

TEST(RoleInferenceTest, ASkeletonWithoutLegsNamesEachMissingRoleAndWhy)
{
  const std::string text = "HIERARCHY\nROOT Hips\n{\n OFFSET 0 0 0\n CHANNELS 3 Xrotation "
                           "Yrotation Zrotation\n JOINT Spine\n {\n  OFFSET 0 10 0\n  CHANNELS 3 "
                           "Xrotation Yrotation Zrotation\n  End Site\n  {\n   OFFSET 0 10 0\n  "
                           "}\n }\n}\nMOTION\nFrames: 1\nFrame Time: 0.01\n0 0 0 0 0 0\n";
  Motion motion;
  Diagnostics diagnostics;
  ASSERT_TRUE(ParseBvhString(text, "stick.bvh", motion, diagnostics)) << diagnostics.Report();
  EXPECT_EQ(motion.Skel.RoleConventionName, "none");
  EXPECT_FALSE(RequireRoles(motion.Skel, { Role::Root, Role::LKnee }, "stick.bvh", diagnostics));
  const std::string message = diagnostics.FirstError();
  EXPECT_NE(message.find("stick.bvh"), std::string::npos) << message;
  EXPECT_NE(message.find("root, lknee (no knees: no joint named as a knee"), std::string::npos)
    << message;
  EXPECT_NE(message.find("Hips, Spine"), std::string::npos) << message;
}

// Issue 31, finding 9: names swapped Left for Right map the sides the wrong way round, which
// only the pose can tell; the loader warns naming the hips, unless a role map settles the sides.
TEST(RoleInferenceTest, MirroredNamesAreToldByThePose)
{
  const std::string folder = test::MakeTemporaryFolder("mirrored");
  std::string text = test::FileBytes(test::DataPath("cmu-bvh/07/07_01.bvh"));
  for (const auto& [from, to] :
    { std::pair<std::string, std::string>{ "Left", "@" }, { "Right", "Left" }, { "@", "Right" } })
  {
    for (std::size_t at = text.find(from); at != std::string::npos; at = text.find(from, at))
    {
      text.replace(at, from.size(), to);
      at += to.size();
    }
  }
  const std::string mirrored = folder + "/mirrored.bvh";
  std::ofstream(mirrored) << text;
  LoadOptions options;
  options.Path = mirrored;
  Motion motion;
  Diagnostics diagnostics;
  ASSERT_TRUE(LoadMotion(options, motion, diagnostics)) << diagnostics.Report();
  EXPECT_EQ(diagnostics.Report(),
    "warning: " + mirrored +
      ": the joint named as the left hip, 'LeftUpLeg', stands on the right and 'RightUpLeg' on the "
      "left in 284 of 284 frames whose knees bend (forward): are the names mirrored? A role map "
      "sets the sides\n");

  options.Path = test::DataPath("cmu-bvh/07/07_01.bvh");
  Diagnostics original;
  ASSERT_TRUE(LoadMotion(options, motion, original));
  EXPECT_EQ(original.Report(), "");

  std::ofstream(folder + "/sides.roles") << "lhip RightUpLeg\nrhip LeftUpLeg\n";
  options.Path = mirrored;
  options.RoleMapPath = folder + "/sides.roles";
  Diagnostics mapped;
  ASSERT_TRUE(LoadMotion(options, motion, mapped)) << mapped.Report();
  EXPECT_EQ(mapped.Report(), "");
  std::filesystem::remove_all(folder);
}

} // namespace mocap
