// SPDX-License-Identifier: BSD-3-Clause
// BVH dialects the reader tolerates, and the kinematic conventions it applies.
#include "TestData.h"

#include "Readers/BvhReader.h"

#include <gtest/gtest.h>

#include <cmath>

namespace mocap
{
namespace
{
Motion Parse(const std::string& text, Diagnostics& diagnostics)
{
  Motion motion;
  EXPECT_TRUE(ParseBvhString(text, "test.bvh", motion, diagnostics)) << diagnostics.Report();
  return motion;
}

// A two-bone arm along +X; the elbow rotates about Z by the frame's value.
std::string Arm(const std::string& elbowChannels, const std::string& rows,
  const std::string& newline = "\n", const std::string& frames = "1")
{
  return "HIERARCHY" + newline + "ROOT Shoulder" + newline + "{" + newline + "\tOFFSET 1 2 3" +
    newline + "\tCHANNELS 3 Xposition Yposition Zposition" + newline + "\tJOINT Elbow" + newline +
    "\t{" + newline + "\t\tOFFSET 10 0 0" + newline + "\t\tCHANNELS " + elbowChannels + newline +
    "\t\tEnd Site" + newline + "\t\t{" + newline + "\t\t\tOFFSET 10 0 0" + newline + "\t\t}" +
    newline + "\t}" + newline + "}" + newline + "MOTION" + newline + "Frames:\t" + frames +
    newline + "Frame Time:\t0.0333333" + newline + rows;
}
}

TEST(BvhReaderTest, JointRotationMovesChildrenNotItself)
{
  Diagnostics diagnostics;
  const Motion motion = Parse(Arm("1 Zrotation", "0 0 0 90\n"), diagnostics);
  ASSERT_EQ(motion.JointCount(), 3);
  EXPECT_EQ(motion.Skel.Joints[2].Name, "Elbow_Nub");
  EXPECT_TRUE(motion.Skel.Joints[2].IsEndSite);
  // Root position channels replace its OFFSET; the elbow sits at its offset; the end site
  // swings from +X to +Y with the elbow's 90 degrees.
  EXPECT_TRUE(motion.Position(0, 0).isApprox(Eigen::Vector3d(0, 0, 0)));
  EXPECT_TRUE(motion.Position(0, 1).isApprox(Eigen::Vector3d(10, 0, 0)));
  EXPECT_LT((motion.Position(0, 2) - Eigen::Vector3d(10, 10, 0)).norm(), 1e-12);
}

TEST(BvhReaderTest, RotationOrderIsChannelOrder)
{
  // Rz(90) * Rx(90) applied to the end site's +X offset: Rx leaves X, Rz turns it to +Y.
  // Rx(90) * Rz(90): Rz turns +X to +Y, then Rx turns +Y to +Z.
  Diagnostics diagnostics;
  const Motion zx = Parse(Arm("2 Zrotation Xrotation", "0 0 0 90 90\n"), diagnostics);
  const Motion xz = Parse(Arm("2 Xrotation Zrotation", "0 0 0 90 90\n"), diagnostics);
  EXPECT_LT((zx.Position(0, 2) - Eigen::Vector3d(10, 10, 0)).norm(), 1e-12);
  EXPECT_LT((xz.Position(0, 2) - Eigen::Vector3d(10, 0, 10)).norm(), 1e-12);
}

TEST(BvhReaderTest, PositionChannelsOnNonRootJointsReplaceTheOffset)
{
  Diagnostics diagnostics;
  const Motion motion = Parse(
    Arm("6 Xposition Yposition Zposition Zrotation Xrotation Yrotation", "0 0 0 4 5 6 0 0 0\n"),
    diagnostics);
  EXPECT_TRUE(motion.Position(0, 1).isApprox(Eigen::Vector3d(4, 5, 6)));
}

TEST(BvhReaderTest, CrlfTabsAndRowCountMismatch)
{
  Diagnostics diagnostics;
  const Motion motion =
    Parse(Arm("1 Zrotation", "0 0 0 0\r\n1 1 1 0\r\n2 2 2 0\r\n", "\r\n", "2"), diagnostics);
  EXPECT_EQ(motion.FrameCount, 3);
  ASSERT_EQ(diagnostics.Entries().size(), 1u);
  EXPECT_EQ(diagnostics.Entries()[0].Level, Severity::Warning);
  EXPECT_EQ(diagnostics.Entries()[0].ToString(),
    "test.bvh:17: 'Frames:' declares 2 frames, found 3 rows from line 19; reading the 3 rows "
    "present");
  EXPECT_DOUBLE_EQ(motion.FrameRate, 30.0);
}

TEST(BvhReaderTest, FrameRateSnapsOnlyRoundedFrameTimes)
{
  EXPECT_DOUBLE_EQ(FrameRateFromFrameTime(0.0083333), 120.0);
  EXPECT_DOUBLE_EQ(FrameRateFromFrameTime(0.0333333), 30.0);
  EXPECT_NEAR(FrameRateFromFrameTime(0.04), 25.0, 1e-12);
  EXPECT_NEAR(FrameRateFromFrameTime(1.0 / 59.5), 59.5, 1e-9);
}

TEST(BvhReaderTest, RealFileWithMoreRowsThanDeclaredReadsEveryRow)
{
  // Debian's assimp-testmodels Boxing_Toes.bvh declares 3069 frames and holds 3070 rows.
  Motion motion;
  Diagnostics diagnostics;
  const std::string path = "/usr/share/assimp/models/BVH/Boxing_Toes.bvh";
  ASSERT_TRUE(ReadBvhFile(path, motion, diagnostics)) << diagnostics.Report();
  EXPECT_EQ(motion.FrameCount, 3070);
  ASSERT_EQ(diagnostics.Entries().size(), 1u);
  EXPECT_NE(diagnostics.Entries()[0].Message.find("declares 3069 frames, found 3070 rows"),
    std::string::npos);
  EXPECT_EQ(motion.Skel.RoleConventionName, "motionbuilder-bvh");
}

TEST(BvhReaderTest, FrameRateOverride)
{
  Motion motion;
  Diagnostics diagnostics;
  ASSERT_TRUE(ReadBvhFile(test::DataPath("cmu-bvh/07/07_01.bvh"), motion, diagnostics, 60.0));
  EXPECT_DOUBLE_EQ(motion.FrameRate, 60.0);
}
}
