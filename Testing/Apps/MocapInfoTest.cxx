// SPDX-License-Identifier: BSD-3-Clause
// `mocap info` and the command line's global behaviour.
#include "RunMocap.h"
#include "TestData.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <unistd.h>

namespace mocap
{
using test::DataPath;
using test::RunMocap;

TEST(MocapInfoTest, HelpListsCommandsAndOptionsWithDefaults)
{
  const auto help = RunMocap("--help");
  EXPECT_EQ(help.ExitCode, 0);
  for (const char* command : { "info", "export", "features", "segment", "plot", "bench" })
  {
    EXPECT_NE(help.Out.find(std::string("  ") + command), std::string::npos) << command;
  }
  const auto info = RunMocap("info --help");
  EXPECT_EQ(info.ExitCode, 0);
  EXPECT_NE(info.Out.find("--json"), std::string::npos);
  EXPECT_NE(info.Out.find("--frame-rate ] arg (=0)"), std::string::npos) << info.Out;
  EXPECT_EQ(RunMocap("--list-commands").Out,
    "info\nexport\nfeatures\nsegment\nplot\nrender\nindex\nquery\ngallery\nview\ntemplate\neval\nbe"
    "nch"
    "\n");
}

// Counts of one are singular: an index of one recording has "1 document".
TEST(MocapInfoTest, CountsOfOneAreSingular)
{
  const std::string index = "/tmp/mocap-info-test-" + std::to_string(::getpid()) + ".mocapidx";
  const auto run = RunMocap("index -q -o " + index + " '" + DataPath("cmu-bvh/07/07_01.bvh") + "'");
  std::remove(index.c_str());
  ASSERT_EQ(run.ExitCode, 0) << run.Err;
  EXPECT_NE(run.Out.find(": 1 document (1 added), 317 frames, "), std::string::npos) << run.Out;
}

// Each command's help is its own: render's describes trajectories and shows `mocap render`, and
// every example in a help names a file that exists in the shared data.
TEST(MocapInfoTest, HelpOfEachCommandIsItsOwn)
{
  const auto render = RunMocap("render --help");
  ASSERT_EQ(render.ExitCode, 0) << render.Err;
  EXPECT_NE(render.Out.find("Example: xvfb-run -a mocap render ../shared/data/"), std::string::npos)
    << render.Out;
  EXPECT_EQ(render.Out.find("mocap plot "), std::string::npos) << render.Out;
  EXPECT_EQ(render.Out.find("The strips show"), std::string::npos) << render.Out;
  const auto plot = RunMocap("plot --help");
  EXPECT_NE(plot.Out.find("Example: xvfb-run -a mocap plot ../shared/data/"), std::string::npos);
  for (const char* command :
    { "export", "features", "segment", "plot", "render", "index", "query", "gallery", "template" })
  {
    const auto help = RunMocap(std::string(command) + " --help");
    for (const char* missing : { " walk.bvh", " squat.amc", " kick_bd.amc", " motions/",
           " kick1.amc", " walk.amc", " kicks.mocapidx" })
    {
      EXPECT_EQ(help.Out.find(missing), std::string::npos) << command << " --help names" << missing;
    }
  }
}

TEST(MocapInfoTest, DescribesBvhWithRolesFramesAndBounds)
{
  const auto run = RunMocap("info '" + DataPath("cmu-bvh/07/07_01.bvh") + "'");
  ASSERT_EQ(run.ExitCode, 0) << run.Err;
  EXPECT_NE(run.Out.find("BVH, 38 joints (7 end sites), 96 channels"), std::string::npos);
  EXPECT_NE(run.Out.find("24/24 mapped (cmu-bvh)"), std::string::npos);
  EXPECT_NE(run.Out.find("317 at 120.00 Hz, 2.642 s"), std::string::npos) << run.Out;
  EXPECT_NE(run.Err.find("1 motion read (317 frames, "), std::string::npos) << run.Err;
  // BVH does not say how long its unit is; an ASF does (HDM05: inches / 0.45 = 5.64 cm).
  EXPECT_NE(run.Out.find("] file units (the format does not say how long)\n"), std::string::npos)
    << run.Out;
  const auto amc =
    RunMocap("info '" + DataPath("hdm05/squat1Reps/HDM_bd_squat1Reps_001_120.amc") + "'");
  ASSERT_EQ(amc.ExitCode, 0) << amc.Err;
  EXPECT_NE(amc.Out.find("] file units (5.64 cm each, from the ASF)\n"), std::string::npos)
    << amc.Out;
  const auto json =
    RunMocap("info --json '" + DataPath("hdm05/squat1Reps/HDM_bd_squat1Reps_001_120.amc") + "'");
  EXPECT_NE(json.Out.find("\"centimetresPerUnit\": 5.644444444"), std::string::npos) << json.Out;
}

TEST(MocapInfoTest, JsonForAFolderWalkedRecursively)
{
  const auto run = RunMocap("info --json '" + DataPath("hdm05/squat1Reps") + "'");
  ASSERT_EQ(run.ExitCode, 0) << run.Err;
  EXPECT_EQ(run.Out.front(), '[');
  std::size_t objects = 0;
  for (std::size_t at = run.Out.find("{\"file\""); at != std::string::npos;
       at = run.Out.find("{\"file\"", at + 1))
  {
    ++objects;
  }
  EXPECT_EQ(objects, 36u);
  EXPECT_NE(run.Out.find("\"frames\": 201"), std::string::npos);
  EXPECT_NE(run.Out.find("\"unmappedRoles\": []"), std::string::npos);
  EXPECT_NE(run.Err.find("36 motions read"), std::string::npos) << run.Err;
}

TEST(MocapInfoTest, AmcWithoutSkeletonSkippedInFoldersButAnErrorWhenNamed)
{
  const auto walk = RunMocap("info '" + DataPath("cmu-amc") + "'");
  EXPECT_EQ(walk.ExitCode, 0) << walk.Err;
  EXPECT_NE(walk.Err.find("14 motions read"), std::string::npos) << walk.Err;
  EXPECT_NE(walk.Err.find("7 skipped"), std::string::npos);

  const auto named = RunMocap("info '" + DataPath("cmu-amc/amc/49_08_cartwheel.amc") + "'");
  EXPECT_EQ(named.ExitCode, 1);
  EXPECT_NE(named.Err.find("49_08_cartwheel.amc: expected a skeleton (ASF)"), std::string::npos)
    << named.Err;

  const auto given = RunMocap("info '" + DataPath("cmu-amc/amc/49_08_cartwheel.amc") +
    "' --skeleton '" + DataPath("cmu-amc/asf/07-walk.asf") + "'");
  EXPECT_EQ(given.ExitCode, 0) << given.Err;
  EXPECT_NE(given.Out.find("ASF/AMC, 31 joints"), std::string::npos);
}

TEST(MocapInfoTest, TyposGetASuggestion)
{
  const auto command = RunMocap("querry");
  EXPECT_EQ(command.ExitCode, 2);
  EXPECT_NE(command.Err.find("unknown command 'querry' (did you mean 'query'?)"), std::string::npos)
    << command.Err;
  const auto option = RunMocap("index --outptu x.mocapidx");
  EXPECT_EQ(option.ExitCode, 2);
  EXPECT_NE(
    option.Err.find("unrecognised option '--outptu' (did you mean '--output'?)"), std::string::npos)
    << option.Err;
  const auto far = RunMocap("xyzzy");
  EXPECT_EQ(far.Err.find("did you mean"), std::string::npos) << far.Err;
}

TEST(MocapInfoTest, ErrorsNameTheFileAndExitNonZero)
{
  const auto missing = RunMocap("info /no/such/file.bvh");
  EXPECT_EQ(missing.ExitCode, 1);
  EXPECT_NE(
    missing.Err.find("/no/such/file.bvh: expected a motion file or folder"), std::string::npos)
    << missing.Err;
  const auto usage = RunMocap("info --frame-rate fast");
  EXPECT_EQ(usage.ExitCode, 2);
  EXPECT_NE(usage.Err.find("see 'mocap info --help'"), std::string::npos) << usage.Err;
  EXPECT_EQ(RunMocap("nosuchcommand").ExitCode, 2);
}
}

namespace mocap
{
// The input limits are set from the command line, and a file over one names the option.
TEST(MocapInfoTest, InputLimitsAreOptionsNamedInTheirErrors)
{
  const std::string walk = "'" + test::DataPath("cmu-bvh/07/07_01.bvh") + "'";
  const auto joints = test::RunMocap("info " + walk + " --max-joints 20");
  EXPECT_EQ(joints.ExitCode, 1);
  EXPECT_NE(
    joints.Err.find("expected at most 20 joints (raise with --max-joints), found a further joint"),
    std::string::npos)
    << joints.Err;
  const auto frames = test::RunMocap("info " + walk + " --max-frames 100");
  EXPECT_NE(frames.Err.find("07_01.bvh:"), std::string::npos) << frames.Err;
  EXPECT_NE(frames.Err.find("expected a frame count of at most 100 frames (raise with "
                            "--max-frames), found '317'"),
    std::string::npos)
    << frames.Err;
  const std::string large = "'" + test::DataPath("cmu-bvh/01/01_06.bvh") + "'";
  const auto size = test::RunMocap("info " + large + " --max-file-mib 1");
  EXPECT_NE(size.Err.find("expected at most 1048576 bytes (raise with --max-file-mib), found a "
                          "file of 3888173 bytes"),
    std::string::npos)
    << size.Err;
  const auto zero = test::RunMocap("info " + walk + " --max-file-mib 0");
  EXPECT_EQ(zero.ExitCode, 2);
  EXPECT_NE(zero.Err.find("--max-file-mib: expected 1 to 1048576, found 0"), std::string::npos)
    << zero.Err;
  EXPECT_EQ(test::RunMocap("info " + walk + " --max-joints 38 --max-frames 317").ExitCode, 0);
  // The commands that read through vtkMocapReader (plot, render, gallery) apply them too.
  const auto plot = test::RunMocap("plot " + walk + " --max-joints 20 -o /tmp/never-written.png");
  EXPECT_NE(plot.ExitCode, 0);
  EXPECT_NE(plot.Err.find("(raise with --max-joints)"), std::string::npos) << plot.Err;
  EXPECT_NE(test::RunMocap("info --help").Out.find("--max-joint-frames arg (=100000000)"),
    std::string::npos);
}
}
