// SPDX-License-Identifier: BSD-3-Clause
// The ranking cost (RunDtw.h): equal to the frame-level DTW when every run is one frame,
// indifferent to run lengths when the codes agree, growing with the frames that disagree; and
// the database side, a group's runs over any frame span, against the segmentation it came from.
#include "TestData.h"

#include "Query/RunDtw.h"

#include <gtest/gtest.h>

#include <limits>
#include <random>

namespace mocap
{
namespace
{
// The textbook frame-level DTW with steps (1,0), (0,1), (1,1), the longest of equally cheap
// paths counting, normalised by the path length and the bits: what RunDtw generalises.
double FrameDtw(
  const std::vector<std::uint64_t>& a, const std::vector<std::uint64_t>& b, std::uint64_t mask)
{
  const std::size_t n = a.size(), m = b.size();
  const double bits = CountBits(mask);
  std::vector<std::vector<double>> cost(
    n + 1, std::vector<double>(m + 1, std::numeric_limits<double>::infinity()));
  std::vector<std::vector<int>> length(n + 1, std::vector<int>(m + 1, 0));
  cost[0][0] = 0;
  for (std::size_t i = 1; i <= n; ++i)
  {
    for (std::size_t j = 1; j <= m; ++j)
    {
      std::size_t bi = i - 1, bj = j - 1;
      for (const auto& [pi, pj] : { std::pair{ i - 1, j }, std::pair{ i, j - 1 } })
      {
        if (cost[pi][pj] < cost[bi][bj] ||
          (cost[pi][pj] == cost[bi][bj] && length[pi][pj] > length[bi][bj]))
        {
          bi = pi;
          bj = pj;
        }
      }
      cost[i][j] = cost[bi][bj] + CountBits((a[i - 1] ^ b[j - 1]) & mask);
      length[i][j] = length[bi][bj] + 1;
    }
  }
  return cost[n][m] / (length[n][m] * bits);
}

// Random codes of `bits` bits where no two neighbours agree on `mask`: every run is one frame.
std::vector<std::uint64_t> RandomSingleFrameRuns(
  std::mt19937& random, std::size_t length, int bits, std::uint64_t mask)
{
  std::uniform_int_distribution<std::uint64_t> code(0, (std::uint64_t(1) << bits) - 1);
  std::vector<std::uint64_t> codes;
  while (codes.size() < length)
  {
    const std::uint64_t next = code(random);
    if (codes.empty() || ((codes.back() ^ next) & mask) != 0)
    {
      codes.push_back(next);
    }
  }
  return codes;
}
}

TEST(RunDtwTest, EqualsFrameLevelDtwWhenEveryRunIsOneFrame)
{
  std::mt19937 random(7);
  for (int trial = 0; trial < 200; ++trial)
  {
    const std::uint64_t mask = trial % 2 ? 0x3f : 0x2d;
    const auto a = RandomSingleFrameRuns(random, 1 + trial % 17, 6, mask);
    const auto b = RandomSingleFrameRuns(random, 1 + trial % 23, 6, mask);
    ASSERT_EQ(MaskedRuns(a, mask).size(), a.size());
    EXPECT_DOUBLE_EQ(HammingDtw(a, b, mask), FrameDtw(a, b, mask)) << "trial " << trial;
  }
}

TEST(RunDtwTest, CodesThatAgreeCostNothingWhateverTheRunLengths)
{
  EXPECT_EQ(HammingDtw({ 1, 1, 3, 3 }, { 1, 3 }, 3), 0.0) << "time warping absorbs repeats";
  EXPECT_EQ(HammingDtw({ 0, 4 }, { 0, 0 }, 3), 0.0) << "masked bits do not count";
  const std::vector<Segment> example = { { 0, 12, 5 }, { 12, 3, 6 }, { 15, 40, 1 } };
  const std::vector<Segment> longer = { { 0, 90, 5 }, { 90, 1, 6 }, { 91, 7, 1 } };
  EXPECT_EQ(RunDtw(example, longer, 7), 0.0);
}

TEST(RunDtwTest, CostGrowsWithTheFramesThatDisagree)
{
  EXPECT_DOUBLE_EQ(HammingDtw({ 0, 0 }, { 3, 3 }, 3), 1.0);
  EXPECT_DOUBLE_EQ(HammingDtw({ 0, 0 }, { 1, 1 }, 3), 0.5);
  const std::vector<Segment> example = { { 0, 10, 0 }, { 10, 10, 1 } };
  double previous = -1;
  for (int wrong : { 0, 1, 3, 6, 10 })
  {
    // The second run of the hit is `wrong` frames of a code two bits off, then the right one.
    std::vector<Segment> hit = { { 0, 10, 0 } };
    AppendRun(hit, { 10, wrong, 2 }, 3); // nothing for 0 frames
    AppendRun(hit, { 10 + wrong, 10 - wrong, 1 }, 3);
    const double cost = RunDtw(example, hit, 3);
    EXPECT_GT(cost, previous) << wrong << " frames off";
    EXPECT_LE(cost, 1.0);
    previous = cost;
  }
  EXPECT_EQ(RunDtw({}, {}, 3), 0.0);
  EXPECT_EQ(RunDtw(example, {}, 3), 1.0);
}

TEST(RunDtwTest, RecordingsOfDaysCompareAtACoarserTimeScale)
{
  // 2.4 * 10^9 frames in all: counted in units of 3 frames, which divide every run here.
  const std::vector<Segment> a = { { 0, 1200000000, 0 } };
  const std::vector<Segment> b = { { 0, 300000000, 0 }, { 300000000, 900000000, 1 } };
  const std::vector<Segment> small = { { 0, 4, 0 } };
  const std::vector<Segment> smallB = { { 0, 1, 0 }, { 1, 3, 1 } };
  const double cost = RunDtw(a, b, 1);
  EXPECT_GT(cost, 0.0);
  EXPECT_LT(cost, 1.0);
  EXPECT_DOUBLE_EQ(cost, RunDtw(small, smallB, 1));
}

TEST(RunDtwTest, AppendRunKeepsRunsMaximalOnTheMask)
{
  std::vector<Segment> runs;
  AppendRun(runs, { 0, 4, 0b101 }, 0b001);
  AppendRun(runs, { 4, 2, 0b111 }, 0b001); // the same on the mask: merged
  AppendRun(runs, { 6, 3, 0b110 }, 0b001);
  ASSERT_EQ(runs.size(), 2u);
  EXPECT_EQ(runs[0].StartFrame, 0);
  EXPECT_EQ(runs[0].Length, 6);
  EXPECT_EQ(runs[0].Code, 1u);
  EXPECT_EQ(runs[1].StartFrame, 6);
  EXPECT_EQ(runs[1].Length, 3);
  EXPECT_EQ(runs[1].Code, 0u);
}

TEST(RunDtwTest, SpanRunsAreTheIndexedSegmentsCutToTheSpan)
{
  const MotionDatabase db = test::IndexOf({ "hdm05/squat1Reps/HDM_bd_squat1Reps_001_120.amc" });
  ASSERT_EQ(db.Documents.size(), 1u);
  const Motion motion = test::LoadFile(db.Documents[0].Path);
  std::vector<std::vector<Segment>> segmentations;
  Diagnostics diagnostics;
  ASSERT_TRUE(db.Segment(motion, segmentations, diagnostics)) << diagnostics.Report();
  const int last = motion.FrameCount - 1;
  for (std::size_t g = 0; g < db.Groups.size(); ++g)
  {
    const std::uint64_t all = (std::uint64_t(1) << db.Groups[g].Selection.Features.size()) - 1;
    std::vector<Segment> runs;
    db.SpanRuns(g, 0, 0, last, all, runs);
    const std::vector<Segment>& segments = segmentations[g];
    ASSERT_EQ(runs.size(), segments.size()) << db.Groups[g].Name;
    for (std::size_t s = 0; s < runs.size(); ++s)
    {
      EXPECT_EQ(runs[s].StartFrame, segments[s].StartFrame);
      EXPECT_EQ(runs[s].Length, segments[s].Length);
      EXPECT_EQ(runs[s].Code, segments[s].Code);
    }

    // A span inside, on one feature: maximal runs covering exactly its frames, with the codes
    // the segmentation has there.
    const int first = segments.size() > 2 ? segments[1].StartFrame + 1 : 0;
    const int end = segments.size() > 2 ? segments[segments.size() - 2].StartFrame : last;
    runs.clear();
    db.SpanRuns(g, 0, first, end, 1, runs);
    ASSERT_FALSE(runs.empty());
    EXPECT_EQ(runs.front().StartFrame, first);
    EXPECT_EQ(runs.back().EndFrame(), end);
    for (std::size_t r = 0; r < runs.size(); ++r)
    {
      if (r > 0)
      {
        EXPECT_EQ(runs[r].StartFrame, runs[r - 1].EndFrame() + 1);
        EXPECT_NE(runs[r].Code, runs[r - 1].Code) << "maximal runs";
      }
      for (const Segment& segment : segments)
      {
        if (segment.StartFrame <= runs[r].StartFrame && runs[r].StartFrame <= segment.EndFrame())
        {
          EXPECT_EQ(runs[r].Code, segment.Code & 1);
        }
      }
    }
  }
}
}
