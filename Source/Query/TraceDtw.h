// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file TraceDtw.h
 * @brief DTW between two stretches of feature traces (FeatureTrace.h): the cost of two columns
 * is the mean absolute difference of their features' values (0 to 1) over the cells of the
 * first that are reliable (all of an example's; a motion template's unmasked ones), optionally
 * weighted per feature; steps (1,0), (0,1), (1,1); the cost of the cheapest path divided by its
 * length in steps, within a band around the diagonal (TraceDtwBand).
 *
 * Columns are compared 16 bytes at a time (a sum of absolute byte differences, one SSE2
 * instruction on x86-64), and each database column once per query however many candidate hits
 * cover it (TraceColumnCosts): ranking thousands of overlapping candidates costs milliseconds.
 */
#ifndef mocap_TraceDtw_h
#define mocap_TraceDtw_h

#include <cstdint>
#include <utility>
#include <vector>

namespace mocap
{

/// A stretch of columns of a trace: Columns x Stride bytes, column-major, values 0-255 in the
/// first Features bytes of each column and 0 after them.
struct TraceSpan
{
  const std::uint8_t* Bytes = nullptr;
  /// Optional, beside Bytes: 255 for a reliable cell, 0 for a masked one (and the padding).
  const std::uint8_t* Mask = nullptr;
  int Columns = 0;
  int Stride = 0; ///< a multiple of 16
  int Features = 0;
};

/// How much each feature counts: Stride entries, 256 for 1 (at most 256), 0 for the padding.
using TraceWeights = std::vector<std::uint16_t>;

/// Scales every column of `bytes` (columns x stride) by the weights: v * w / 256. `out` may be
/// `bytes`.
void WeighColumns(const std::uint8_t* bytes, int columns, int stride, const TraceWeights& weights,
  std::uint8_t* out);

/// The cost of two columns that differ in every reliable cell by all they can: costs are fixed
/// point, so that the DTW adds and compares integers.
constexpr std::uint32_t TraceCostOne = 1u << 20;

/// The costs of an example's columns against the columns of one document's trace, each
/// document column computed when first asked for.
class TraceColumnCosts
{
public:
  /// `example` (and its mask) must outlive this; with weights, it must be weighed already.
  TraceColumnCosts(const TraceSpan& example, TraceWeights weights);
  /// Forgets the costs of the document before. `document` spans the whole trace; with `factor`
  /// above 1 it is compared `factor` times coarser (each column the mean of `factor`, as
  /// CoarserTrace), the coarse columns made as they are asked for.
  void SetDocument(const TraceSpan& document, int factor = 1);
  /// Columns of the document at the compared rate.
  int DocumentColumns() const { return static_cast<int>(this->Done.size()); }
  /// The example's Columns costs against column `column` of the document, 0 to TraceCostOne.
  const std::uint32_t* Column(int column)
  {
    return this->Column(column, 0, this->Example.Columns - 1);
  }
  /// The same, where only the costs of example columns `low` to `high` are read: a DTW band
  /// needs a part of each column, and the rest is computed only when another hit asks for it.
  const std::uint32_t* Column(int column, int low, int high);
  int ExampleColumns() const { return this->Example.Columns; }
  /// A lower bound of TraceDtw over `columns` document columns whose values (as compared:
  /// coarsened, weighed) lie between `low` and `high` (Stride bytes each; EnvelopeOfBlocks): every
  /// example column meets one of them at least its distance from that envelope, every further
  /// step costs at least the least of those, and a path is at most Columns + columns - 1 steps.
  /// Never above TraceDtw's cost, in the same fixed point (TraceDtwTest).
  double LowerBound(const std::uint8_t* low, const std::uint8_t* high, int columns) const;

  /// The costs of every column of an unmasked example (`columns` of them, each of the kernel's
  /// stride) against one document column: distances times their fixed-point scales. SSE2 or AVX2
  /// (TraceDtw.cxx), the hot loop of ranking.
  using DistanceKernel = void (*)(const std::uint8_t* example, int columns,
    const std::uint8_t* column, const std::uint64_t* scales, std::uint32_t* costs);

private:
  TraceSpan Example;
  TraceWeights Weights;
  // Per example column: TraceCostOne / (255 x its reliable weight), in fixed point.
  std::vector<std::uint64_t> Scales;
  TraceSpan Document;
  int Factor = 1;
  DistanceKernel Kernel = nullptr;  // by stride and processor; null for the generic loop
  std::vector<std::uint32_t> Costs; // document columns x example columns
  // Per document column: the example columns whose costs are computed, [From, To) (none when
  // equal), and its bytes as compared (coarsened, weighed), made on the first request.
  struct Computed
  {
    int From = 0;
    int To = 0;
  };
  std::vector<Computed> Done;
  std::vector<std::uint8_t> Prepared; // document columns x stride, where Done is not empty
  // The costs of example columns [from, to) against a document column's prepared bytes.
  void Compute(int column, const std::uint8_t* bytes, int from, int to);
};

/// Paths stay within this fraction of the longer sequence of the diagonal (a Sakoe-Chiba band,
/// at least 2 columns): a hit may not spend a third of its length on one moment of the example.
/// 0.3 raised the distractor protocol's class-mean AP a little over no band (Retrieval.md).
constexpr double TraceDtwBand = 0.3;

/// Working memory of TraceDtw, reused across calls.
struct TraceDtwBuffers
{
  std::vector<std::int64_t> Previous, Current;
};

/// DTW cost, 0 (alike) to 1, of the example against columns [first, last] of the document.
double TraceDtw(TraceColumnCosts& costs, int first, int last, TraceDtwBuffers& buffers);

/// The least and the greatest value of each byte over the columns of blocks [firstBlock,
/// lastBlock], from their stored envelopes (TraceEnvelopes: each block's least, then its greatest
/// column), then weighed as TraceColumnCosts compares columns (`weights` empty: as they are): an
/// envelope for TraceColumnCosts::LowerBound of the coarse columns that cover them too (a mean
/// lies between).
void EnvelopeOfBlocks(const TraceSpan& envelopes, int firstBlock, int lastBlock,
  const TraceWeights& weights, std::uint8_t* low, std::uint8_t* high);

/// DTW cost of a against b, 0 (alike) to 1. Strides must agree; empty spans cost 1. With
/// `weights` (not empty), `a` must be weighed already (WeighColumns); `b` is weighed here.
double TraceDtw(const TraceSpan& a, const TraceSpan& b, const TraceWeights& weights = {});

/// The cheapest warping path of TraceDtw: (column of a, column of b) pairs from (0, 0) to both
/// ends, for aligning examples; empty for empty spans.
std::vector<std::pair<int, int>> TracePath(const TraceSpan& a, const TraceSpan& b);

} // namespace mocap

#endif
