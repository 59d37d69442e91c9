// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file Suggestions.h
 * @brief "Did you mean ...?" for mistyped names: commands, options, features, groups.
 */
#ifndef mocap_Suggestions_h
#define mocap_Suggestions_h

#include <string>
#include <string_view>
#include <vector>

namespace mocap
{

/// Edits (insertions, deletions, substitutions, swaps of neighbours) from `a` to `b`, ignoring
/// letter case.
std::size_t EditDistance(std::string_view a, std::string_view b);

/// The candidate nearest to `word` when it is near enough to be a typo (at most a third of the
/// word's letters edited, and at least one), else "".
std::string NearestName(std::string_view word, const std::vector<std::string>& candidates);

/// " (did you mean 'NAME'?)" for the nearest candidate, or "".
std::string DidYouMean(std::string_view word, const std::vector<std::string>& candidates);

} // namespace mocap

#endif
