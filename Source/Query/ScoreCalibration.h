// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file ScoreCalibration.h
 * @brief A hit's ranking cost turned into a score a user can threshold: the probability that
 * the hit is relevant, from its cost and how it compares with the query's other candidates.
 *
 * A raw cost says little on its own: an example of many switching features costs more against
 * its own class than a quiet one against walks. Relative to what a stretch of the database of
 * the example's duration costs in the median (the background: stretches spread evenly over all
 * recordings, whatever the search found) it says more: a true hit costs a fraction of that. The
 * logistic model below was fitted by maximum likelihood on the judged hits of the distractor
 * protocol on the shared data (Retrieval.md, "Calibrated scores"), so 0.5 means "as likely relevant
 * as not" there.
 */
#ifndef mocap_ScoreCalibration_h
#define mocap_ScoreCalibration_h

#include <vector>

namespace mocap
{
struct FrameHit;

/// The probability that a hit of cost `score` is relevant when a stretch of the database costs
/// `background` in the median.
double HitRelevance(double score, double background);

/// Sets every hit's Relevance from its Score and the background cost.
void CalibrateHits(std::vector<FrameHit>& hits, double background);

} // namespace mocap

#endif
