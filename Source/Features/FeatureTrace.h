// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file FeatureTrace.h
 * @brief How decisively each feature holds, sampled at a low fixed rate: the continuous side of
 * a relational feature, for ranking hits and for motion templates (Müller and Röder, SCA 2006,
 * who compare feature matrices at 10 Hz).
 *
 * A bit only says on or off; two motions can share every bit and still differ in how far a knee
 * bends or how fast a foot moves (a sneak and a walk). A trace keeps the margin: the feature's
 * scalar minus its on-threshold, in the body unit of the threshold (degrees / 30 for angles),
 * passed through a logistic, so 0.5 is at the threshold, about 0.88 one unit beyond it and 0.12
 * one unit short. Values are averaged over each 0.1 s column and stored as bytes (0-255).
 */
#ifndef mocap_FeatureTrace_h
#define mocap_FeatureTrace_h

#include "Features/BodyMeasures.h"
#include "Features/FeatureTable.h"

#include <cstdint>
#include <vector>

namespace mocap
{

/// Columns per second of every trace.
constexpr double TraceRate = 10.0;

struct FeatureTrace
{
  int Features = 0;
  int Columns = 0;
  /// Bytes per column: Features rounded up to a multiple of 16, the padding 0, so that a column
  /// compares in whole vector registers (TraceDtw.h).
  int Stride = 0;
  /// Columns x Stride bytes, column-major: 0 far below the threshold, 255 far beyond it.
  std::vector<std::uint8_t> Values;
  /// Instead of Values, the same bytes where they lie in a memory-mapped index file
  /// (IndexStorage.h), which outlives the trace; null for a trace in memory.
  const std::uint8_t* Viewed = nullptr;

  /// An all-zero trace of this shape.
  static FeatureTrace Zero(int features, int columns);
  static int StrideOf(int features) { return (features + 15) / 16 * 16; }
  /// The Columns x Stride bytes, wherever they are.
  const std::uint8_t* Data() const { return this->Viewed ? this->Viewed : this->Values.data(); }
  /// The trace with its bytes in memory (a copy of a viewed one).
  FeatureTrace Owned() const;
  const std::uint8_t* Column(int column) const
  {
    return this->Data() + static_cast<std::size_t>(column) * this->Stride;
  }
  std::uint8_t* Column(int column)
  {
    return this->Values.data() + static_cast<std::size_t>(column) * this->Stride;
  }
};

/// The trace at a `factor` times coarser rate: each column the mean of `factor` columns.
FeatureTrace CoarserTrace(const FeatureTrace& trace, int factor);
/// The rounded mean of columns [first, end) of column-major bytes into `mean` (stride bytes).
void MeanOfColumns(const std::uint8_t* bytes, int first, int end, int stride, std::uint8_t* mean);

/// Trace columns one block of a trace's envelopes covers (TraceEnvelopes).
constexpr int EnvelopeColumns = 16;
/// Blocks of EnvelopeColumns columns of a trace of `columns` columns, the last maybe partial.
inline int EnvelopeBlocks(int columns)
{
  return (columns + EnvelopeColumns - 1) / EnvelopeColumns;
}
/// Per block of EnvelopeColumns columns of `trace`, the least and the greatest value of each
/// byte: a trace of 2 x EnvelopeBlocks columns, each block's least then its greatest. What a
/// query bounds a hit's ranking cost with before it reads the trace (HitRanking.h); an index
/// stores them beside the traces.
FeatureTrace TraceEnvelopes(const FeatureTrace& trace);
/// Widens [low, high] byte by byte (`stride` bytes, a multiple of 16) to hold [lows, highs]: a
/// column (lows = highs) or an envelope.
void WidenEnvelope(const std::uint8_t* lows, const std::uint8_t* highs, int stride,
  std::uint8_t* low, std::uint8_t* high);

/// The trace column holding a frame of a recording at `frameRate`.
int TraceColumn(int frame, double frameRate);
/// TraceColumn of each frame, at most `columns` - 1: computed once for all the features of a
/// trace (AddToTrace).
std::vector<int> TraceColumnOfFrames(int frames, double frameRate, int columns);
/// Columns of a recording of `frames` frames at `frameRate`.
int TraceColumns(int frames, double frameRate);

/// Adds one feature's per-frame scalars to `trace` as feature `index` (Features and Columns set).
/// `columnOfFrame` is TraceColumnOfFrames of the recording.
void AddToTrace(const FeatureDefinition& feature, const Rule& rule,
  const std::vector<double>& scalar, const BodyMeasures& measures,
  const std::vector<int>& columnOfFrame, int index, FeatureTrace& trace);

} // namespace mocap

#endif
