// SPDX-License-Identifier: BSD-3-Clause
// `mocap bench` stages the test suite can afford: what they report and that they show progress.
// Their figures of time are measured, not tested (Documentation/Benchmarks.md).
#include "RunMocap.h"
#include "TestData.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>
#include <unistd.h>

namespace mocap
{
// Finding 6: reading stays within the documented multiple of the file size, on the largest
// real recordings and on hostile files (peak memory per child process, not a timing).
TEST(MocapBenchTest, MemoryOfReadingStaysWithinItsBound)
{
  const auto run = test::RunMocap("bench memory");
  ASSERT_EQ(run.ExitCode, 0) << run.Out << run.Err;
  EXPECT_NE(run.Out.find("| hostile: 3x10^6 bare AMC frame numbers | 22.9 | refused: expected "
                         "at most 32 bytes of motion per byte"),
    std::string::npos)
    << run.Out;
  EXPECT_EQ(run.Out.find("| NO |"), std::string::npos) << run.Out;
  EXPECT_NE(run.Out.find("01_06.bvh | 3.9 | read |"), std::string::npos) << run.Out;
}

TEST(MocapBenchTest, RetrievalTimesTheIndexAndDtwOnTheSameExamples)
{
  const auto run =
    test::RunMocap("bench retrieval '" + test::DataPath("hdm05/squat1Reps") + "' --queries 3");
  ASSERT_EQ(run.ExitCode, 0) << run.Err;
  EXPECT_NE(run.Out.find("3 recordings of 36 (6147 frames) as examples"), std::string::npos)
    << run.Out;
  EXPECT_NE(run.Out.find("| index, automatic selection, every hit ranked on every feature | "),
    std::string::npos)
    << run.Out;
  EXPECT_NE(run.Out.find("| DTW on normalised joint positions, full frame rate (baseline) | "),
    std::string::npos)
    << run.Out;
  // Progress for people, a line per step in a log.
  EXPECT_NE(run.Err.find("bench retrieval: 3/3 queries\n"), std::string::npos) << run.Err;
  EXPECT_EQ(run.Err.find('\r'), std::string::npos) << run.Err;
  const auto none = test::RunMocap("bench retrieval --queries 0");
  EXPECT_NE(none.ExitCode, 0);
  EXPECT_NE(none.Err.find("--queries: expected 1 to 100000000, found 0"), std::string::npos)
    << none.Err;
}

// --scales chooses the database sizes of the query stage, as copies of the corpus; its
// progress counts the scenarios of every scale.
TEST(MocapBenchTest, QueryStageMeasuresTheScalesAsked)
{
  const auto run = test::RunMocap("bench query --scales 1,2 --queries 5");
  ASSERT_EQ(run.ExitCode, 0) << run.Err;
  EXPECT_NE(run.Out.find(" frames (1 copy of the corpus), "), std::string::npos) << run.Out;
  EXPECT_NE(run.Out.find(" frames (2 copies of the corpus), "), std::string::npos) << run.Out;
  EXPECT_EQ(run.Out.find("70 copies"), std::string::npos) << run.Out;
  EXPECT_NE(run.Err.find("bench query: 16/16 scenarios\n"), std::string::npos) << run.Err;
  EXPECT_NE(
    run.Out.find("1 mismatch, one code per set, 10 segments vs (d) scan"), std::string::npos);
  const auto bad = test::RunMocap("bench query --scales 0");
  EXPECT_EQ(bad.ExitCode, 2);
  EXPECT_NE(bad.Err.find("--scales: expected 1 to 100000, found 0"), std::string::npos) << bad.Err;
}

// The queries of each scenario run on every core; what they find is the serial run's: every
// row's query, bucket, count and mean hits (the first four cells) are the same on 1 and 2 threads.
TEST(MocapBenchTest, QueryStageCountsAreTheSerialRunsOnEveryCore)
{
  const auto counts = [](const std::string& table)
  {
    std::istringstream lines(table);
    std::string kept;
    for (std::string line; std::getline(lines, line);)
    {
      if (line.rfind("| exact", 0) == 0 || line.rfind("| adaptive", 0) == 0)
      {
        std::size_t at = 0;
        for (int cell = 0; cell < 4 && at != std::string::npos; ++cell)
        {
          at = line.find('|', at + 1);
        }
        kept += line.substr(0, at) + "\n";
      }
    }
    return kept;
  };
  const auto serial = test::RunMocap("bench query --scales 1 --queries 40 -j 1 -q");
  const auto parallel = test::RunMocap("bench query --scales 1 --queries 40 -j 2 -q");
  ASSERT_EQ(serial.ExitCode, 0) << serial.Err;
  ASSERT_EQ(parallel.ExitCode, 0) << parallel.Err;
  EXPECT_EQ(counts(serial.Out), counts(parallel.Out));
  EXPECT_NE(counts(serial.Out).find("| exact, 5 segments vs (a) linear scan | all | 40 |"),
    std::string::npos)
    << serial.Out;
}

// Real indexes of copies of a corpus, built, verified and queried by child processes: the table
// counts what each copy adds, and the plot is drawn.
TEST(MocapBenchTest, GrowthBuildsAndQueriesRealIndexesOfCopies)
{
  const std::string work = "/tmp/mocap-growth-test-" + std::to_string(::getpid());
  const std::string plot = work + ".png";
  const auto run = test::RunMocap("bench growth '" + test::DataPath("cmu-bvh/07") +
    "' --scales 1,2 --repeat 1 --work " + work + " --plot " + plot);
  ASSERT_EQ(run.ExitCode, 0) << run.Err;
  EXPECT_NE(run.Out.find("| 1 | 12 | "), std::string::npos) << run.Out;
  EXPECT_NE(run.Out.find("| 2 | 24 | "), std::string::npos) << run.Out;
  EXPECT_NE(run.Err.find("bench growth: 8/8 steps\n"), std::string::npos) << run.Err;
  EXPECT_NE(run.Err.find("wrote " + plot + ": a log-log plot of 2 scales"), std::string::npos)
    << run.Err;
  // The copies are other files of the same bytes: hard links of the recordings.
  EXPECT_TRUE(std::filesystem::equivalent(
    work + "/corpus/copy-0002/07/07_01.bvh", test::DataPath("cmu-bvh/07/07_01.bvh")));
  EXPECT_TRUE(std::filesystem::exists(work + "/index-2.mocapidx"));
  EXPECT_GT(std::filesystem::file_size(plot), 10000u);
  std::filesystem::remove_all(work);
  std::filesystem::remove(plot);
  // Issue 31, finding 9: a work folder inside the corpus copied the corpus into itself.
  const std::string corpus = test::MakeTemporaryFolder("growth-corpus");
  std::filesystem::copy_file(test::DataPath("cmu-bvh/07/07_01.bvh"), corpus + "/07_01.bvh");
  const auto inside = test::RunMocap(
    "bench growth '" + corpus + "' --scales 1,2 --repeat 1 --work '" + corpus + "/work/'");
  EXPECT_EQ(inside.ExitCode, 2) << inside.Err;
  EXPECT_NE(inside.Err.find("--work: expected a folder outside the corpus, found " + corpus +
              "/work/ inside " + corpus),
    std::string::npos)
    << inside.Err;
  EXPECT_FALSE(std::filesystem::exists(corpus + "/work"));
  std::filesystem::remove_all(corpus);
  const auto down = test::RunMocap("bench growth --scales 10,2");
  EXPECT_EQ(down.ExitCode, 2);
  EXPECT_NE(down.Err.find("--scales: expected increasing copies for growth, found '10,2'"),
    std::string::npos)
    << down.Err;
}
}
