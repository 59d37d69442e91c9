// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file TextCursor.h
 * @brief Line-aware tokenizer shared by the text readers (ASF, AMC, BVH, role maps).
 *
 * Works on a whole file held in memory. Words are separated by spaces, tabs, VT and FF; LF, CRLF
 * and a lone CR each end a line, so files of any of those line endings, or mixed ones, read alike.
 * Numbers are parsed with std::from_chars: locale-independent and without allocation, which keeps
 * frame rows fast.
 */
#ifndef mocap_TextCursor_h
#define mocap_TextCursor_h

#include "Core/Diagnostics.h"

#include <cstddef>
#include <string>
#include <string_view>

namespace mocap
{

/// ASCII lower case, for keywords that files write in any case.
std::string ToLower(std::string_view word);

class TextCursor
{
public:
  TextCursor(std::string_view text, std::string_view path, Diagnostics& diagnostics);

  bool AtEnd() const { return this->Position >= this->Text.size(); }
  /// 1-based line of the cursor.
  std::size_t Line() const { return this->CurrentLine; }
  std::string_view Path() const { return this->FilePath; }
  /// Byte offset of the cursor in the text.
  std::size_t Offset() const { return this->Position; }

  /// Skips blanks on the current line; true when nothing but blanks remains on it.
  bool AtLineEnd();
  /// Moves to the start of the next line (or the end of the text).
  void NextLine();
  /// Skips blanks and line breaks.
  void SkipWhitespace();
  /// Skips whitespace and lines whose first word starts with `commentChar`.
  void SkipBlankAndCommentLines(char commentChar);

  /// The next word on the current line; empty at the end of the line.
  std::string_view Word();
  /// The next word on the current line without consuming it.
  std::string_view PeekWord();
  /// The remainder of the current line with surrounding blanks trimmed; consumes the line break.
  std::string_view RestOfLine();

  /// Reads one number from the current line; reports "expected <what>, found ..." on failure.
  bool Number(double& value, std::string_view what);
  bool Integer(long& value, std::string_view what);
  /// Reads the next word and reports an error unless it equals `keyword` (case-sensitive).
  bool Keyword(std::string_view keyword);

  /// Reports "expected <what>, found <token>" at the current line.
  void Fail(std::string_view what, std::string_view found);
  /// Reports "expected <what>, found <next word on the line>" at the current line.
  void FailAtWord(std::string_view what);
  Diagnostics& Report() { return this->Sink; }

  /// Parses a whole word as a finite number of magnitude below MaximumMagnitude; false if it is
  /// not one (so "nan", "inf" and "1e999" are refused like any other non-number).
  static bool ParseNumber(std::string_view word, double& value);
  /// Numbers at or beyond this magnitude are refused: no real coordinate, angle or time comes
  /// near it, and forward kinematics of larger values overflows to infinity.
  static constexpr double MaximumMagnitude = 1e15;
  /// How a word ParseNumber refused is quoted in "found ...": a number out of range says so.
  static std::string QuoteNonNumber(std::string_view word, bool atEndOfFile);

  /// Fast path for frame rows: reads the next word of the line as a number. On failure (line end,
  /// or a word that is not a number) the cursor stays at that word and false is returned, so the
  /// caller can report it with Number() or FailAtWord().
  bool NextNumber(double& value)
  {
    const char* const text = this->Text.data();
    const std::size_t size = this->Text.size();
    std::size_t at = this->Position;
    while (at < size && (text[at] == ' ' || text[at] == '\t'))
    {
      ++at;
    }
    std::size_t end = at;
    while (end<size&& static_cast<unsigned char>(text[end])> ' ')
    {
      ++end;
    }
    this->Position = at;
    if (end == at || !TextCursor::ParseNumber(std::string_view(text + at, end - at), value))
    {
      return false;
    }
    this->Position = end;
    return true;
  }

private:
  std::string_view Text;
  std::string_view FilePath;
  Diagnostics& Sink;
  std::size_t Position = 0;
  std::size_t CurrentLine = 1;
};

} // namespace mocap

#endif
