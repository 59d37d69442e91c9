// SPDX-License-Identifier: BSD-3-Clause
// Motion templates (learn, save and load, match), the trace DTW they are matched with, and the
// calibrated relevance of hits, on real HDM05 kicks.
#include "TestData.h"

#include "Core/Motion.h"
#include "Query/MotionTemplate.h"
#include "Query/QueryByExample.h"
#include "Query/ScoreCalibration.h"
#include "Query/TraceDtw.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace mocap
{
namespace
{
const char* const Kicks = "hdm05/kickLFront1Reps/";

// The index of every HDM05 kick and squat, built once.
const MotionDatabase& KicksAndSquats()
{
  static const MotionDatabase database = test::IndexOf(
    { "hdm05/kickLFront1Reps", "hdm05/squat1Reps", "hdm05/jogLeftCircle4StepsRstart" });
  return database;
}

MotionTemplate LearnOf(const std::vector<const Motion*>& clips, Diagnostics& diagnostics)
{
  std::vector<TemplateExample> examples;
  for (const Motion* clip : clips)
  {
    examples.push_back({ clip, 0, -1 });
  }
  MotionTemplate learnt;
  EXPECT_TRUE(LearnTemplate(KicksAndSquats(), examples, TemplateOptions(), learnt, diagnostics))
    << diagnostics.Report();
  return learnt;
}

// Bytes of a fixed linear congruential sequence, for traces of random columns.
class RandomBytes
{
public:
  explicit RandomBytes(std::uint32_t seed)
    : State(seed)
  {
  }
  std::uint8_t operator()()
  {
    this->State = this->State * 1664525u + 1013904223u;
    return static_cast<std::uint8_t>(this->State >> 24);
  }
  // Every feature value of every column of `trace`, column after column.
  void Fill(FeatureTrace& trace)
  {
    for (int c = 0; c < trace.Columns; ++c)
    {
      for (int f = 0; f < trace.Features; ++f)
      {
        trace.Column(c)[f] = (*this)();
      }
    }
  }

private:
  std::uint32_t State;
};
}

TEST(TraceDtwTest, AlikeStretchesCostNothingAndMaskedCellsDoNotCount)
{
  FeatureTrace a = FeatureTrace::Zero(3, 4), b = FeatureTrace::Zero(3, 6);
  for (int c = 0; c < 4; ++c)
  {
    a.Column(c)[0] = static_cast<std::uint8_t>(60 * c);
    a.Column(c)[1] = 255;
  }
  // b is a slowed down by half, with feature 2 full on where a has it off.
  for (int c = 0; c < 6; ++c)
  {
    b.Column(c)[0] = a.Column(c * 4 / 6)[0];
    b.Column(c)[1] = 255;
    b.Column(c)[2] = 255;
  }
  const auto span = [](const FeatureTrace& t, const std::uint8_t* mask = nullptr) {
    return TraceSpan{ t.Values.data(), mask, t.Columns, t.Stride, t.Features };
  };
  EXPECT_EQ(TraceDtw(span(a), span(a)), 0.0);
  // Feature 2 differs by 1 everywhere: a third of the mean, whatever the warping.
  EXPECT_NEAR(TraceDtw(span(a), span(b)), 1.0 / 3.0, 1e-6);
  // Masked, feature 2 does not count, and the slowed-down copy costs nothing.
  FeatureTrace mask = FeatureTrace::Zero(3, 4);
  for (int c = 0; c < 4; ++c)
  {
    mask.Column(c)[0] = mask.Column(c)[1] = 255;
  }
  EXPECT_NEAR(TraceDtw(span(a, mask.Values.data()), span(b)), 0.0, 1e-6);
  // Weighing feature 2 down to a quarter: it counts a quarter as much as the others.
  TraceWeights weights(a.Stride, 0);
  weights[0] = weights[1] = 256;
  weights[2] = 64;
  FeatureTrace weighed = a;
  WeighColumns(a.Values.data(), a.Columns, a.Stride, weights, weighed.Values.data());
  EXPECT_NEAR(TraceDtw(span(weighed), span(b), weights), 0.25 / 2.25, 0.01);
  // A document compared three times coarser column by column costs what its coarser trace does.
  FeatureTrace long_ = FeatureTrace::Zero(3, 17);
  for (int c = 0; c < 17; ++c)
  {
    long_.Column(c)[0] = static_cast<std::uint8_t>(15 * c);
    long_.Column(c)[2] = static_cast<std::uint8_t>(c % 3 == 0 ? 255 : 0);
  }
  const FeatureTrace coarse = CoarserTrace(long_, 3);
  EXPECT_EQ(coarse.Columns, 6);
  TraceColumnCosts lazily(span(a), {});
  lazily.SetDocument(span(long_), 3);
  EXPECT_EQ(lazily.DocumentColumns(), 6);
  TraceDtwBuffers buffers;
  EXPECT_DOUBLE_EQ(TraceDtw(lazily, 1, 5, buffers),
    TraceDtw(span(a), TraceSpan{ coarse.Column(1), nullptr, 5, coarse.Stride, coarse.Features }));

  // The path runs from corner to corner.
  const auto path = TracePath(span(a), span(b));
  ASSERT_FALSE(path.empty());
  EXPECT_EQ(path.front(), std::make_pair(0, 0));
  EXPECT_EQ(path.back(), std::make_pair(3, 5));
}

// The SIMD column kernels (SSE2 or AVX2, by processor), the fixed-point costs and the integer
// DTW against a plain DTW in doubles, on 70 features (sets A and B's count) of random bytes;
// three example columns, so that the band holds every cell.
TEST(TraceDtwTest, FastKernelsAgreeWithAPlainDtw)
{
  RandomBytes random(12345);
  FeatureTrace a = FeatureTrace::Zero(70, 3), b = FeatureTrace::Zero(70, 11);
  random.Fill(a);
  random.Fill(b);
  const auto cost = [&](int i, int j)
  {
    double sum = 0;
    for (int f = 0; f < 70; ++f)
    {
      sum += std::abs(a.Column(i)[f] - b.Column(j)[f]);
    }
    return sum / (255.0 * 70);
  };
  // Cheapest path (cost, then length) over the whole grid.
  const int n = a.Columns, m = b.Columns;
  std::vector<std::pair<double, int>> total(n * m);
  for (int j = 0; j < m; ++j)
  {
    for (int i = 0; i < n; ++i)
    {
      std::pair<double, int> best{ i == 0 && j == 0 ? 0.0 : 1e300, 0 };
      if (i > 0 && j > 0)
      {
        best = std::min(best, total[(i - 1) * m + j - 1]);
      }
      if (j > 0)
      {
        best = std::min(best, total[i * m + j - 1]);
      }
      if (i > 0)
      {
        best = std::min(best, total[(i - 1) * m + j]);
      }
      total[i * m + j] = { best.first + cost(i, j), best.second + 1 };
    }
  }
  const std::pair<double, int> path = total[n * m - 1];
  const auto span = [](const FeatureTrace& t) {
    return TraceSpan{ t.Values.data(), nullptr, t.Columns, t.Stride, t.Features };
  };
  EXPECT_NEAR(TraceDtw(span(a), span(b)), path.first / path.second, 1e-5);
  // One column against one: the kernel's distance alone.
  EXPECT_NEAR(TraceDtw(TraceSpan{ a.Column(1), nullptr, 1, a.Stride, 70 },
                TraceSpan{ b.Column(7), nullptr, 1, b.Stride, 70 }),
    cost(1, 7), 1e-5);

  // Coarser columns are rounded means, whatever the count.
  for (int factor : { 2, 3, 4, 11 })
  {
    const FeatureTrace coarse = CoarserTrace(b, factor);
    for (int c = 0; c < coarse.Columns; ++c)
    {
      const int from = c * factor, to = std::min(b.Columns, from + factor);
      for (int f = 0; f < 70; ++f)
      {
        int sum = 0;
        for (int k = from; k < to; ++k)
        {
          sum += b.Column(k)[f];
        }
        ASSERT_EQ(coarse.Column(c)[f], (sum + (to - from) / 2) / (to - from))
          << "factor " << factor << ", column " << c << ", feature " << f;
      }
    }
  }
}

// Ranking shares one TraceColumnCosts over a document's hits, each DTW band computing only the
// rows it reads, the rest when a later hit asks for them: every stretch, in an order whose bands
// reach past both ends of what is computed, costs what it costs with costs of its own; weighed
// and at a coarser rate as ranking compares long examples.
TEST(TraceDtwTest, SharedColumnCostsGiveEachStretchItsOwnCost)
{
  RandomBytes random(777);
  FeatureTrace example = FeatureTrace::Zero(70, 30), document = FeatureTrace::Zero(70, 240);
  random.Fill(example);
  random.Fill(document);
  TraceWeights weights(example.Stride, 0);
  for (int f = 0; f < example.Features; ++f)
  {
    weights[f] = static_cast<std::uint16_t>(1 + random());
  }
  WeighColumns(
    example.Values.data(), example.Columns, example.Stride, weights, example.Values.data());
  const TraceSpan exampleSpan{ example.Values.data(), nullptr, example.Columns, example.Stride,
    example.Features };
  const TraceSpan documentSpan{ document.Values.data(), nullptr, document.Columns, document.Stride,
    document.Features };
  const std::vector<std::pair<int, int>> stretches = { { 40, 69 }, { 20, 59 }, { 55, 100 },
    { 0, 29 }, { 41, 50 }, { 30, 119 }, { 90, 119 }, { 10, 14 } };
  for (const int factor : { 1, 2 })
  {
    SCOPED_TRACE(factor);
    TraceColumnCosts shared(exampleSpan, weights);
    shared.SetDocument(documentSpan, factor);
    TraceDtwBuffers buffers;
    for (const auto& [first, last] : stretches)
    {
      TraceColumnCosts own(exampleSpan, weights);
      own.SetDocument(documentSpan, factor);
      TraceDtwBuffers ownBuffers;
      EXPECT_EQ(TraceDtw(shared, first, last, buffers), TraceDtw(own, first, last, ownBuffers))
        << "columns " << first << " to " << last;
    }
    for (int c = 0; c < shared.DocumentColumns(); ++c)
    {
      TraceColumnCosts own(exampleSpan, weights);
      own.SetDocument(documentSpan, factor);
      const std::uint32_t* expected = own.Column(c);
      const std::uint32_t* costs = shared.Column(c);
      ASSERT_TRUE(std::equal(expected, expected + example.Columns, costs)) << "column " << c;
    }
  }
}

TEST(MotionTemplateTest, OneExampleIsItsOwnTraceEveryCellReliable)
{
  const Motion kick = test::Load(std::string(Kicks) + "HDM_bd_kickLFront1Reps_001_120.amc");
  Diagnostics diagnostics;
  const MotionTemplate learnt = LearnOf({ &kick }, diagnostics);
  EXPECT_EQ(learnt.Examples, 1);
  EXPECT_EQ(learnt.Columns, TraceColumns(kick.FrameCount, kick.FrameRate));
  EXPECT_EQ(learnt.FeatureCount(), 79) << "every feature of sets A, B and C";
  EXPECT_EQ(learnt.MaskedFraction(), 0.0);
  EXPECT_EQ(learnt.SearchFeatures.rfind("A.footLeftLift;", 0), 0u) << learnt.SearchFeatures;
  ASSERT_EQ(learnt.Activity.size(), 79u);
  // Its values are the example's trace.
  ExampleFeatures described;
  ASSERT_TRUE(DescribeExample(KicksAndSquats(), kick, 0, -1, described, diagnostics));
  for (int c = 0; c < learnt.Columns; ++c)
  {
    for (int f = 0; f < learnt.FeatureCount(); ++f)
    {
      ASSERT_NEAR(learnt.Values[std::size_t(c) * learnt.FeatureCount() + f],
        described.Trace.Column(c)[f] / 255.0, 1e-6);
    }
  }
}

TEST(MotionTemplateTest, ThreeKicksMaskWhatTheyDisagreeOnAndFindKicksOfOtherActors)
{
  std::vector<Motion> kicks;
  for (const char* take : { "HDM_bd_kickLFront1Reps_001_120.amc",
         "HDM_bd_kickLFront1Reps_002_120.amc", "HDM_bd_kickLFront1Reps_003_120.amc" })
  {
    kicks.push_back(test::Load(std::string(Kicks) + take));
  }
  Diagnostics diagnostics;
  const MotionTemplate learnt = LearnOf({ &kicks[0], &kicks[1], &kicks[2] }, diagnostics);
  EXPECT_EQ(learnt.Examples, 3);
  EXPECT_GT(learnt.MaskedFraction(), 0.01);
  EXPECT_LT(learnt.MaskedFraction(), 0.5);
  // The template lasts about as long as a kick (the median example's length).
  EXPECT_GT(learnt.Seconds(), 1.0);
  EXPECT_LT(learnt.Seconds(), 2.5);

  QueryOptions options;
  options.Top = 0;
  options.MinimumRelevance = 0; // every candidate
  QueryResult result;
  ASSERT_TRUE(RunTemplateQuery(KicksAndSquats(), learnt, options, result, diagnostics))
    << diagnostics.Report();
  EXPECT_EQ(result.Features, learnt.SearchFeatures);
  // Of the ten best hits outside bd's own takes, most are kicks of bk and dg (9 measured).
  int others = 0, kicksFound = 0;
  for (const FrameHit& hit : result.Hits)
  {
    const std::string& path = KicksAndSquats().Documents[hit.Document].Path;
    if (path.find("HDM_bd_") != std::string::npos)
    {
      continue;
    }
    kicksFound += path.find("kickLFront1Reps") != std::string::npos;
    if (++others == 10)
    {
      break;
    }
  }
  EXPECT_GE(kicksFound, 8);
}

TEST(MotionTemplateTest, SavedAndLoadedTemplatesMatchAndDamageIsRefused)
{
  const Motion a = test::Load(std::string(Kicks) + "HDM_bk_kickLFront1Reps_007_120.amc");
  const Motion b = test::Load(std::string(Kicks) + "HDM_bk_kickLFront1Reps_008_120.amc");
  Diagnostics diagnostics;
  MotionTemplate learnt = LearnOf({ &a, &b }, diagnostics);
  learnt.Label = "kickLFront1Reps";
  const std::string folder = test::MakeTemporaryFolder("template");
  const std::string path = folder + "/kick.mocaptpl";
  ASSERT_TRUE(SaveTemplate(learnt, path, diagnostics)) << diagnostics.Report();
  MotionTemplate loaded;
  ASSERT_TRUE(LoadTemplate(path, loaded, diagnostics)) << diagnostics.Report();
  EXPECT_EQ(loaded.Label, learnt.Label);
  EXPECT_EQ(loaded.Groups, learnt.Groups);
  EXPECT_EQ(loaded.GroupFeatures, learnt.GroupFeatures);
  EXPECT_EQ(loaded.Features, learnt.Features);
  EXPECT_EQ(loaded.SearchFeatures, learnt.SearchFeatures);
  EXPECT_EQ(loaded.Examples, 2);
  EXPECT_EQ(loaded.Columns, learnt.Columns);
  EXPECT_EQ(loaded.Reliable, learnt.Reliable);
  ASSERT_EQ(loaded.Values.size(), learnt.Values.size());
  for (std::size_t k = 0; k < loaded.Values.size(); ++k)
  {
    ASSERT_NEAR(loaded.Values[k], learnt.Values[k], 5e-4);
  }
  // Written again, the text is the same: the round trip is stable.
  EXPECT_EQ(SerializeTemplate(loaded), SerializeTemplate(learnt));
  // The loaded one finds what the learnt one finds, in the same order.
  QueryOptions options;
  QueryResult fromLearnt, fromLoaded;
  ASSERT_TRUE(RunTemplateQuery(KicksAndSquats(), learnt, options, fromLearnt, diagnostics));
  ASSERT_TRUE(RunTemplateQuery(KicksAndSquats(), loaded, options, fromLoaded, diagnostics));
  ASSERT_EQ(fromLoaded.Hits.size(), fromLearnt.Hits.size());
  for (std::size_t r = 0; r < std::min<std::size_t>(5, fromLoaded.Hits.size()); ++r)
  {
    EXPECT_EQ(fromLoaded.Hits[r].Document, fromLearnt.Hits[r].Document);
  }

  // A changed value breaks the checksum, reported with the file and the checksum's line.
  std::string text = SerializeTemplate(learnt);
  const std::size_t values = text.find("\nvalues\n") + 8;
  text[values] = text[values] == '0' ? '1' : '0';
  MotionTemplate damaged;
  Diagnostics damage;
  EXPECT_FALSE(ParseTemplate(text, "kick.mocaptpl", damaged, damage));
  EXPECT_NE(damage.FirstError().find("kick.mocaptpl:"), std::string::npos) << damage.FirstError();
  EXPECT_NE(
    damage.FirstError().find("expected the checksum of the lines before it"), std::string::npos)
    << damage.FirstError();
  Diagnostics truncated;
  EXPECT_FALSE(ParseTemplate(text.substr(0, values), "kick.mocaptpl", damaged, truncated));
  EXPECT_NE(truncated.FirstError().find("ending in a checksum line"), std::string::npos)
    << truncated.FirstError();

  // A template of other groups is refused by the index, naming both.
  MotionTemplate other = learnt;
  other.Groups = { "B.lower" };
  QueryResult refused;
  Diagnostics mismatch;
  EXPECT_FALSE(RunTemplateQuery(KicksAndSquats(), other, options, refused, mismatch));
  EXPECT_NE(mismatch.FirstError().find("expected a template of the index's feature groups"),
    std::string::npos)
    << mismatch.FirstError();
}

TEST(ScoreCalibrationTest, RelevanceFallsWithCostAndTheCutOffKeepsTheLikelyHits)
{
  // Cheaper than the nearest misses and the median stretch is likely relevant; as costly as the
  // median, hardly; the cheaper, the likelier.
  const BackgroundCost background{ 0.25, 0.2 };
  EXPECT_GT(HitRelevance(0.05, background), 0.95);
  EXPECT_LT(HitRelevance(0.25, background), 0.01);
  EXPECT_GT(HitRelevance(0.15, background), HitRelevance(0.15, BackgroundCost{ 0.25, 0.1 }));
  for (double score = 0.01; score < 0.3; score += 0.01)
  {
    EXPECT_GE(HitRelevance(score, background), HitRelevance(score + 0.01, background)) << score;
  }

  const Motion kick = test::Load(std::string(Kicks) + "HDM_bd_kickLFront1Reps_001_120.amc");
  QueryOptions every;
  every.MinimumRelevance = 0; // every candidate, as eval ranks them
  every.Top = 0;
  QueryResult all, likely;
  Diagnostics diagnostics;
  ASSERT_TRUE(RunQuery(KicksAndSquats(), kick, 0, -1, every, all, diagnostics));
  QueryOptions cut = every;
  cut.MinimumRelevance = 0.5;
  ASSERT_TRUE(RunQuery(KicksAndSquats(), kick, 0, -1, cut, likely, diagnostics));
  ASSERT_FALSE(likely.Hits.empty());
  EXPECT_LT(likely.Hits.size(), all.Hits.size() / 4);
  // The likely hits are the best-ranked ones, all kicks, their relevance falling with rank.
  for (std::size_t r = 0; r < likely.Hits.size(); ++r)
  {
    EXPECT_GE(likely.Hits[r].Relevance, 0.5);
    EXPECT_EQ(likely.Hits[r].Document, all.Hits[r].Document);
    EXPECT_NE(KicksAndSquats().Documents[likely.Hits[r].Document].Path.find("kickLFront1Reps"),
      std::string::npos);
  }
  EXPECT_LT(all.Hits[likely.Hits.size()].Relevance, 0.5);
}
}
