// SPDX-License-Identifier: BSD-3-Clause
// Joint world positions against ../shared/data/fkref: values from independent public
// implementations, which a correct reader matches to 1e-6 in raw file units.
#include "TestData.h"

#include "Readers/MotionLoader.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cstdio>

namespace mocap
{
namespace
{
// `frameBase` converts the CSV's frame column to our 0-based index (AMC numbers from 1).
void ExpectMatchesFkref(const Motion& motion, const std::string& csv, int frameBase)
{
  const auto reference = test::ReadFkref(csv);
  ASSERT_GT(reference.size(), 60u);
  std::size_t compared = 0;
  double worst = 0;
  for (const auto& [key, expected] : reference)
  {
    const int frame = key.first - frameBase;
    const int joint = motion.Skel.FindJoint(key.second);
    ASSERT_GE(joint, 0) << "joint " << key.second << " missing";
    ASSERT_LT(frame, motion.FrameCount);
    const double error = (motion.Position(frame, joint) - expected).cwiseAbs().maxCoeff();
    worst = std::max(worst, error);
    EXPECT_LT(error, 1e-6) << csv << " frame " << key.first << " joint " << key.second;
    ++compared;
  }
  EXPECT_EQ(compared, reference.size());
  char worstText[32];
  std::snprintf(worstText, sizeof(worstText), "%.3g", worst);
  ::testing::Test::RecordProperty("worst_error", worstText);
}
}

TEST(FkrefTest, CmuAmcMatches)
{
  ExpectMatchesFkref(test::Load("cmu-amc/amc/07_01-walk.amc"), "cmu_amc_07_01.csv", 1);
}

TEST(FkrefTest, Hdm05AmcMatches)
{
  ExpectMatchesFkref(test::Load("hdm05/kickLFront1Reps/HDM_bd_kickLFront1Reps_001_120.amc"),
    "hdm05_bd_kickLFront1Reps_001.csv", 1);
}

TEST(FkrefTest, CmuBvhMatchesIncludingEndSitesAndTPose)
{
  ExpectMatchesFkref(test::Load("cmu-bvh/07/07_01.bvh"), "cmu_bvh_07_01.csv", 0);
}

TEST(FkrefTest, BandaiBvhPositionChannelsReplaceOffsets)
{
  ExpectMatchesFkref(
    test::Load("bandai-ds1/data/dataset-1_kick_normal_001.bvh"), "bandai_kick_normal_001.csv", 0);
}

namespace
{
// The joint model written out as products, frame by frame: W = W(parent) C R(angles) C^-1 for a
// turning bone with an axis frame, W(parent) R without one, W(parent) for a bone that does not
// turn; positions W t (ASF bones), W(parent) t (BVH), plus the parent's. The oracle of the
// composed evaluation ForwardKinematics runs.
std::vector<double> DirectPositions(const Motion& motion)
{
  const Skeleton& skeleton = motion.Skel;
  const std::vector<int> starts = skeleton.ChannelStarts();
  const int joints = skeleton.JointCount();
  std::vector<double> positions(static_cast<std::size_t>(motion.FrameCount) * joints * 3);
  std::vector<Eigen::Matrix3d> world(joints);
  for (int f = 0; f < motion.FrameCount; ++f)
  {
    const double* values =
      motion.ChannelValues.data() + static_cast<std::size_t>(f) * skeleton.ChannelCount();
    for (int j = 0; j < joints; ++j)
    {
      const Joint& joint = skeleton.Joints[j];
      const bool rootless = joint.Model == JointModel::AsfRoot || joint.Parent < 0;
      const Eigen::Matrix3d parent = rootless ? Eigen::Matrix3d::Identity() : world[joint.Parent];
      std::array<double, 3> angles = { 0, 0, 0 };
      bool turns = false;
      Eigen::Vector3d translation = joint.Offset;
      for (std::size_t c = 0; c < joint.Channels.size(); ++c)
      {
        const int axis = static_cast<int>(joint.Channels[c]) % 3;
        const double value = values[starts[j] + static_cast<int>(c)];
        if (IsRotation(joint.Channels[c]))
        {
          turns = true;
          for (int k = 0; k < 3; ++k)
          {
            angles[k] = joint.RotationOrder[k] == axis ? value : angles[k];
          }
        }
        else
        {
          translation[axis] = joint.Model == JointModel::Bvh ? value : translation[axis] + value;
        }
      }
      // With the C library's sine and cosine (Eigen's AngleAxis), not the reader's own.
      Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
      for (int k = 0; k < 3; ++k)
      {
        rotation = rotation *
          Eigen::AngleAxisd(angles[k], Eigen::Vector3d::Unit(joint.RotationOrder[k]))
            .toRotationMatrix();
      }
      world[j] =
        !turns ? parent : Eigen::Matrix3d(parent * joint.Axis * rotation * joint.Axis.transpose());
      Eigen::Map<Eigen::Vector3d> position(
        positions.data() + (static_cast<std::size_t>(f) * joints + j) * 3);
      position = joint.Model == JointModel::AsfRoot ? translation
        : joint.Model == JointModel::AsfBone        ? Eigen::Vector3d(world[j] * translation)
                                                    : Eigen::Vector3d(parent * translation);
      if (joint.Parent >= 0)
      {
        position += Eigen::Map<const Eigen::Vector3d>(
          positions.data() + (static_cast<std::size_t>(f) * joints + joint.Parent) * 3);
      }
    }
  }
  return positions;
}
}

// Every recording of the shared data (AMC with their axis frames, BVH with and without position
// channels): the composed evaluation gives the direct products' positions to 1e-9 file units.
TEST(FkrefTest, ComposedEvaluationGivesTheDirectProductsEverywhere)
{
  Diagnostics diagnostics;
  const std::vector<MotionFileEntry> files =
    CollectMotionFiles({ test::DataPath("hdm05"), test::DataPath("cmu-bvh"),
                         test::DataPath("bandai-ds1"), test::DataPath("cmu-amc") },
      diagnostics);
  std::size_t checked = 0;
  double worst = 0;
  for (const MotionFileEntry& file : files)
  {
    Motion motion;
    Diagnostics reading;
    LoadOptions options;
    options.Path = file.Path;
    if (!LoadMotion(options, motion, reading))
    {
      continue; // files without a skeleton beside them; the readers' tests cover those
    }
    const std::vector<double> direct = DirectPositions(motion);
    ASSERT_EQ(direct.size(), motion.Positions.size()) << file.Path;
    for (std::size_t k = 0; k < direct.size(); ++k)
    {
      worst = std::max(worst, std::abs(direct[k] - motion.Positions[k]));
    }
    ASSERT_LE(worst, 1e-9) << file.Path;
    ++checked;
  }
  EXPECT_GT(checked, 300u);
  char worstText[32];
  std::snprintf(worstText, sizeof(worstText), "%.3g", worst);
  ::testing::Test::RecordProperty("worst_error", worstText);
}
}
