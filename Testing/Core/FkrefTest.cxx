// SPDX-License-Identifier: BSD-3-Clause
// Joint world positions against ../shared/data/fkref: values from independent public
// implementations, which a correct reader matches to 1e-6 in raw file units.
#include "TestData.h"

#include <gtest/gtest.h>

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
  ::testing::Test::RecordProperty("worst_error", std::to_string(worst));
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
}
