// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file PoseDtw.h
 * @brief The numerical retrieval baseline: subsequence DTW over normalised joint positions, with
 * the hit extraction of the motion-template retrieval (Retrieval.md, "Methods compared").
 *
 * A pose is the 23 canonical role joints other than the root, relative to the root, turned about
 * the vertical (Y) axis so the hips face +Z, divided by the body length (BodyMeasures): skeletons
 * of every convention and size compare. The cost of two poses is their mean joint distance, in
 * body lengths. Subsequence DTW takes steps (1,1), (1,2), (2,1) weighted 1, 1, 2; a hit may start
 * anywhere in a document, and its cost is the path cost divided by the query length.
 */
#ifndef mocap_PoseDtw_h
#define mocap_PoseDtw_h

#include "Core/Diagnostics.h"
#include "Query/FrameHit.h"

#include <cstdint>
#include <vector>

namespace mocap
{
struct Motion;

/// Normalised poses of a motion's frames, every `Step`-th frame from `First`.
struct PoseSequence
{
  static constexpr int Dimensions = 3 * 23;
  int First = 0;
  int Last = -1; ///< last motion frame covered
  int Step = 1;
  int Samples = 0;
  std::vector<float> Values; ///< Samples x Dimensions

  const float* Pose(int sample) const
  {
    return this->Values.data() + std::size_t(sample) * Dimensions;
  }
  /// The motion frame of a sample.
  int Frame(int sample) const { return this->First + sample * this->Step; }
};

/// Poses of frames [first, last] (last -1: the end) every `step` frames. Fails (naming the roles)
/// when the skeleton lacks a canonical role.
bool MakePoseSequence(const Motion& motion, int first, int last, int step, PoseSequence& poses,
  Diagnostics& diagnostics);

struct PoseDtwOptions
{
  /// Hits cost at most this (mean joint distance along the path, in body lengths).
  double Threshold = 0.08;
  /// Hits kept, best first; 0 keeps all.
  int Top = 0;
  /// Hits at most this many per document (the motion-template retrieval allows 500 over the
  /// database).
  int HitsPerDocument = 20;
};

/// Hits of `query` in each document's poses, best (lowest cost) first; FrameHit::Score is the
/// cost, Document the index into `documents`.
std::vector<FrameHit> SearchPoseDtw(const std::vector<PoseSequence>& documents,
  const PoseSequence& query, const PoseDtwOptions& options);

} // namespace mocap

#endif
