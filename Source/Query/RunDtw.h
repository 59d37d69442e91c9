// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file RunDtw.h
 * @brief The ranking cost of a hit (Retrieval.md, "Ranking"): DTW between the example's and the
 * hit's code sequences on the chosen features, computed on their runs of equal codes (Coarse-DTW,
 * Dupont and Marteau 2016) instead of frame by frame.
 *
 * Feature codes stay constant for many frames, so a hit of a few hundred frames is a dozen runs:
 * the run-level table has about a thousandth of the frame-level cells, and needs no resampling.
 * A step into cell (k, l) pairs run k of one sequence with run l of the other and costs their
 * Hamming distance on the mask times the frames the step covers: the longer of the two runs for
 * the diagonal step, the newly entered run otherwise; of equally cheap paths the longest counts.
 * With one-frame runs this is the frame-level DTW with steps (1,0), (0,1), (1,1).
 */
#ifndef mocap_RunDtw_h
#define mocap_RunDtw_h

#include "Segmentation/Segment.h"

#include <cstdint>
#include <vector>

namespace mocap
{

/// Set bits, without a library call on CPUs compiled for without a popcount instruction.
inline int CountBits(std::uint64_t x)
{
#if defined(__POPCNT__)
  return __builtin_popcountll(x);
#else
  x = x - ((x >> 1) & 0x5555555555555555ull);
  x = (x & 0x3333333333333333ull) + ((x >> 2) & 0x3333333333333333ull);
  x = (x + (x >> 4)) & 0x0f0f0f0f0f0f0f0full;
  return static_cast<int>((x * 0x0101010101010101ull) >> 56);
#endif
}

/// Working memory of RunDtw, reused across calls when ranking many hits.
struct RunDtwBuffers
{
  std::vector<std::uint64_t> Rows, Codes, Lengths;
};

/// DTW cost of two run sequences on the bits of `mask`, divided by the path length in frames and
/// the number of bits: 0 when they agree up to run lengths, at most 1.
double RunDtw(const std::vector<Segment>& a, const std::vector<Segment>& b, std::uint64_t mask,
  RunDtwBuffers& buffers);
double RunDtw(const std::vector<Segment>& a, const std::vector<Segment>& b, std::uint64_t mask);

/// RunDtw of the maximal runs of two per-frame code sequences.
double HammingDtw(
  const std::vector<std::uint64_t>& a, const std::vector<std::uint64_t>& b, std::uint64_t mask);

} // namespace mocap

#endif
