// SPDX-License-Identifier: BSD-3-Clause
// Automatic feature selection: the rule on hand-made feature columns, the choice on a real squat
// (the knees and the torso, as a user would pick), and the widening to more mismatches.
#include "TestData.h"

#include "Core/Motion.h"
#include "Index/IndexBuilder.h"
#include "Query/AutomaticFeatures.h"
#include "Query/QueryByExample.h"

#include <gtest/gtest.h>

namespace mocap
{
namespace
{
// Columns given as strings of '0'/'1', one character a frame.
FeatureMatrix Columns(const std::vector<std::pair<std::string, std::string>>& columns)
{
  FeatureMatrix matrix;
  matrix.FrameCount = static_cast<int>(columns.front().second.size());
  for (const auto& column : columns)
  {
    matrix.Ids.push_back(column.first);
  }
  for (int frame = 0; frame < matrix.FrameCount; ++frame)
  {
    for (const auto& column : columns)
    {
      matrix.Bits.push_back(column.second[frame] == '1');
    }
  }
  return matrix;
}
}

TEST(AutomaticFeaturesTest, KeepsDecisiveSwitchesAndSteadyOnMasksFlickerAndOff)
{
  // At 20 Hz the minimum run is 2 frames.
  const FeatureMatrix matrix =
    Columns({ { "once", "000000111111" }, { "flicker", "000010000000" }, { "on", "111111111111" },
      { "off", "000000000000" }, { "borderBlip", "100000000001" }, { "twice", "000111000111" } });
  FeatureChoiceOptions options;
  options.MaximumFeatures = 5;
  const FeatureChoice choice = ChooseFeatures({ matrix }, 0, 11, 20.0, options);
  EXPECT_EQ(choice.Switching, (std::vector<std::string>{ "once", "borderBlip", "twice" }));
  EXPECT_EQ(choice.SteadyOn, (std::vector<std::string>{ "on" }));
  EXPECT_EQ(choice.Masked, (std::vector<std::string>{ "flicker", "off" }));
  EXPECT_EQ(choice.Features, "once,borderBlip,twice,on");

  // The cap keeps the steadiest switches first; the clip bounds what is read.
  options.MaximumFeatures = 1;
  EXPECT_EQ(ChooseFeatures({ matrix }, 0, 11, 20.0, options).Features, "once");
  options.MaximumFeatures = 5;
  // Frames 6-11: "once" is on throughout there, "flicker" off.
  EXPECT_EQ(ChooseFeatures({ matrix }, 6, 11, 20.0, options).Features, "borderBlip,twice,once,on");
}

TEST(AutomaticFeaturesTest, SeveralExamplesKeepOnlyWhatQualifiesInEvery)
{
  const FeatureMatrix first = Columns(
    { { "once", "000000111111" }, { "steady", "111111111111" }, { "shaky", "000000111111" } });
  const FeatureMatrix second = Columns(
    { { "once", "000111111111" }, { "steady", "111111111111" }, { "shaky", "000101111111" } });
  FeatureChoiceOptions options;
  options.MaximumFeatures = 3;
  const FeatureChoice choice =
    ChooseFeatures({ { { first }, 0, 11, 20.0 }, { { second }, 0, 11, 20.0 } }, options);
  EXPECT_EQ(choice.Features, "once,steady");
  EXPECT_EQ(choice.Masked, (std::vector<std::string>{ "shaky" })) << "it flickers in the second";
}

// Kicks of three actors agree on the kicking leg, which one kick alone does not single out by
// steadiness (three features kept, as a user would pick them); by activity, one kick alone
// picks the kicking foot, the body part that moves most.
TEST(AutomaticFeaturesTest, KicksOfThreeActorsChooseTheKickingLeg)
{
  const MotionDatabase database = test::IndexOf({ "hdm05/kickLFront1Reps" });
  const Motion bd = test::Load("hdm05/kickLFront1Reps/HDM_bd_kickLFront1Reps_001_120.amc");
  const Motion bk = test::Load("hdm05/kickLFront1Reps/HDM_bk_kickLFront1Reps_007_120.amc");
  const Motion dg = test::Load("hdm05/kickLFront1Reps/HDM_dg_kickLFront1Reps_013_120.amc");
  QueryOptions options;
  options.MinimumRelevance = 0; // every candidate, as eval ranks them
  options.Choice.MaximumFeatures = 3;
  options.Searches = 1; // the choice of one search
  options.Top = 0;
  QueryResult alone, together;
  Diagnostics diagnostics;
  for (const Motion* kick : { &bd, &bk, &dg })
  {
    ASSERT_TRUE(RunQuery(database, *kick, 0, -1, options, alone, diagnostics));
    EXPECT_EQ(alone.Features.rfind("A.footLeft", 0), 0u)
      << kick->SourcePath << ": " << alone.Features;
    // The reasons say why: the first kept is the fastest-moving of the decisive features.
    ASSERT_EQ(alone.Choice.size(), 3u);
    EXPECT_EQ(alone.Features.rfind(alone.Choice[0].Id + ",", 0), 0u);
    EXPECT_EQ(alone.Choice[0].RankOfActivity, 1u);
    EXPECT_GT(alone.Choice[0].Switches, 0);
    EXPECT_GE(alone.Choice[0].Activity, alone.Choice[1].Activity);
    EXPECT_GE(alone.Choice[0].Qualifying, 3u);
    EXPECT_GT(alone.Choice[0].ShortestRunSeconds, 0.1);
  }
  options.Choice.Order = FeatureOrder::Steadiness;
  ASSERT_TRUE(RunQuery(database, bd, 0, -1, options, alone, diagnostics)) << diagnostics.Report();
  options.MoreExamples = { { &bk, 0, -1 }, { &dg, 0, -1 } };
  ASSERT_TRUE(RunQuery(database, bd, 0, -1, options, together, diagnostics))
    << diagnostics.Report();
  EXPECT_EQ(alone.Features.find("A.footLeftLift"), std::string::npos) << alone.Features;
  EXPECT_NE(together.Features.find("A.footLeftLift"), std::string::npos) << together.Features;
  EXPECT_NE(together.Features.find("A.kneeLeftAngle"), std::string::npos) << together.Features;
  EXPECT_GT(together.Hits.size(), alone.Hits.size());

  options.MoreExamples = { { &bk, 0, 5000 } };
  EXPECT_FALSE(RunQuery(database, bd, 0, -1, options, together, diagnostics));
  EXPECT_NE(diagnostics.FirstError().find("expected example frames within 0.."), std::string::npos);
}

TEST(AutomaticFeaturesTest, ASquatChoosesKneesAndTorsoAndWidensUntilItFindsEnough)
{
  const MotionDatabase database = test::IndexOf({ "hdm05/squat1Reps", "hdm05/kickLFront1Reps" });
  Diagnostics diagnostics;
  const Motion squat = test::Load("hdm05/squat1Reps/HDM_bd_squat1Reps_001_120.amc");

  // By default the decisive feature whose body parts move most, a knee (the steadiest is a knee
  // too); with room for three, the knees and what moves next, the feet relative to the sinking
  // root, or by steadiness the knees and the torso, as a user would pick them.
  FeatureChoice choice;
  ASSERT_TRUE(
    ChooseQueryFeatures(database, squat, 0, -1, FeatureChoiceOptions(), choice, diagnostics));
  EXPECT_EQ(choice.Features, "A.kneeLeftAngle");
  FeatureChoiceOptions three;
  three.MaximumFeatures = 3;
  ASSERT_TRUE(ChooseQueryFeatures(database, squat, 0, -1, three, choice, diagnostics));
  EXPECT_EQ(choice.Features, "A.kneeLeftAngle,A.kneeRightAngle,A.footLeftLift");
  three.Order = FeatureOrder::Steadiness;
  ASSERT_TRUE(ChooseQueryFeatures(database, squat, 0, -1, three, choice, diagnostics));
  EXPECT_EQ(choice.Features, "A.kneeLeftAngle,A.kneeRightAngle,A.torsoBent");

  QueryOptions automatic;
  automatic.MinimumRelevance = 0; // every candidate, as eval ranks them
  automatic.Choice = three;
  automatic.Searches = 1;
  automatic.Top = 0;
  QueryResult result;
  ASSERT_TRUE(RunQuery(database, squat, 0, -1, automatic, result, diagnostics));
  EXPECT_EQ(result.Features, choice.Features);
  // With no mismatch the squat finds fewer than 20 hits, so one mismatch is allowed.
  QueryOptions strict;
  strict.Features = choice.Features;
  strict.Top = 0;
  QueryResult strictResult;
  ASSERT_TRUE(RunQuery(database, squat, 0, -1, strict, strictResult, diagnostics));
  ASSERT_LT(strictResult.Hits.size(), 20u);
  EXPECT_EQ(result.Mismatches, 1);
  EXPECT_GE(result.Hits.size(), 20u);
  automatic.Top = 5;
  ASSERT_TRUE(RunQuery(database, squat, 0, -1, automatic, result, diagnostics));
  EXPECT_EQ(result.Hits.size(), 5u);

  // The default: five searches of one feature each, a knee first, find candidates among squats
  // and kicks alike; ranked on every feature's trace, the best ten are squats.
  automatic = QueryOptions();
  automatic.MinimumRelevance = 0; // every candidate, as eval ranks them
  automatic.Top = 10;
  ASSERT_TRUE(RunQuery(database, squat, 0, -1, automatic, result, diagnostics));
  EXPECT_EQ(
    result.Features, "A.kneeLeftAngle;A.kneeRightAngle;A.footLeftLift;A.torsoBent;A.footRightLift");
  ASSERT_EQ(result.Hits.size(), 10u);
  for (const FrameHit& hit : result.Hits)
  {
    EXPECT_NE(database.Documents[hit.Document].Path.find("squat1Reps"), std::string::npos)
      << database.Documents[hit.Document].Path;
  }
}
}

namespace mocap
{
// A left kick mirrored is a right kick: its left-foot features read the right foot. Queried with
// --mirror, the left kick finds the mirrored recording as well as it finds itself.
TEST(MirrorTest, AMirroredQueryFindsTheOtherSide)
{
  MotionDatabase database = test::IndexOf({ "hdm05/kickLFront1Reps", "hdm05/squat1Reps" });
  const Motion kick = test::Load("hdm05/kickLFront1Reps/HDM_bd_kickLFront1Reps_001_120.amc");
  Motion rightKick = MirroredMotion(kick);
  rightKick.SourcePath = "/mirrored/HDM_bd_kickRFront1Reps_001_120.amc";
  Diagnostics diagnostics;
  ASSERT_TRUE(database.Add(rightKick, "", diagnostics)) << diagnostics.Report();
  const std::uint32_t mirroredDocument = static_cast<std::uint32_t>(database.Documents.size() - 1);

  // Mirroring twice gives the motion back, positions and roles alike.
  const Motion twice = MirroredMotion(rightKick);
  EXPECT_EQ(twice.Positions, kick.Positions);
  EXPECT_EQ(twice.Skel.Roles, kick.Skel.Roles);
  EXPECT_EQ(rightKick.Skel.RoleJoint(Role::LAnkle), kick.Skel.RoleJoint(Role::RAnkle));

  QueryOptions options;
  options.MinimumRelevance = 0; // every candidate, as eval ranks them
  options.Searches = 1;
  options.Top = 0;
  QueryResult plain, mirrored;
  ASSERT_TRUE(RunQuery(database, kick, 0, -1, options, plain, diagnostics));
  options.Mirror = true;
  ASSERT_TRUE(RunQuery(database, kick, 0, -1, options, mirrored, diagnostics));
  EXPECT_EQ(plain.Features, "A.footLeftLift");
  EXPECT_EQ(mirrored.MirroredFeatures, "A.footRightLift");
  const auto rankOf = [&](const QueryResult& result)
  {
    for (std::size_t r = 0; r < result.Hits.size(); ++r)
    {
      if (result.Hits[r].Document == mirroredDocument)
      {
        return r;
      }
    }
    return result.Hits.size();
  };
  EXPECT_GT(rankOf(plain), 5u) << "a right kick is no left kick";
  ASSERT_LT(rankOf(mirrored), 2u) << "found as well as the example's own recording";
  EXPECT_TRUE(mirrored.Hits[rankOf(mirrored)].Mirrored);
  EXPECT_NEAR(mirrored.Hits[rankOf(mirrored)].Score, mirrored.Hits.front().Score, 1e-6);
  EXPECT_GE(mirrored.Hits.size(), plain.Hits.size());
}
}
