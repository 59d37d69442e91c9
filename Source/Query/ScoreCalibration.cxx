// SPDX-License-Identifier: BSD-3-Clause
#include "Query/ScoreCalibration.h"

#include "Query/QueryByExample.h"

#include <algorithm>
#include <cmath>

namespace mocap
{

double HitRelevance(double score, const BackgroundCost& background)
{
  // Fitted 2026-12-17 by maximum likelihood on the judged hits of the distractor protocol (one
  // example a query, 179,826 hits) and of HDM05 leave-one-out (28,504), weighed alike, ranked
  // with the variation weighting (Retrieval.md, "Calibrated scores"):
  // log odds = a + b ln(score / nearest) + c ln(score / median) + d score.
  constexpr double a = 2.317, b = -1.947, c = -3.694, d = -30.342;
  constexpr double least = 1e-4; // ratios at least this, so that the logarithms are finite
  const auto logRatio = [&](double cost)
  { return cost > 0 ? std::log(std::max(score / cost, least)) : 0.0; };
  return 1.0 /
    (1.0 +
      std::exp(
        -(a + b * logRatio(background.Nearest) + c * logRatio(background.Median) + d * score)));
}

void CalibrateHits(std::vector<FrameHit>& hits, const BackgroundCost& background)
{
  for (FrameHit& hit : hits)
  {
    hit.Relevance = HitRelevance(hit.Score, background);
  }
}

} // namespace mocap
