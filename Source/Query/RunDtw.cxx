// SPDX-License-Identifier: BSD-3-Clause
#include "Query/RunDtw.h"

#include <algorithm>
#include <limits>

namespace mocap
{

void AppendRun(std::vector<Segment>& runs, const Segment& segment, std::uint64_t mask)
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

std::vector<Segment> MaskedRuns(const std::vector<std::uint64_t>& codes, std::uint64_t mask)
{
  std::vector<Segment> runs;
  for (std::size_t t = 0; t < codes.size(); ++t)
  {
    AppendRun(runs, { static_cast<int>(t), 1, codes[t] }, mask);
  }
  return runs;
}

double RunDtw(const std::vector<Segment>& a, const std::vector<Segment>& b, std::uint64_t mask)
{
  const std::size_t n = a.size(), m = b.size();
  const int bits = CountBits(mask);
  if (n == 0 || m == 0 || bits == 0)
  {
    return n == m ? 0.0 : 1.0;
  }
  // Costs are whole numbers (bits times frames), so the table is exact and ties are real ties.
  // Ranking calls this for every candidate hit: the table is reused and walked by row pointers.
  struct Cell
  {
    std::int64_t Cost;
    std::int64_t Frames; // path length
  };
  constexpr std::int64_t unreachable = std::numeric_limits<std::int64_t>::max() / 4;
  thread_local std::vector<Cell> table;
  table.assign((n + 1) * (m + 1), { unreachable, 0 });
  table[0] = { 0, 0 };
  for (std::size_t k = 1; k <= n; ++k)
  {
    const Cell* up = table.data() + (k - 1) * (m + 1);
    Cell* row = table.data() + k * (m + 1);
    const std::uint64_t code = a[k - 1].Code & mask;
    const std::int64_t rowFrames = a[k - 1].Length;
    for (std::size_t l = 1; l <= m; ++l)
    {
      const std::int64_t distance = CountBits((code ^ b[l - 1].Code) & mask);
      const std::int64_t columnFrames = b[l - 1].Length;
      // Diagonal first, then up, then left: the first of equal costs wins.
      const std::int64_t diagonalFrames = std::max(rowFrames, columnFrames);
      Cell best = { up[l - 1].Cost + distance * diagonalFrames, up[l - 1].Frames + diagonalFrames };
      const std::int64_t fromUp = up[l].Cost + distance * rowFrames;
      if (fromUp < best.Cost)
      {
        best = { fromUp, up[l].Frames + rowFrames };
      }
      const std::int64_t fromLeft = row[l - 1].Cost + distance * columnFrames;
      if (fromLeft < best.Cost)
      {
        best = { fromLeft, row[l - 1].Frames + columnFrames };
      }
      row[l] = best;
    }
  }
  const Cell& end = table[n * (m + 1) + m];
  return static_cast<double>(end.Cost) / (static_cast<double>(end.Frames) * bits);
}

double HammingDtw(
  const std::vector<std::uint64_t>& a, const std::vector<std::uint64_t>& b, std::uint64_t mask)
{
  return RunDtw(MaskedRuns(a, mask), MaskedRuns(b, mask), mask);
}

} // namespace mocap
