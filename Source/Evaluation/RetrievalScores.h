// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file RetrievalScores.h
 * @brief Precision, recall, F1, average precision, precision at 1, 5 and 10 and R-precision of one
 * ranked hit list, and their means.
 *
 * A hit is relevant when it finds a clip of the query's class not found by a better-ranked hit:
 * each relevant clip counts once, and a second hit on a found clip counts as returned but not
 * relevant (Documentation/Retrieval.md, "Protocol").
 */
#ifndef mocap_RetrievalScores_h
#define mocap_RetrievalScores_h

#include <array>
#include <vector>

namespace mocap
{

struct RetrievalScores
{
  int Returned = 0;         ///< hits returned
  int RelevantReturned = 0; ///< distinct relevant clips among them
  int Relevant = 0;         ///< relevant clips in the database (the query's own left out)
  double Precision = 0;     ///< RelevantReturned / Returned; 0 when nothing is returned
  double Recall = 0;        ///< RelevantReturned / Relevant
  double F1 = 0;
  double AveragePrecision = 0; ///< mean over relevant clips of the precision at the rank found
  /// Distinct relevant clips among the first k hits, over k (a list shorter than k counts its
  /// missing ranks as misses): what a user looking at the top of the list sees.
  double PrecisionAt1 = 0;
  double PrecisionAt5 = 0;
  double PrecisionAt10 = 0;
  /// Precision at rank R, R the relevant clips: 1 when the first R hits find them all.
  double RPrecision = 0;
  double Milliseconds = 0; ///< query time
  /// Interpolated precision at recall 0, 0.1, ..., 1: the best precision at any rank whose
  /// recall reaches the level (0 when it never does), the points of a precision/recall curve.
  std::array<double, 11> InterpolatedPrecision{};

  /// Scores a ranked list: `clipOfHit[k]` is the relevant clip the k-th hit finds, or -1.
  static RetrievalScores FromRanking(const std::vector<int>& clipOfHit, int relevant);
  /// The mean of each figure over several queries (counts summed); zeros for none.
  static RetrievalScores Mean(const std::vector<RetrievalScores>& scores);
};

/// True when [first, last] and [otherFirst, otherLast] overlap by at least half of the shorter.
bool OverlapsByHalf(int first, int last, int otherFirst, int otherLast);

} // namespace mocap

#endif
