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
  // Distinct relevant clips among the first rank + 1 hits.
  std::vector<std::size_t> foundBy(clipOfHit.size());
  for (std::size_t rank = 0; rank < clipOfHit.size(); ++rank)
  {
    if (clipOfHit[rank] >= 0 && found.insert(clipOfHit[rank]).second)
    {
      precisionSum += static_cast<double>(found.size()) / static_cast<double>(rank + 1);
    }
    foundBy[rank] = found.size();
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
  // Ranks past the list's end find nothing more.
  const auto precisionAt = [&foundBy](std::size_t k)
  {
    const std::size_t seen = std::min(k, foundBy.size());
    return seen ? static_cast<double>(foundBy[seen - 1]) / static_cast<double>(k) : 0.0;
  };
  scores.PrecisionAt1 = precisionAt(1);
  scores.PrecisionAt5 = precisionAt(5);
  scores.PrecisionAt10 = precisionAt(10);
  scores.RPrecision = precisionAt(static_cast<std::size_t>(std::max(relevant, 0)));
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
    mean.PrecisionAt1 += s.PrecisionAt1;
    mean.PrecisionAt5 += s.PrecisionAt5;
    mean.PrecisionAt10 += s.PrecisionAt10;
    mean.RPrecision += s.RPrecision;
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
  mean.PrecisionAt1 /= n;
  mean.PrecisionAt5 /= n;
  mean.PrecisionAt10 /= n;
  mean.RPrecision /= n;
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
