// SPDX-License-Identifier: BSD-3-Clause
// Query by example on HDM05 (11 classes, labels in the file names): one clip per class, a
// feature choice for the class, precision and recall over documents; the floors sit just under
// what Documentation/Retrieval.md records, so a regression fails.
#include "TestData.h"

#include "Index/IndexBuilder.h"
#include "Query/QueryEngine.h"
#include "Readers/MotionLoader.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <set>

namespace mocap
{
namespace
{
std::string ClassOf(const std::string& path)
{
  const std::string name = std::filesystem::path(path).filename().string();
  const std::size_t first = name.find('_', 4); // HDM_xx_<class>_...
  return name.substr(first + 1, name.find('_', first + 1) - first - 1);
}

const MotionDatabase& Hdm05()
{
  static const MotionDatabase database = []
  {
    MotionDatabase db;
    Diagnostics diagnostics;
    db.Configure(MotionDatabase::DefaultGroups('A'), 'A', QuirkVariant::BodyRelative, diagnostics);
    IndexBuildOptions options;
    options.Paths = { test::DataPath("hdm05") };
    IndexBuildReport report;
    EXPECT_TRUE(AddMotionFiles(db, options, report, diagnostics)) << diagnostics.Report();
    return db;
  }();
  return database;
}

struct Scores
{
  double Precision = 0;
  double Recall = 0;
  int Retrieved = 0;
};

// Documents retrieved by any hit, the query's own document left out.
Scores Evaluate(const std::string& motionClass, const std::string& features, int mismatches)
{
  const MotionDatabase& db = Hdm05();
  std::vector<std::string> members;
  for (const IndexedDocument& document : db.Documents)
  {
    if (ClassOf(document.Path) == motionClass)
    {
      members.push_back(document.Path);
    }
  }
  std::sort(members.begin(), members.end());
  const Motion example = test::LoadFile(members.front());
  Diagnostics diagnostics;
  QueryOptions options;
  options.Features = features;
  options.Mismatches = mismatches;
  options.Top = 0;
  options.MinimumRelevance = 0; // every candidate
  QueryResult result;
  EXPECT_TRUE(RunQuery(db, example, 0, -1, options, result, diagnostics)) << diagnostics.Report();
  std::set<std::string> retrieved;
  for (const FrameHit& hit : result.Hits)
  {
    if (db.Documents[hit.Document].Path != members.front())
    {
      retrieved.insert(db.Documents[hit.Document].Path);
    }
  }
  int relevant = 0;
  for (const std::string& path : retrieved)
  {
    relevant += ClassOf(path) == motionClass ? 1 : 0;
  }
  Scores scores;
  scores.Retrieved = static_cast<int>(retrieved.size());
  scores.Precision = retrieved.empty() ? 0 : static_cast<double>(relevant) / retrieved.size();
  scores.Recall = static_cast<double>(relevant) / (members.size() - 1);
  return scores;
}
}

struct RetrievalCase
{
  const char* Class;
  const char* Features;
  int Mismatches;
  double PrecisionFloor;
  double RecallFloor;
};

void PrintTo(const RetrievalCase& c, std::ostream* out)
{
  *out << c.Class;
}

class RetrievalTest : public ::testing::TestWithParam<RetrievalCase>
{
};

TEST_P(RetrievalTest, FindsMostOfItsClass)
{
  const RetrievalCase& c = GetParam();
  const Scores scores = Evaluate(c.Class, c.Features, c.Mismatches);
  std::printf("%-30s P=%.2f R=%.2f (%d documents retrieved)\n", c.Class, scores.Precision,
    scores.Recall, scores.Retrieved);
  EXPECT_GE(scores.Precision, c.PrecisionFloor);
  EXPECT_GE(scores.Recall, c.RecallFloor);
}

// clang-format off
INSTANTIATE_TEST_SUITE_P(Hdm05, RetrievalTest, ::testing::Values(
  RetrievalCase{ "squat1Reps", "A.kneeRightAngle,A.kneeLeftAngle,A.torsoBent", 1, 0.59, 0.66 },
  RetrievalCase{ "kickLFront1Reps", "A.kneeRightAngle,A.kneeLeftAngle,A.torsoBent", 0, 0.88, 0.71 },
  RetrievalCase{ "hopBothLegs1hops", "A.handRightFront,A.handRightLift,A.elbowRightAngle,A.handRightHighVel", 0, 0.48, 0.61 },
  RetrievalCase{ "jogLeftCircle4StepsRstart", "A.kneeRightAngle,A.kneeLeftAngle,A.torsoBent", 0, 0.95, 0.95 },
  RetrievalCase{ "elbowToKnee1RepsLelbowStart", "A.footLeftLift,A.footRightLift,A.footLeftHighVel,A.footRightHighVel", 1, 0.95, 0.83 },
  RetrievalCase{ "sneak2StepsLStart", "A.footLeftLift,A.footRightLift,A.footLeftHighVel,A.footRightHighVel", 0, 0.55, 0.95 },
  RetrievalCase{ "rotateArmsBothBackward1Reps", "A.handRightFront,A.handRightLift,A.elbowRightAngle,A.handRightHighVel", 0, 0.95, 0.95 },
  RetrievalCase{ "grabHighR", "A.handRightLift,A.handLeftLift,A.elbowRightAngle,A.elbowLeftAngle", 1, 0.95, 0.42 },
  RetrievalCase{ "depositFloorR", "A.handRightFront,A.handRightLift,A.elbowRightAngle,A.handRightHighVel", 1, 0.75, 0.42 },
  RetrievalCase{ "throwBasketball", "A.handRightLift,A.handLeftLift", 1, 0.15, 0.45 },
  RetrievalCase{ "lieDownFloor", "A.kneeRightAngle,A.kneeLeftAngle,A.torsoBent", 0, 0.28, 0.18 }),
  [](const ::testing::TestParamInfo<RetrievalCase>& info) { return std::string(info.param.Class); });
// clang-format on

// Ranked on the chosen features, the example's own recording scores 0, the best there is;
// ranked on every feature, it is the first hit (its frames beyond the example's differ on
// features not chosen, so it scores a little above 0).
// The length penalty adds to each hit's cost in proportion to how far its length is from the
// example's, on a log scale: the same hits, each dearer by exactly that much.
TEST(QueryEngineTest, LengthPenaltyAddsTheLogLengthRatio)
{
  const MotionDatabase& db = Hdm05();
  const Motion example = test::LoadFile(db.Documents[40].Path);
  Diagnostics diagnostics;
  QueryOptions options;
  options.Features = "A.kneeLeftAngle,A.kneeRightAngle";
  options.Top = 0;
  options.MinimumRelevance = 0; // every candidate
  options.LengthPenalty = 0;
  QueryResult plain, penalised;
  ASSERT_TRUE(RunQuery(db, example, 10, 80, options, plain, diagnostics)) << diagnostics.Report();
  options.LengthPenalty = 0.5;
  ASSERT_TRUE(RunQuery(db, example, 10, 80, options, penalised, diagnostics));
  ASSERT_GT(plain.Hits.size(), 3u);
  // The penalty may change which of two trivial matches (TrivialMatchZone) stays, no more.
  EXPECT_NEAR(
    static_cast<double>(penalised.Hits.size()), plain.Hits.size(), 0.05 * plain.Hits.size());
  int differing = 0, shared = 0;
  for (const FrameHit& hit : penalised.Hits)
  {
    const auto same = std::find_if(plain.Hits.begin(), plain.Hits.end(),
      [&](const FrameHit& other)
      {
        return other.Document == hit.Document && other.StartFrame == hit.StartFrame &&
          other.EndFrame == hit.EndFrame;
      });
    if (same == plain.Hits.end())
    {
      continue;
    }
    ++shared;
    const double ratio = std::abs(std::log((hit.EndFrame - hit.StartFrame + 1) / 71.0));
    EXPECT_NEAR(hit.Score, same->Score + 0.5 * ratio, 1e-12);
    differing += (same - plain.Hits.begin()) != (&hit - penalised.Hits.data());
  }
  EXPECT_GT(shared, 0.9 * penalised.Hits.size());
  EXPECT_GT(differing, 0) << "the penalty reorders some hits";
  for (std::size_t i = 1; i < penalised.Hits.size(); ++i)
  {
    EXPECT_LE(penalised.Hits[i - 1].Score, penalised.Hits[i].Score);
  }
}

// Of ranked hits, one lying within half of the shorter's length of a better hit of its document
// (overlapping it, or after a smaller gap) is a trivial match of it and dropped; hits further
// apart, or of other documents, stay (TrivialMatchZone).
TEST(QueryEngineTest, TrivialMatchesOfABetterHitAreDropped)
{
  const auto hit = [](std::uint32_t document, int start, int end)
  {
    FrameHit h;
    h.Document = document;
    h.StartFrame = start;
    h.EndFrame = end;
    return h;
  };
  const std::vector<FrameHit> ranked = { hit(0, 100, 199), hit(0, 240, 339), hit(0, 260, 359),
    hit(1, 100, 199), hit(0, 150, 249), hit(0, 0, 59) };
  std::vector<FrameHit> kept;
  DropTrivialMatches(ranked, 0, kept);
  // 240-339 starts 40 frames after 100-199, under half of 100: dropped; 260-359, 60 after: kept;
  // 150-249 overlaps it: dropped; 0-59 ends 40 frames before it, over half of its own 60: kept.
  ASSERT_EQ(kept.size(), 4u);
  EXPECT_EQ(kept[0].StartFrame, 100);
  EXPECT_EQ(kept[1].StartFrame, 260);
  EXPECT_EQ(kept[2].Document, 1u);
  EXPECT_EQ(kept[3].StartFrame, 0);
  // Overlapping by half (how distinct candidates are counted while a search widens) keeps 240-339.
  DropOverlappingHits(ranked, 0, kept);
  EXPECT_EQ(kept[1].StartFrame, 240);
  DropTrivialMatches(ranked, 2, kept);
  EXPECT_EQ(kept.size(), 2u) << "at most top";
}

TEST(QueryEngineTest, TheExampleItselfIsAHitWithTheBestScore)
{
  const MotionDatabase& db = Hdm05();
  const Motion example = test::LoadFile(db.Documents[40].Path);
  ASSERT_GT(example.FrameCount, 0);
  Diagnostics diagnostics;
  for (QueryRanking ranking : { QueryRanking::ChosenFeatures, QueryRanking::AllFeatures })
  {
    for (QueryMode mode : { QueryMode::Exact, QueryMode::Fuzzy, QueryMode::Adaptive })
    {
      QueryOptions options;
      options.Mode = mode;
      options.Ranking = ranking;
      options.LengthPenalty = 0;    // the features' cost alone (LengthPenaltyAddsTheLogLengthRatio)
      options.MinimumRelevance = 0; // every candidate
      options.Features = mode == QueryMode::Exact ? EveryFeature : "A.lower";
      QueryResult result;
      ASSERT_TRUE(RunQuery(db, example, 10, 80, options, result, diagnostics))
        << diagnostics.Report();
      const std::string what =
        std::string(QueryModeName(mode)) + ", ranked on " + std::string(QueryRankingName(ranking));
      ASSERT_FALSE(result.Hits.empty()) << what;
      const auto self = std::find_if(result.Hits.begin(), result.Hits.end(),
        [](const FrameHit& hit) { return hit.Document == 40; });
      ASSERT_NE(self, result.Hits.end()) << what;
      EXPECT_LE(self->StartFrame, 10);
      EXPECT_GE(self->EndFrame, 80);
      if (ranking == QueryRanking::ChosenFeatures)
      {
        EXPECT_EQ(result.Hits.front().Score, 0.0) << what;
        EXPECT_EQ(self->Score, 0.0) << what;
      }
      else
      {
        EXPECT_EQ(self, result.Hits.begin()) << what;
        EXPECT_LT(self->Score, 0.05) << what;
      }
      for (std::size_t i = 1; i < result.Hits.size(); ++i)
      {
        EXPECT_LE(result.Hits[i - 1].Score, result.Hits[i].Score) << "ranked by score";
      }
    }
  }
}

TEST(QueryEngineTest, ClearErrors)
{
  const MotionDatabase& db = Hdm05();
  const Motion example = test::LoadFile(db.Documents[0].Path);
  ASSERT_GT(example.FrameCount, 0);
  Diagnostics diagnostics;
  QueryOptions options;
  QueryResult result;
  EXPECT_FALSE(RunQuery(db, example, 0, example.FrameCount, options, result, diagnostics));
  EXPECT_NE(diagnostics.FirstError().find("expected example frames within 0.."), std::string::npos);
  diagnostics.Clear();
  options.Features = "B.kneeRightBent";
  EXPECT_FALSE(RunQuery(db, example, 0, -1, options, result, diagnostics));
  EXPECT_EQ(diagnostics.FirstError(),
    "query: expected features of the index's groups (A.lower, "
    "A.upper, A.mix, C.travel, C.posture), found 'B.kneeRightBent'");
}
}
