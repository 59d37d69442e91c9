// SPDX-License-Identifier: BSD-3-Clause
#include "Evaluation/RetrievalScores.h"

#include <algorithm>
#include <set>

namespace mocap
{

RetrievalScores RetrievalScores::FromRanking(const std::vector<int>& clipOfHit, int relevant)
{
  RetrievalScores scores;
  scores.Returned = static_cast<int>(clipOfHit.size());
  scores.Relevant = relevant;
  std::set<int> found;
  double precisionSum = 0;
  for (std::size_t rank = 0; rank < clipOfHit.size(); ++rank)
  {
    if (clipOfHit[rank] >= 0 && found.insert(clipOfHit[rank]).second)
    {
      precisionSum += static_cast<double>(found.size()) / static_cast<double>(rank + 1);
    }
    const double precision = static_cast<double>(found.size()) / static_cast<double>(rank + 1);
    const double recall = relevant ? static_cast<double>(found.size()) / relevant : 0.0;
    for (std::size_t level = 0; level < scores.InterpolatedPrecision.size(); ++level)
    {
      // A small tolerance so that recall 3/10 reaches the level 0.3.
      if (relevant && recall + 1e-9 >= level / 10.0)
      {
        double& point = scores.InterpolatedPrecision[level];
        point = std::max(point, precision);
      }
    }
  }
  scores.RelevantReturned = static_cast<int>(found.size());
  scores.Precision = scores.Returned ? double(scores.RelevantReturned) / scores.Returned : 0.0;
  scores.Recall = relevant ? double(scores.RelevantReturned) / relevant : 0.0;
  const double sum = scores.Precision + scores.Recall;
  scores.F1 = sum > 0 ? 2 * scores.Precision * scores.Recall / sum : 0.0;
  scores.AveragePrecision = relevant ? precisionSum / relevant : 0.0;
  return scores;
}

RetrievalScores RetrievalScores::Mean(const std::vector<RetrievalScores>& scores)
{
  RetrievalScores mean;
  if (scores.empty())
  {
    return mean;
  }
  for (const RetrievalScores& s : scores)
  {
    mean.Returned += s.Returned;
    mean.RelevantReturned += s.RelevantReturned;
    mean.Relevant += s.Relevant;
    mean.Precision += s.Precision;
    mean.Recall += s.Recall;
    mean.F1 += s.F1;
    mean.AveragePrecision += s.AveragePrecision;
    mean.Milliseconds += s.Milliseconds;
    for (std::size_t level = 0; level < s.InterpolatedPrecision.size(); ++level)
    {
      mean.InterpolatedPrecision[level] += s.InterpolatedPrecision[level];
    }
  }
  const double n = static_cast<double>(scores.size());
  mean.Precision /= n;
  mean.Recall /= n;
  mean.F1 /= n;
  mean.AveragePrecision /= n;
  mean.Milliseconds /= n;
  for (double& point : mean.InterpolatedPrecision)
  {
    point /= n;
  }
  return mean;
}

bool OverlapsByHalf(int first, int last, int otherFirst, int otherLast)
{
  const int overlap = std::min(last, otherLast) - std::max(first, otherFirst) + 1;
  const int shorter = std::min(last - first + 1, otherLast - otherFirst + 1);
  return overlap > 0 && 2 * overlap >= shorter;
}

} // namespace mocap
