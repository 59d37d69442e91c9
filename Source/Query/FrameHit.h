// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file FrameHit.h
 * @brief A hit of a query: a stretch of frames of one indexed document, its ranking cost and how
 * likely it is relevant.
 */
#ifndef mocap_FrameHit_h
#define mocap_FrameHit_h

#include <cstdint>

namespace mocap
{

struct FrameHit
{
  std::uint32_t Document = 0;
  int StartFrame = 0;
  int EndFrame = 0; ///< inclusive
  int Segments = 0; ///< database segments spanned, summed over groups
  int Mismatches = 0;
  /// Ranking cost on what QueryOptions::Ranking (QueryByExample.h) names, 0 for alike: on traces
  /// (TraceDtw.h) the weighted mean absolute difference of the features' values along the warping
  /// path, on codes (RunDtw.h) the mean fraction of features that disagree; plus the length
  /// penalty.
  double Score = 0;
  /// Found by the mirrored example (QueryOptions::Mirror): the motion with left and right
  /// swapped.
  bool Mirrored = false;
  /// How likely the hit is relevant, 0 to 1: Score calibrated against the query's other
  /// candidates (ScoreCalibration.h). QueryOptions::MinimumRelevance cuts on it.
  double Relevance = 0;
};

} // namespace mocap

#endif
