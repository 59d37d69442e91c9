// SPDX-License-Identifier: BSD-3-Clause
#include "Query/ScoreCalibration.h"

#include "Query/QueryEngine.h"

#include <algorithm>
#include <cmath>

namespace mocap
{

double HitRelevance(double score, double background)
{
  // Fitted 2026-12-15 by maximum likelihood on the 179,826 judged hits of the distractor
  // protocol, one example a query (Retrieval.md, "Calibrated scores"):
  // log odds = a + b ln(score / background) + c score.
  constexpr double a = -12.559, b = -16.572, c = 22.912;
  const double relative = background > 0 ? std::max(score / background, 1e-4) : 1.0;
  return 1.0 / (1.0 + std::exp(-(a + b * std::log(relative) + c * score)));
}

void CalibrateHits(std::vector<FrameHit>& hits, double background)
{
  for (FrameHit& hit : hits)
  {
    hit.Relevance = HitRelevance(hit.Score, background);
  }
}

} // namespace mocap
