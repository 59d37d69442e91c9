// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file NamePattern.h
 * @brief File-name patterns such as `HDM_<subject>_<label>_<take>_<rate>`: literal text with
 * `<name>` placeholders, matched in time linear in the name and the pattern (no backtracking,
 * so no pattern or name can make a match slow or deep).
 */
#ifndef mocap_NamePattern_h
#define mocap_NamePattern_h

#include "Core/Diagnostics.h"

#include <string>
#include <vector>

namespace mocap
{

class NamePattern
{
public:
  /// Parses `pattern`; `source` names it in messages (e.g. "label-pattern", the key). Placeholders
  /// are
  /// `<name>` (a name holds no '<' or '>'); two placeholders must be separated by literal text,
  /// which is what makes the match unambiguous and linear.
  bool Parse(const std::string& pattern, const std::string& source, Diagnostics& diagnostics);

  /// Matches the whole of `text`. Each placeholder takes one or more characters: the shortest
  /// that lets the literal after it be found (its first occurrence), the last one everything up
  /// to the final literal. These are the captures of the regular expression with `(.+?)` per
  /// placeholder, found without backtracking. `captures` gets one string per placeholder.
  bool Match(const std::string& text, std::vector<std::string>& captures) const;

  /// The placeholder's position among the placeholders, or -1 when the pattern has none so named.
  int PlaceholderIndex(const std::string& name) const;
  std::size_t PlaceholderCount() const { return this->Names.size(); }

private:
  /// Literals[0] before the first placeholder, Literals[i] after placeholder i - 1; the inner
  /// ones are never empty.
  std::vector<std::string> Literals;
  /// Knuth-Morris-Pratt failure tables of the inner literals, so each is found in linear time.
  std::vector<std::vector<std::size_t>> Failures;
  std::vector<std::string> Names;
};

} // namespace mocap

#endif
