// SPDX-License-Identifier: BSD-3-Clause
// A clip, FILE:START-END (frames, or seconds with an s), is taken by every command that reads a
// recording, as --example takes it, so a hit row can be pasted to look at it: the output covers
// the clip's frames, numbered as in the recording; a range of neither frames nor seconds is a
// usage error (exit 2), frames beyond the recording a data error (exit 1).
#include "RunMocap.h"
#include "TestData.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <sstream>
#include <string>
#include <unistd.h>
#include <vector>

namespace mocap
{
namespace
{
using test::DataPath;
using test::RunMocap;

const std::string Kick = "hdm05/kickLFront1Reps/HDM_bd_kickLFront1Reps_001_120.amc";

std::string Clip(const std::string& range)
{
  return "'" + DataPath(Kick) + ":" + range + "'";
}

// The first CSV field of each data row (after the header), as integers.
std::vector<int> FirstColumn(const std::string& csv, int column = 0)
{
  std::vector<int> values;
  std::istringstream lines(csv);
  std::string line;
  std::getline(lines, line);
  while (std::getline(lines, line))
  {
    std::istringstream fields(line);
    std::string field;
    for (int c = 0; c <= column; ++c)
    {
      std::getline(fields, field, ',');
    }
    values.push_back(std::stoi(field));
  }
  return values;
}

TEST(MocapClipsTest, EveryCommandThatReadsARecordingTakesAClip)
{
  const auto exported = RunMocap("export " + Clip("13-122"));
  ASSERT_EQ(exported.ExitCode, 0) << exported.Err;
  const std::vector<int> exportedFrames = FirstColumn(exported.Out, 1);
  ASSERT_FALSE(exportedFrames.empty());
  EXPECT_EQ(exportedFrames.front(), 13);
  EXPECT_EQ(exportedFrames.back(), 122);

  const auto features = RunMocap("features " + Clip("13-122"));
  ASSERT_EQ(features.ExitCode, 0) << features.Err;
  const std::vector<int> rows = FirstColumn(features.Out);
  ASSERT_EQ(rows.size(), 110u);
  EXPECT_EQ(rows.front(), 13);
  EXPECT_EQ(rows.back(), 122);
  // The features of the recording at those frames: the same rows as of the whole recording.
  const auto whole = RunMocap("features '" + DataPath(Kick) + "'");
  ASSERT_EQ(whole.ExitCode, 0) << whole.Err;
  EXPECT_NE(whole.Out.find(features.Out.substr(features.Out.find('\n') + 1)), std::string::npos);

  const auto segments = RunMocap("segment " + Clip("13-122") + " --features A.footLeftLift");
  ASSERT_EQ(segments.ExitCode, 0) << segments.Err;
  const std::vector<int> starts = FirstColumn(segments.Out), ends = FirstColumn(segments.Out, 1);
  ASSERT_FALSE(starts.empty());
  EXPECT_EQ(starts.front(), 13);
  EXPECT_EQ(ends.back(), 122);

  const auto info = RunMocap("info " + Clip("0.1s-1s"));
  ASSERT_EQ(info.ExitCode, 0) << info.Err;
  EXPECT_NE(info.Out.find("clip      frames 12-120"), std::string::npos) << info.Out;

  const std::string image = "/tmp/mocap-clips-" + std::to_string(::getpid()) + ".png";
  for (const std::string& command : { std::string("plot"), std::string("render") })
  {
    const auto drawn = RunMocap(command + " " + Clip("13-122") + " -o " + image);
    ASSERT_EQ(drawn.ExitCode, 0) << command << ": " << drawn.Err;
    EXPECT_NE(drawn.Err.find("wrote " + image), std::string::npos) << drawn.Err;
  }
  const auto view = RunMocap("view " + Clip("13-122") + " --screenshot " + image);
  ASSERT_EQ(view.ExitCode, 0) << view.Err;
  EXPECT_NE(view.Out.find("frame 13 (1 of 110)"), std::string::npos) << view.Out;
  std::remove(image.c_str());
}

TEST(MocapClipsTest, AMistypedClipIsRefusedAndOneBeyondTheRecordingIsAnError)
{
  for (const std::string& command : { "export", "features", "segment", "info", "view" })
  {
    const auto mistyped = RunMocap(command + " " + Clip("0.5-1.5"));
    EXPECT_EQ(mistyped.ExitCode, 2) << command;
    EXPECT_NE(mistyped.Err.find("each end a frame (an integer: 120) or seconds with an s (1.5s)"),
      std::string::npos)
      << command << ": " << mistyped.Err;
  }
  for (const std::string& command : { "export", "features", "segment", "info" })
  {
    const auto beyond = RunMocap(command + " " + Clip("13-999"));
    EXPECT_EQ(beyond.ExitCode, 1) << command;
    EXPECT_NE(beyond.Err.find("expected frames within 0..160, found 13-999"), std::string::npos)
      << command << ": " << beyond.Err;
  }
}

} // namespace
} // namespace mocap
