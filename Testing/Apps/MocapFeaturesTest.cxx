// SPDX-License-Identifier: BSD-3-Clause
// `mocap features`, `mocap segment` and `mocap plot` run as a user runs them.
#include "RunMocap.h"
#include "TestData.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

namespace mocap
{
using test::DataPath;
using test::RunMocap;

namespace
{
std::vector<std::string> Lines(const std::string& text)
{
  std::vector<std::string> lines;
  std::stringstream stream(text);
  std::string line;
  while (std::getline(stream, line))
  {
    lines.push_back(line);
  }
  return lines;
}
// The rows of a tab-separated table, without its '#' legend lines.
std::vector<std::string> TableLines(const std::string& text)
{
  std::vector<std::string> rows;
  for (const std::string& line : Lines(text))
  {
    if (line.rfind("#", 0) != 0)
    {
      rows.push_back(line);
    }
  }
  return rows;
}
const std::string Squat = "hdm05/squat1Reps/HDM_bd_squat1Reps_001_120.amc";
}

TEST(MocapFeaturesTest, CsvHasFrameTimeOneColumnPerFeatureAndCode)
{
  const auto run = RunMocap("features '" + DataPath(Squat) + "' --group A.lower");
  ASSERT_EQ(run.ExitCode, 0) << run.Err;
  const auto lines = Lines(run.Out);
  ASSERT_EQ(lines.size(), 1u + 140u);
  EXPECT_EQ(lines[0].rfind("frame,time,A.footRightBack,A.footLeftBack,", 0), 0u) << lines[0];
  EXPECT_NE(lines[0].find(",A.footLeftHighVel,code"), std::string::npos);
  // Frame 60 is mid-squat: both knees bent (A7, A8 = bits 6, 7).
  const std::string row = lines[61];
  EXPECT_EQ(row.rfind("60,0.500000,", 0), 0u) << row;
  const std::string code = row.substr(row.rfind(',') + 1);
  EXPECT_EQ(std::stoull(code) & 0xC0u, 0xC0u) << row;
}

TEST(MocapFeaturesTest, SegmentsTileTheMotion)
{
  const auto run =
    RunMocap("segment '" + DataPath(Squat) + "' --features kneeRightAngle,kneeLeftAngle");
  ASSERT_EQ(run.ExitCode, 0) << run.Err;
  const auto lines = Lines(run.Out);
  ASSERT_GE(lines.size(), 4u);
  EXPECT_EQ(lines[0], "start,end,start_time,end_time,frames,code,A.kneeRightAngle,A.kneeLeftAngle");
  int next = 0;
  for (std::size_t i = 1; i < lines.size(); ++i)
  {
    int start = 0, end = 0, frames = 0;
    double startTime = -1, endTime = -1;
    ASSERT_EQ(std::sscanf(
                lines[i].c_str(), "%d,%d,%lf,%lf,%d", &start, &end, &startTime, &endTime, &frames),
      5)
      << lines[i];
    EXPECT_EQ(start, next);
    EXPECT_EQ(frames, end - start + 1);
    // Seconds beside frames: frame f at f / 120 s.
    EXPECT_NEAR(startTime, start / 120.0, 1e-4) << lines[i];
    EXPECT_NEAR(endTime, end / 120.0, 1e-4) << lines[i];
    next = end + 1;
  }
  EXPECT_EQ(next, 140);
  EXPECT_NE(run.Out.find(",3,1,1\n"), std::string::npos) << "a segment with both knees bent";
}

TEST(MocapFeaturesTest, ListAndErrors)
{
  const auto list = RunMocap("features --list");
  EXPECT_EQ(list.ExitCode, 0);
  EXPECT_EQ(TableLines(list.Out).size(), 80u); // the header and 79 features
  // The abbreviations of the on and off columns are spelt out after the table.
  for (const char* legend : { "\n# on, off: ", " fl_R right femur length |rhip - rknee|",
         " hw hip width |lhip - rhip|", " cl chest length |chest - neck|", "\n# scalar: " })
  {
    EXPECT_NE(list.Out.find(legend), std::string::npos) << legend << "\n" << list.Out;
  }
  EXPECT_NE(
    list.Out.find(
      "B.kneeRightBent\tB.lower\tF20\tangle\tangleJoint(rhip, rankle; rknee)\t<= 110\t> 120"),
    std::string::npos);
  const auto unknown = RunMocap("features '" + DataPath(Squat) + "' --features A.kneeRightBent");
  EXPECT_EQ(unknown.ExitCode, 2);
  EXPECT_NE(unknown.Err.find("found 'A.kneeRightBent'"), std::string::npos) << unknown.Err;
  const auto both = RunMocap("features '" + DataPath(Squat) + "' --group A.lower --features x");
  EXPECT_EQ(both.ExitCode, 2);
  EXPECT_NE(both.Err.find("give one of them"), std::string::npos);
}

// B.handsMoveTogether and the feet's B.*RelHips velocities of this recording are exactly zero,
// some of them negative zeros, on 77 frames: they read "0", never "-0".
TEST(MocapFeaturesTest, ValuesOfZeroHaveNoSign)
{
  const auto run = RunMocap("features '" + DataPath("cmu-bvh/06/06_02.bvh") + "' --set B --values");
  ASSERT_EQ(run.ExitCode, 0) << run.Err;
  EXPECT_EQ(run.Out.find(",-0,"), std::string::npos);
  EXPECT_EQ(run.Out.find(",-0\n"), std::string::npos);
  EXPECT_NE(run.Out.find(",0,"), std::string::npos);
}

TEST(MocapFeaturesTest, WrittenFilesAreReported)
{
  const std::string csv = "/tmp/mocap-features-test-" + std::to_string(::getpid()) + ".csv";
  const auto features = RunMocap("features '" + DataPath(Squat) + "' --group A.lower --csv " + csv);
  ASSERT_EQ(features.ExitCode, 0) << features.Err;
  EXPECT_NE(features.Err.find("wrote " + csv + ": 140 rows, a row per frame, 11 features of "),
    std::string::npos)
    << features.Err;
  const auto segments = RunMocap(
    "segment '" + DataPath(Squat) + "' --features kneeRightAngle,kneeLeftAngle --csv " + csv);
  ASSERT_EQ(segments.ExitCode, 0) << segments.Err;
  EXPECT_NE(segments.Err.find("wrote " + csv + ": "), std::string::npos) << segments.Err;
  EXPECT_NE(segments.Err.find(" segments of 140 frames on 2 features of "), std::string::npos)
    << segments.Err;
  std::remove(csv.c_str());
}

TEST(MocapFeaturesTest, ValuesGiveTheThresholdedScalars)
{
  const auto run =
    RunMocap("features '" + DataPath(Squat) + "' --features A.kneeRightAngle --values");
  ASSERT_EQ(run.ExitCode, 0) << run.Err;
  const auto lines = Lines(run.Out);
  double first = 0, middle = 0;
  std::sscanf(lines[1].c_str(), "%*d,%*f,%lf", &first);
  std::sscanf(lines[61].c_str(), "%*d,%*f,%lf", &middle);
  EXPECT_GT(first, 120.0) << "standing knee angle in degrees";
  EXPECT_LT(middle, 110.0) << "squatting knee angle in degrees";
}

TEST(MocapFeaturesTest, PlotWritesOnePngWithStripsAboveTrajectories)
{
  const std::string out = "/tmp/mocap-plot-test-" + std::to_string(::getpid()) + ".png";
  const auto run = RunMocap("plot '" + DataPath(Squat) +
    "' --features A.kneeRightAngle,A.kneeLeftAngle --joints rankle,root --width 400 -o " + out);
  ASSERT_EQ(run.ExitCode, 0) << run.Err;
  std::ifstream png(out, std::ios::binary);
  unsigned char header[24] = {};
  png.read(reinterpret_cast<char*>(header), sizeof(header));
  EXPECT_EQ(header[1], 'P');
  const unsigned width = (header[16] << 24) | (header[17] << 16) | (header[18] << 8) | header[19];
  const unsigned height = (header[20] << 24) | (header[21] << 16) | (header[22] << 8) | header[23];
  EXPECT_EQ(width, 400u);
  EXPECT_EQ(height, (90u + 34u * (2u + 1u)) + 400u * 3u / 5u); // two strips and the band
  std::remove(out.c_str());

  // `mocap render` is the trajectory view alone: width x 3/5 width.
  const auto render =
    RunMocap("render '" + DataPath(Squat) + "' --features A.kneeRightAngle --width 500 -o " + out);
  ASSERT_EQ(render.ExitCode, 0) << render.Err;
  std::ifstream rendered(out, std::ios::binary);
  rendered.read(reinterpret_cast<char*>(header), sizeof(header));
  EXPECT_EQ((header[16] << 24) | (header[17] << 16) | (header[18] << 8) | header[19], 500);
  EXPECT_EQ((header[20] << 24) | (header[21] << 16) | (header[22] << 8) | header[23], 300);
  std::remove(out.c_str());

  const auto badJoint = RunMocap("plot '" + DataPath(Squat) + "' --joints elbow -o " + out);
  EXPECT_EQ(badJoint.ExitCode, 1);
  EXPECT_NE(badJoint.Err.find("found 'elbow'"), std::string::npos) << badJoint.Err;
  EXPECT_FALSE(std::ifstream(out).good()) << "nothing written on failure";
}

// Vector graphics: a chart as SVG with its text as text and its strips as polygons; the 3D view
// as PDF (its scene a raster under vector text), and refused as SVG before any work.
TEST(MocapFeaturesTest, PlotsAndViewsWriteVectorGraphics)
{
  const std::string stem = "/tmp/mocap-vector-test-" + std::to_string(::getpid());
  const auto strips = RunMocap("plot '" + DataPath(Squat) +
    "' --view strips --features A.kneeRightAngle,A.kneeLeftAngle -o " + stem + ".svg");
  ASSERT_EQ(strips.ExitCode, 0) << strips.Err;
  EXPECT_NE(strips.Err.find("points, strips of 2 features"), std::string::npos) << strips.Err;
  const std::string svg = test::FileBytes(stem + ".svg");
  EXPECT_EQ(svg.rfind("<?xml", 0), 0u);
  EXPECT_NE(svg.find(">A.kneeRightAngle</text>"), std::string::npos);
  EXPECT_NE(svg.find(">segments</text>"), std::string::npos);
  EXPECT_NE(svg.find(">time (s)</text>"), std::string::npos);
  EXPECT_NE(svg.find("<polygon"), std::string::npos) << "the strips as shapes";
  std::remove((stem + ".svg").c_str());

  const auto view = RunMocap("render '" + DataPath(Squat) +
    "' --features A.kneeRightAngle,A.kneeLeftAngle -o " + stem + ".pdf");
  ASSERT_EQ(view.ExitCode, 0) << view.Err;
  EXPECT_EQ(view.Err.find("ERR|"), std::string::npos) << view.Err;
  const std::string pdf = test::FileBytes(stem + ".pdf");
  EXPECT_EQ(pdf.rfind("%PDF-", 0), 0u);
  EXPECT_NE(
    pdf.find("(HDM_bd_squat1Reps_001_120.amc: rankle,lankle by segment)"), std::string::npos)
    << "the title as text";
  EXPECT_NE(pdf.find("/Subtype /Image"), std::string::npos) << "the 3D scene as a raster";
  std::remove((stem + ".pdf").c_str());

  const auto svgView = RunMocap("render '" + DataPath(Squat) + "' -o " + stem + ".svg");
  EXPECT_EQ(svgView.ExitCode, 2);
  EXPECT_NE(
    svgView.Err.find(stem + ".svg: expected .pdf, .eps or .ps for a 3D scene"), std::string::npos)
    << svgView.Err;
  const auto both = RunMocap("plot '" + DataPath(Squat) + "' -o " + stem + ".pdf");
  EXPECT_EQ(both.ExitCode, 2);
  EXPECT_NE(both.Err.find("--view both: expected -o OUT.png"), std::string::npos) << both.Err;
  for (const auto& entry : std::filesystem::directory_iterator("/tmp"))
  {
    EXPECT_NE(entry.path().string().rfind(stem, 0), 0u) << "left behind: " << entry.path();
  }
}
}

namespace mocap
{
// Documentation/Features.md carries the catalog as a table generated from `mocap features
// --list`; it must list every feature with the code's scalar and thresholds.
TEST(MocapFeaturesTest, CatalogTableInDocumentationIsCurrent)
{
  std::ifstream file(std::string(MOCAP_SOURCE_DIR) + "/Documentation/Features.md");
  ASSERT_TRUE(file.good());
  std::stringstream doc;
  doc << file.rdbuf();
  const auto list = TableLines(RunMocap("features --list").Out);
  ASSERT_EQ(list.size(), 80u); // the header and sets A, B and C
  for (std::size_t i = 1; i < list.size(); ++i)
  {
    std::vector<std::string> fields;
    std::stringstream row(list[i]);
    std::string field;
    while (std::getline(row, field, '\t'))
    {
      std::string escaped;
      for (char c : field)
      {
        escaped += c == '|' ? std::string("\\|") : std::string(1, c);
      }
      fields.push_back(escaped);
    }
    ASSERT_GE(fields.size(), 8u);
    const std::string expected = "| `" + fields[0] + "` | " + fields[1] + " | " + fields[2] +
      " | " + fields[3] + " | " + fields[4] + " | " + fields[5] + " | " + fields[6] + " | " +
      fields[7] + " |";
    EXPECT_NE(doc.str().find(expected), std::string::npos) << "stale or missing: " << expected;
  }
}

// Over a folder (and several files), features and segments come with a file column, recordings
// in the order of the files, the single file's rows under each, and the same bytes on one
// thread as on two; an unreadable recording is skipped with a warning.
TEST(MocapFeaturesTest, ManyRecordingsOnEveryCoreGiveTheSerialOutput)
{
  const std::string folder = DataPath("cmu-bvh/07");
  for (const std::string command : { "features", "segment" })
  {
    const auto serial = RunMocap(command + " '" + folder + "' --group A.lower -j 1");
    const auto parallel = RunMocap(command + " '" + folder + "' --group A.lower -j 2");
    ASSERT_EQ(serial.ExitCode, 0) << serial.Err;
    ASSERT_EQ(parallel.ExitCode, 0) << parallel.Err;
    EXPECT_EQ(serial.Out, parallel.Out) << command;
    EXPECT_EQ(serial.Out.rfind(command == "features" ? "file,frame,time,A.footRightBack,"
                                                     : "file,start,end,start_time,end_time,",
                0),
      0u)
      << serial.Out.substr(0, 200);
    // The rows of 07_02.bvh are those of it alone, prefixed with its path, after 07_01.bvh's.
    const auto one = RunMocap(command + " '" + folder + "/07_02.bvh' --group A.lower");
    ASSERT_EQ(one.ExitCode, 0) << one.Err;
    std::istringstream lines(one.Out);
    std::string line, prefixed;
    std::getline(lines, line); // the header
    while (std::getline(lines, line))
    {
      prefixed += folder + "/07_02.bvh," + line + "\n";
    }
    const std::size_t at = serial.Out.find(prefixed);
    EXPECT_NE(at, std::string::npos) << command;
    EXPECT_LT(serial.Out.find(folder + "/07_01.bvh,"), at);
  }
  // export has its file column already: over a folder, the files' rows one after the other.
  const auto exportSerial = RunMocap("export '" + folder + "' --frames 0,300 -j 1");
  const auto exportParallel = RunMocap("export '" + folder + "' --frames 0,300 -j 2");
  ASSERT_EQ(exportSerial.ExitCode, 0) << exportSerial.Err;
  EXPECT_EQ(exportSerial.Out, exportParallel.Out);
  const auto exportOne = RunMocap("export '" + folder + "/07_02.bvh' --frames 0,300");
  ASSERT_EQ(exportOne.ExitCode, 0) << exportOne.Err;
  EXPECT_NE(
    exportSerial.Out.find(exportOne.Out.substr(exportOne.Out.find('\n') + 1)), std::string::npos);
  EXPECT_EQ(exportSerial.Out.rfind("file,frame,joint,x,y,z\n", 0), 0u);
  const std::string bad = "/tmp/mocap-features-batch-" + std::to_string(::getpid()) + ".bvh";
  std::ofstream(bad) << "HIERARCHY\nROOT";
  const auto skipped =
    RunMocap("segment '" + DataPath("cmu-bvh/07/07_01.bvh") + "' " + bad + " --group A.lower");
  EXPECT_EQ(skipped.ExitCode, 0) << skipped.Err;
  EXPECT_NE(skipped.Err.find("warning: skipped " + bad + ":"), std::string::npos) << skipped.Err;
  EXPECT_NE(skipped.Out.find("/07_01.bvh,0,"), std::string::npos);
  std::remove(bad.c_str());
}
}
