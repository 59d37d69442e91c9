// SPDX-License-Identifier: BSD-3-Clause
// Hit search on the paper's running example and against a brute-force oracle written straight
// from the definitions (the paper, eq. 2, 5, the adaptive definition, mismatches by counting), on
// random sequences and on real feature sequences of ../shared/data.
#include "TestData.h"

#include "Features/RelationalFeatures.h"
#include "Query/HitSearch.h"

#include <gtest/gtest.h>

#include <random>

namespace mocap
{
namespace
{
// F2 = (F^r, F^l) with b0 = F^r: (10) -> 1, (01) -> 2, (11) -> 3.
constexpr std::uint32_t V10 = 1, V01 = 2, V11 = 3;

struct Database
{
  InvertedIndex Index;
  DocumentStarts Starts{ 0 };
};

Database Build(int features, const std::vector<std::vector<std::uint32_t>>& documents)
{
  Database database{ InvertedIndex(features) };
  for (const auto& codes : documents)
  {
    std::vector<Segment> segments;
    for (std::size_t i = 0; i < codes.size(); ++i)
    {
      segments.push_back({ static_cast<int>(10 * i), 10, codes[i] });
    }
    database.Index.AppendDocument(segments);
    database.Starts.push_back(database.Index.SegmentCount());
  }
  return database;
}

SegmentQuery Query(std::uint32_t mask, const std::vector<std::uint32_t>& codes)
{
  SegmentQuery query;
  for (std::uint32_t code : codes)
  {
    query.Positions.push_back({ { mask, code & mask }, true });
  }
  return query;
}

// The paper's D_walk, segments 1..11 there, 0..10 here.
Database Walk()
{
  return Build(2, { { V11, V01, V11, V10, V11, V01, V11, V10, V11, V01, V11 } });
}

std::vector<std::uint32_t> Starts(const std::vector<SegmentHit>& hits)
{
  std::vector<std::uint32_t> starts;
  for (const SegmentHit& hit : hits)
  {
    starts.push_back(hit.FirstSegment + 1); // in the paper's 1-based numbering
  }
  return starts;
}

// --- The oracle: definitions, no index. -----------------------------------------------------
std::vector<SegmentHit> OracleFuzzy(const Database& db, const SegmentQuery& query, int budget)
{
  std::vector<SegmentHit> hits;
  const std::size_t count = query.Positions.size();
  budget = std::max(0, std::min(budget, static_cast<int>(count) - 2)); // the paper's m < N
  for (std::uint32_t d = 0; d + 1 < db.Starts.size(); ++d)
  {
    for (std::uint32_t k = db.Starts[d]; k + count <= db.Starts[d + 1]; ++k)
    {
      int mismatches = 0;
      bool ok = true;
      for (std::size_t n = 0; n < count && ok; ++n)
      {
        if (!query.Positions[n].Set.Contains(db.Index.Code(k + static_cast<std::uint32_t>(n))))
        {
          ok = query.Positions[n].Mismatchable && ++mismatches <= budget;
        }
      }
      if (ok)
      {
        hits.push_back({ d, k, k + static_cast<std::uint32_t>(count) - 1, mismatches });
      }
    }
  }
  return hits;
}

// Adaptive: from a start k that begins a maximal run of V_0, take maximal runs position by
// position; the next position must begin exactly where the previous run ended.
std::vector<SegmentHit> OracleAdaptive(const Database& db, const SegmentQuery& query)
{
  std::vector<SegmentHit> hits;
  for (std::uint32_t d = 0; d + 1 < db.Starts.size(); ++d)
  {
    const std::uint32_t begin = db.Starts[d], end = db.Starts[d + 1];
    for (std::uint32_t k = begin; k < end; ++k)
    {
      if (k > begin && query.Positions[0].Set.Contains(db.Index.Code(k - 1)))
      {
        continue;
      }
      std::uint32_t j = k;
      bool ok = true;
      for (const QueryPosition& position : query.Positions)
      {
        if (j >= end || !position.Set.Contains(db.Index.Code(j)))
        {
          ok = false;
          break;
        }
        while (j < end && position.Set.Contains(db.Index.Code(j)))
        {
          ++j;
        }
      }
      if (ok)
      {
        hits.push_back({ d, k, j - 1, 0 });
      }
    }
  }
  return hits;
}

// Adaptive with mismatches by enumerating which positions mismatch (each consumes exactly one
// segment outside its set), fewest first.
std::vector<SegmentHit> OracleAdaptiveMismatch(
  const Database& db, const SegmentQuery& query, int budget)
{
  std::vector<SegmentHit> hits;
  const std::size_t count = query.Positions.size();
  budget = std::max(0, std::min(budget, static_cast<int>(count) - 2));
  for (std::uint32_t d = 0; d + 1 < db.Starts.size(); ++d)
  {
    const std::uint32_t begin = db.Starts[d], end = db.Starts[d + 1];
    for (std::uint32_t k = begin; k < end; ++k)
    {
      const FuzzySet& first = query.Positions[0].Set;
      if (k > begin && first.Contains(db.Index.Code(k)) && first.Contains(db.Index.Code(k - 1)))
      {
        continue;
      }
      int bestUsed = -1;
      std::uint32_t bestEnd = 0;
      for (std::uint32_t subset = 0; subset < (1u << count); ++subset)
      {
        const int used = __builtin_popcount(subset);
        if (used > budget || (bestUsed >= 0 && used >= bestUsed))
        {
          continue;
        }
        std::uint32_t j = k;
        bool ok = true;
        for (std::size_t n = 0; n < count && ok; ++n)
        {
          const QueryPosition& position = query.Positions[n];
          if (j >= end)
          {
            ok = false;
          }
          else if (subset & (1u << n))
          {
            ok = position.Mismatchable && !position.Set.Contains(db.Index.Code(j));
            ++j;
          }
          else
          {
            ok = position.Set.Contains(db.Index.Code(j));
            while (ok && j < end && position.Set.Contains(db.Index.Code(j)))
            {
              ++j;
            }
          }
        }
        if (ok)
        {
          bestUsed = used;
          bestEnd = j;
        }
      }
      if (bestUsed >= 0)
      {
        hits.push_back({ d, k, bestEnd - 1, bestUsed });
      }
    }
  }
  return hits;
}

SegmentQuery RandomQuery(std::mt19937& random, int features, const Database& db, bool disjoint)
{
  // Cut a piece of the database so most queries hit, then mask some features.
  const std::uint32_t all = (1u << features) - 1;
  const std::uint32_t mask =
    all & ~static_cast<std::uint32_t>(random() % (1u << features) & random());
  const std::uint32_t length = 1 + random() % 6;
  const std::uint32_t start = random() % db.Index.SegmentCount();
  SegmentQuery query;
  for (std::uint32_t i = 0; i < length; ++i)
  {
    const std::uint32_t code = start + i < db.Index.SegmentCount() && random() % 5
      ? db.Index.Code(start + i)
      : random() & all;
    const FuzzySet set{ mask, code & mask };
    if (disjoint && !query.Positions.empty() && query.Positions.back().Set.Intersects(set))
    {
      continue;
    }
    query.Positions.push_back({ set, random() % 4 != 0 });
  }
  return query;
}
}

TEST(HitSearchTest, SeedRunningExampleInvertedLists)
{
  const Database walk = Walk();
  const auto plusOne = [](ArrayView<std::uint32_t> view)
  {
    std::vector<std::uint32_t> list = view.Copy();
    for (auto& s : list)
    {
      ++s;
    }
    return list;
  };
  EXPECT_EQ(plusOne(walk.Index.List(V11)), (std::vector<std::uint32_t>{ 1, 3, 5, 7, 9, 11 }));
  EXPECT_EQ(plusOne(walk.Index.List(V01)), (std::vector<std::uint32_t>{ 2, 6, 10 }));
  EXPECT_EQ(plusOne(walk.Index.List(V10)), (std::vector<std::uint32_t>{ 4, 8 }));
  EXPECT_TRUE(walk.Index.List(0).empty());
}

TEST(HitSearchTest, SeedRunningExampleExactHits)
{
  const Database walk = Walk();
  const SegmentQuery query = Query(3, { V10, V11, V01 });
  EXPECT_EQ(
    Starts(FindFuzzyHits(walk.Index, walk.Starts, query)), (std::vector<std::uint32_t>{ 4, 8 }));
  EXPECT_EQ(Starts(FindFuzzyHitsByListIntersection(walk.Index, walk.Starts, query)),
    (std::vector<std::uint32_t>{ 4, 8 }));
}

TEST(HitSearchTest, SeedRunningExampleFuzzyAndAdaptiveHits)
{
  const Database walk = Walk();
  // V0 = V2 = {(01)}, V1 = {(10), (11)}: F^r fixed to 1 in V1, F^l free.
  SegmentQuery query;
  query.Positions = { { { 3, V01 }, true }, { { 1, 1 }, true }, { { 3, V01 }, true } };
  const auto plusOne = [](ArrayView<std::uint32_t> view)
  {
    std::vector<std::uint32_t> list = view.Copy();
    for (auto& s : list)
    {
      ++s;
    }
    return list;
  };
  EXPECT_EQ(plusOne(FuzzyList(walk.Index, query.Positions[0].Set)),
    (std::vector<std::uint32_t>{ 2, 6, 10 }));
  EXPECT_EQ(plusOne(FuzzyList(walk.Index, query.Positions[1].Set)),
    (std::vector<std::uint32_t>{ 1, 3, 4, 5, 7, 8, 9, 11 }));
  const Runs runs = RunsOf(FuzzyList(walk.Index, query.Positions[1].Set), walk.Starts);
  EXPECT_EQ(plusOne(runs.Starts), (std::vector<std::uint32_t>{ 1, 3, 7, 11 }));
  EXPECT_EQ(runs.Lengths, (std::vector<std::uint32_t>{ 1, 3, 3, 1 }));
  EXPECT_TRUE(FindFuzzyHits(walk.Index, walk.Starts, query).empty());
  const std::vector<SegmentHit> adaptive = FindAdaptiveHits(walk.Index, walk.Starts, query);
  EXPECT_EQ(Starts(adaptive), (std::vector<std::uint32_t>{ 2, 6 }));
  // The paper's intermediate lists (1-based there): R0 = (3, 7, 11), T0 = (1, 1, 1);
  // R1 = (6, 10, 12), T1 = (1, 1, 1) + (3, 3, 1), which the paper prints as (4, 4, 1) but sums to
  // (4, 4, 2); R2 = (7, 11), T2 = (5, 5); hits R2 - T2 = (2, 6).
  std::vector<Runs> steps;
  EXPECT_EQ(FindAdaptiveHitsByRuns(walk.Index, walk.Starts, query, &steps), adaptive);
  ASSERT_EQ(steps.size(), 3u);
  EXPECT_EQ(plusOne(steps[0].Starts), (std::vector<std::uint32_t>{ 3, 7, 11 }));
  EXPECT_EQ(steps[0].Lengths, (std::vector<std::uint32_t>{ 1, 1, 1 }));
  EXPECT_EQ(plusOne(steps[1].Starts), (std::vector<std::uint32_t>{ 6, 10, 12 }));
  EXPECT_EQ(steps[1].Lengths, (std::vector<std::uint32_t>{ 4, 4, 2 }));
  EXPECT_EQ(plusOne(steps[2].Starts), (std::vector<std::uint32_t>{ 7, 11 }));
  EXPECT_EQ(steps[2].Lengths, (std::vector<std::uint32_t>{ 5, 5 }));
  // The first hit: V0 is segment 2, V1 segments 3-5, V2 segment 6.
  ASSERT_EQ(adaptive.size(), 2u);
  EXPECT_EQ(adaptive[0].LastSegment + 1, 6u);
}

TEST(HitSearchTest, HitsNeverCrossDocuments)
{
  // Two documents whose junction would match (10),(11) across the boundary.
  const Database db = Build(2, { { V11, V01, V10 }, { V11, V01 } });
  const SegmentQuery query = Query(3, { V10, V11 });
  EXPECT_TRUE(FindFuzzyHits(db.Index, db.Starts, query).empty());
  EXPECT_TRUE(FindFuzzyHitsByListIntersection(db.Index, db.Starts, query).empty());
  EXPECT_TRUE(FindAdaptiveHits(db.Index, db.Starts, query).empty());
  EXPECT_TRUE(FindAdaptiveHits(db.Index, db.Starts, query, 1).size() <= 2u);
  for (const SegmentHit& hit : FindFuzzyHits(db.Index, db.Starts, query, 1))
  {
    EXPECT_EQ(DocumentOf(db.Starts, hit.FirstSegment), DocumentOf(db.Starts, hit.LastSegment));
  }
}

TEST(HitSearchTest, AgreesWithTheOracleOnRandomSequences)
{
  std::mt19937 random(4242);
  int nonEmpty = 0;
  int withMismatches = 0;
  for (int trial = 0; trial < 30000; ++trial)
  {
    const int features = 1 + random() % 4;
    std::vector<std::vector<std::uint32_t>> documents(1 + random() % 4);
    for (auto& document : documents)
    {
      const std::size_t length = 1 + random() % 30;
      for (std::size_t i = 0; i < length; ++i)
      {
        std::uint32_t code = random() % (1u << features);
        if (!document.empty() && code == document.back())
        {
          code = (code + 1) % (1u << features);
        }
        document.push_back(code);
      }
    }
    const Database db = Build(features, documents);
    const SegmentQuery query = RandomQuery(random, features, db, true);
    if (query.Positions.empty())
    {
      continue;
    }
    const int budget = trial % 3 == 0 ? static_cast<int>(1 + random() % 2) : 0;
    withMismatches += budget > 0 ? 1 : 0;
    const auto expected = OracleFuzzy(db, query, budget);
    ASSERT_EQ(FindFuzzyHits(db.Index, db.Starts, query, budget), expected) << "trial " << trial;
    if (budget > 0)
    {
      const auto adaptive = OracleAdaptiveMismatch(db, query, budget);
      ASSERT_EQ(FindAdaptiveHits(db.Index, db.Starts, query, budget), adaptive)
        << "trial " << trial;
      ASSERT_EQ(FindAdaptiveHitsByScan(db.Index, db.Starts, query, budget), adaptive)
        << "trial " << trial;
    }
    if (budget == 0)
    {
      ASSERT_EQ(FindFuzzyHitsByListIntersection(db.Index, db.Starts, query), expected);
      const auto adaptive = OracleAdaptive(db, query);
      ASSERT_EQ(FindAdaptiveHits(db.Index, db.Starts, query), adaptive) << "trial " << trial;
      ASSERT_EQ(FindAdaptiveHitsByRuns(db.Index, db.Starts, query), adaptive) << "trial " << trial;
    }
    nonEmpty += expected.empty() ? 0 : 1;
  }
  EXPECT_GT(nonEmpty, 8000) << "the queries must hit often enough to test something";
  EXPECT_GE(withMismatches, 10000) << "at least 10,000 queries in each mismatch mode";
  EXPECT_GE(30000 - withMismatches, 10000);
}

TEST(HitSearchTest, AgreesWithTheOracleOnRealFeatureSequences)
{
  // Four HDM05 clips through the A.lower features, 10,000 queries cut from them and masked, in
  // every mode.
  Database db{ InvertedIndex(11) };
  for (const char* path : { "hdm05/kickLFront1Reps/HDM_bd_kickLFront1Reps_001_120.amc",
         "hdm05/squat1Reps/HDM_bd_squat1Reps_001_120.amc",
         "hdm05/hopBothLegs1hops/HDM_bd_hopBothLegs1hops_001_120.amc",
         "hdm05/jogLeftCircle4StepsRstart/HDM_bd_jogLeftCircle4StepsRstart_001_120.amc" })
  {
    const Motion motion = test::Load(path);
    FeatureSelection selection;
    FeatureMatrix matrix;
    Diagnostics diagnostics;
    ASSERT_TRUE(ParseFeatureSelection("A.lower", 'A', selection, diagnostics) &&
      ComputeFeatures(motion, selection, matrix, diagnostics));
    db.Index.AppendDocument(SegmentCodes(matrix.Codes));
    db.Starts.push_back(db.Index.SegmentCount());
  }
  std::mt19937 random(7);
  int nonEmpty = 0;
  for (int trial = 0; trial < 10000; ++trial)
  {
    const SegmentQuery query = RandomQuery(random, 11, db, true);
    // m-mismatch: candidates from the lists (FindAdaptiveHits) and from every start (the scan).
    for (int budget : { 1, 2 })
    {
      const auto adaptive = OracleAdaptiveMismatch(db, query, budget);
      ASSERT_EQ(FindAdaptiveHits(db.Index, db.Starts, query, budget), adaptive);
      ASSERT_EQ(FindAdaptiveHitsByScan(db.Index, db.Starts, query, budget), adaptive);
    }
    const auto expected = OracleFuzzy(db, query, 0);
    ASSERT_EQ(FindFuzzyHits(db.Index, db.Starts, query), expected);
    ASSERT_EQ(FindFuzzyHitsByListIntersection(db.Index, db.Starts, query), expected);
    ASSERT_EQ(FindAdaptiveHits(db.Index, db.Starts, query), OracleAdaptive(db, query));
    ASSERT_EQ(FindAdaptiveHitsByRuns(db.Index, db.Starts, query), OracleAdaptive(db, query));
    ASSERT_EQ(FindFuzzyHits(db.Index, db.Starts, query, 1), OracleFuzzy(db, query, 1));
    nonEmpty += expected.empty() ? 0 : 1;
  }
  EXPECT_GT(nonEmpty, 2500);
}
}
