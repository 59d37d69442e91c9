// SPDX-License-Identifier: BSD-3-Clause
// Every motion listed in ../shared/data/labels.tsv loads with the frame count and rate listed
// there, its skeleton found automatically; the AMC files without an ASF give one clear error and
// load once a CMU ASF is given explicitly (the CMU subjects share bone names).
#include "TestData.h"

#include "Core/FileText.h"
#include "Core/RoleInference.h"
#include "Readers/MotionLoader.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

namespace mocap
{

TEST(CorpusTest, EveryLabelledMotionLoadsWithItsFrameCount)
{
  const auto labels = test::ReadLabels();
  ASSERT_EQ(labels.size(), 482u);
  int withoutSkeleton = 0;
  for (const auto& row : labels)
  {
    const std::string path = test::DataPath(row.at("path"));
    SCOPED_TRACE(row.at("path"));
    LoadOptions options;
    options.Path = path;
    Motion motion;
    Diagnostics diagnostics;
    if (row.at("format") == "amc" && row.at("skeleton").empty())
    {
      ++withoutSkeleton;
      ASSERT_FALSE(LoadMotion(options, motion, diagnostics));
      EXPECT_NE(diagnostics.FirstError().find("expected a skeleton (ASF)"), std::string::npos)
        << diagnostics.FirstError();
      EXPECT_EQ(diagnostics.FirstError().rfind(path + ": ", 0), 0u) << "names the AMC";
      diagnostics.Clear();
      options.SkeletonPath = test::DataPath("cmu-amc/asf/07-walk.asf");
    }
    else if (row.at("format") == "amc")
    {
      Diagnostics finder;
      EXPECT_EQ(std::filesystem::canonical(FindSkeletonFile(path, finder)),
        std::filesystem::canonical(test::DataPath(row.at("skeleton"))));
    }
    ASSERT_TRUE(LoadMotion(options, motion, diagnostics)) << diagnostics.Report();
    EXPECT_EQ(motion.FrameCount, std::stoi(row.at("frames")));
    EXPECT_DOUBLE_EQ(motion.FrameRate, std::stod(row.at("fps")));
    EXPECT_EQ(motion.Positions.size(), 3u * motion.FrameCount * motion.JointCount());
    for (double value : motion.Positions)
    {
      ASSERT_TRUE(std::isfinite(value));
    }
    // Every skeleton of the corpus follows a built-in convention with all 24 roles, whose sides
    // the pose confirms (no SideContradiction warning on any real recording).
    EXPECT_TRUE(MissingRoles(motion.Skel, AllRoles()).empty()) << motion.Skel.RoleConventionName;
    EXPECT_EQ(SideContradiction(motion), "");
  }
  EXPECT_EQ(withoutSkeleton, 7);
}

// cgspeed's converter prepends a T-pose: frame 0 of the BVH is not AMC data, frame k is AMC frame
// k. The T-pose holds both arms out sideways, the hands farther apart than in any walking frame.
TEST(CorpusTest, CgspeedFrameZeroIsTheConvertersTPose)
{
  const Motion bvh = test::Load("cmu-bvh/07/07_01.bvh");
  const Motion amc = test::Load("cmu-amc/amc/07_01-walk.amc");
  EXPECT_EQ(bvh.FrameCount, amc.FrameCount + 1);
  const auto span = [](const Motion& m, int frame)
  { return (m.Position(frame, Role::LWrist) - m.Position(frame, Role::RWrist)).norm(); };
  const double tPoseSpan = span(bvh, 0);
  // Arms within 15 degrees of horizontal (the converter's T-pose droops them by about 8).
  for (Role shoulder : { Role::LShoulder, Role::RShoulder })
  {
    const Role wrist = shoulder == Role::LShoulder ? Role::LWrist : Role::RWrist;
    const Eigen::Vector3d arm = bvh.Position(0, wrist) - bvh.Position(0, shoulder);
    EXPECT_LT(std::abs(arm.y()) / arm.norm(), std::sin(15.0 * M_PI / 180.0));
  }
  for (int frame = 1; frame < bvh.FrameCount; ++frame)
  {
    ASSERT_LT(span(bvh, frame), 0.8 * tPoseSpan) << "frame " << frame;
  }
}

TEST(CorpusTest, UpperCaseAmcExtensionLoads)
{
  int found = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(test::DataPath("hdm05")))
  {
    if (entry.path().extension() == ".AMC")
    {
      ++found;
      LoadOptions options;
      options.Path = entry.path().string();
      Motion motion;
      Diagnostics diagnostics;
      EXPECT_TRUE(LoadMotion(options, motion, diagnostics)) << diagnostics.Report();
      EXPECT_GT(motion.FrameCount, 0);
    }
  }
  EXPECT_EQ(found, 1);
}
}
