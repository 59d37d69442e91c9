// SPDX-License-Identifier: BSD-3-Clause
#include "Evaluation/NamePattern.h"

namespace mocap
{
namespace
{
std::vector<std::size_t> FailureTable(const std::string& literal)
{
  std::vector<std::size_t> failure(literal.size(), 0);
  std::size_t matched = 0;
  for (std::size_t i = 1; i < literal.size(); ++i)
  {
    while (matched > 0 && literal[i] != literal[matched])
    {
      matched = failure[matched - 1];
    }
    if (literal[i] == literal[matched])
    {
      ++matched;
    }
    failure[i] = matched;
  }
  return failure;
}

/// The first position >= `from` where `literal` starts in `text`, or npos.
std::size_t FindLiteral(const std::string& text, std::size_t from, const std::string& literal,
  const std::vector<std::size_t>& failure)
{
  std::size_t matched = 0;
  for (std::size_t i = from; i < text.size(); ++i)
  {
    while (matched > 0 && text[i] != literal[matched])
    {
      matched = failure[matched - 1];
    }
    if (text[i] == literal[matched] && ++matched == literal.size())
    {
      return i + 1 - literal.size();
    }
  }
  return std::string::npos;
}

bool EndsWith(const std::string& text, const std::string& suffix)
{
  return text.size() >= suffix.size() &&
    text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
}
}

bool NamePattern::Parse(
  const std::string& pattern, const std::string& source, Diagnostics& diagnostics)
{
  this->Literals.assign(1, std::string());
  this->Names.clear();
  for (std::size_t i = 0; i < pattern.size();)
  {
    if (pattern[i] == '>')
    {
      diagnostics.Expected(source, 0, "'>' only closing a '<name>' placeholder",
        Quote(pattern.substr(i, 40)) + " at character " + std::to_string(i + 1));
      return false;
    }
    if (pattern[i] != '<')
    {
      this->Literals.back() += pattern[i++];
      continue;
    }
    const std::size_t close = pattern.find_first_of("<>", i + 1);
    if (close == std::string::npos || pattern[close] != '>' || close == i + 1)
    {
      diagnostics.Expected(
        source, 0, "'<name>' placeholders closed by '>'", Quote(pattern.substr(i, 40)));
      return false;
    }
    if (!this->Names.empty() && this->Literals.back().empty())
    {
      diagnostics.Expected(source, 0, "literal text between two placeholders",
        Quote(pattern.substr(i - std::min<std::size_t>(i, 20), 40)) + " at character " +
          std::to_string(i + 1));
      return false;
    }
    this->Names.push_back(pattern.substr(i + 1, close - i - 1));
    this->Literals.emplace_back();
    i = close + 1;
  }
  this->Failures.clear();
  for (const std::string& literal : this->Literals)
  {
    this->Failures.push_back(FailureTable(literal));
  }
  return true;
}

bool NamePattern::Match(const std::string& text, std::vector<std::string>& captures) const
{
  captures.clear();
  const std::string& first = this->Literals.front();
  const std::string& last = this->Literals.back();
  if (text.compare(0, first.size(), first) != 0)
  {
    return false;
  }
  if (this->Names.empty())
  {
    return text == first;
  }
  if (!EndsWith(text, last) || text.size() < first.size() + last.size())
  {
    return false;
  }
  // Inner literals are found at their first occurrence after a placeholder of one character:
  // if the rest matches from a later occurrence it matches from the first one too.
  const std::size_t end = text.size() - last.size(); // where the final literal starts
  std::size_t position = first.size();
  for (std::size_t p = 0; p + 1 < this->Names.size(); ++p)
  {
    const std::string& literal = this->Literals[p + 1];
    const std::size_t found = FindLiteral(text, position + 1, literal, this->Failures[p + 1]);
    if (found == std::string::npos || found + literal.size() > end)
    {
      captures.clear();
      return false;
    }
    captures.push_back(text.substr(position, found - position));
    position = found + literal.size();
  }
  if (position >= end)
  {
    captures.clear();
    return false;
  }
  captures.push_back(text.substr(position, end - position));
  return true;
}

int NamePattern::PlaceholderIndex(const std::string& name) const
{
  for (std::size_t p = 0; p < this->Names.size(); ++p)
  {
    if (this->Names[p] == name)
    {
      return static_cast<int>(p);
    }
  }
  return -1;
}

} // namespace mocap
