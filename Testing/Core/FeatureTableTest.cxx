// SPDX-License-Identifier: BSD-3-Clause
// The feature catalog: both sets complete with the spec's groups, identifiers and numbers, and
// selections parsed from groups, sets and names.
#include "Core/Diagnostics.h"
#include "Features/FeatureSelection.h"

#include <gtest/gtest.h>

#include <set>

namespace mocap
{

TEST(FeatureTableTest, SetsAndGroupsHaveTheSpecsSizes)
{
  EXPECT_EQ(FeatureCatalog().size(), 79u);
  const std::pair<const char*, std::size_t> sizes[] = { { "A", 31 }, { "A.lower", 11 },
    { "A.upper", 12 }, { "A.mix", 8 }, { "B", 39 }, { "B.upper", 14 }, { "B.lower", 12 },
    { "B.mix", 13 }, { "C", 9 }, { "C.travel", 7 }, { "C.posture", 2 } };
  for (const auto& [group, size] : sizes)
  {
    EXPECT_EQ(FeaturesOfGroup(group).size(), size) << group;
  }
  std::set<std::string_view> ids, numbers;
  for (const FeatureDefinition& feature : FeatureCatalog())
  {
    EXPECT_TRUE(ids.insert(feature.Id).second) << feature.Id;
    EXPECT_TRUE(numbers.insert(feature.Number).second) << feature.Number;
    EXPECT_EQ(feature.Id.substr(0, 2), feature.Group.substr(0, 2));
    EXPECT_FALSE(feature.Terms.empty());
    EXPECT_FALSE(feature.RolesUsed().empty()) << feature.Id;
  }
  // Set A numbering A1..A31 in order, set B F1..F39 in paper order (upper, lower, mix).
  EXPECT_EQ(FeatureCatalog()[6].Id, "A.kneeRightAngle");
  EXPECT_EQ(FeatureCatalog()[6].Number, "A7");
  EXPECT_EQ(FeatureCatalog()[31].Number, "F1");
  EXPECT_EQ(FeatureCatalog()[31 + 19].Id, "B.kneeRightBent");
  EXPECT_EQ(FeatureCatalog()[69].Number, "F39");
  EXPECT_EQ(FeatureCatalog()[70].Id, "C.travelForward");
  EXPECT_EQ(FeatureCatalog()[76].Number, "C7");
}

TEST(FeatureTableTest, OnlyTheQuirkFeaturesHaveAFaithfulVariant)
{
  std::set<std::string_view> quirks;
  for (const FeatureDefinition& feature : FeatureCatalog())
  {
    if (feature.HasFaithful)
    {
      quirks.insert(feature.Id);
    }
  }
  EXPECT_EQ(quirks,
    (std::set<std::string_view>{ "A.footRightHighVel", "A.footLeftHighVel", "A.rootMoving" }));
  const FeatureDefinition& a10 = *FeaturesOfGroup("A.lower")[9];
  EXPECT_TRUE(a10.RuleFor(QuirkVariant::BodyRelative).Hysteresis);
  EXPECT_FALSE(a10.RuleFor(QuirkVariant::Faithful).Hysteresis);
  EXPECT_EQ(a10.RuleFor(QuirkVariant::Faithful).On.ToString(), "> 1 fl_R");
}

TEST(FeatureTableTest, SelectionsFromGroupsSetsAndNames)
{
  FeatureSelection selection;
  Diagnostics diagnostics;
  ASSERT_TRUE(ParseFeatureSelection("A.upper", 'A', selection, diagnostics));
  EXPECT_EQ(selection.Features.size(), 12u);
  ASSERT_TRUE(ParseFeatureSelection("kneeRightBent, B.kneeLeftBent", 'B', selection, diagnostics));
  EXPECT_EQ(selection.Ids(), (std::vector<std::string>{ "B.kneeRightBent", "B.kneeLeftBent" }));
  ASSERT_TRUE(ParseFeatureSelection("A.lower,A.upper", 'A', selection, diagnostics));
  EXPECT_EQ(selection.Features.size(), 23u);
  EXPECT_FALSE(ParseFeatureSelection("A.kneeRightBent", 'A', selection, diagnostics));
  EXPECT_NE(diagnostics.FirstError().find("found 'A.kneeRightBent'"), std::string::npos)
    << diagnostics.FirstError();
  diagnostics.Clear();
  EXPECT_FALSE(ParseFeatureSelection("B", 'A', selection, diagnostics) &&
    ParseFeatureSelection("A,B", 'A', selection, diagnostics));
  EXPECT_NE(
    diagnostics.FirstError().find("expected 1 to 64 features, found 70"), std::string::npos);
}
}
