// SPDX-License-Identifier: BSD-3-Clause
// `mocap gallery` and `mocap view` on a query's hits: the images, the scripted viewer, the
// animations, and what they do without a display.
#include "TwoClassIndex.h"

#include "Index/IndexFile.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <optional>
#include <sstream>
#include <unistd.h>

namespace mocap::test
{
class MocapGalleryTest : public TwoClassIndexTest
{
};

// Without an X server every command that renders refuses at once, exit 1 (the environment's
// fault, not the command line's), with the way out;
// never VTK's abort after the work (exit 134), and no output written.
TEST_F(MocapGalleryTest, RenderingCommandsWithoutADisplayExitOneFirst)
{
  const char* display = std::getenv("DISPLAY");
  const std::optional<std::string> saved =
    display ? std::optional<std::string>(display) : std::nullopt;
  ::setenv("DISPLAY", "", 1);
  const std::string out = Index + ".nodisplay.png";
  const std::string example = " '" + DataPath(Squat) + "'";
  for (const std::string& command : { "gallery " + Index + " --example" + example + " -o " + out,
         "plot" + example + " -o " + out, "render" + example + " -o " + out,
         "eval " + Index + " --label-pattern 'HDM_<subject>_<label>_<t>_<r>' --plot " + out,
         "view" + example, "view" + example + " --screenshot " + out })
  {
    const auto run = RunMocap(command);
    EXPECT_EQ(run.ExitCode, 1) << command << "\n" << run.Err;
    EXPECT_NE(run.Err.find("no X display: run under xvfb-run -a"), std::string::npos)
      << command << "\n"
      << run.Err;
    EXPECT_EQ(run.Out, "") << command << ": no work done before the refusal";
    EXPECT_FALSE(std::filesystem::exists(out)) << command;
  }
  if (saved)
  {
    ::setenv("DISPLAY", saved->c_str(), 1);
  }
  else
  {
    ::unsetenv("DISPLAY");
  }
}

TEST_F(MocapGalleryTest, GalleryWritesTheExampleAndOneRowPerHit)
{
  const std::string out = Index + ".png";
  const auto run = RunMocap("gallery " + Index + " --example '" + DataPath(Squat) +
    "' --features A.kneeRightAngle,A.kneeLeftAngle --top 3 --min-relevance 0 --tile-width 400 "
    "--tile-height 100 -o " +
    out);
  ASSERT_EQ(run.ExitCode, 0) << run.Err;
  EXPECT_NE(run.Out.find("the example and 3 hits"), std::string::npos) << run.Out;
  const auto [width, height] = PngSize(out);
  EXPECT_EQ(width, 400u);
  EXPECT_EQ(height, 4u * 100u);
  std::remove(out.c_str());
  // Progress goes to standard error (a pipe here: lines, no redraws); -q silences it.
  EXPECT_NE(run.Err.find("drawing 3 hits 100%\n"), std::string::npos) << run.Err;
  EXPECT_EQ(run.Err.find('\r'), std::string::npos);

  // --top 0 --min-relevance 0: a tile for every candidate, however many, and the example's.
  const auto all = RunMocap("gallery -q " + Index + " --example '" + DataPath(Squat) +
    ":0.5s-1s' --features A.kneeRightAngle,A.kneeLeftAngle,A.torsoBent --top 0 --min-relevance 0 "
    "--tile-width 100 --tile-height 64 --poses 2 --columns 8 -o " +
    out);
  ASSERT_EQ(all.ExitCode, 0) << all.Err;
  EXPECT_EQ(all.Err.find("drawing"), std::string::npos) << all.Err;
  const std::size_t says = all.Out.find("the example and ");
  ASSERT_NE(says, std::string::npos) << all.Out;
  const int hits = std::stoi(all.Out.substr(says + 16));
  EXPECT_GT(hits, 20) << "more than the default --top: " << all.Out;
  const unsigned allHeight = PngSize(out).second;
  EXPECT_EQ(allHeight, 64u * static_cast<unsigned>((hits + 1 + 7) / 8)) << hits << " hits";
  // --view side turns every row's poses by 90 degrees from facing the viewer: another image.
  const std::string side = Index + ".side.png";
  const auto sideRun = RunMocap("gallery -q " + Index + " --example '" + DataPath(Squat) +
    ":0.5s-1s' --features A.kneeRightAngle,A.kneeLeftAngle,A.torsoBent --top 0 --min-relevance 0 "
    "--tile-width 100 --tile-height 64 --poses 2 --columns 8 --view side -o " +
    side);
  ASSERT_EQ(sideRun.ExitCode, 0) << sideRun.Err;
  EXPECT_EQ(PngSize(side), PngSize(out));
  EXPECT_NE(test::FileBytes(side), test::FileBytes(out));
  std::remove(side.c_str());
  const auto badView =
    RunMocap("gallery -q " + Index + " --example '" + DataPath(Squat) + "' --view top -o " + side);
  EXPECT_EQ(badView.ExitCode, 2);
  EXPECT_NE(badView.Err.find("--view: expected front, three-quarter or side, found 'top'"),
    std::string::npos)
    << badView.Err;

  std::remove(out.c_str());

  // As vector graphics: the poses stick figures of 2D lines, the labels text, in SVG and PDF.
  // The squat's knees, two hits, to `path` (with `options`).
  const auto kneeGallery = [&](const std::string& options, const std::string& path)
  {
    return RunMocap("gallery -q " + Index + " --example '" + DataPath(Squat) +
      "' --features A.kneeRightAngle,A.kneeLeftAngle --top 2 " + options + "-o " + path);
  };
  const std::string svgPath = Index + ".svg";
  const auto svg = kneeGallery("--poses 3 ", svgPath);
  ASSERT_EQ(svg.ExitCode, 0) << svg.Err;
  const std::string svgText = test::FileBytes(svgPath);
  EXPECT_EQ(svgText.rfind("<?xml", 0), 0u);
  EXPECT_NE(svgText.find("frames 0-139</text>"), std::string::npos) << "the example's range";
  std::size_t lines = 0;
  for (std::size_t at = svgText.find("<polyline"); at != std::string::npos;
       at = svgText.find("<polyline", at + 1))
  {
    ++lines;
  }
  // Three tiles of three poses, each some twenty bones, and their ground lines.
  EXPECT_GT(lines, 3u * 3u * 15u) << "the bones as lines";
  std::remove(svgPath.c_str());
  const std::string pdf = Index + ".pdf";
  const auto vector = kneeGallery("", pdf);
  ASSERT_EQ(vector.ExitCode, 0) << vector.Err;
  const std::string pdfBytes = test::FileBytes(pdf);
  EXPECT_EQ(pdfBytes.rfind("%PDF-", 0), 0u);
  EXPECT_NE(pdfBytes.find("frames 0-139"), std::string::npos) << "the example's range as text";
  std::remove(pdf.c_str());
  const auto missing =
    RunMocap("gallery " + Index + ".missing --example '" + DataPath(Squat) + "' -o " + out);
  EXPECT_EQ(missing.ExitCode, 1);
  EXPECT_NE(missing.Err.find("cannot open"), std::string::npos) << missing.Err;
}

// `mocap view` scripted: keys pressed through the viewer's interactor, then a screenshot; the
// example comes first, n steps to the hits, space and ticks play.
TEST_F(MocapGalleryTest, ViewStepsThroughTheHitsByScript)
{
  const std::string out = Index + ".view.png";
  const auto run = RunMocap("view " + Index + " --example '" + DataPath(Squat) +
    "' --features A.kneeRightAngle,A.kneeLeftAngle --top 3 --keys n,space,tick,tick,tick "
    "--width 640 --height 400 --screenshot " +
    out);
  ASSERT_EQ(run.ExitCode, 0) << run.Err;
  EXPECT_NE(run.Err.find("showing the example and 3 hits"), std::string::npos) << run.Err;
  EXPECT_EQ(run.Out.rfind("1  HDM_bd_squat1Reps_001_120.amc  frames 0-139  score ", 0), 0u)
    << run.Out;
  EXPECT_NE(run.Out.find("frame 12 (13 of 140)  0.10 s"), std::string::npos) << run.Out;
  EXPECT_NE(run.Out.find("playing   [2 of 4]"), std::string::npos) << run.Out;
  EXPECT_NE(run.Out.find("features on: "), std::string::npos) << run.Out;
  EXPECT_EQ(PngSize(out), std::make_pair(640u, 400u));
  std::remove(out.c_str());

  // A recording alone.
  const auto alone = RunMocap("view '" + DataPath(Squat) +
    "' --features A.kneeRightAngle --keys End,Left --screenshot " + out);
  ASSERT_EQ(alone.ExitCode, 0) << alone.Err;
  EXPECT_NE(alone.Out.find("frame 138 (139 of 140)"), std::string::npos) << alone.Out;
  std::remove(out.c_str());
  const auto vector = RunMocap("view '" + DataPath(Squat) + "' --screenshot " + Index + ".svg");
  EXPECT_EQ(vector.ExitCode, 2);
  EXPECT_NE(vector.Err.find("--screenshot: expected a .png file"), std::string::npos) << vector.Err;
}

// --animate: the example and the hits playing side by side, as Ogg Theora or a PNG sequence, at
// 30 frames a second for 120 Hz recordings, as long as the longest tile; the walk, alone.
TEST_F(MocapGalleryTest, AnimationsPlayTheHitsAtTheRecordingsPace)
{
  const std::string stem = Index + ".anim";
  const auto frames = RunMocap("gallery -q " + Index + " --example '" + DataPath(Squat) +
    "' --features A.kneeRightAngle,A.kneeLeftAngle --top 2 --animate -o " + stem + ".png");
  ASSERT_EQ(frames.ExitCode, 0) << frames.Err;
  // The longest of the example's 140 frames and the hits' at 120 Hz, every fourth frame.
  const auto query = RunMocap("query " + Index + " --example '" + DataPath(Squat) +
    "' --features A.kneeRightAngle,A.kneeLeftAngle --min-relevance 0 --top 2 --format csv");
  ASSERT_EQ(query.ExitCode, 0) << query.Err;
  long long longest = 140;
  std::stringstream rows(query.Out);
  std::string row;
  std::getline(rows, row); // the header
  while (std::getline(rows, row))
  {
    std::stringstream cells(row);
    std::vector<std::string> cell;
    for (std::string c; std::getline(cells, c, ',');)
    {
      cell.push_back(c);
    }
    ASSERT_GE(cell.size(), 4u) << row;
    longest = std::max(longest, std::stoll(cell[3]) - std::stoll(cell[2]) + 1);
  }
  const long long expected = (longest + 3) / 4;
  EXPECT_NE(frames.Err.find(std::to_string(expected) + " frames at 30 fps"), std::string::npos)
    << frames.Err << query.Out;
  // The frames lie in the folder named after -o: stem/0000.png, ...
  char last[32];
  std::snprintf(last, sizeof(last), "/%04lld.png", expected - 1);
  EXPECT_EQ(PngSize(stem + "/0000.png"), std::make_pair(3u * 240u, 300u));
  EXPECT_EQ(PngSize(stem + last), std::make_pair(3u * 240u, 300u));
  EXPECT_NE(test::FileBytes(stem + "/0000.png"), test::FileBytes(stem + last));
  std::snprintf(last, sizeof(last), "/%04lld.png", expected);
  EXPECT_FALSE(std::filesystem::exists(stem + last)) << "no frame past the longest tile";
  std::filesystem::remove_all(stem);

  const auto video = RunMocap("gallery -q " + Index + " --example '" + DataPath(Squat) +
    "' --features A.kneeRightAngle,A.kneeLeftAngle --top 2 --animate -o " + stem + ".ogv");
  ASSERT_EQ(video.ExitCode, 0) << video.Err;
  const std::string ogg = test::FileBytes(stem + ".ogv");
  EXPECT_EQ(ogg.rfind("OggS", 0), 0u) << "an Ogg stream";
  EXPECT_NE(ogg.find("\x80theora"), std::string::npos) << "of Theora video";
  std::remove((stem + ".ogv").c_str());

  const auto walk = RunMocap("render '" + DataPath("cmu-amc/amc/07_01-walk.amc") +
    "' --features A.footRightBack,A.footLeftBack --width 320 --animate -o " + stem + ".ogv");
  ASSERT_EQ(walk.ExitCode, 0) << walk.Err;
  EXPECT_NE(walk.Err.find("79 frames at 30 fps, 2.63 s"), std::string::npos) << walk.Err;
  EXPECT_EQ(test::FileBytes(stem + ".ogv").rfind("OggS", 0), 0u);
  std::remove((stem + ".ogv").c_str());
  const auto notAnimation = RunMocap(
    "gallery " + Index + " --example '" + DataPath(Squat) + "' --animate -o " + stem + ".gif");
  EXPECT_EQ(notAnimation.ExitCode, 2);
  EXPECT_NE(notAnimation.Err.find("expected an animation ending .ogv"), std::string::npos)
    << notAnimation.Err;
  const auto videoWithout = RunMocap("render '" + DataPath(Squat) + "' -o " + stem + ".ogv");
  EXPECT_EQ(videoWithout.ExitCode, 2);
  for (const auto& entry : std::filesystem::directory_iterator("/tmp"))
  {
    EXPECT_NE(entry.path().string().rfind(stem, 0), 0u) << "left behind: " << entry.path();
  }
}

} // namespace mocap::test
