// SPDX-License-Identifier: BSD-3-Clause
#include "Query/RunDtw.h"

#include <algorithm>
#include <limits>

namespace mocap
{
// With a popcount instruction where the CPU has one: GCC compiles the table loop twice and picks
// at load time (the x86-64 baseline lacks the instruction; the generic bit count costs ten).
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && !defined(__POPCNT__)
#define mocap_PopcountClones __attribute__((target_clones("popcnt", "default")))
#else
#define mocap_PopcountClones
#endif

mocap_PopcountClones double RunDtw(const std::vector<Segment>& a, const std::vector<Segment>& b,
  std::uint64_t mask, RunDtwBuffers& buffers)
{
  const std::size_t n = a.size(), m = b.size();
  const int bits = __builtin_popcountll(mask);
  if (n == 0 || m == 0 || bits == 0)
  {
    return n == m ? 0.0 : 1.0;
  }
  // A cell packs its accumulated cost (bits times frames, a whole number) above the complement
  // of its path length in frames: one unsigned minimum picks the cheapest path and, among equal
  // costs, the longest, whose normalised cost is lowest. Only the last cell is needed: two rows.
  constexpr int lengthBits = 32;
  constexpr std::uint64_t lengthMask = (std::uint64_t(1) << lengthBits) - 1;
  constexpr std::uint64_t unreachable = ~std::uint64_t(0) >> 1;
  // Costs stay below 2^30, so reachable cells stay far below `unreachable` and no sum wraps,
  // while bits times all frames do; beyond (150 hours at 120 Hz for 16 features) run lengths
  // are counted in units of `scale` frames.
  std::vector<std::uint64_t>& columnCodes = buffers.Codes;
  std::vector<std::uint64_t>& columnLengths = buffers.Lengths;
  columnCodes.resize(m);
  columnLengths.resize(m);
  std::uint64_t frames = 0;
  for (std::size_t l = 0; l < m; ++l)
  {
    columnCodes[l] = b[l].Code & mask;
    columnLengths[l] = static_cast<std::uint64_t>(std::max(b[l].Length, 0));
    frames += columnLengths[l];
  }
  for (const Segment& run : a)
  {
    frames += static_cast<std::uint64_t>(std::max(run.Length, 0));
  }
  const std::uint64_t scale = 1 + frames * bits / (std::uint64_t(1) << 30);
  const auto length = [scale](std::uint64_t frames) { return (frames + scale - 1) / scale; };
  if (scale > 1)
  {
    for (std::uint64_t& columnLength : columnLengths)
    {
      columnLength = length(columnLength);
    }
  }
  const auto step = [](std::uint64_t cell, std::uint64_t cost, std::uint64_t frames)
  { return cell + (cost << lengthBits) - frames; };
  std::vector<std::uint64_t>& rows = buffers.Rows;
  rows.assign(2 * (m + 1), unreachable);
  std::uint64_t* up = rows.data();
  std::uint64_t* row = rows.data() + (m + 1);
  up[0] = lengthMask; // cost 0, length 0
  for (std::size_t k = 1; k <= n; ++k)
  {
    const std::uint64_t code = a[k - 1].Code & mask;
    const std::uint64_t rowFrames =
      length(static_cast<std::uint64_t>(std::max(a[k - 1].Length, 0)));
    row[0] = unreachable;
    for (std::size_t l = 1; l <= m; ++l)
    {
      const std::uint64_t distance = __builtin_popcountll(code ^ columnCodes[l - 1]);
      const std::uint64_t columnFrames = columnLengths[l - 1];
      const std::uint64_t diagonalFrames = std::max(rowFrames, columnFrames);
      row[l] = std::min({ step(up[l - 1], distance * diagonalFrames, diagonalFrames),
        step(up[l], distance * rowFrames, rowFrames),
        step(row[l - 1], distance * columnFrames, columnFrames) });
    }
    std::swap(up, row);
  }
  const std::uint64_t end = up[m];
  const double cost = static_cast<double>(end >> lengthBits);
  const double pathFrames = static_cast<double>(lengthMask - (end & lengthMask));
  return pathFrames > 0 ? cost / (pathFrames * bits) : 0.0;
}

double RunDtw(const std::vector<Segment>& a, const std::vector<Segment>& b, std::uint64_t mask)
{
  RunDtwBuffers buffers;
  return RunDtw(a, b, mask, buffers);
}

double HammingDtw(
  const std::vector<std::uint64_t>& a, const std::vector<std::uint64_t>& b, std::uint64_t mask)
{
  return RunDtw(MaskedRuns(a, mask), MaskedRuns(b, mask), mask);
}

} // namespace mocap
