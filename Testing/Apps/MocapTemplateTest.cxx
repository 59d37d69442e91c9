// SPDX-License-Identifier: BSD-3-Clause
// `mocap template`: templates learnt from examples, shown and queried with.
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
class MocapTemplateTest : public TwoClassIndexTest
{
};

// Motion templates on the command line: learnt from three kicks, shown, drawn and queried with;
// hits carry a calibrated relevance, and by default query keeps only the likely relevant.
TEST_F(MocapTemplateTest, TemplatesAreLearntShownAndQueriedWith)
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

} // namespace mocap::test
