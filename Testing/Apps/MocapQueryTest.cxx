// SPDX-License-Identifier: BSD-3-Clause
// `mocap query` run as a user runs it: its formats, clips, errors, rankings and the automatic
// feature choice.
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
class MocapQueryTest : public TwoClassIndexTest
{
};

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
  EXPECT_NE(version.Err.find("expected index format version 10"), std::string::npos) << version.Err;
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

} // namespace mocap::test
