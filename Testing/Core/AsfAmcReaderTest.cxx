// SPDX-License-Identifier: BSD-3-Clause
// ASF/AMC dialects the readers tolerate and the Acclaim conventions they apply.
#include "TestData.h"

#include "Readers/AmcReader.h"
#include "Readers/AsfReader.h"

#include <gtest/gtest.h>

#include <cmath>

namespace mocap
{
namespace
{
// A root at (1, 2, 3) and a 10-unit femur straight down, whose axis frame C is Rz(90 degrees).
const std::string Asf = "# comment line\n"
                        ":units\n  mass 1\n  length 0.45\n  angle deg\n"
                        ":root\n  order TX TY TZ RX RY RZ\n  axis XYZ\n  position 1 2 3\n"
                        "  orientation 0 0 0\n"
                        ":bonedata\n  begin\n    id 1\n    name femur\n"
                        "    direction 0 -1 0\n    length 10\n    axis 0 0 90 XYZ\n"
                        "    dof rx rz\n    limits (-160.0 20.0) (-70.0 70.0)\n  end\n"
                        ":hierarchy\n  begin\n    root femur\n  end\n";

Motion ParseAmc(const std::string& amc, const std::string& asf = Asf)
{
  Motion motion;
  Diagnostics diagnostics;
  EXPECT_TRUE(ParseAsfString(asf, "test.asf", motion.Skel, diagnostics)) << diagnostics.Report();
  EXPECT_TRUE(ParseAmcString(amc, "test.amc", motion, diagnostics)) << diagnostics.Report();
  return motion;
}
}

TEST(AsfAmcReaderTest, UnitsAndLimitsAreRecorded)
{
  Skeleton skeleton;
  Diagnostics diagnostics;
  ASSERT_TRUE(ParseAsfString(Asf, "test.asf", skeleton, diagnostics));
  EXPECT_DOUBLE_EQ(skeleton.LengthUnit, 0.45);
  ASSERT_EQ(skeleton.JointCount(), 2);
  ASSERT_EQ(skeleton.Joints[1].Limits.size(), 2u);
  EXPECT_NEAR(skeleton.Joints[1].Limits[0][0], -160.0 * M_PI / 180.0, 1e-12);
  EXPECT_NEAR(skeleton.Joints[1].Limits[1][1], 70.0 * M_PI / 180.0, 1e-12);
}

TEST(AsfAmcReaderTest, RootTranslationAddsToAsfPositionAndBoneEndsAreFarEnds)
{
  const Motion motion = ParseAmc("1\nroot 10 0 0 0 0 0\nfemur 0 0\n");
  EXPECT_TRUE(motion.Position(0, 0).isApprox(Eigen::Vector3d(11, 2, 3)));
  EXPECT_TRUE(motion.Position(0, 1).isApprox(Eigen::Vector3d(11, -8, 3)));
  EXPECT_DOUBLE_EQ(motion.FrameRate, DefaultAmcFrameRate);
}

TEST(AsfAmcReaderTest, BoneRotationActsInItsAxisFrame)
{
  // rz 90: W = C * Rz(90) * C^-1 = Rz(90), which turns the downward femur (-Y) to +X.
  const Motion motion = ParseAmc("1\nroot 0 0 0 0 0 0\nfemur 0 90\n");
  EXPECT_LT((motion.Position(0, 1) - Eigen::Vector3d(1 + 10, 2, 3)).norm(), 1e-12);
  // Local X under C = Rz(90) is world Y; rotating a -Y vector about Y leaves it in place.
  const Motion aboutY = ParseAmc("1\nroot 0 0 0 0 0 0\nfemur 90 0\n");
  EXPECT_LT((aboutY.Position(0, 1) - Eigen::Vector3d(1, -8, 3)).norm(), 1e-12);
}

TEST(AsfAmcReaderTest, AbsentBonesTakeTheRestPoseAndBonesComeInAnyOrder)
{
  const Motion motion = ParseAmc(":FULLY-SPECIFIED\r\n:DEGREES\r\n1\nfemur 0 90\r\n"
                                 "root 0 0 0 0 0 0\r\n2\nroot 0 0 0 0 0 0\r\n");
  ASSERT_EQ(motion.FrameCount, 2);
  EXPECT_LT((motion.Position(0, 1) - Eigen::Vector3d(11, 2, 3)).norm(), 1e-12);
  EXPECT_LT((motion.Position(1, 1) - Eigen::Vector3d(1, -8, 3)).norm(), 1e-12);
}

// The reader expects each frame's bones in the first frame's order (one name comparison); a
// frame in another order, or naming a bone twice, reads as the lookup by name reads it.
TEST(AsfAmcReaderTest, FramesInAnotherOrderThanTheFirstReadTheSame)
{
  const Motion ordered = ParseAmc("1\nroot 0 0 0 0 0 0\nfemur 0 90\n"
                                  "2\nroot 1 0 0 0 0 0\nfemur 90 0\n"
                                  "3\nroot 2 0 0 0 0 0\nfemur 0 45\n");
  const Motion shuffled = ParseAmc("1\nroot 0 0 0 0 0 0\nfemur 0 90\n"
                                   "2\nfemur 90 0\nroot 1 0 0 0 0 0\n"
                                   "3\nroot 2 0 0 0 0 0\nfemur 0 45\n");
  ASSERT_EQ(shuffled.FrameCount, 3);
  EXPECT_EQ(shuffled.ChannelValues, ordered.ChannelValues);
  EXPECT_EQ(shuffled.Positions, ordered.Positions);
  Motion twice;
  Diagnostics diagnostics;
  ASSERT_TRUE(ParseAsfString(Asf, "test.asf", twice.Skel, diagnostics));
  EXPECT_FALSE(ParseAmcString("1\nroot 0 0 0 0 0 0\nfemur 0 90\n2\nroot 0 0 0 0 0 0\n"
                              "root 0 0 0 0 0 0\n",
    "test.amc", twice, diagnostics));
  EXPECT_NE(
    diagnostics.Report().find("test.amc:6: expected each bone once per frame"), std::string::npos)
    << diagnostics.Report();
}

TEST(AsfAmcReaderTest, RadiansAndLatin1Comments)
{
  const Motion motion = ParseAmc("#!OML:ASF X:\\f\xfcr Bonn\n:RADIANS\n1\n"
                                 "root 0 0 0 0 0 0\nfemur 0 1.5707963267948966\n");
  EXPECT_LT((motion.Position(0, 1) - Eigen::Vector3d(11, 2, 3)).norm(), 1e-12);
}

TEST(AsfAmcReaderTest, Hdm05SkeletonHasThirtyBonesInAsfOrder)
{
  Skeleton skeleton;
  Diagnostics diagnostics;
  ASSERT_TRUE(ReadAsfFile(test::DataPath("hdm05/HDM_dg.asf"), skeleton, diagnostics));
  ASSERT_EQ(skeleton.JointCount(), 31);
  const char* order[] = { "root", "lhipjoint", "lfemur", "ltibia", "lfoot", "ltoes", "rhipjoint",
    "rfemur", "rtibia", "rfoot", "rtoes", "lowerback", "upperback", "thorax", "lowerneck",
    "upperneck", "head", "lclavicle", "lhumerus", "lradius", "lwrist", "lhand", "lfingers",
    "lthumb", "rclavicle", "rhumerus", "rradius", "rwrist", "rhand", "rfingers", "rthumb" };
  for (int j = 0; j < 31; ++j)
  {
    EXPECT_EQ(skeleton.Joints[j].Name, order[j]);
  }
  EXPECT_EQ(skeleton.RoleConventionName, "asf");
  // Body-measure sanity values, from ASF lengths / 0.45 * 2.54 cm: femur about 37.8 cm.
  const double femur = skeleton.Joints[skeleton.FindJoint("lfemur")].Offset.norm();
  EXPECT_NEAR(femur / 0.45 * 2.54, 37.8, 0.1);
}
}
