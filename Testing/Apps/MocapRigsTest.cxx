// SPDX-License-Identifier: BSD-3-Clause
// Other rigs from the command line: `mocap info --roles` says how each role was found; an index
// over mixed rigs skips what it cannot read, naming the file and why, and answers queries and
// galleries with hits from several rigs.
#include "RunMocap.h"
#include "TestData.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace mocap
{
using test::DataPath;
using test::RunMocap;

namespace
{
std::string Q(const std::string& path)
{
  return "'" + path + "'";
}

// A BVH with a spine and no limbs, and one cut off in its hierarchy.
void WriteBadRecordings(const std::string& folder)
{
  std::ofstream(folder + "/stick.bvh")
    << "HIERARCHY\nROOT Hips\n{\n OFFSET 0 0 0\n CHANNELS 3 Xrotation Yrotation Zrotation\n "
       "JOINT Spine\n {\n  OFFSET 0 10 0\n  CHANNELS 3 Xrotation Yrotation Zrotation\n  End "
       "Site\n  {\n   OFFSET 0 10 0\n  }\n }\n}\nMOTION\nFrames: 1\nFrame Time: 0.01\n0 0 0 0 0 "
       "0\n";
  std::ofstream(folder + "/cut.bvh") << "HIERARCHY\nROOT Hips\n{\n OFFSET 0 0\n";
}
}

TEST(MocapRigsTest, InfoSaysWhichRuleMappedEachRole)
{
  const auto run = RunMocap("info --roles " + Q(DataPath("rigs/poser_sl_angry_tantrum.bvh")));
  ASSERT_EQ(run.ExitCode, 0) << run.Err;
  EXPECT_NE(run.Out.find("24/24 mapped (inferred (names))"), std::string::npos) << run.Out;
  EXPECT_NE(run.Out.find("lknee      lShin                    named as a knee, side by name"),
    std::string::npos)
    << run.Out;
  EXPECT_NE(run.Out.find("lhip       lThigh                   parent of lknee"), std::string::npos);
  const auto builtIn = RunMocap("info --roles " + Q(DataPath("cmu-bvh/07/07_01.bvh")));
  EXPECT_NE(
    builtIn.Out.find("lknee      LeftLeg                  convention cmu-bvh"), std::string::npos)
    << builtIn.Out;
  const auto json = RunMocap("info --json " + Q(DataPath("rigs/mixamo_freebvh.bvh")));
  EXPECT_NE(json.Out.find("\"rknee\": {\"joint\": \"mixamorig:RightLeg\", \"rule\": \"named as a "
                          "knee, side by name\"}"),
    std::string::npos)
    << json.Out;
}

TEST(MocapRigsTest, IndexSkipsBadRecordingsNamingThemAndIndexesTheRest)
{
  const std::string folder = test::MakeTemporaryFolder("rigs-index");
  WriteBadRecordings(folder);
  const std::string index = folder + "/mixed.mocapidx";
  const auto run = RunMocap("index -q -o " + Q(index) + " " + Q(DataPath("rigs")) + " " +
    Q(folder + "/stick.bvh") + " " + Q(folder + "/cut.bvh"));
  ASSERT_EQ(run.ExitCode, 0) << run.Err;
  EXPECT_NE(run.Out.find("7 documents (7 added, 2 skipped)"), std::string::npos) << run.Out;
  EXPECT_NE(run.Err.find("warning: skipped " + folder +
              "/stick.bvh: expected joints for the roles root, lhip, lknee"),
    std::string::npos)
    << run.Err;
  EXPECT_NE(run.Err.find("(no knees: no joint named as a knee"), std::string::npos) << run.Err;
  EXPECT_NE(run.Err.find("warning: skipped " + folder +
              "/cut.bvh:5: expected an OFFSET coordinate, found end of file"),
    std::string::npos)
    << run.Err;

  // --strict stops at the first bad file and writes nothing.
  const std::string strictIndex = folder + "/strict.mocapidx";
  const auto strict = RunMocap(
    "index -q --strict -o " + Q(strictIndex) + " " + Q(DataPath("rigs")) + " " + Q(folder));
  EXPECT_EQ(strict.ExitCode, 1);
  EXPECT_NE(
    strict.Err.find(folder + "/cut.bvh:5: expected an OFFSET coordinate, found end of file"),
    std::string::npos)
    << strict.Err;
  EXPECT_FALSE(std::filesystem::exists(strictIndex));

  // Nothing indexable at all is an error, not an empty index.
  const auto none = RunMocap("index -q -o " + Q(folder + "/none.mocapidx") + " " + Q(folder));
  EXPECT_EQ(none.ExitCode, 1);
  EXPECT_NE(none.Err.find("none of the 2 new files could be indexed"), std::string::npos)
    << none.Err;
  std::filesystem::remove_all(folder);
}

TEST(MocapRigsTest, MixedRigIndexAnswersAndRendersHitsFromSeveralRigs)
{
  const std::string folder = test::MakeTemporaryFolder("rigs-gallery");
  const std::string index = folder + "/mixed.mocapidx";
  ASSERT_EQ(RunMocap("index -q -o " + Q(index) + " " + Q(DataPath("rigs")) + " " +
              Q(DataPath("hdm05/kickLFront1Reps")) + " " + Q(DataPath("bandai-ds1")) + " " +
              Q(DataPath("cmu-bvh")))
              .ExitCode,
    0);
  // The Mixamo walk finds walks of Bandai's and CMU's rigs besides itself.
  const auto query = RunMocap("query --index " + Q(index) + " --example " +
    Q(DataPath("rigs/mixamo_freebvh.bvh")) + " --top 6");
  ASSERT_EQ(query.ExitCode, 0) << query.Err;
  EXPECT_NE(query.Out.find("rigs/mixamo_freebvh.bvh"), std::string::npos) << query.Out;
  EXPECT_NE(query.Out.find("bandai-ds1/"), std::string::npos) << query.Out;
  EXPECT_NE(query.Out.find("cmu-bvh/"), std::string::npos) << query.Out;
  const std::string png = folder + "/walks.png";
  const auto gallery = RunMocap("gallery --index " + Q(index) + " --example " +
    Q(DataPath("rigs/mixamo_freebvh.bvh")) + " --top 6 -o " + Q(png));
  ASSERT_EQ(gallery.ExitCode, 0) << gallery.Err;
  EXPECT_GT(std::filesystem::file_size(png), 10000u);
  std::filesystem::remove_all(folder);
}

} // namespace mocap
