// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file Segment.h
 * @brief Adaptive temporal segmentation: F-segments are the maximal runs of equal feature-vector
 * codes within one motion; their codes form the F-feature sequence F[D] (the paper, eq. 1).
 */
#ifndef mocap_Segment_h
#define mocap_Segment_h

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

/// Appends the frames of `segment`, which follow the last run's, with its code on the bits of
/// `mask`, lengthening the last run when that code is the same: the runs stay maximal. Empty
/// segments add nothing.
inline void AppendRun(std::vector<Segment>& runs, const Segment& segment, std::uint64_t mask)
{
  const std::uint64_t code = segment.Code & mask;
  if (segment.Length <= 0)
  {
    return;
  }
  if (!runs.empty() && runs.back().Code == code)
  {
    runs.back().Length += segment.Length;
    return;
  }
  runs.push_back({ segment.StartFrame, segment.Length, code });
}

/// Maximal runs of `codes` on the bits of `mask`.
std::vector<Segment> MaskedRuns(const std::vector<std::uint64_t>& codes, std::uint64_t mask);

/// The maximal runs of equal codes, in frame order; adjacent segments always differ in code
/// (MaskedRuns on every bit).
std::vector<Segment> SegmentCodes(const std::vector<std::uint64_t>& codes);

/// F[D]: the code of each segment.
std::vector<std::uint64_t> FeatureSequence(const std::vector<Segment>& segments);

} // namespace mocap

#endif
