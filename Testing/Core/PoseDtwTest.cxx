// SPDX-License-Identifier: BSD-3-Clause
// The DTW baseline on real recordings: a stretch of a recording finds itself at zero cost and in
// place; poses do not depend on where the actor stands or faces; squats find squats.
#include "TestData.h"

#include "Core/Motion.h"
#include "Query/PoseDtw.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

namespace mocap
{
namespace
{
PoseSequence Poses(const Motion& motion, int first = 0, int last = -1, int step = 1)
{
  PoseSequence poses;
  Diagnostics diagnostics;
  EXPECT_TRUE(MakePoseSequence(motion, first, last, step, poses, diagnostics))
    << diagnostics.Report();
  return poses;
}
}

TEST(PoseDtwTest, AStretchOfARecordingFindsItselfInPlace)
{
  const Motion squat = test::Load("hdm05/squat1Reps/HDM_bd_squat1Reps_001_120.amc");
  const Motion kick = test::Load("hdm05/kickLFront1Reps/HDM_bd_kickLFront1Reps_001_120.amc");
  const std::vector<PoseSequence> documents = { Poses(kick, 0, -1, 2), Poses(squat, 0, -1, 2) };
  const PoseSequence query = Poses(squat, 40, 119, 2);
  PoseDtwOptions options;
  const std::vector<FrameHit> hits = SearchPoseDtw(documents, query, options);
  ASSERT_FALSE(hits.empty());
  EXPECT_EQ(hits[0].Document, 1u);
  EXPECT_EQ(hits[0].StartFrame, 40);
  EXPECT_EQ(hits[0].EndFrame, 119);
  EXPECT_LT(hits[0].Score, 1e-6);
  for (std::size_t h = 1; h < hits.size(); ++h)
  {
    EXPECT_GE(hits[h].Score, hits[h - 1].Score) << "ranked by cost";
    EXPECT_LE(hits[h].Score, options.Threshold);
    EXPECT_LE(hits[h].EndFrame, documents[hits[h].Document].Last);
  }
}

TEST(PoseDtwTest, PosesIgnoreWhereTheActorStandsAndFaces)
{
  Motion squat = test::Load("hdm05/squat1Reps/HDM_bd_squat1Reps_001_120.amc");
  const PoseSequence original = Poses(squat);
  // Turn the whole recording 70 degrees about the vertical and move it 3 m: the same poses.
  const Eigen::Matrix3d turn = Eigen::AngleAxisd(1.2, Eigen::Vector3d::UnitY()).toRotationMatrix();
  for (std::size_t p = 0; p < squat.Positions.size(); p += 3)
  {
    Eigen::Map<Eigen::Vector3d> position(squat.Positions.data() + p);
    position = turn * position + Eigen::Vector3d(300, 0, -120);
  }
  const PoseSequence moved = Poses(squat);
  ASSERT_EQ(moved.Values.size(), original.Values.size());
  for (std::size_t k = 0; k < moved.Values.size(); ++k)
  {
    ASSERT_NEAR(moved.Values[k], original.Values[k], 1e-4) << k;
  }
}

TEST(PoseDtwTest, MissingRolesAreAnError)
{
  Motion motion = test::Load("hdm05/squat1Reps/HDM_bd_squat1Reps_001_120.amc");
  motion.Skel.Roles[static_cast<int>(Role::LWrist)] = -1;
  PoseSequence poses;
  Diagnostics diagnostics;
  EXPECT_FALSE(MakePoseSequence(motion, 0, -1, 1, poses, diagnostics));
  EXPECT_NE(diagnostics.FirstError().find("lwrist"), std::string::npos) << diagnostics.Report();
}
}
