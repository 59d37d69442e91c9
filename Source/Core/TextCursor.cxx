// SPDX-License-Identifier: BSD-3-Clause
#include "Core/TextCursor.h"

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>

namespace mocap
{
namespace
{
inline bool IsBlank(char c)
{
  return c == ' ' || c == '\t' || c == '\v' || c == '\f';
}

// LF, CRLF and a lone CR (classic Mac OS) each end a line.
inline bool IsLineBreak(char c)
{
  return c == '\n' || c == '\r';
}
}

std::string ToLower(std::string_view word)
{
  std::string lower(word);
  for (char& c : lower)
  {
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  return lower;
}

TextCursor::TextCursor(std::string_view text, std::string_view path, Diagnostics& diagnostics)
  : Text(text)
  , FilePath(path)
  , Sink(diagnostics)
{
  // A UTF-8 byte order mark is not content.
  if (this->Text.substr(0, 3) == "\xEF\xBB\xBF")
  {
    this->Position = 3;
  }
}

bool TextCursor::AtLineEnd()
{
  while (this->Position < this->Text.size() && IsBlank(this->Text[this->Position]))
  {
    ++this->Position;
  }
  return this->Position >= this->Text.size() || IsLineBreak(this->Text[this->Position]);
}

void TextCursor::NextLine()
{
  const std::size_t size = this->Text.size();
  std::size_t at = this->Position;
  while (at < size && !IsLineBreak(this->Text[at]))
  {
    ++at;
  }
  if (at == size)
  {
    this->Position = size;
    return;
  }
  // CRLF is one line break.
  at += this->Text[at] == '\r' && at + 1 < size && this->Text[at + 1] == '\n' ? 2 : 1;
  this->Position = at;
  ++this->CurrentLine;
}

void TextCursor::SkipWhitespace()
{
  while (this->Position < this->Text.size())
  {
    const char c = this->Text[this->Position];
    // A CR counts as a line unless an LF follows it (CRLF counts once, at the LF).
    if (c == '\n' ||
      (c == '\r' &&
        (this->Position + 1 == this->Text.size() || this->Text[this->Position + 1] != '\n')))
    {
      ++this->CurrentLine;
    }
    else if (!IsBlank(c) && c != '\r')
    {
      return;
    }
    ++this->Position;
  }
}

void TextCursor::SkipBlanksAndComments(char commentChar)
{
  for (;;)
  {
    this->SkipWhitespace();
    if (this->AtEnd() || this->Text[this->Position] != commentChar)
    {
      return;
    }
    this->NextLine();
  }
}

std::string_view TextCursor::Word()
{
  if (this->AtLineEnd())
  {
    return {};
  }
  const std::size_t start = this->Position;
  while (this->Position < this->Text.size())
  {
    const char c = this->Text[this->Position];
    if (IsLineBreak(c) || IsBlank(c))
    {
      break;
    }
    ++this->Position;
  }
  return this->Text.substr(start, this->Position - start);
}

std::string_view TextCursor::PeekWord()
{
  const std::size_t position = this->Position;
  const std::string_view word = this->Word();
  this->Position = position;
  return word;
}

std::string_view TextCursor::RestOfLine()
{
  this->AtLineEnd();
  const std::size_t start = this->Position;
  std::size_t end = start;
  while (end < this->Text.size() && !IsLineBreak(this->Text[end]))
  {
    ++end;
  }
  std::size_t last = end;
  while (last > start && IsBlank(this->Text[last - 1]))
  {
    --last;
  }
  this->Position = end;
  this->NextLine();
  return this->Text.substr(start, last - start);
}

bool TextCursor::ParseNumber(std::string_view word, double& value)
{
  const char* first = word.data();
  const char* last = word.data() + word.size();
  if (first != last && *first == '+')
  {
    ++first;
    if (first != last && *first == '-')
    {
      return false;
    }
  }
  if (first == last)
  {
    return false;
  }
  if (TextCursor::ScanExactDecimal(first, last, value) == last)
  {
    return true;
  }
  const auto result = std::from_chars(first, last, value);
  return result.ec == std::errc() && result.ptr == last && std::abs(value) < MaximumMagnitude;
}

std::string TextCursor::QuoteNonNumber(std::string_view word, bool atEndOfFile)
{
  double value = 0;
  const auto result = std::from_chars(word.data(), word.data() + word.size(), value);
  const bool outOfRange = !word.empty() && result.ptr == word.data() + word.size() &&
    (result.ec == std::errc::result_out_of_range || !(std::abs(value) < MaximumMagnitude));
  return Quote(word, atEndOfFile) +
    (outOfRange ? " (numbers must be finite and below 1e15 in magnitude)" : "");
}

bool TextCursor::Number(double& value, std::string_view what)
{
  const std::string_view word = this->Word();
  if (TextCursor::ParseNumber(word, value))
  {
    return true;
  }
  this->Fail(what, TextCursor::QuoteNonNumber(word, this->AtEnd()));
  return false;
}

bool TextCursor::Integer(long& value, std::string_view what)
{
  const std::string_view word = this->Word();
  const auto result = std::from_chars(word.data(), word.data() + word.size(), value);
  if (!word.empty() && result.ec == std::errc() && result.ptr == word.data() + word.size())
  {
    return true;
  }
  this->Fail(what, Quote(word, this->AtEnd()));
  return false;
}

bool TextCursor::Keyword(std::string_view keyword)
{
  const std::string_view word = this->Word();
  if (word == keyword)
  {
    return true;
  }
  this->Fail("'" + std::string(keyword) + "'", Quote(word, this->AtEnd()));
  return false;
}

void TextCursor::Fail(std::string_view what, std::string_view found)
{
  this->Sink.Expected(this->FilePath, this->CurrentLine, what, found);
}

void TextCursor::FailAtWord(std::string_view what)
{
  const std::string_view word = this->PeekWord();
  this->Fail(what, Quote(word, this->AtEnd()));
}

} // namespace mocap
