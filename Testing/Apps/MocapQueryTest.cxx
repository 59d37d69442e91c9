// SPDX-License-Identifier: BSD-3-Clause
// `mocap index` and `mocap query` run as a user runs them.
#include "RunMocap.h"
#include "TestData.h"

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

namespace mocap
{
using test::DataPath;
using test::RunMocap;

namespace
{
class MocapQueryTest : public ::testing::Test
{
protected:
  static void SetUpTestSuite()
  {
    Index = "/tmp/mocap-query-test-" + std::to_string(::getpid()) + ".mocapidx";
    const auto run = RunMocap("index -q -o " + Index + " '" + DataPath("hdm05/squat1Reps") + "' '" +
      DataPath("hdm05/kickLFront1Reps") + "'");
    ASSERT_EQ(run.ExitCode, 0) << run.Err;
    Output = run.Out;
  }
  static void TearDownTestSuite() { std::remove(Index.c_str()); }
  static std::string Index;
  static std::string Output;
};
std::string MocapQueryTest::Index;
std::string MocapQueryTest::Output;
const std::string Squat = "hdm05/squat1Reps/HDM_bd_squat1Reps_001_120.amc";
const std::string Kick = "hdm05/kickLFront1Reps/HDM_bd_kickLFront1Reps_001_120.amc";

// Width and height from a PNG's IHDR chunk; 0, 0 for a file that is not there.
std::pair<unsigned, unsigned> PngSize(const std::string& path)
{
  unsigned char header[24] = {};
  std::ifstream(path, std::ios::binary).read(reinterpret_cast<char*>(header), sizeof(header));
  const auto big = [&](int at)
  { return (header[at] << 24) | (header[at + 1] << 16) | (header[at + 2] << 8) | header[at + 3]; };
  return { static_cast<unsigned>(big(16)), static_cast<unsigned>(big(20)) };
}
}

TEST_F(MocapQueryTest, IndexReportsDocumentsFramesSegmentsAndBytes)
{
  EXPECT_NE(Output.find(": 54 documents (54 added)"), std::string::npos) << Output;
  EXPECT_NE(Output.find("  A.lower: 11 features, "), std::string::npos);
  EXPECT_NE(Output.find(" bytes, "), std::string::npos);
  // Appending the same folder adds nothing.
  const auto again =
    RunMocap("index -q --append -o " + Index + " '" + DataPath("hdm05/squat1Reps") + "'");
  EXPECT_EQ(again.ExitCode, 0) << again.Err;
  EXPECT_NE(again.Out.find("54 documents (0 added, 36 already indexed)"), std::string::npos)
    << again.Out;
}

TEST_F(MocapQueryTest, ProgressInALogIsALinePerTenthNotARedrawPerFile)
{
  // Standard error is a pipe here, as in a log: no carriage returns, at most one line per tenth
  // of the files (5 s would add more only on a slow machine), and the last.
  const std::string index = Index + ".progress";
  const auto run = RunMocap("index -o " + index + " '" + DataPath("hdm05/squat1Reps") + "'");
  std::remove(index.c_str());
  ASSERT_EQ(run.ExitCode, 0) << run.Err;
  EXPECT_EQ(run.Err.find('\r'), std::string::npos) << run.Err;
  std::size_t lines = 0;
  for (std::size_t at = run.Err.find("indexing "); at != std::string::npos;
       at = run.Err.find("indexing ", at + 1))
  {
    ++lines;
  }
  EXPECT_GE(lines, 2u) << run.Err;
  EXPECT_LE(lines, 11u) << run.Err;
  EXPECT_NE(run.Err.find("indexing 36/36 files\n"), std::string::npos) << run.Err;
}

TEST_F(MocapQueryTest, JsonHitsAreRankedWithFramesTimesAndScores)
{
  const auto run = RunMocap("query " + Index + " --example '" + DataPath(Squat) +
    ":0-139' --features A.kneeRightAngle,A.kneeLeftAngle,A.torsoBent --mismatches 1 --top 5 "
    "--format json");
  ASSERT_EQ(run.ExitCode, 0) << run.Err;
  for (const char* key : { "\"query\": {", "\"start_frame\": 0", "\"end_frame\": 139",
         "\"mode\": \"adaptive\"", "\"hits\": [", "\"rank\": 1", "\"score\": ", "\"segments\": ",
         "\"mismatches\": ", "\"start_time\": ", "\"stats\": {\"time_ms\": " })
  {
    EXPECT_NE(run.Out.find(key), std::string::npos) << key << "\n" << run.Out;
  }
  EXPECT_NE(run.Out.find("\"rank\": 5"), std::string::npos);
  EXPECT_EQ(run.Out.find("\"rank\": 6"), std::string::npos) << "--top 5";
  EXPECT_NE(run.Out.find("squat1Reps"), std::string::npos);
}

// The JSON says what the query did and how to run it again: the automatically chosen features,
// the mismatches each search spent, and the index by path and checksum (its file's last 8
// bytes); its "command" run again gives the same hits.
TEST_F(MocapQueryTest, JsonCarriesWhatReproducesTheQuery)
{
  const auto run =
    RunMocap("query " + Index + " --example '" + DataPath(Kick) + ":40-130' --format json");
  ASSERT_EQ(run.ExitCode, 0) << run.Err;
  const auto field = [&](const std::string& key)
  {
    const std::size_t at = run.Out.find("\"" + key + "\": ");
    EXPECT_NE(at, std::string::npos) << key << "\n" << run.Out;
    const std::size_t start = at + key.size() + 4;
    const bool quoted = run.Out[start] == '"';
    const std::size_t end =
      quoted ? run.Out.find('"', start + 1) : run.Out.find_first_of(",}", start);
    return run.Out.substr(quoted ? start + 1 : start, end - start - (quoted ? 1 : 0));
  };
  EXPECT_EQ(field("automatic_features"), "true");
  EXPECT_EQ(field("features_given"), "");
  EXPECT_NE(field("features"), "") << "the chosen features, not the empty option";
  EXPECT_NE(field("features").find(';'), std::string::npos) << "four searches";
  EXPECT_NE(run.Out.find("\"searches\": [{\"features\": \"A."), std::string::npos) << run.Out;
  EXPECT_EQ(field("start_frame"), "40");
  EXPECT_EQ(field("end_frame"), "130");
  EXPECT_EQ(field("index"), Index);

  const std::string bytes = test::FileBytes(Index);
  ASSERT_GT(bytes.size(), 8u);
  char hex[17];
  std::uint64_t stored = 0;
  for (int b = 7; b >= 0; --b)
  {
    stored = (stored << 8) | static_cast<unsigned char>(bytes[bytes.size() - 8 + b]);
  }
  std::snprintf(hex, sizeof(hex), "%016llx", static_cast<unsigned long long>(stored));
  EXPECT_EQ(field("index_checksum"), hex);

  std::string command;
  for (std::size_t at = run.Out.find("\"command\": \"") + 12; run.Out[at] != '"'; ++at)
  {
    command += run.Out[at] == '\\' ? run.Out[++at] : run.Out[at];
  }
  ASSERT_EQ(command.rfind("mocap query ", 0), 0u) << command;
  const auto again = RunMocap(command.substr(6));
  ASSERT_EQ(again.ExitCode, 0) << command << "\n" << again.Err;
  const auto hits = [](const std::string& out)
  { return out.substr(out.find("\"hits\": ["), out.find("\"stats\"") - out.find("\"hits\": [")); };
  EXPECT_EQ(hits(again.Out), hits(run.Out)) << command;
}

// "FILE:1.5s-3.2s": each end a time in seconds, its nearest frame (120 Hz here).
TEST_F(MocapQueryTest, ExampleCutsInSeconds)
{
  const std::string options = " --features A.kneeRightAngle,A.kneeLeftAngle --format json";
  const auto seconds =
    RunMocap("query " + Index + " --example '" + DataPath(Squat) + ":0.25s-1.0s'" + options);
  ASSERT_EQ(seconds.ExitCode, 0) << seconds.Err;
  EXPECT_NE(seconds.Out.find("\"start_frame\": 30, \"end_frame\": 120, \"start_time\": 0.25, "
                             "\"end_time\": 1"),
    std::string::npos)
    << seconds.Out;
  const auto frames =
    RunMocap("query " + Index + " --example '" + DataPath(Squat) + ":30-120'" + options);
  const auto hits = [](const std::string& out) { return out.substr(out.find("\"hits\": [")); };
  EXPECT_EQ(hits(seconds.Out).substr(0, 2000), hits(frames.Out).substr(0, 2000));
  const auto mixed =
    RunMocap("query " + Index + " --example '" + DataPath(Squat) + ":30-1.0s'" + options);
  EXPECT_NE(mixed.Out.find("\"start_frame\": 30, \"end_frame\": 120"), std::string::npos)
    << mixed.Out << mixed.Err;
  const auto backwards =
    RunMocap("query " + Index + " --example '" + DataPath(Squat) + ":1.0s-0.5s'" + options);
  EXPECT_EQ(backwards.ExitCode, 2);
  EXPECT_NE(backwards.Err.find("each end a frame (an integer: 120) or seconds with an s (1.5s)"),
    std::string::npos)
    << backwards.Err;
  const auto late =
    RunMocap("query " + Index + " --example '" + DataPath(Squat) + ":0.5s-9s'" + options);
  EXPECT_EQ(late.ExitCode, 1);
  EXPECT_NE(late.Err.find("1080"), std::string::npos) << "9 s is frame 1080: " << late.Err;
}

// The table names its columns in a footer; counts read "1 mismatch", "2 mismatches".
TEST_F(MocapQueryTest, TableExplainsItsColumns)
{
  const auto run = RunMocap("query " + Index + " --example '" + DataPath(Squat) +
    ":0s-' --features A.kneeRightAngle,A.kneeLeftAngle,A.torsoBent --mismatches 1");
  ASSERT_EQ(run.ExitCode, 0) << run.Err;
  EXPECT_NE(run.Out.find(" frames 0-139 (0.000-1.158 s), adaptive"), std::string::npos) << run.Out;
  EXPECT_NE(run.Out.find(", 1 mismatch\n"), std::string::npos) << run.Out;
  EXPECT_NE(run.Out.find("\nscore: ranking cost, 0 = alike; relev: "), std::string::npos)
    << run.Out;
  EXPECT_NE(run.Out.find("; segs: database segments the hit spans"), std::string::npos);
  EXPECT_NE(run.Out.find("; mm: query segments that mismatch\n"), std::string::npos);
}

// An index has one set of groups: --append under another --set, --groups or --quirks is refused
// and the index left as it was; the index's own groups are accepted.
TEST_F(MocapQueryTest, AppendWithOtherGroupsIsRefused)
{
  const std::string bytes = test::FileBytes(Index);
  const std::string more = "'" + DataPath("hdm05/hopBothLegs1hops") + "'";
  for (const std::string options : { "--set B", "--groups A.lower", "--quirks faithful" })
  {
    const auto run = RunMocap("index -q --append -o " + Index + " " + options + " " + more);
    EXPECT_EQ(run.ExitCode, 2) << options;
    EXPECT_NE(
      run.Err.find(options.substr(0, options.find(' ')) + ": expected the groups of " + Index +
        " to append to (A.lower;A.upper;A.mix;C.travel;C.posture, quirks body-relative), found "),
      std::string::npos)
      << run.Err;
    EXPECT_NE(run.Err.find("nothing was written"), std::string::npos) << run.Err;
    EXPECT_EQ(test::FileBytes(Index), bytes) << options;
  }
  const std::string copy = Index + ".append";
  std::filesystem::copy_file(Index, copy);
  const auto same = RunMocap("index -q --append --set A -o " + copy + " " + more);
  std::remove(copy.c_str());
  EXPECT_EQ(same.ExitCode, 0) << same.Err;
  EXPECT_NE(same.Out.find(" added"), std::string::npos) << same.Out;
}

// mocap index --update: only the new and changed recordings are read, the gone ones dropped,
// and the index is a fresh build's; a query whose hits are in a recording changed since then
// warns, naming it.
TEST(MocapIndexUpdateTest, UpdatesInPlaceAndQueriesWarnOfChangedRecordings)
{
  namespace fs = std::filesystem;
  const fs::path folder =
    fs::temp_directory_path() / ("mocap-update-" + std::to_string(::getpid()));
  fs::remove_all(folder);
  fs::create_directories(folder / "rec");
  const auto copy = [&](const std::string& from, const std::string& to)
  {
    fs::copy_file(DataPath(from), folder / "rec" / to, fs::copy_options::overwrite_existing);
    fs::permissions(folder / "rec" / to, fs::perms::owner_write, fs::perm_options::add);
  };
  for (const char* take : { "07_01", "07_02", "07_03" })
  {
    copy(std::string("cmu-bvh/07/") + take + ".bvh", std::string(take) + ".bvh");
  }
  const std::string index = (folder / "walks.mocapidx").string();
  const std::string rec = "'" + (folder / "rec").string() + "'";
  ASSERT_EQ(RunMocap("index -q -o " + index + " " + rec).ExitCode, 0);
  copy("cmu-bvh/07/07_04.bvh", "07_04.bvh");
  fs::remove(folder / "rec" / "07_02.bvh");
  copy("cmu-bvh/07/07_05.bvh", "07_03.bvh");

  const auto update = RunMocap("index -q --update " + index + " " + rec);
  ASSERT_EQ(update.ExitCode, 0) << update.Err;
  EXPECT_NE(update.Out.find(": 3 documents (1 added, 1 changed and read again, 1 removed, 1 "
                            "unchanged), "),
    std::string::npos)
    << update.Out;
  EXPECT_NE(
    update.Err.find("07_03.bvh changed since it was indexed: read again"), std::string::npos)
    << update.Err;
  EXPECT_NE(update.Err.find("07_02.bvh is gone: dropped from the index"), std::string::npos);
  const std::string fresh = index + ".fresh";
  ASSERT_EQ(RunMocap("index -q -o " + fresh + " " + rec).ExitCode, 0);
  EXPECT_EQ(test::FileBytes(index), test::FileBytes(fresh)) << "an updated index is a fresh build";

  copy("cmu-bvh/07/07_06.bvh", "07_01.bvh");
  const auto query = RunMocap("query " + index + " --example '" + DataPath("cmu-bvh/07/07_02.bvh") +
    "' --min-relevance 0 --top 0");
  ASSERT_EQ(query.ExitCode, 0) << query.Err;
  EXPECT_NE(query.Err.find("07_01.bvh: changed since it was indexed (its size changed from "),
    std::string::npos)
    << query.Err;
  EXPECT_NE(query.Err.find("(mocap index --update " + index + ")"), std::string::npos);
  const auto missing = RunMocap("index --update " + index + ".none " + rec);
  EXPECT_EQ(missing.ExitCode, 1);
  EXPECT_NE(
    missing.Err.find(".none: cannot open: no such file (--update brings"), std::string::npos)
    << missing.Err;
  const auto both = RunMocap("index --update " + index + " --append " + rec);
  EXPECT_EQ(both.ExitCode, 2);
  fs::remove_all(folder);
}

TEST_F(MocapQueryTest, CsvAndTable)
{
  const auto csv =
    RunMocap("query " + Index + " --example '" + DataPath(Squat) + "' --format csv --top 3");
  ASSERT_EQ(csv.ExitCode, 0) << csv.Err;
  EXPECT_EQ(csv.Out.rfind(
              "rank,document,start_frame,end_frame,start_time,end_time,segments,mismatches,score,"
              "relevance\n1,",
              0),
    0u)
    << csv.Out;
  const auto table =
    RunMocap("query " + Index + " --example '" + DataPath(Squat) + "' --mode exact");
  ASSERT_EQ(table.ExitCode, 0) << table.Err;
  EXPECT_NE(table.Out.find("exact; A.lower "), std::string::npos) << table.Out;
}

// Without an X server every command that renders refuses at once, exit 1 (the environment's
// fault, not the command line's), with the way out;
// never VTK's abort after the work (exit 134), and no output written.
TEST_F(MocapQueryTest, RenderingCommandsWithoutADisplayExitOneFirst)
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

TEST_F(MocapQueryTest, GalleryWritesTheExampleAndOneRowPerHit)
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
TEST_F(MocapQueryTest, ViewStepsThroughTheHitsByScript)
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
TEST_F(MocapQueryTest, AnimationsPlayTheHitsAtTheRecordingsPace)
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

// A query opens the index lazily and checks what it reads: a damaged block in the A.upper index
// stops a query on A.upper features, naming the byte, and not one on A.lower's; --verify reads
// everything and finds it.
TEST_F(MocapQueryTest, QueriesCheckWhatTheyReadAndVerifyChecksEverything)
{
  const auto sound = RunMocap("index --verify " + Index);
  EXPECT_EQ(sound.ExitCode, 0) << sound.Err;
  EXPECT_NE(sound.Out.find(Index + ": sound, "), std::string::npos) << sound.Out;
  EXPECT_NE(sound.Out.find("blocks of " + std::to_string(std::filesystem::file_size(Index)) +
              " bytes matching their checksums, 54 documents and "),
    std::string::npos)
    << sound.Out;

  MotionDatabase database;
  Diagnostics diagnostics;
  ASSERT_TRUE(LoadDatabase(
    Index, database, diagnostics, IndexLocking::Take, InputLimits(), IndexOpening::Lazy))
    << diagnostics.Report();
  ASSERT_EQ(database.Groups[1].Name, "A.upper");
  // A byte of the upper group's in a block that holds nothing of another group's: a section's
  // first and last blocks may be shared with its neighbours (sections are 64-byte aligned).
  const auto [upperOffset, upperSize] = database.Storage->SectionBytes(database.Groups[1].Section);
  const std::size_t at = (upperOffset / IndexBlockBytes + 1) * IndexBlockBytes + 100;
  ASSERT_LE((at / IndexBlockBytes + 1) * IndexBlockBytes, upperOffset + upperSize);
  std::string bytes(database.Storage->Bytes());
  bytes[at] ^= 0x08;
  const std::string damaged = Index + ".damaged";
  std::ofstream(damaged, std::ios::binary) << bytes;
  const std::string block = std::to_string(at / IndexBlockBytes);

  const auto lower = RunMocap("query " + damaged + " --example '" + DataPath(Squat) +
    "' --features A.kneeRightAngle,A.kneeLeftAngle");
  EXPECT_EQ(lower.ExitCode, 0) << lower.Err;
  EXPECT_NE(lower.Out.find("HDM_bd_squat1Reps_001_120.amc"), std::string::npos) << lower.Out;
  const auto upper = RunMocap("query " + damaged + " --example '" + DataPath(Squat) +
    "' --features A.elbowRightAngle,A.handRightLift");
  EXPECT_EQ(upper.ExitCode, 1);
  EXPECT_NE(upper.Err.find(damaged + ": byte " +
              std::to_string(at / IndexBlockBytes * IndexBlockBytes) + ": expected bytes "),
    std::string::npos)
    << upper.Err;
  EXPECT_NE(
    upper.Err.find("to match block " + block + "'s checksum, found other bytes"), std::string::npos)
    << upper.Err;
  const auto verify = RunMocap("index --verify " + damaged);
  EXPECT_NE(verify.ExitCode, 0);
  EXPECT_NE(verify.Err.find("to match block " + block + "'s checksum"), std::string::npos)
    << verify.Err;

  // The example's entry is read, and checked, when the query finds it in the index.
  const std::string squat = std::filesystem::canonical(DataPath(Squat)).string();
  std::string pathBytes(database.Storage->Bytes());
  const std::size_t pathAt = pathBytes.find(squat) + squat.size() / 2;
  ASSERT_LT(pathAt, pathBytes.size());
  pathBytes[pathAt] ^= 0x02;
  std::ofstream(damaged, std::ios::binary) << pathBytes;
  const auto example = RunMocap("query " + damaged + " --example '" + DataPath(Squat) +
    "' --features A.kneeRightAngle,A.kneeLeftAngle");
  EXPECT_EQ(example.ExitCode, 1);
  EXPECT_NE(example.Err.find(damaged + ": byte " +
              std::to_string(pathAt / IndexBlockBytes * IndexBlockBytes) + ": expected bytes "),
    std::string::npos)
    << example.Err;
  std::remove(damaged.c_str());
}

// What the command line gets wrong exits 2 on any machine with any data (an unknown feature, a
// value out of range); what the data causes exits 1 (frames beyond the example, a damaged index).
TEST_F(MocapQueryTest, ErrorsAreOneLineAndExitByTheirCause)
{
  const auto unknown =
    RunMocap("query " + Index + " --example '" + DataPath(Squat) + "' --features A.kneeRightBent");
  EXPECT_EQ(unknown.ExitCode, 2);
  EXPECT_NE(unknown.Err.find("found 'A.kneeRightBent'"), std::string::npos) << unknown.Err;
  const auto range = RunMocap("query " + Index + " --example '" + DataPath(Squat) + ":100-900'");
  EXPECT_EQ(range.ExitCode, 1);
  EXPECT_NE(range.Err.find("expected example frames within 0..139"), std::string::npos)
    << range.Err;
  const std::string bogus = Index + ".bogus";
  std::FILE* file = std::fopen(bogus.c_str(), "wb");
  const char header[12] = { 'M', 'O', 'C', 'A', 'P', 'I', 'D', 'X', 6, 0, 0, 0 };
  std::fwrite(header, 1, sizeof(header), file);
  std::fclose(file);
  const auto version = RunMocap("query " + bogus + " --example '" + DataPath(Squat) + "'");
  EXPECT_EQ(version.ExitCode, 1);
  EXPECT_NE(version.Err.find("expected index format version 9"), std::string::npos) << version.Err;
  std::remove(bogus.c_str());
  // The core names a parameter by its key; the command line spells it as its option.
  const auto pattern = RunMocap("eval " + Index + " --label-pattern 'HDM_<subject'");
  EXPECT_EQ(pattern.ExitCode, 2);
  EXPECT_NE(pattern.Err.find("mocap eval: --label-pattern: expected '<name>' placeholders closed"),
    std::string::npos)
    << pattern.Err;
  // A value the parameter table refuses is a usage error: the message and the pointer to --help.
  const auto mode = RunMocap("query " + Index + " --example x.bvh --mode fast");
  EXPECT_EQ(mode.ExitCode, 2);
  EXPECT_EQ(mode.Err,
    "mocap query: --mode: expected exact, fuzzy or adaptive, found 'fast'\n"
    "(see 'mocap query --help')\n");
  const auto fraction = RunMocap("query " + Index + " --example x.bvh --top 1.5");
  EXPECT_EQ(fraction.ExitCode, 2);
  EXPECT_NE(fraction.Err.find("--top: expected an integer, found '1.5'"), std::string::npos)
    << fraction.Err;
  const auto rank = RunMocap("query " + Index + " --example x.bvh --rank best");
  EXPECT_EQ(rank.ExitCode, 2);
  EXPECT_NE(
    rank.Err.find("--rank: expected traces, all or chosen, found 'best'"), std::string::npos)
    << rank.Err;
  const auto automatic = RunMocap("query " + Index + " --example x.bvh --auto-features 0");
  EXPECT_EQ(automatic.ExitCode, 2);
  EXPECT_NE(automatic.Err.find("--auto-features: expected 1 to 64, found 0"), std::string::npos)
    << automatic.Err;
}

// The chosen features find the hits; --rank decides their order: on every feature (the
// default), the squat's own recording comes first and the kicks that also bend a knee go last.
TEST_F(MocapQueryTest, RankingOnEveryFeatureOrFromTheChosenOnes)
{
  const std::string query = "query " + Index + " --example '" + DataPath(Squat) +
    "' --features A.kneeLeftAngle --top 0 --min-relevance 0 --format csv";
  const auto all = RunMocap(query);
  const auto chosen = RunMocap(query + " --rank chosen");
  ASSERT_EQ(all.ExitCode, 0) << all.Err;
  ASSERT_EQ(chosen.ExitCode, 0) << chosen.Err;
  const auto documents = [](const std::string& csv)
  {
    std::vector<std::string> rows;
    std::istringstream lines(csv);
    std::string line;
    std::getline(lines, line);
    while (std::getline(lines, line))
    {
      rows.push_back(line);
    }
    return rows;
  };
  const std::vector<std::string> byAll = documents(all.Out), byChosen = documents(chosen.Out);
  ASSERT_GT(byAll.size(), 20u);
  EXPECT_EQ(byAll.size(), byChosen.size()) << "the same hits";
  EXPECT_NE(byAll, byChosen) << "in another order";
  EXPECT_NE(byAll.front().find(Squat.substr(Squat.rfind('/') + 1)), std::string::npos)
    << byAll.front();
  const auto squats = [](const std::vector<std::string>& rows, std::size_t count)
  {
    return std::count_if(rows.begin(), rows.begin() + count,
      [](const std::string& row) { return row.find("squat1Reps") != std::string::npos; });
  };
  EXPECT_EQ(squats(byAll, 20), 20) << "the best 20 on every feature are squats";
  EXPECT_LT(squats(byChosen, 20), 20) << "on the knee alone, kicks are as good";
}
}

namespace mocap
{
// `mocap eval` on the two-class index: leave-one-out scores per class in every format, and the
// same figures from labels.tsv as from the file-name pattern.
TEST_F(MocapQueryTest, EvalScoresEveryClassInEveryFormat)
{
  const std::string features = " --features A.kneeRightAngle,A.kneeLeftAngle,A.torsoBent";
  const auto table = RunMocap("eval -q " + Index + " --labels '" + DataPath("labels.tsv") + "'" +
    features + " --mismatches 1");
  ASSERT_EQ(table.ExitCode, 0) << table.Err;
  EXPECT_NE(
    table.Out.find("class                           queries  precision  recall"), std::string::npos)
    << table.Out;
  EXPECT_NE(table.Out.find("\nkickLFront1Reps                      18  "), std::string::npos);
  EXPECT_NE(table.Out.find("\nsquat1Reps                           36  "), std::string::npos);
  EXPECT_NE(table.Out.find("\noverall                              54  "), std::string::npos);

  const auto csv = RunMocap("eval -q " + Index +
    " --label-pattern 'HDM_<subject>_<label>_<t>_<r>'" + features + " --mismatches 1 --format csv");
  ASSERT_EQ(csv.ExitCode, 0) << csv.Err;
  EXPECT_EQ(csv.Out.substr(0, csv.Out.find('\n')),
    "class,queries,precision,recall,f1,average_precision,precision_at_1,precision_at_5,"
    "precision_at_10,r_precision,milliseconds_per_query");
  // The table's figures again (the time column differs run to run).
  const std::size_t squat = csv.Out.find("squat1Reps,36,");
  ASSERT_NE(squat, std::string::npos) << csv.Out;
  const std::string squatRow = csv.Out.substr(squat, csv.Out.find('\n', squat) - squat);
  const std::string precision = squatRow.substr(14, 6);
  EXPECT_NE(table.Out.find(precision.substr(0, 5)), std::string::npos) << squatRow;

  const auto json =
    RunMocap("eval -q " + Index + " --label-pattern 'HDM_<subject>_<label>_<t>_<r>'" + features +
      " --cross-subject --format json");
  ASSERT_EQ(json.ExitCode, 0) << json.Err;
  EXPECT_NE(json.Out.find("\"cross_subject\": true"), std::string::npos);
  EXPECT_NE(json.Out.find("\"label\": \"squat1Reps\", \"queries\": 36"), std::string::npos);
  EXPECT_NE(json.Out.find("\"subject\": \"bd\""), std::string::npos);
  // The figures at the top of the list: a squat example finds a squat first (P@1 of the class
  // mean over its queries is well above chance, 36 of 54 clips) and the CSV agrees with the
  // table's columns.
  const std::size_t squatJson = json.Out.find("\"label\": \"squat1Reps\"");
  ASSERT_NE(squatJson, std::string::npos) << json.Out;
  const std::size_t at1 = json.Out.find("\"precision_at_1\": ", squatJson);
  ASSERT_NE(at1, std::string::npos) << json.Out;
  EXPECT_GT(std::stod(json.Out.substr(at1 + 19, 8)), 0.8) << json.Out.substr(squatJson, 400);
  EXPECT_NE(json.Out.find("\"r_precision\": ", squatJson), std::string::npos);
  EXPECT_NE(table.Out.find("P@1    P@5   P@10  R-prec"), std::string::npos) << table.Out;

  const std::string plot = Index + ".png";
  const auto plotted = RunMocap("eval -q " + Index +
    " --label-pattern 'HDM_<subject>_<label>_<t>_<r>' --method dtw --dtw-step 8 --plot " + plot);
  ASSERT_EQ(plotted.ExitCode, 0) << plotted.Err;
  std::ifstream png(plot, std::ios::binary);
  char signature[8] = {};
  png.read(signature, 8);
  EXPECT_EQ(std::string(signature + 1, 3), "PNG") << "a PNG of the curves";
  std::remove(plot.c_str());

  const auto unlabelled = RunMocap("eval -q " + Index + " --label-pattern 'walk_<label>'");
  EXPECT_EQ(unlabelled.ExitCode, 1);
  EXPECT_NE(unlabelled.Err.find("no labelled recording in the database"), std::string::npos)
    << unlabelled.Err;
}
}

namespace mocap
{
// Without --features the query chooses them from the example, or from several with --also.
TEST_F(MocapQueryTest, FeaturesAreChosenFromOneOrSeveralExamples)
{
  const std::string kick = "hdm05/kickLFront1Reps/HDM_bd_kickLFront1Reps_001_120.amc";
  const auto one = RunMocap("query " + Index + " --example '" + DataPath(kick) + "' --top 3");
  ASSERT_EQ(one.ExitCode, 0) << one.Err;
  // Five searches by default, the kicking foot's first.
  EXPECT_NE(one.Out.find("matching on A.footLeftLift; A.footRightBack; A.footLeftSideways; "
                         "A.kneeLeftAngle; A.handTouch (chosen from the example)"),
    std::string::npos)
    << one.Out;
  // It says why: how the feature switches, and that its body parts move fastest.
  EXPECT_NE(one.Out.find("\n  why A.footLeftLift: switches "), std::string::npos) << one.Out;
  EXPECT_NE(one.Out.find(" units/s, the fastest of "), std::string::npos) << one.Out;
  const auto json =
    RunMocap("query " + Index + " --example '" + DataPath(kick) + "' --top 3 --format json");
  EXPECT_NE(json.Out.find("\"chosen\": [{\"feature\": \"A.footLeftLift\", \"switches\": "),
    std::string::npos)
    << json.Out;
  EXPECT_NE(json.Out.find("\"rank_of_activity\": 1, "), std::string::npos) << json.Out;
  const auto several = RunMocap("query " + Index + " --example '" + DataPath(kick) + "' --also '" +
    DataPath("hdm05/kickLFront1Reps/HDM_bk_kickLFront1Reps_007_120.amc") + "' '" +
    DataPath("hdm05/kickLFront1Reps/HDM_dg_kickLFront1Reps_013_120.amc") +
    ":0-' --auto-features 3 --top 3");
  ASSERT_EQ(several.ExitCode, 0) << several.Err;
  EXPECT_NE(several.Out.find("A.footLeftLift"), std::string::npos) << several.Out;
  EXPECT_NE(several.Out.find("(chosen from 3 examples)"), std::string::npos) << several.Out;
  const auto every =
    RunMocap("query " + Index + " --example '" + DataPath(kick) + "' --features all");
  EXPECT_NE(every.Out.find("matching on every feature, 0 mismatches"), std::string::npos)
    << every.Out;
  EXPECT_EQ(every.Out.find("  why "), std::string::npos) << "nothing chosen, nothing to explain";
  // Mirrored, the left kick also matches on the right foot.
  const auto mirrored = RunMocap(
    "query " + Index + " --example '" + DataPath(kick) + "' --mirror --top 0 --min-relevance 0");
  ASSERT_EQ(mirrored.ExitCode, 0) << mirrored.Err;
  EXPECT_NE(mirrored.Out.find("(chosen from the example), mirrored on A.footRightLift; "
                              "A.footLeftBack; A.footRightSideways; A.kneeRightAngle"),
    std::string::npos)
    << mirrored.Out;
  EXPECT_NE(mirrored.Out.find("  (mirrored)\n"), std::string::npos) << mirrored.Out;
  const auto mirroredJson = RunMocap("query " + Index + " --example '" + DataPath(kick) +
    "' --mirror --top 0 --min-relevance 0 --format json");
  EXPECT_NE(mirroredJson.Out.find("\"mirror\": true, \"mirrored_features\": \"A.footRightLift;"),
    std::string::npos)
    << mirroredJson.Out.substr(0, 400);
  EXPECT_NE(mirroredJson.Out.find("\"mirrored\": true}"), std::string::npos);
  const auto both = RunMocap("query " + Index + " --example '" + DataPath(kick) + "' --also '" +
    DataPath(kick) + "' --features A.lower");
  EXPECT_EQ(both.ExitCode, 2);
  EXPECT_NE(both.Err.find("--also: expected no --features"), std::string::npos) << both.Err;

  // The gallery takes further examples the same way.
  const std::string out = Index + "-also.png";
  const auto gallery = RunMocap("gallery " + Index + " --example '" + DataPath(kick) +
    "' --also '" + DataPath("hdm05/kickLFront1Reps/HDM_bk_kickLFront1Reps_007_120.amc") + "' '" +
    DataPath("hdm05/kickLFront1Reps/HDM_dg_kickLFront1Reps_013_120.amc") +
    ":0-' --auto-features 3 --top 2 --tile-width 200 --tile-height 64 -o " + out);
  ASSERT_EQ(gallery.ExitCode, 0) << gallery.Err;
  EXPECT_NE(gallery.Out.find("A.footLeftLift"), std::string::npos) << gallery.Out;
  EXPECT_NE(gallery.Out.find("(chosen from 3 examples)"), std::string::npos) << gallery.Out;
  EXPECT_TRUE(std::filesystem::exists(out));
  std::remove(out.c_str());
  const auto badFrames = RunMocap("gallery " + Index + " --example '" + DataPath(kick) +
    "' --also '" + DataPath(kick) + ":0-9999' -o " + out);
  EXPECT_EQ(badFrames.ExitCode, 1);
  EXPECT_NE(badFrames.Err.find("expected example frames within 0.."), std::string::npos)
    << badFrames.Err;
  EXPECT_FALSE(std::filesystem::exists(out));
}
}

namespace mocap
{
// `mocap bench retrieval` times both methods on the same examples; only the report's shape is
// checked here (speed is measured, not tested: Documentation/Benchmarks.md).
// Motion templates on the command line: learnt from three kicks, shown, drawn and queried with;
// hits carry a calibrated relevance, and by default query keeps only the likely relevant.
TEST_F(MocapQueryTest, TemplatesAreLearntShownAndQueriedWith)
{
  const std::string kicks = DataPath("hdm05/kickLFront1Reps/");
  const std::string tpl = "/tmp/mocap-query-test-" + std::to_string(::getpid()) + ".mocaptpl";
  const std::string png = "/tmp/mocap-query-test-" + std::to_string(::getpid()) + "-tpl.png";
  const auto learn = RunMocap("template learn '" + kicks + "HDM_bd_kickLFront1Reps_001_120.amc' '" +
    kicks + "HDM_bd_kickLFront1Reps_002_120.amc' '" + kicks +
    "HDM_bd_kickLFront1Reps_003_120.amc:0-' -o " + tpl + " --label kickLFront1Reps --index " +
    Index);
  ASSERT_EQ(learn.ExitCode, 0) << learn.Err;
  EXPECT_NE(learn.Out.find(": 3 examples, "), std::string::npos) << learn.Out;
  EXPECT_NE(learn.Out.find(" x 79 features, "), std::string::npos) << learn.Out;
  EXPECT_NE(learn.Out.find("searches on A.footLeftLift;"), std::string::npos) << learn.Out;

  const auto show = RunMocap("template show " + tpl + " -o " + png + " --cell-size 4");
  ASSERT_EQ(show.ExitCode, 0) << show.Err;
  EXPECT_NE(show.Out.find("label: kickLFront1Reps\nexamples: 3\n"), std::string::npos) << show.Out;
  EXPECT_NE(show.Out.find(" x 316 px, a row per feature"), std::string::npos) << show.Out;
  std::FILE* image = std::fopen(png.c_str(), "rb");
  ASSERT_NE(image, nullptr);
  char magic[4] = {};
  EXPECT_EQ(std::fread(magic, 1, 4, image), 4u);
  std::fclose(image);
  EXPECT_EQ(std::string(magic + 1, 3), "PNG");

  // Queried with, the template finds the other actors' kicks first (bd's own are in the index
  // too), each hit with its relevance.
  const auto query = RunMocap(
    "query " + Index + " --template " + tpl + " --min-relevance 0 " + "--top 12 --format csv");
  ASSERT_EQ(query.ExitCode, 0) << query.Err;
  int kickRows = 0, rows = -1; // the header is no hit
  std::istringstream lines(query.Out);
  for (std::string line; std::getline(lines, line);)
  {
    ++rows;
    kickRows += line.find("kickLFront1Reps") != std::string::npos;
  }
  EXPECT_EQ(rows, 12);
  EXPECT_GE(kickRows, 11) << query.Out;
  const auto table = RunMocap("query " + Index + " --template " + tpl);
  ASSERT_EQ(table.ExitCode, 0) << table.Err;
  EXPECT_NE(table.Out.find("query by template " + tpl + " (kickLFront1Reps, 3 examples, "),
    std::string::npos)
    << table.Out;
  EXPECT_NE(table.Out.find("(the template's searches)"), std::string::npos) << table.Out;
  // The default cut-off keeps the likely relevant: fewer than the 20 of --top, all kicks.
  const std::size_t shown = std::count(table.Out.begin(), table.Out.end(), '\n') - 4;
  EXPECT_LT(shown, 20u) << table.Out;
  EXPECT_EQ(table.Out.find("squat1Reps"), std::string::npos) << table.Out;

  // Mistakes are usage errors: an example with a template, a template over its example.
  const auto both = RunMocap("query " + Index + " --template " + tpl + " --example '" + kicks +
    "HDM_bd_kickLFront1Reps_001_120.amc'");
  EXPECT_EQ(both.ExitCode, 2);
  EXPECT_NE(both.Err.find("--template: expected no --example"), std::string::npos) << both.Err;
  const auto over = RunMocap("template learn " + tpl + " -o " + tpl);
  EXPECT_EQ(over.ExitCode, 2) << over.Err;
  const auto damaged = RunMocap("template show '" + kicks + "HDM_bd_kickLFront1Reps_001_120.amc'");
  EXPECT_NE(damaged.ExitCode, 0);
  EXPECT_NE(damaged.Err.find("ending in a checksum line"), std::string::npos) << damaged.Err;
  std::remove(tpl.c_str());
  std::remove(png.c_str());
}

// Issue 32: an example that travels gets a search of its own on set C's travel, and says why; a
// walk back finds walks back first.
TEST(MocapTravelQueryTest, AnExampleThatTravelsSearchesForWhatTravelsAlike)
{
  const std::string index = "/tmp/mocap-travel-" + std::to_string(::getpid()) + ".mocapidx";
  ASSERT_EQ(RunMocap("index -q -o " + index + " '" + DataPath("bandai-ds1") + "'").ExitCode, 0);
  const std::string example = DataPath("bandai-ds1/data/dataset-1_walk-back_normal_001.bvh");
  const auto run = RunMocap("query " + index + " --example '" + example + "' --top 5");
  const auto json =
    RunMocap("query " + index + " --example '" + example + "' --top 5 --format json");
  std::remove(index.c_str());
  ASSERT_EQ(run.ExitCode, 0) << run.Err;
  EXPECT_NE(run.Out.find("; C.travelBackward (chosen from the example)"), std::string::npos)
    << run.Out;
  EXPECT_NE(run.Out.find("  why C.travelBackward: the example holds it in 100 % of its frames; a "
                         "search of its own finds what travels alike\n"),
    std::string::npos)
    << run.Out;
  std::istringstream lines(run.Out.substr(run.Out.find("rank  score")));
  std::string line;
  std::getline(lines, line); // the header
  for (int rank = 1; rank <= 5 && std::getline(lines, line); ++rank)
  {
    EXPECT_NE(line.find("dataset-1_walk-back_"), std::string::npos) << rank << ": " << line;
  }
  EXPECT_NE(
    json.Out.find("{\"feature\": \"C.travelBackward\", \"switches\": 0"), std::string::npos);
  EXPECT_NE(json.Out.find("\"travel_share\": 1}"), std::string::npos);
}
}
