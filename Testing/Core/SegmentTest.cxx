// SPDX-License-Identifier: BSD-3-Clause
#include "Segmentation/Segment.h"

#include <gtest/gtest.h>

namespace mocap
{

TEST(SegmentTest, MaximalRunsOfEqualCodes)
{
  const std::vector<std::uint64_t> codes = { 3, 3, 1, 1, 1, 3, 2, 2 };
  const std::vector<Segment> segments = SegmentCodes(codes);
  ASSERT_EQ(segments.size(), 4u);
  EXPECT_EQ(segments[0].StartFrame, 0);
  EXPECT_EQ(segments[0].Length, 2);
  EXPECT_EQ(segments[1].StartFrame, 2);
  EXPECT_EQ(segments[1].EndFrame(), 4);
  EXPECT_EQ(segments[3].Code, 2u);
  EXPECT_EQ(FeatureSequence(segments), (std::vector<std::uint64_t>{ 3, 1, 3, 2 }));
  EXPECT_TRUE(SegmentCodes({}).empty());
}
}
