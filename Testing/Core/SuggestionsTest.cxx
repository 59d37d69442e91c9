// SPDX-License-Identifier: BSD-3-Clause
// "Did you mean": edit distances with swaps and letter case, and the nearest name only when it
// is near enough to be a typo; a mistyped feature gets its suggestion in the parse error.
#include "Core/Suggestions.h"
#include "Core/Diagnostics.h"
#include "Features/FeatureSelection.h"

#include <gtest/gtest.h>

namespace mocap
{

TEST(SuggestionsTest, EditDistanceCountsSwapsAsOneAndIgnoresCase)
{
  EXPECT_EQ(EditDistance("query", "query"), 0u);
  EXPECT_EQ(EditDistance("querry", "query"), 1u);
  EXPECT_EQ(EditDistance("kneeRigthAngle", "kneeRightAngle"), 1u);
  EXPECT_EQ(EditDistance("INDEX", "index"), 0u);
  EXPECT_EQ(EditDistance("", "abc"), 3u);
  EXPECT_EQ(EditDistance("gallery", "eval"), 6u);
}

TEST(SuggestionsTest, OnlyNearNamesAreSuggested)
{
  const std::vector<std::string> commands = { "info", "index", "query", "gallery", "eval" };
  EXPECT_EQ(NearestName("querry", commands), "query");
  EXPECT_EQ(NearestName("galery", commands), "gallery");
  EXPECT_EQ(NearestName("xyzzy", commands), "");
  EXPECT_EQ(DidYouMean("idnex", commands), " (did you mean 'index'?)");
  EXPECT_EQ(DidYouMean("render", commands), "");
}

TEST(SuggestionsTest, AMistypedFeatureIsAnsweredWithTheFeature)
{
  FeatureSelection selection;
  Diagnostics diagnostics;
  EXPECT_FALSE(ParseFeatureSelection("A.kneeRigthAngle", 'A', selection, diagnostics));
  EXPECT_NE(diagnostics.FirstError().find("found 'A.kneeRigthAngle' (did you mean "
                                          "'A.kneeRightAngle'?)"),
    std::string::npos)
    << diagnostics.FirstError();
}

} // namespace mocap
