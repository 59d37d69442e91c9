// SPDX-License-Identifier: BSD-3-Clause
#include "Core/Suggestions.h"

#include <algorithm>
#include <cctype>

namespace mocap
{

std::size_t EditDistance(std::string_view a, std::string_view b)
{
  const auto same = [](char x, char y)
  {
    return std::tolower(static_cast<unsigned char>(x)) ==
      std::tolower(static_cast<unsigned char>(y));
  };
  // Optimal string alignment: three rows of the dynamic programme.
  std::vector<std::size_t> before(b.size() + 1), previous(b.size() + 1), current(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j)
  {
    previous[j] = j;
  }
  for (std::size_t i = 1; i <= a.size(); ++i)
  {
    current[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j)
    {
      const std::size_t cost = same(a[i - 1], b[j - 1]) ? 0 : 1;
      current[j] = std::min({ previous[j] + 1, current[j - 1] + 1, previous[j - 1] + cost });
      if (i > 1 && j > 1 && same(a[i - 1], b[j - 2]) && same(a[i - 2], b[j - 1]))
      {
        current[j] = std::min(current[j], before[j - 2] + 1);
      }
    }
    std::swap(before, previous);
    std::swap(previous, current);
  }
  return previous[b.size()];
}

std::string NearestName(std::string_view word, const std::vector<std::string>& candidates)
{
  const std::size_t allowed = std::max<std::size_t>(1, word.size() / 3);
  std::string best;
  std::size_t bestDistance = allowed + 1;
  for (const std::string& candidate : candidates)
  {
    const std::size_t distance = EditDistance(word, candidate);
    if (distance < bestDistance)
    {
      best = candidate;
      bestDistance = distance;
    }
  }
  return best;
}

std::string DidYouMean(std::string_view word, const std::vector<std::string>& candidates)
{
  const std::string nearest = NearestName(word, candidates);
  return nearest.empty() ? std::string() : " (did you mean '" + nearest + "'?)";
}

} // namespace mocap
