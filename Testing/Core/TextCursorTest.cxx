// SPDX-License-Identifier: BSD-3-Clause
// The tokenizer under every reader: its fast number path must give exactly what from_chars
// gives, and line accounting must hold across CRLF, LF and blank lines.
#include "Core/TextCursor.h"

#include <gtest/gtest.h>

#include <charconv>
#include <cmath>
#include <cstring>
#include <random>

namespace mocap
{

TEST(TextCursorTest, FastNumbersAreBitIdenticalToFromChars)
{
  std::mt19937_64 random(20261212);
  std::uniform_int_distribution<int> digitCount(1, 17);
  std::uniform_int_distribution<int> digit(0, 9);
  for (int trial = 0; trial < 200000; ++trial)
  {
    std::string text = random() % 2 ? "-" : "";
    const int integerDigits = digitCount(random) % 6;
    const int fractionDigits = digitCount(random) - 1;
    for (int i = 0; i < integerDigits; ++i)
    {
      text += static_cast<char>('0' + digit(random));
    }
    if (fractionDigits > 0 || integerDigits == 0)
    {
      text += '.';
      for (int i = 0; i < std::max(fractionDigits, 1); ++i)
      {
        text += static_cast<char>('0' + digit(random));
      }
    }
    if (trial % 7 == 0)
    {
      text += "e-0" + std::to_string(digit(random));
    }
    else if (trial % 7 == 1)
    {
      // Exponents on both sides of the exact range (|power| <= 22) and past the magnitude limit.
      const int exponent = static_cast<int>(random() % 61) - 30;
      text += (trial % 3 ? "e" : "E") + std::string(exponent >= 0 && trial % 2 ? "+" : "") +
        std::to_string(exponent);
    }
    double expected = 0;
    const auto result = std::from_chars(text.data(), text.data() + text.size(), expected);
    ASSERT_EQ(result.ec, std::errc()) << text;
    double parsed = 0;
    if (!(std::abs(expected) < TextCursor::MaximumMagnitude))
    {
      ASSERT_FALSE(TextCursor::ParseNumber(text, parsed)) << text;
      continue;
    }
    ASSERT_TRUE(TextCursor::ParseNumber(text, parsed)) << text;
    ASSERT_EQ(std::memcmp(&parsed, &expected, sizeof(double)), 0) << text;
    // The frame-row path converts the same word in place, whatever separates it.
    const std::string row = " " + text + (trial % 2 ? "\t7\n" : "\r\n");
    Diagnostics diagnostics;
    TextCursor cursor(row, "row", diagnostics);
    double inRow = 0;
    ASSERT_TRUE(cursor.NextNumber(inRow)) << text;
    ASSERT_EQ(std::memcmp(&inRow, &expected, sizeof(double)), 0) << text;
    ASSERT_EQ(cursor.Offset(), 1 + text.size()) << text;
  }
}

TEST(TextCursorTest, RejectsWhatIsNotANumber)
{
  double value = 0;
  for (const char* word : { "", "-", "+", ".", "1.2.3", "12a", "x", "+-1", "1e", "--1", "1e+",
         "2e-", "1e5x", "-.e1", "1e15", "-1e15", "1e99999", "nan", "inf", "0x10" })
  {
    EXPECT_FALSE(TextCursor::ParseNumber(word, value)) << word;
  }
  EXPECT_TRUE(TextCursor::ParseNumber("+2.5", value));
  EXPECT_EQ(value, 2.5);
  EXPECT_TRUE(TextCursor::ParseNumber("7.62852e-016", value));
  EXPECT_EQ(value, 7.62852e-16);
  EXPECT_TRUE(TextCursor::ParseNumber("999999999999999.9e-1", value));
  EXPECT_EQ(value, 99999999999999.99);
  // Words the row path refuses stay for the caller to report.
  Diagnostics diagnostics;
  TextCursor cursor("  12a 3", "row", diagnostics);
  EXPECT_FALSE(cursor.NextNumber(value));
  EXPECT_EQ(cursor.Offset(), 2u);
}

TEST(TextCursorTest, LinesCountAcrossLineEndings)
{
  Diagnostics diagnostics;
  TextCursor cursor("a b\r\n\r\n  c\n\td\t\r\n", "t.txt", diagnostics);
  EXPECT_EQ(cursor.Word(), "a");
  EXPECT_EQ(cursor.Word(), "b");
  EXPECT_TRUE(cursor.AtLineEnd());
  cursor.SkipWhitespace();
  EXPECT_EQ(cursor.Line(), 3u);
  EXPECT_EQ(cursor.Word(), "c");
  cursor.NextLine();
  EXPECT_EQ(cursor.RestOfLine(), "d");
  EXPECT_TRUE(cursor.AtEnd());
  EXPECT_EQ(cursor.Line(), 5u);
}

// Classic Mac OS files end lines in a lone CR: each is a line, and CRLF still counts once.
TEST(TextCursorTest, ALoneCarriageReturnEndsALine)
{
  Diagnostics diagnostics;
  TextCursor cursor("a 1\rb 2\r\rc\r\nd", "t.txt", diagnostics);
  double value = 0;
  EXPECT_EQ(cursor.Word(), "a");
  EXPECT_TRUE(cursor.NextNumber(value));
  EXPECT_EQ(value, 1.0);
  EXPECT_TRUE(cursor.AtLineEnd());
  cursor.NextLine();
  EXPECT_EQ(cursor.Line(), 2u);
  EXPECT_EQ(cursor.RestOfLine(), "b 2");
  cursor.SkipWhitespace();
  EXPECT_EQ(cursor.Line(), 4u);
  EXPECT_EQ(cursor.Word(), "c");
  EXPECT_TRUE(cursor.AtLineEnd());
  cursor.NextLine();
  EXPECT_EQ(cursor.Line(), 5u);
  EXPECT_EQ(cursor.Word(), "d");
}
}
