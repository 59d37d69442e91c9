// SPDX-License-Identifier: BSD-3-Clause
// File-name patterns (--label-pattern): the captures of the regular expression they replace, found
// without backtracking, and patterns that made that expression crash or run for minutes.
#include "Evaluation/NamePattern.h"
#include "../Fuzz/FuzzChecks.h"
#include "Evaluation/ClipLabels.h"

#include <gtest/gtest.h>

#include <random>

namespace mocap
{
TEST(NamePatternTest, PlaceholdersTakeTheShortestRunBeforeTheirLiteral)
{
  NamePattern pattern;
  Diagnostics diagnostics;
  ASSERT_TRUE(pattern.Parse("HDM_<subject>_<label>_<take>_<rate>", "test", diagnostics));
  std::vector<std::string> captures;
  ASSERT_TRUE(pattern.Match("HDM_bd_walk_4StepsRstart_001_120", captures));
  // As `HDM_(.+?)_(.+?)_(.+?)_(.+?)` matches it: the last placeholder takes the rest.
  EXPECT_EQ(captures, (std::vector<std::string>{ "bd", "walk", "4StepsRstart", "001_120" }));
  EXPECT_EQ(pattern.PlaceholderIndex("label"), 1);
  EXPECT_EQ(pattern.PlaceholderIndex("missing"), -1);
  EXPECT_FALSE(pattern.Match("HDM_bd_walk_001", captures)); // one field short
  EXPECT_TRUE(captures.empty());
  EXPECT_FALSE(pattern.Match("HDM__a_b_c", captures)); // a placeholder takes one character or more

  ASSERT_TRUE(pattern.Parse("<a>aab<b>.end", "test", diagnostics));
  ASSERT_TRUE(pattern.Match("aaaabxaab.end.end", captures)); // the literal's first occurrence
  EXPECT_EQ(captures, (std::vector<std::string>{ "aa", "xaab.end" }));
  EXPECT_FALSE(pattern.Match("aab.end", captures));
  EXPECT_TRUE(diagnostics.FirstError().empty());
}

TEST(NamePatternTest, AmbiguousOrUnclosedPlaceholdersAreRefused)
{
  const std::pair<const char*, const char*> cases[] = {
    { "x<label><take>",
      "test: expected literal text between two placeholders, found 'x<label><take>' "
      "at character 9" },
    { "HDM_<subject>_<take", "test: expected '<name>' placeholders closed by '>', found '<take'" },
    { "a<>b", "test: expected '<name>' placeholders closed by '>', found '<>b'" },
    { "a<b<label>", "test: expected '<name>' placeholders closed by '>', found '<b<label>'" },
    { "a>b<label>",
      "test: expected '>' only closing a '<name>' placeholder, found '>b<label>' at "
      "character 2" },
  };
  for (const auto& [text, message] : cases)
  {
    NamePattern pattern;
    Diagnostics diagnostics;
    EXPECT_FALSE(pattern.Parse(text, "test", diagnostics)) << text;
    EXPECT_EQ(diagnostics.FirstError(), message);
  }
}

TEST(NamePatternTest, AgreesWithTheRegularExpressionOnRandomCases)
{
  // Small alphabets make literals recur inside names, where a first-occurrence rule could differ
  // from backtracking; the fuzz target's check compares both (FuzzChecks.h).
  std::mt19937 random(31);
  const std::string pieces[] = { "a", "b", "_", "ab", "<x>", "<label>", "<s>" };
  int matched = 0;
  for (int trial = 0; trial < 20000; ++trial)
  {
    std::string pattern, name;
    for (int i = std::uniform_int_distribution<int>(1, 7)(random); i > 0; --i)
    {
      pattern += pieces[std::uniform_int_distribution<int>(0, 6)(random)];
    }
    for (int i = std::uniform_int_distribution<int>(0, 14)(random); i > 0; --i)
    {
      name += "ab_"[std::uniform_int_distribution<int>(0, 2)(random)];
    }
    ASSERT_EQ(fuzz::CheckNamePattern(pattern + "\n" + name), "") << pattern << " / " << name;
    NamePattern parsed;
    Diagnostics diagnostics;
    std::vector<std::string> captures;
    matched += parsed.Parse(pattern, "test", diagnostics) && parsed.Match(name, captures);
  }
  EXPECT_GT(matched, 1000); // the comparison saw matches, not only refusals
}

TEST(NamePatternTest, HugePatternsAndManyPlaceholdersStayLinear)
{
  // std::regex overflowed its stack compiling 100,000 characters and backtracked for minutes
  // over 60 placeholders against a 42-character name (issue 31, finding 8).
  ClipLabels labels;
  Diagnostics diagnostics;
  ASSERT_TRUE(labels.SetPattern(std::string(100000, 'x') + "<label>", diagnostics));
  ClipLabel label;
  EXPECT_FALSE(labels.Find("/data/" + std::string(42, 'x') + ".bvh", label));
  ASSERT_TRUE(labels.Find("/data/" + std::string(100000, 'x') + "walk.bvh", label));
  EXPECT_EQ(label.Label, "walk");

  std::string many = "<label>";
  for (int p = 0; p < 60; ++p)
  {
    many += "_<p" + std::to_string(p) + ">";
  }
  ASSERT_TRUE(labels.SetPattern(many, diagnostics));
  EXPECT_FALSE(labels.Find("/data/a_b_c_d_e_f_g_h_i_j_k_l_m_n_o_p_q_r_s_t_u.bvh", label));
  std::string fits = "walk";
  for (int p = 0; p < 60; ++p)
  {
    fits += "_" + std::to_string(p);
  }
  ASSERT_TRUE(labels.Find("/data/" + fits + ".bvh", label));
  EXPECT_EQ(label.Label, "walk");
  EXPECT_TRUE(diagnostics.FirstError().empty());
}
}
