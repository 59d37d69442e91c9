// SPDX-License-Identifier: BSD-3-Clause
// `mocap export` against the fkref CSVs, whose columns and conventions it shares (but for the
// 0-based frame index).
#include "RunMocap.h"

#include "Commands/ExportCommand.h"
#include "TestData.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <unistd.h>

namespace mocap
{
namespace
{
void ExpectExportMatchesFkref(const std::string& motion, const std::string& csv, int frameBase)
{
  std::ifstream referenceFile(test::DataPath("fkref/" + csv));
  std::string header;
  const test::PositionRows reference = test::ParsePositionCsv(referenceFile, &header);
  std::set<int> frames;
  for (const auto& [key, value] : reference)
  {
    frames.insert(key.first - frameBase);
  }
  std::string list;
  for (int frame : frames)
  {
    list += (list.empty() ? "" : ",") + std::to_string(frame);
  }
  const auto run = test::RunMocap("export '" + test::DataPath(motion) + "' --frames " + list);
  ASSERT_EQ(run.ExitCode, 0) << run.Err;
  std::stringstream out(run.Out);
  std::string ourHeader;
  const test::PositionRows ours = test::ParsePositionCsv(out, &ourHeader);
  EXPECT_EQ(ourHeader, header);
  for (const auto& [key, expected] : reference)
  {
    const auto found = ours.find({ key.first - frameBase, key.second });
    ASSERT_NE(found, ours.end()) << key.second << " frame " << key.first;
    for (int axis = 0; axis < 3; ++axis)
    {
      EXPECT_NEAR(found->second[axis], expected[axis], 1e-6) << key.second;
    }
  }
}
}

TEST(MocapExportTest, AmcRowsMatchFkrefWithZeroBasedFrames)
{
  ExpectExportMatchesFkref("cmu-amc/amc/07_01-walk.amc", "cmu_amc_07_01.csv", 1);
}

TEST(MocapExportTest, BvhRowsMatchFkrefWithEndSitesAsNubs)
{
  ExpectExportMatchesFkref("cmu-bvh/07/07_01.bvh", "cmu_bvh_07_01.csv", 0);
}

TEST(MocapExportTest, WritesFileAtomicallyAndRejectsBadFrames)
{
  const std::string out = "/tmp/mocap-export-test-" + std::to_string(::getpid()) + ".csv";
  const auto ok = test::RunMocap("export '" +
    test::DataPath("bandai-ds1/data/dataset-1_kick_normal_001.bvh") + "' --frames 0-2 -o " + out);
  ASSERT_EQ(ok.ExitCode, 0) << ok.Err;
  std::ifstream file(out);
  const test::PositionRows rows = test::ParsePositionCsv(file);
  EXPECT_EQ(rows.size(), 3u * 27u);
  EXPECT_NE(ok.Err.find("wrote " + out + ": 81 rows (3 frames x 27 joints) of "), std::string::npos)
    << ok.Err;
  std::remove(out.c_str());

  const auto late = test::RunMocap("export '" +
    test::DataPath("bandai-ds1/data/dataset-1_kick_normal_001.bvh") + "' --frames 400 -o " + out);
  EXPECT_EQ(late.ExitCode, 2);
  EXPECT_NE(late.Err.find("expected frames 0..357"), std::string::npos) << late.Err;
  EXPECT_FALSE(std::ifstream(out).good()) << "no output on failure";
}

TEST(MocapExportTest, FrameListSyntax)
{
  using apps::ExportCommand;
  EXPECT_EQ(ExportCommand::ParseFrameList("5,1-3,3"), (std::vector<int>{ 1, 2, 3, 5 }));
  EXPECT_THROW(ExportCommand::ParseFrameList("1,x"), apps::UsageError);
  EXPECT_THROW(ExportCommand::ParseFrameList("4-2"), apps::UsageError);
}
}
