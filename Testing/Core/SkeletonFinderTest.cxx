// SPDX-License-Identifier: BSD-3-Clause
// Finding the ASF of an AMC by subject prefix, in folder layouts written by the test.
#include "TestData.h"

#include "Readers/MotionLoader.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace mocap
{
namespace
{
void Touch(const std::string& path)
{
  std::filesystem::create_directories(std::filesystem::path(path).parent_path());
  std::ofstream(path) << "\n";
}
}

TEST(SkeletonFinderTest, SubjectPrefixAcrossLayouts)
{
  const std::string root = test::MakeTemporaryFolder("finder");
  Touch(root + "/hdm/HDM_bd.asf");
  Touch(root + "/hdm/HDM_bk.asf");
  Touch(root + "/hdm/kick/HDM_bd_kick_001_120.amc");
  Touch(root + "/cmu/asf/07-walk.asf");
  Touch(root + "/cmu/asf/131-dance.asf");
  Touch(root + "/cmu/amc/07_01-walk.amc");
  Touch(root + "/cmu/amc/131_04-dance.amc");
  Touch(root + "/cmu/amc/13_01.amc");
  Diagnostics diagnostics;
  EXPECT_EQ(FindSkeletonFile(root + "/hdm/kick/HDM_bd_kick_001_120.amc", diagnostics),
    root + "/hdm/HDM_bd.asf");
  EXPECT_EQ(
    FindSkeletonFile(root + "/cmu/amc/07_01-walk.amc", diagnostics), root + "/cmu/asf/07-walk.asf");
  EXPECT_EQ(FindSkeletonFile(root + "/cmu/amc/131_04-dance.amc", diagnostics),
    root + "/cmu/asf/131-dance.asf");
  EXPECT_FALSE(diagnostics.HasErrors()) << diagnostics.Report();
  // "13" is not a prefix of subject "131" nor the other way round.
  EXPECT_EQ(FindSkeletonFile(root + "/cmu/amc/13_01.amc", diagnostics), "");
  EXPECT_NE(diagnostics.FirstError().find("expected a skeleton (ASF) named after the subject "
                                          "prefix of '13_01'"),
    std::string::npos)
    << diagnostics.FirstError();
  std::filesystem::remove_all(root);
}

TEST(SkeletonFinderTest, NoSkeletonNamesWhatWouldMatchAndTheCallersOption)
{
  const std::string root = test::MakeTemporaryFolder("no-skeleton");
  Touch(root + "/HDM_bd_kick_001_120.amc");
  Diagnostics diagnostics;
  EXPECT_EQ(
    FindSkeletonFile(root + "/HDM_bd_kick_001_120.amc", diagnostics, "--skeleton (-s)"), "");
  const std::string error = diagnostics.FirstError();
  EXPECT_NE(error.find("'HDM_bd_kick_001_120' (HDM.asf, HDM_bd.asf, or such a name with '-' and "
                       "more before .asf), found none in " +
              root),
    std::string::npos)
    << error;
  EXPECT_NE(error.find("; name the skeleton with --skeleton (-s) (any ASF with the same bone "
                       "names will do)"),
    std::string::npos)
    << error;
  std::filesystem::remove_all(root);
}

TEST(SkeletonFinderTest, TwoEquallyGoodSkeletonsAreAmbiguous)
{
  const std::string root = test::MakeTemporaryFolder("ambiguous");
  Touch(root + "/07-walk.asf");
  Touch(root + "/07-run.asf");
  Touch(root + "/07_01.amc");
  Diagnostics diagnostics;
  EXPECT_EQ(FindSkeletonFile(root + "/07_01.amc", diagnostics), "");
  EXPECT_EQ(diagnostics.FirstError(),
    root + "/07_01.amc: expected one skeleton (ASF) for subject of '07_01', found " + root +
      "/07-run.asf and " + root + "/07-walk.asf; pass the skeleton explicitly");
  std::filesystem::remove_all(root);
}

TEST(SkeletonFinderTest, CollectWalksFoldersAndFlagsWhatItFound)
{
  Diagnostics diagnostics;
  const auto files = CollectMotionFiles(
    { test::DataPath("cmu-amc"), test::DataPath("cmu-bvh/07/07_01.bvh"), "/no/such/path" },
    diagnostics);
  ASSERT_EQ(files.size(), 22u);
  EXPECT_TRUE(files.front().FoundInFolder);
  EXPECT_FALSE(files.back().FoundInFolder);
  EXPECT_EQ(diagnostics.FirstError(),
    "/no/such/path: expected a motion file or folder, found nothing at this path");
}
}
