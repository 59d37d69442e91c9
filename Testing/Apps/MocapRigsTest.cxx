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

// A humanoid whose names say nothing and whose feet have no length: its roles cannot be
// inferred (no side tells left from right), so only a role map maps it. Each frame bends the
// knees a little more.
void WriteAnonymousHumanoid(const std::string& path)
{
  std::ofstream bvh(path);
  const auto chain = [&](const std::string& indent, const std::vector<std::string>& joints,
                       const std::vector<std::string>& offsets)
  {
    for (std::size_t j = 0; j < joints.size(); ++j)
    {
      const std::string in = indent + std::string(j, ' ');
      bvh << in << "JOINT " << joints[j] << "\n"
          << in << "{\n"
          << in << " OFFSET " << offsets[j] << "\n"
          << in << " CHANNELS 3 Zrotation Xrotation Yrotation\n";
    }
    const std::string in = indent + std::string(joints.size(), ' ');
    bvh << in << "End Site\n"
        << in << "{\n"
        << in << " OFFSET " << offsets.back() << "\n"
        << in << "}\n";
    for (std::size_t j = joints.size(); j-- > 0;)
    {
      bvh << indent << std::string(j, ' ') << "}\n";
    }
  };
  bvh << "HIERARCHY\nROOT p\n{\n OFFSET 0 90 0\n CHANNELS 6 Xposition Yposition Zposition "
         "Zrotation Xrotation Yrotation\n";
  chain(" ", { "a1", "a2", "a3" }, { "10 -5 0", "0 -40 0", "0 -40 0", "0 0 0" });
  chain(" ", { "b1", "b2", "b3" }, { "-10 -5 0", "0 -40 0", "0 -40 0", "0 0 0" });
  bvh << " JOINT s1\n {\n  OFFSET 0 20 0\n  CHANNELS 3 Zrotation Xrotation Yrotation\n"
         "  JOINT s2\n  {\n   OFFSET 0 20 0\n   CHANNELS 3 Zrotation Xrotation Yrotation\n";
  chain("   ", { "n1", "n2" }, { "0 10 0", "0 10 0", "0 10 0" });
  chain("   ", { "c1", "c2", "c3" }, { "15 5 0", "30 0 0", "25 0 0", "10 0 0" });
  chain("   ", { "d1", "d2", "d3" }, { "-15 5 0", "-30 0 0", "-25 0 0", "-10 0 0" });
  bvh << "  }\n }\n}\nMOTION\nFrames: 60\nFrame Time: 0.033333\n";
  for (int f = 0; f < 60; ++f)
  {
    bvh << "0 90 " << f;
    for (int joint = 0; joint < 17; ++joint)
    {
      const bool knee = joint == 2 || joint == 5;
      bvh << " 0 " << (joint == 0 ? 0.0 : knee ? -1.5 * f : 0.0) << " 0";
    }
    bvh << "\n";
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
  // The Mixamo walk finds walks of Bandai's and CMU's rigs besides itself (ranked: the CMU walk
  // is third, at a relevance just under the default cut-off).
  const auto query = RunMocap("query --index " + Q(index) + " --example " +
    Q(DataPath("rigs/mixamo_freebvh.bvh")) + " --top 6 --min-relevance 0");
  ASSERT_EQ(query.ExitCode, 0) << query.Err;
  EXPECT_NE(query.Out.find("rigs/mixamo_freebvh.bvh"), std::string::npos) << query.Out;
  EXPECT_NE(query.Out.find("bandai-ds1/"), std::string::npos) << query.Out;
  EXPECT_NE(query.Out.find("cmu-bvh/07/07_01.bvh"), std::string::npos) << query.Out;
  const std::string png = folder + "/walks.png";
  const auto gallery = RunMocap("gallery --index " + Q(index) + " --example " +
    Q(DataPath("rigs/mixamo_freebvh.bvh")) + " --top 6 -o " + Q(png));
  ASSERT_EQ(gallery.ExitCode, 0) << gallery.Err;
  EXPECT_GT(std::filesystem::file_size(png), 10000u);
  std::filesystem::remove_all(folder);
}

TEST(MocapRigsTest, IndexedRoleMapsServeQueriesAndGalleriesWithoutTheMap)
{
  const std::string folder = test::MakeTemporaryFolder("rigs-rolemap");
  const std::string humanoid = folder + "/humanoid.bvh";
  WriteAnonymousHumanoid(humanoid);
  const auto info = RunMocap("info " + Q(humanoid));
  EXPECT_NE(info.Out.find("0/24 mapped (none)"), std::string::npos) << info.Out;
  std::ofstream(folder + "/rig.roles")
    << "[humanoid.bvh]\nroot p\nlhip a1\nlknee a2\nlankle a3\nltoes a3_Nub\nrhip b1\n"
       "rknee b2\nrankle b3\nrtoes b3_Nub\nbelly s1\nchest s2\nneck n1\nhead n2\n"
       "headtop n2_Nub\nlclavicle s2\nlshoulder c1\nlelbow c2\nlwrist c3\nlfingers c3_Nub\n"
       "rclavicle s2\nrshoulder d1\nrelbow d2\nrwrist d3\nrfingers d3_Nub\n";
  const std::string index = folder + "/mapped.mocapidx";
  const auto indexed = RunMocap("index -q -o " + Q(index) + " --role-map " +
    Q(folder + "/rig.roles") + " " + Q(humanoid) + " " + Q(DataPath("hdm05/squat1Reps")));
  ASSERT_EQ(indexed.ExitCode, 0) << indexed.Err;
  EXPECT_NE(indexed.Out.find("37 documents (37 added)"), std::string::npos) << indexed.Out;
  // No --role-map from here on: the index holds the humanoid's roles.
  const auto query = RunMocap("query --index " + Q(index) + " --example " + Q(humanoid) +
    " --features A.kneeLeftAngle,A.kneeRightAngle --top 3");
  ASSERT_EQ(query.ExitCode, 0) << query.Err;
  EXPECT_NE(query.Out.find("humanoid.bvh"), std::string::npos) << query.Out;
  const std::string png = folder + "/humanoid.png";
  const auto gallery = RunMocap("gallery --index " + Q(index) + " --example " + Q(humanoid) +
    " --features A.kneeLeftAngle,A.kneeRightAngle --top 3 -o " + Q(png));
  ASSERT_EQ(gallery.ExitCode, 0) << gallery.Err;
  EXPECT_TRUE(std::filesystem::exists(png));
  std::filesystem::remove_all(folder);
}

} // namespace mocap
