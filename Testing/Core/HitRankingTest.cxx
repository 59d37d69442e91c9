// SPDX-License-Identifier: BSD-3-Clause
// The bounded ranking (HitRanking.h): the lower bound of a hit's trace DTW never exceeds its
// cost, on random traces (and a bound that assumes too short a path does, so the test can tell),
// and a query that keeps K hits costs only what can reach them yet returns exactly the hits,
// scores and order of costing every candidate, on HDM05's traces and on random ones.
#include "TestData.h"

#include "Query/HitRanking.h"
#include "Query/QueryByExample.h"
#include "Query/TraceDtw.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

namespace mocap
{
namespace
{
std::vector<std::uint8_t> RandomColumns(std::mt19937& random, int columns, int features, int stride)
{
  std::vector<std::uint8_t> bytes(static_cast<std::size_t>(columns) * stride, 0);
  // Runs of alike values, as traces have, and noise.
  std::uniform_int_distribution<int> value(0, 255), change(0, 3);
  for (int f = 0; f < features; ++f)
  {
    int level = value(random);
    for (int c = 0; c < columns; ++c)
    {
      level = change(random) == 0 ? value(random) : level;
      bytes[static_cast<std::size_t>(c) * stride + f] = static_cast<std::uint8_t>(level);
    }
  }
  return bytes;
}
}

TEST(HitRankingTest, TheTraceBoundNeverExceedsTheCost)
{
  std::mt19937 random(20261225);
  std::uniform_int_distribution<int> strides(1, 5), length(1, 40), documentLength(2, 90),
    factors(1, 3), coin(0, 1);
  int positive = 0, wrongAbove = 0;
  for (int trial = 0; trial < 3000; ++trial)
  {
    const int stride = 16 * strides(random);
    const int features = std::uniform_int_distribution<int>(1, stride)(random);
    const int n = length(random), columns = documentLength(random), factor = factors(random);
    std::vector<std::uint8_t> example = RandomColumns(random, n, features, stride);
    const std::vector<std::uint8_t> document = RandomColumns(random, columns, features, stride);
    TraceWeights weights;
    if (coin(random))
    {
      weights.assign(stride, 0);
      for (int f = 0; f < features; ++f)
      {
        weights[f] = static_cast<std::uint16_t>(std::uniform_int_distribution<int>(0, 256)(random));
      }
      WeighColumns(example.data(), n, stride, weights, example.data());
    }
    std::vector<std::uint8_t> mask;
    if (coin(random) && coin(random))
    {
      mask.assign(example.size(), 0);
      for (std::size_t k = 0; k < mask.size(); ++k)
      {
        mask[k] = static_cast<int>(k % stride) < features && coin(random) ? 255 : 0;
      }
    }
    TraceColumnCosts costs(
      { example.data(), mask.empty() ? nullptr : mask.data(), n, stride, features }, weights);
    const TraceSpan trace{ document.data(), nullptr, columns, stride, features };
    costs.SetDocument(trace, factor);
    const int compared = costs.DocumentColumns();
    const int first = std::uniform_int_distribution<int>(0, compared - 1)(random);
    const int last = std::uniform_int_distribution<int>(first, compared - 1)(random);
    // The stored envelopes of the blocks the compared columns lie in, as a query reads them.
    FeatureTrace owned;
    owned.Features = features;
    owned.Columns = columns;
    owned.Stride = stride;
    owned.Values = document;
    const FeatureTrace envelopes = TraceEnvelopes(owned);
    std::vector<std::uint8_t> low(stride), high(stride);
    EnvelopeOfBlocks({ envelopes.Data(), nullptr, envelopes.Columns, stride, features },
      first * factor / EnvelopeColumns,
      std::min(columns - 1, last * factor + factor - 1) / EnvelopeColumns, weights, low.data(),
      high.data());
    const int m = last - first + 1;
    const double bound = costs.LowerBound(low.data(), high.data(), m);
    TraceDtwBuffers buffers;
    const double cost = TraceDtw(costs, first, last, buffers);
    ASSERT_LE(bound, cost) << "trial " << trial << ": n " << n << ", m " << m << ", factor "
                           << factor << (weights.empty() ? "" : ", weighed")
                           << (mask.empty() ? "" : ", masked");
    positive += bound > 0;
    // A bound that took the shortest path for the length is wrong, and this test tells.
    wrongAbove += bound * (n + m - 1) / std::max(n, m) > cost;
  }
  EXPECT_GT(positive, 2000) << "the bound says something";
  EXPECT_GT(wrongAbove, 0) << "a wrong bound is caught";
}

namespace
{
// The hits of the query of document `document`'s frames, with the cut `top` and costing every
// candidate (top 0) then cut to `top`, must agree exactly; returns what the bounded one costed.
void ExpectBoundedIsExhaustive(const MotionDatabase& database, const Motion& example,
  QueryOptions options, int top, std::size_t& costed, std::size_t& ranked)
{
  Diagnostics diagnostics;
  QueryResult bounded, every;
  options.Top = top;
  ASSERT_TRUE(RunQuery(database, example, 0, -1, options, bounded, diagnostics))
    << diagnostics.Report();
  options.Top = 0;
  ASSERT_TRUE(RunQuery(database, example, 0, -1, options, every, diagnostics))
    << diagnostics.Report();
  if (static_cast<int>(every.Hits.size()) > top)
  {
    every.Hits.resize(top);
  }
  ASSERT_EQ(bounded.Hits.size(), every.Hits.size()) << example.SourcePath << " top " << top;
  for (std::size_t k = 0; k < every.Hits.size(); ++k)
  {
    const FrameHit& a = bounded.Hits[k];
    const FrameHit& b = every.Hits[k];
    EXPECT_EQ(a.Document, b.Document) << example.SourcePath << " top " << top << " hit " << k;
    EXPECT_EQ(a.StartFrame, b.StartFrame) << example.SourcePath << " hit " << k;
    EXPECT_EQ(a.EndFrame, b.EndFrame) << example.SourcePath << " hit " << k;
    EXPECT_EQ(a.Mismatches, b.Mismatches) << example.SourcePath << " hit " << k;
    EXPECT_EQ(a.Score, b.Score) << example.SourcePath << " hit " << k;
    EXPECT_EQ(a.Relevance, b.Relevance) << example.SourcePath << " hit " << k;
  }
  costed += bounded.Statistics.Costed;
  ranked += bounded.Statistics.Ranked;
}

void ExpectBoundedIsExhaustiveOn(const MotionDatabase& database)
{
  std::size_t costed = 0, ranked = 0;
  for (std::size_t document : { 0, 37, 80, 121, 166, 201 })
  {
    if (document >= database.Documents.size())
    {
      continue;
    }
    const Motion example = test::LoadFile(database.Documents[document].Path);
    for (int top : { 1, 5, 20, 100 })
    {
      QueryOptions automatic; // mocap query's default: chosen features, ranked on traces
      ExpectBoundedIsExhaustive(database, example, automatic, top, costed, ranked);
      QueryOptions chosen; // every candidate costed on the chosen features' traces, no cut
      chosen.Ranking = QueryRanking::ChosenFeatures;
      chosen.MinimumRelevance = 0;
      ExpectBoundedIsExhaustive(database, example, chosen, top, costed, ranked);
    }
  }
  EXPECT_LT(costed, ranked) << "the bounds left candidates uncosted";
}
}

TEST(HitRankingTest, BoundedRankingIsTheExhaustiveOneOnRealTraces)
{
  ExpectBoundedIsExhaustiveOn(test::Hdm05Database());
}

TEST(HitRankingTest, BoundedRankingIsTheExhaustiveOneOnRandomTraces)
{
  MotionDatabase database = test::Hdm05Database();
  std::mt19937 random(12251);
  for (std::size_t d = 0; d < database.Traces.size(); ++d)
  {
    FeatureTrace& trace = database.Traces[d];
    trace = trace.Owned();
    trace.Values = RandomColumns(random, trace.Columns, trace.Features, trace.Stride);
    database.Envelopes[d] = TraceEnvelopes(trace); // in step, as an index keeps them
  }
  ExpectBoundedIsExhaustiveOn(database);
}

} // namespace mocap
