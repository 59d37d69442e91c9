// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file ScoreCalibration.h
 * @brief A hit's ranking cost turned into a score a user can threshold: the probability that
 * the hit is relevant, from its cost and how it compares with the query's other candidates.
 *
 * A raw cost says little on its own: an example of many switching features costs more against
 * its own class than a quiet one against walks. Relative to what stretches of the database of
 * the example's duration cost (the background: stretches spread evenly over all recordings,
 * whatever the search found) it says more: a true hit costs a fraction of the median stretch,
 * and less than the nearest misses (the mean of the cheapest eighth). The logistic model below
 * was fitted by maximum likelihood on the judged hits of two protocols on the shared data, the
 * distractor protocol and HDM05 leave-one-out, weighed alike (Retrieval.md, "Calibrated
 * scores"): a database where the example's class is rare and one where it is common.
 */
#ifndef mocap_ScoreCalibration_h
#define mocap_ScoreCalibration_h

#include <vector>

namespace mocap
{
struct FrameHit;

/// What stretches of the database of the example's duration cost, whatever the search found.
struct BackgroundCost
{
  double Median = 0;  ///< the median stretch
  double Nearest = 0; ///< the mean of the cheapest eighth: the nearest misses, about
};

/// The probability that a hit of cost `score` is relevant against that background.
double HitRelevance(double score, const BackgroundCost& background);

/// Sets every hit's Relevance from its Score and the background.
void CalibrateHits(std::vector<FrameHit>& hits, const BackgroundCost& background);

} // namespace mocap

#endif
