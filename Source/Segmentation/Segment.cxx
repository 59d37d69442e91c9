// SPDX-License-Identifier: BSD-3-Clause
#include "Segmentation/Segment.h"

namespace mocap
{

std::vector<Segment> MaskedRuns(const std::vector<std::uint64_t>& codes, std::uint64_t mask)
{
  std::vector<Segment> runs;
  for (std::size_t t = 0; t < codes.size(); ++t)
  {
    AppendRun(runs, { static_cast<int>(t), 1, codes[t] }, mask);
  }
  return runs;
}

std::vector<Segment> SegmentCodes(const std::vector<std::uint64_t>& codes)
{
  return MaskedRuns(codes, ~std::uint64_t(0));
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
