// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file AdaptiveSegmenter.h
 * @brief Adaptive temporal segmentation: F-segments are the maximal runs of equal feature-vector
 * codes within one motion; their codes form the F-feature sequence F[D] (seed eq. 1).
 */
#ifndef mocap_AdaptiveSegmenter_h
#define mocap_AdaptiveSegmenter_h

#include <cstdint>
#include <vector>

namespace mocap
{

struct Segment
{
  int StartFrame = 0;
  int Length = 0;
  std::uint64_t Code = 0;

  int EndFrame() const { return this->StartFrame + this->Length - 1; }
};

/// The maximal runs of equal codes, in frame order; adjacent segments always differ in code.
std::vector<Segment> SegmentCodes(const std::vector<std::uint64_t>& codes);

/// F[D]: the code of each segment.
std::vector<std::uint64_t> FeatureSequence(const std::vector<Segment>& segments);

} // namespace mocap

#endif
