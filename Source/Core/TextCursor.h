// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file TextCursor.h
 * @brief Line-aware tokenizer shared by the text readers (ASF, AMC, BVH, role maps).
 *
 * Works on a whole file held in memory. Words are separated by spaces, tabs, VT and FF; LF, CRLF
 * and a lone CR each end a line, so files of any of those line endings, or mixed ones, read alike.
 * Numbers are converted in place when the conversion is exact (ScanExactDecimal, bit for bit what
 * std::from_chars gives) and by std::from_chars otherwise: locale-independent and without
 * allocation, which keeps frame rows fast.
 */
#ifndef mocap_TextCursor_h
#define mocap_TextCursor_h

#include "Core/Diagnostics.h"

#include <cstddef>
#include <cstdint>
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
  void SkipBlankAndCommentLines(char commentChar)
  {
    // Rows of frames start with their first word: nothing to skip, no call.
    if (this->Position < this->Text.size())
    {
      const char c = this->Text[this->Position];
      if (c != commentChar && !TextCursor::IsSeparator(c))
      {
        return;
      }
    }
    this->SkipBlanksAndComments(commentChar);
  }
  /// Moves past a line break right at the cursor (LF, CRLF or a lone CR) and returns true; false,
  /// not moving, when something else is there. The frame rows' way to the next line.
  bool SkipLineBreak()
  {
    const std::size_t size = this->Text.size();
    std::size_t at = this->Position;
    if (at < size && this->Text[at] == '\n')
    {
      ++at;
    }
    else if (at < size && this->Text[at] == '\r')
    {
      at += at + 1 < size && this->Text[at + 1] == '\n' ? 2 : 1;
    }
    else
    {
      return false;
    }
    this->Position = at;
    ++this->CurrentLine;
    return true;
  }

  /// The next word on the current line; empty at the end of the line.
  std::string_view Word();
  /// What ends a word: a blank or a line break.
  static bool IsSeparator(char c)
  {
    return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f';
  }
  /// Consumes `word` when the cursor is at it and a blank, line break or the end follows; the
  /// readers' check for the name they expect next, without cutting out the word first.
  bool SkipWord(std::string_view word)
  {
    const std::size_t end = this->Position + word.size();
    if (end > this->Text.size() ||
      (end < this->Text.size() && !TextCursor::IsSeparator(this->Text[end])))
    {
      return false;
    }
    // Names are short: a byte loop beats a call to memcmp.
    const char* const at = this->Text.data() + this->Position;
    for (std::size_t i = 0; i < word.size(); ++i)
    {
      if (at[i] != word[i])
      {
        return false;
      }
    }
    this->Position = end;
    return true;
  }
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

  /// Converts a plain decimal at `first` ("-21.0000", "1.25234e-014") when the conversion is
  /// exact: at most 19 digits forming an integer m <= 2^53 and a power of ten p with |p| <= 22,
  /// so one IEEE multiplication or division of exact operands gives the correctly rounded value,
  /// bit for bit what from_chars gives (Clinger's fast path). Returns the end of the number, or
  /// nullptr for text that needs from_chars or is no number. The caller checks what follows.
  static const char* ScanExactDecimal(const char* first, const char* last, double& value)
  {
    static constexpr double PowersOfTen[] = { 1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9,
      1e10, 1e11, 1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22 };
    const char* p = first;
    const bool negative = p != last && *p == '-';
    p += negative ? 1 : 0;
    std::uint64_t mantissa = 0;
    const char* const integerStart = p;
    for (; p != last && static_cast<unsigned>(*p - '0') <= 9; ++p)
    {
      mantissa = 10 * mantissa + static_cast<unsigned>(*p - '0');
    }
    long digits = p - integerStart;
    int power = 0;
    if (p != last && *p == '.')
    {
      const char* const fractionStart = ++p;
      for (; p != last && static_cast<unsigned>(*p - '0') <= 9; ++p)
      {
        mantissa = 10 * mantissa + static_cast<unsigned>(*p - '0');
      }
      digits += p - fractionStart;
      power = -static_cast<int>(p - fractionStart);
    }
    if (digits == 0 || digits > 19 || mantissa > (std::uint64_t(1) << 53))
    {
      return nullptr;
    }
    if (p != last && (*p == 'e' || *p == 'E'))
    {
      ++p;
      const bool negativeExponent = p != last && *p == '-';
      p += p != last && (*p == '-' || *p == '+') ? 1 : 0;
      const char* const exponentStart = p;
      int exponent = 0;
      for (; p != last && static_cast<unsigned>(*p - '0') <= 9 && p - exponentStart < 4; ++p)
      {
        exponent = 10 * exponent + (*p - '0');
      }
      if (p == exponentStart || (p != last && static_cast<unsigned>(*p - '0') <= 9))
      {
        return nullptr;
      }
      power += negativeExponent ? -exponent : exponent;
    }
    if (power < -22 || power > 22)
    {
      return nullptr;
    }
    const double magnitude = power < 0 ? static_cast<double>(mantissa) / PowersOfTen[-power]
                                       : static_cast<double>(mantissa) * PowersOfTen[power];
    if (!(magnitude < MaximumMagnitude))
    {
      return nullptr;
    }
    value = negative ? -magnitude : magnitude;
    return p;
  }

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
    this->Position = at;
    // One pass over the digits when the number converts exactly and a separator follows it.
    const char* const scanned = TextCursor::ScanExactDecimal(text + at, text + size, value);
    if (scanned != nullptr &&
      (scanned == text + size || static_cast<unsigned char>(*scanned) <= ' '))
    {
      this->Position = static_cast<std::size_t>(scanned - text);
      return true;
    }
    std::size_t end = at;
    while (end<size&& static_cast<unsigned char>(text[end])> ' ')
    {
      ++end;
    }
    if (end == at || !TextCursor::ParseNumber(std::string_view(text + at, end - at), value))
    {
      return false;
    }
    this->Position = end;
    return true;
  }

private:
  void SkipBlanksAndComments(char commentChar);

  std::string_view Text;
  std::string_view FilePath;
  Diagnostics& Sink;
  std::size_t Position = 0;
  std::size_t CurrentLine = 1;
};

} // namespace mocap

#endif
