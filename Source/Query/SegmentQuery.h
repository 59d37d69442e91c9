// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file SegmentQuery.h
 * @brief A query as a sequence of fuzzy sets over one index's feature vectors (the paper, §3.3),
 * and the segment hits it finds.
 */
#ifndef mocap_SegmentQuery_h
#define mocap_SegmentQuery_h

#include <cstdint>
#include <vector>

namespace mocap
{

/// V = { v : v & Mask == Code & Mask }: the codes that agree with Code on the fixed (unmasked)
/// features. A full Mask is a single feature vector; masking f features gives |V| = 2^f.
struct FuzzySet
{
  std::uint32_t Mask = 0;
  std::uint32_t Code = 0;

  bool Contains(std::uint32_t code) const
  {
    return (code & this->Mask) == (this->Code & this->Mask);
  }
  bool Intersects(const FuzzySet& other) const
  {
    const std::uint32_t common = this->Mask & other.Mask;
    return (this->Code & common) == (other.Code & common);
  }
};

struct QueryPosition
{
  FuzzySet Set;
  /// Whether an m-mismatch search may let this position disagree completely.
  bool Mismatchable = true;
};

/// (V_0, ..., V_N), adjacent sets disjoint.
struct SegmentQuery
{
  std::vector<QueryPosition> Positions;
};

/// A hit: segments [FirstSegment, LastSegment] of one document, global segment numbers.
struct SegmentHit
{
  std::uint32_t Document = 0;
  std::uint32_t FirstSegment = 0;
  std::uint32_t LastSegment = 0;
  int Mismatches = 0;

  bool operator==(const SegmentHit& other) const
  {
    return this->Document == other.Document && this->FirstSegment == other.FirstSegment &&
      this->LastSegment == other.LastSegment && this->Mismatches == other.Mismatches;
  }
  bool operator<(const SegmentHit& other) const
  {
    return this->FirstSegment != other.FirstSegment ? this->FirstSegment < other.FirstSegment
                                                    : this->LastSegment < other.LastSegment;
  }
};

/// A query from per-frame codes: the run-length encoding of the codes restricted to `mask`
/// (masking before the RLE is the paper's coarsening of adjacent intersecting fuzzy sets).
SegmentQuery MakeSegmentQuery(const std::vector<std::uint64_t>& frameCodes, std::uint32_t mask);

} // namespace mocap

#endif
