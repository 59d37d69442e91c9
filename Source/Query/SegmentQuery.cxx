// SPDX-License-Identifier: BSD-3-Clause
#include "Query/SegmentQuery.h"

namespace mocap
{

SegmentQuery MakeSegmentQuery(const std::vector<std::uint64_t>& frameCodes, std::uint32_t mask)
{
  SegmentQuery query;
  for (std::uint64_t frameCode : frameCodes)
  {
    const std::uint32_t masked = static_cast<std::uint32_t>(frameCode) & mask;
    if (query.Positions.empty() || query.Positions.back().Set.Code != masked)
    {
      query.Positions.push_back({ { mask, masked }, true });
    }
  }
  return query;
}

} // namespace mocap
