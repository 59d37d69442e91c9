// SPDX-License-Identifier: BSD-3-Clause
#include "Segmentation/AdaptiveSegmenter.h"

namespace mocap
{

std::vector<Segment> SegmentCodes(const std::vector<std::uint64_t>& codes)
{
  std::vector<Segment> segments;
  for (std::size_t t = 0; t < codes.size(); ++t)
  {
    if (segments.empty() || segments.back().Code != codes[t])
    {
      segments.push_back({ static_cast<int>(t), 0, codes[t] });
    }
    ++segments.back().Length;
  }
  return segments;
}

std::vector<std::uint64_t> FeatureSequence(const std::vector<Segment>& segments)
{
  std::vector<std::uint64_t> sequence;
  sequence.reserve(segments.size());
  for (const Segment& segment : segments)
  {
    sequence.push_back(segment.Code);
  }
  return sequence;
}

} // namespace mocap
