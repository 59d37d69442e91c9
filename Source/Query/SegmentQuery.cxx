// SPDX-License-Identifier: BSD-3-Clause
#include "Query/SegmentQuery.h"

#include "Segmentation/Segment.h"

namespace mocap
{

SegmentQuery MakeSegmentQuery(const std::vector<std::uint64_t>& frameCodes, std::uint32_t mask)
{
  SegmentQuery query;
  for (const Segment& run : MaskedRuns(frameCodes, mask))
  {
    query.Positions.push_back({ { mask, static_cast<std::uint32_t>(run.Code) }, true });
  }
  return query;
}

} // namespace mocap
