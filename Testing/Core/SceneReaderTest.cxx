// SPDX-License-Identifier: BSD-3-Clause
// FBX, glTF and Collada through assimp: shared BVH files converted by `assimp export` read back
// as our BVH reader reads them; the glTF skin of the rigs folder maps its roles by topology; and
// the malformed-scene catalogue (Reliability.md) gives its exact errors.
#include "ColladaWriter.h"
#include "TestData.h"

#include "Core/Diagnostics.h"
#include "Core/Roles.h"
#include "Readers/MotionLoader.h"
#include "Readers/SceneReader.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <tuple>

namespace mocap
{
namespace
{
const std::string TestModels = "/usr/share/assimp/models";

// Converts a shared BVH into `folder`: glTF with Debian's assimp tool, Collada with the tests'
// writer (assimp's Collada and FBX exporters lose animations). Returns the new file's path.
std::string Convert(
  const std::string& bvhRelative, const std::string& folder, const std::string& extension)
{
  const std::string out =
    folder + "/" + std::filesystem::path(bvhRelative).stem().string() + extension;
  if (extension == ".dae")
  {
    std::ofstream(out) << test::ColladaOfBvhMotion(test::Load(bvhRelative));
    return out;
  }
  const std::string command =
    "assimp export '" + test::DataPath(bvhRelative) + "' '" + out + "' > /dev/null 2>&1";
  EXPECT_EQ(std::system(command.c_str()), 0) << command;
  return out;
}

double BodyHeight(const Motion& motion)
{
  double low = HUGE_VAL, high = -HUGE_VAL;
  for (int j = 0; j < motion.JointCount(); ++j)
  {
    low = std::min(low, motion.Position(0, j).y());
    high = std::max(high, motion.Position(0, j).y());
  }
  return high - low;
}

std::string ReadError(const std::string& path)
{
  Motion motion;
  Diagnostics diagnostics;
  EXPECT_FALSE(ReadSceneFile(path, motion, diagnostics)) << path;
  return diagnostics.FirstError();
}
}

TEST(SceneReaderTest, GltfAndColladaConversionsOfSharedBvhFilesReadBackAsTheBvh)
{
  const std::string folder = test::MakeTemporaryFolder("scene");
  for (const std::string bvhFile :
    { "cmu-bvh/07/07_01.bvh", "bandai-ds1/data/dataset-1_walk_normal_001.bvh",
      "rigs/mixamo_freebvh.bvh", "rigs/poser_sl_angry_tantrum.bvh", "rigs/smpl_romp_dance2.bvh",
      "rigs/xsens_mvn_upperbody.bvh", "rigs/max_hips_chest_mocapbank.bvh" })
  {
    const Motion bvh = test::Load(bvhFile);
    const double tolerance = 1e-4 * BodyHeight(bvh);
    for (const std::string extension : { ".glb", ".gltf", ".dae" })
    {
      const std::string converted = Convert(bvhFile, folder, extension);
      const Motion scene = test::LoadFile(converted);
      ASSERT_EQ(scene.FrameCount, bvh.FrameCount) << converted;
      EXPECT_DOUBLE_EQ(scene.FrameRate, bvh.FrameRate) << converted;
      EXPECT_EQ(scene.Skel.RoleConventionName, bvh.Skel.RoleConventionName) << converted;
      // Joints pair by name (end sites renamed `<joint>_Nub`) and sit where the BVH puts them.
      ASSERT_EQ(scene.JointCount(), bvh.JointCount()) << converted;
      double worst = 0;
      for (int j = 0; j < bvh.JointCount(); ++j)
      {
        const int match = scene.Skel.FindJoint(bvh.Skel.Joints[j].Name);
        ASSERT_GE(match, 0) << converted << ": no joint " << bvh.Skel.Joints[j].Name;
        for (int f = 0; f < bvh.FrameCount; ++f)
        {
          worst = std::max(worst, (scene.Position(f, match) - bvh.Position(f, j)).norm());
        }
      }
      EXPECT_LT(worst, tolerance) << converted;
      for (Role role : AllRoles())
      {
        EXPECT_EQ(scene.Skel.Joints[scene.Skel.RoleJoint(role)].Name,
          bvh.Skel.Joints[bvh.Skel.RoleJoint(role)].Name)
          << converted << ": " << RoleName(role);
      }
    }
  }
  std::filesystem::remove_all(folder);
}

TEST(SceneReaderTest, CesiumManMapsItsGenericJointsByTopology)
{
  const Motion motion = test::Load("rigs/gltf_cesium_man.glb");
  EXPECT_EQ(motion.JointCount(), 19);
  EXPECT_EQ(motion.FrameCount, 48);
  EXPECT_DOUBLE_EQ(motion.FrameRate, 24.0);
  EXPECT_EQ(motion.Skel.RoleConventionName, "inferred (topology)");
  const Skeleton& s = motion.Skel;
  const auto name = [&](Role role) { return s.Joints[s.RoleJoint(role)].Name; };
  EXPECT_EQ(name(Role::Root), "Skeleton_torso_joint_1");
  EXPECT_EQ(name(Role::LHip), "leg_joint_L_1");
  EXPECT_EQ(name(Role::LKnee), "leg_joint_L_2");
  EXPECT_EQ(name(Role::LAnkle), "leg_joint_L_3");
  EXPECT_EQ(name(Role::LToes), "leg_joint_L_5");
  EXPECT_EQ(name(Role::RKnee), "leg_joint_R_2");
  EXPECT_EQ(name(Role::LShoulder), "Skeleton_arm_joint_L__4_");
  EXPECT_EQ(name(Role::LElbow), "Skeleton_arm_joint_L__3_");
  EXPECT_EQ(name(Role::LWrist), "Skeleton_arm_joint_L__2_");
  EXPECT_EQ(name(Role::RShoulder), "Skeleton_arm_joint_R");
  EXPECT_EQ(name(Role::RElbow), "Skeleton_arm_joint_R__2_");
  EXPECT_EQ(name(Role::Neck), "Skeleton_neck_joint_1");
  EXPECT_EQ(name(Role::Head), "Skeleton_neck_joint_2");
  // The documented subset: no hands and nothing above the head, so those roles stand in.
  EXPECT_EQ(s.RoleJoint(Role::LFingers), s.RoleJoint(Role::LWrist));
  EXPECT_EQ(s.RoleJoint(Role::HeadTop), s.RoleJoint(Role::Head));
  EXPECT_NE(s.RoleRules[static_cast<int>(Role::LFingers)].find("stand-in"), std::string::npos);
  // The scene's Z-up node is folded in: the figure stands along +Y, a metre or so tall.
  EXPECT_GT(motion.Position(0, Role::Head).y() - motion.Position(0, Role::LAnkle).y(), 0.9);
}

TEST(SceneReaderTest, MalformedScenesGiveTheirErrors)
{
  const std::string folder = test::MakeTemporaryFolder("scene-bad");
  const std::string glb = Convert("rigs/poser_sl_angry_tantrum.bvh", folder, ".glb");
  std::string bytes;
  {
    std::ifstream in(glb, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), {});
  }
  const std::string truncated = folder + "/truncated.glb";
  std::ofstream(truncated, std::ios::binary) << bytes.substr(0, 4000);
  EXPECT_EQ(ReadError(truncated),
    truncated + ": byte 8: expected a GLB of " + std::to_string(bytes.size()) +
      " bytes as its header says, found 4000 bytes (a truncated or padded file)");
  const std::string junk = folder + "/junk.glb";
  std::ofstream(junk, std::ios::binary) << "\x89PNG\r\n";
  EXPECT_EQ(ReadError(junk),
    junk +
      ": expected a scene assimp can read (glb), found No suitable "
      "reader found for the file format of file \"" +
      junk + "\".");
  // Every prefix of a GLB and of a Collada file fails with one error naming the file.
  const std::string collada =
    test::ColladaOfBvhMotion(test::Load("rigs/poser_sl_angry_tantrum.bvh"));
  for (const auto& [name, whole] :
    { std::pair{ std::string("cut.glb"), bytes }, std::pair{ std::string("cut.dae"), collada } })
  {
    for (std::size_t length = 0; length < whole.size(); length += whole.size() / 37 + 1)
    {
      Motion motion;
      Diagnostics diagnostics;
      EXPECT_FALSE(ReadSceneMemory(whole.substr(0, length), name, motion, diagnostics))
        << name << " cut at " << length;
      EXPECT_EQ(diagnostics.FirstError().rfind(name + ": ", 0), 0u) << diagnostics.FirstError();
    }
  }

  // Files that FuzzScene found to abort and to crash Debian's assimp: its assertions become
  // errors, and a crash ends only the child process that reads the file.
  for (const auto& [finding, name, error] :
    { std::tuple{ "crash-6dacf967b9412490ca311fa5ca6085e7c6d3a37c", "assert.dae",
        "assert.dae: expected a scene assimp can read (dae), found assimp's check pos < "
        "pData.mValues.size() failed (ColladaLoader.cpp:1743)" },
      std::tuple{ "crash-57708c6af4de88a1b12601a501caadf3843d3589", "segv.glb",
        "segv.glb: expected a scene assimp can read (glb), found a file that crashed the "
        "reader (signal 11, SIGSEGV)" } })
  {
    std::ifstream in(std::string(MOCAP_SOURCE_DIR) + "/Testing/Fuzz/Regressions/Scene/" + finding,
      std::ios::binary);
    const std::string found(std::istreambuf_iterator<char>(in), {});
    ASSERT_GT(found.size(), 1u) << finding;
    Motion motion;
    Diagnostics diagnostics;
    EXPECT_FALSE(ReadSceneMemory(found.substr(1), name, motion, diagnostics));
    EXPECT_EQ(diagnostics.FirstError(), error);
  }

  // A truncated FBX (ASCII, as assimp exports it): assimp's parser says where it ran out.
  const std::string fbx = folder + "/poser.fbx";
  const std::string exportFbx = "assimp export '" +
    test::DataPath("rigs/poser_sl_angry_tantrum.bvh") + "' '" + fbx + "' -ffbxa > /dev/null 2>&1";
  ASSERT_EQ(std::system(exportFbx.c_str()), 0);
  std::string fbxText;
  {
    std::ifstream in(fbx, std::ios::binary);
    fbxText.assign(std::istreambuf_iterator<char>(in), {});
  }
  const std::string cutFbx = folder + "/cut.fbx";
  std::ofstream(cutFbx, std::ios::binary) << fbxText.substr(0, fbxText.size() / 2);
  EXPECT_EQ(ReadError(cutFbx).rfind(
              cutFbx + ": expected a scene assimp can read (fbx), found FBX-Parser (", 0),
    0u)
    << ReadError(cutFbx);

  EXPECT_EQ(ReadError(TestModels + "/FBX/box.fbx"),
    TestModels +
      "/FBX/box.fbx: expected a skeletal animation (keyframes on nodes), found no "
      "animation");
  const std::string morph =
    TestModels + "/glTF2/glTF-Sample-Models/AnimatedMorphCube-glTF/AnimatedMorphCube.gltf";
  EXPECT_EQ(ReadError(morph),
    morph +
      ": expected a skeletal animation (keyframes on nodes), found animations without node "
      "channels");

  // A non-humanoid skeleton reads, and its roles say why they are missing.
  Motion bones;
  Diagnostics diagnostics;
  ASSERT_TRUE(ReadSceneFile(TestModels + "/FBX/animation_with_skeleton.fbx", bones, diagnostics))
    << diagnostics.Report();
  EXPECT_EQ(bones.Skel.RoleConventionName, "none");
  EXPECT_FALSE(RequireRoles(bones.Skel, { Role::LKnee }, bones.SourcePath, diagnostics));
  EXPECT_NE(diagnostics.FirstError().find("lknee (no knees: no joint named as a knee, and no pair "
                                          "of like limbs branches from one joint)"),
    std::string::npos)
    << diagnostics.FirstError();
  std::filesystem::remove_all(folder);
}

} // namespace mocap
