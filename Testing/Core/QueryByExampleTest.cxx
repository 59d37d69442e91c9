// SPDX-License-Identifier: BSD-3-Clause
// RunQuery's contract on HDM05: the length penalty, trivial matches, the example as its own best
// hit, and clear errors.
#include "TestData.h"

#include "Query/QueryByExample.h"
#include "Readers/MotionLoader.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

namespace mocap
{
namespace
{
const MotionDatabase& Hdm05()
{
  return test::Hdm05Database();
}
}

// Ranked on the chosen features, the example's own recording scores 0, the best there is;
// ranked on every feature, it is the first hit (its frames beyond the example's differ on
// features not chosen, so it scores a little above 0).
// The length penalty adds to each hit's cost in proportion to how far its length is from the
// example's, on a log scale: the same hits, each dearer by exactly that much.
TEST(QueryByExampleTest, LengthPenaltyAddsTheLogLengthRatio)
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
TEST(QueryByExampleTest, TrivialMatchesOfABetterHitAreDropped)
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

TEST(QueryByExampleTest, TheExampleItselfIsAHitWithTheBestScore)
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

TEST(QueryByExampleTest, ClearErrors)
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
} // namespace mocap
