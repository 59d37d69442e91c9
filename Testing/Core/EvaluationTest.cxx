// SPDX-License-Identifier: BSD-3-Clause
// Retrieval evaluation: scores of hand-made rankings, labels from the shared table and from
// HDM05's file-name pattern, and a leave-one-out run over real HDM05 recordings.
#include "TestData.h"

#include "Evaluation/Evaluation.h"
#include "Index/IndexBuilder.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace mocap
{
namespace fs = std::filesystem;
TEST(RetrievalScoresTest, EachRelevantClipCountsOnce)
{
  // Ranks 1 and 3 find clips 3 and 5; rank 2 is irrelevant; rank 4 finds clip 3 again.
  const RetrievalScores s = RetrievalScores::FromRanking({ 3, -1, 5, 3 }, 4);
  EXPECT_EQ(s.Returned, 4);
  EXPECT_EQ(s.RelevantReturned, 2);
  EXPECT_DOUBLE_EQ(s.Precision, 0.5);
  EXPECT_DOUBLE_EQ(s.Recall, 0.5);
  EXPECT_DOUBLE_EQ(s.F1, 0.5);
  EXPECT_DOUBLE_EQ(s.AveragePrecision, (1.0 / 1 + 2.0 / 3) / 4);
  // Recall 0.25 at rank 1 (precision 1), 0.5 at rank 3 (2/3), never more.
  EXPECT_DOUBLE_EQ(s.InterpolatedPrecision[0], 1.0);
  EXPECT_DOUBLE_EQ(s.InterpolatedPrecision[2], 1.0);
  EXPECT_DOUBLE_EQ(s.InterpolatedPrecision[3], 2.0 / 3);
  EXPECT_DOUBLE_EQ(s.InterpolatedPrecision[5], 2.0 / 3);
  EXPECT_DOUBLE_EQ(s.InterpolatedPrecision[6], 0.0);
  const RetrievalScores none = RetrievalScores::FromRanking({}, 3);
  EXPECT_EQ(none.Precision, 0.0);
  EXPECT_EQ(none.F1, 0.0);
  const RetrievalScores perfect = RetrievalScores::FromRanking({ 0, 1 }, 2);
  EXPECT_DOUBLE_EQ(perfect.AveragePrecision, 1.0);
  const RetrievalScores mean = RetrievalScores::Mean({ s, perfect });
  EXPECT_DOUBLE_EQ(mean.Precision, 0.75);
  EXPECT_EQ(mean.Returned, 6);
}

// Precision at k counts distinct relevant clips among the first k hits over k; a short list
// counts its missing ranks as misses; R-precision cuts at the relevant count.
TEST(RetrievalScoresTest, PrecisionAtKAndRPrecision)
{
  const RetrievalScores s = RetrievalScores::FromRanking({ 3, -1, 5, 3 }, 4);
  EXPECT_DOUBLE_EQ(s.PrecisionAt1, 1.0);
  EXPECT_DOUBLE_EQ(s.PrecisionAt5, 2.0 / 5);
  EXPECT_DOUBLE_EQ(s.PrecisionAt10, 2.0 / 10);
  EXPECT_DOUBLE_EQ(s.RPrecision, 2.0 / 4); // the duplicate at rank 4 finds nothing new
  const RetrievalScores late = RetrievalScores::FromRanking({ -1, -1, 7, 8, 9, 4 }, 3);
  EXPECT_DOUBLE_EQ(late.PrecisionAt1, 0.0);
  EXPECT_DOUBLE_EQ(late.PrecisionAt5, 3.0 / 5);
  EXPECT_DOUBLE_EQ(late.RPrecision, 1.0 / 3);
  const RetrievalScores none = RetrievalScores::FromRanking({}, 3);
  EXPECT_EQ(none.PrecisionAt1, 0.0);
  EXPECT_EQ(none.RPrecision, 0.0);
  const RetrievalScores mean = RetrievalScores::Mean({ s, late });
  EXPECT_DOUBLE_EQ(mean.PrecisionAt5, 0.5);
  EXPECT_DOUBLE_EQ(mean.RPrecision, (0.5 + 1.0 / 3) / 2);
}

TEST(RetrievalScoresTest, OverlapByHalfOfTheShorter)
{
  EXPECT_TRUE(OverlapsByHalf(0, 99, 50, 60)); // contained
  EXPECT_TRUE(OverlapsByHalf(0, 9, 5, 100));  // 5 of the shorter 10
  EXPECT_FALSE(OverlapsByHalf(0, 9, 6, 100)); // 4 of 10
  EXPECT_FALSE(OverlapsByHalf(0, 9, 10, 20)); // disjoint
  EXPECT_TRUE(OverlapsByHalf(10, 20, 0, 10) == OverlapsByHalf(0, 10, 10, 20));
}

TEST(ClipLabelsTest, TableAndFileNamePattern)
{
  ClipLabels labels;
  Diagnostics diagnostics;
  ASSERT_TRUE(labels.ReadTable(test::DataPath("labels.tsv"), diagnostics)) << diagnostics.Report();
  EXPECT_EQ(labels.TableSize(), 482u);
  ClipLabel label;
  ASSERT_TRUE(labels.Find(test::DataPath("hdm05/squat1Reps/HDM_bd_squat1Reps_001_120.amc"), label));
  EXPECT_EQ(label.Label, "squat1Reps");
  EXPECT_EQ(label.Subject, "bd");
  ASSERT_TRUE(labels.Find(test::DataPath("bandai-ds1/data/dataset-1_bow_angry_001.bvh"), label));
  EXPECT_EQ(label.Label, "bow");
  EXPECT_FALSE(labels.Find("/elsewhere/HDM_bk_grabHighR_003_120.amc", label));

  ClipLabels pattern;
  ASSERT_TRUE(pattern.SetPattern("HDM_<subject>_<label>_<take>_<rate>", diagnostics));
  ASSERT_TRUE(pattern.Find("/elsewhere/HDM_bk_grabHighR_003_120.amc", label));
  EXPECT_EQ(label.Label, "grabHighR");
  EXPECT_EQ(label.Subject, "bk");
  EXPECT_FALSE(pattern.Find("/elsewhere/07_01.bvh", label));
  EXPECT_FALSE(pattern.SetPattern("HDM_<subject>_<take", diagnostics));
  EXPECT_EQ(diagnostics.FirstError(),
    "label-pattern: expected '<name>' placeholders closed by '>', found '<take'");

  const std::string folder = test::MakeTemporaryFolder("labels");
  std::ofstream(folder + "/bad.tsv") << "file\tclass\nx.bvh\twalk\n";
  Diagnostics bad;
  EXPECT_FALSE(ClipLabels().ReadTable(folder + "/bad.tsv", bad));
  EXPECT_EQ(bad.FirstError(),
    folder +
      "/bad.tsv:1: expected a tab-separated header naming 'path' and 'label' columns, found "
      "'file?class'");

  // Lone CR line ends (classic Mac OS) read like LF; a row's path is relative to the table.
  std::ofstream(folder + "/x.bvh");
  std::ofstream(folder + "/y.bvh");
  std::ofstream(folder + "/cr.tsv", std::ios::binary) << "path\tlabel\rx.bvh\twalk\r\ry.bvh\trun";
  ClipLabels cr;
  ASSERT_TRUE(cr.ReadTable(folder + "/cr.tsv", diagnostics)) << diagnostics.Report();
  EXPECT_EQ(cr.TableSize(), 2u);
  ASSERT_TRUE(cr.Find(folder + "/./y.bvh", label));
  EXPECT_EQ(label.Label, "run");
}

// Issue 31, finding 9: a table a spreadsheet saved (a byte order mark) reads; a recording
// labelled twice differently is an error naming both rows (the last row won); rows naming files
// that do not exist are each a warning, and counted (they were dropped silently).
TEST(ClipLabelsTest, BomsConflictingRowsAndMissingFilesAreSaid)
{
  const std::string folder = test::MakeTemporaryFolder("labels-rows");
  std::ofstream(folder + "/walk.bvh");
  std::ofstream(folder + "/run.bvh");
  std::ofstream(folder + "/bom.tsv") << "\xEF\xBB\xBFpath\tlabel\tsubject\nwalk.bvh\twalk\t07\n"
                                     << "gone.bvh\twalk\t07\nrun.bvh\trun\t07\nwalk.bvh\twalk\t07\n"
                                     << "also-gone.bvh\trun\t08\n";
  ClipLabels labels;
  Diagnostics diagnostics;
  ASSERT_TRUE(labels.ReadTable(folder + "/bom.tsv", diagnostics)) << diagnostics.Report();
  EXPECT_EQ(labels.TableSize(), 2u);
  EXPECT_EQ(diagnostics.Report(),
    "warning: " + folder + "/bom.tsv:3: the row names " + folder +
      "/gone.bvh, which does not exist: ignored\n" + "warning: " + folder +
      "/bom.tsv:6: the row names " + folder + "/also-gone.bvh, which does not exist: ignored\n" +
      "warning: " + folder + "/bom.tsv: 2 rows name files that do not exist; they were ignored\n");

  std::ofstream(folder + "/twice.tsv") << "path\tlabel\nwalk.bvh\twalk\nrun.bvh\trun\n"
                                       << "./walk.bvh\trun\n";
  Diagnostics twice;
  EXPECT_FALSE(ClipLabels().ReadTable(folder + "/twice.tsv", twice));
  EXPECT_EQ(twice.FirstError(),
    folder +
      "/twice.tsv:4: expected one label per recording, found 'run' for ./walk.bvh, which line 2 "
      "labels 'walk'");
  fs::remove_all(folder);
}

namespace
{
// HDM05's squats and left front kicks indexed once, labelled by file name, one clip per
// recording.
class SquatsAndKicks : public ::testing::Test
{
protected:
  static void SetUpTestSuite()
  {
    Database = new MotionDatabase(test::IndexOf({ "hdm05/squat1Reps", "hdm05/kickLFront1Reps" }));
    Labels = new ClipLabels();
    Diagnostics diagnostics;
    EXPECT_TRUE(Labels->SetPattern("HDM_<subject>_<label>_<take>_<rate>", diagnostics));
    Clips = new std::vector<EvaluationClip>(ClipsOfDatabase(*Database, *Labels));
  }
  static void TearDownTestSuite()
  {
    delete Database;
    delete Labels;
    delete Clips;
  }
  static MotionDatabase* Database;
  static ClipLabels* Labels;
  static std::vector<EvaluationClip>* Clips;
};
MotionDatabase* SquatsAndKicks::Database = nullptr;
ClipLabels* SquatsAndKicks::Labels = nullptr;
std::vector<EvaluationClip>* SquatsAndKicks::Clips = nullptr;
}

// Leave-one-out over two HDM05 classes with knee and torso features: squats find squats, and the
// query's own recording is never among its hits.
TEST_F(SquatsAndKicks, LeaveOneOutScoresSquatsAndLeavesTheQueryOut)
{
  const MotionDatabase& database = *Database;
  const std::vector<EvaluationClip>& clips = *Clips;
  Diagnostics diagnostics;
  ASSERT_EQ(clips.size(), 54u);

  QueryOptions query;
  query.Features = "A.kneeRightAngle,A.kneeLeftAngle,A.torsoBent";
  query.Mismatches = 1;
  query.Top = 0;
  query.MinimumRelevance = 0; // every candidate, as eval ranks them
  std::size_t ownDocumentHits = 0;
  const Retriever index = IndexRetriever(database, query);
  const Retriever spy = [&](const Motion& example, int first, int last,
                          const std::vector<QueryOptions::Example>& more,
                          std::vector<FrameHit>& hits, Diagnostics& errors)
  {
    const bool ok = index(example, first, last, more, hits, errors);
    for (const FrameHit& hit : hits)
    {
      ownDocumentHits += database.Documents[hit.Document].Path == example.SourcePath;
    }
    return ok;
  };
  EvaluationReport report;
  ASSERT_TRUE(
    EvaluateRetrieval(database, clips, clips, spy, EvaluationOptions(), report, diagnostics))
    << diagnostics.Report();
  ASSERT_EQ(report.Queries.size(), 54u);
  ASSERT_EQ(report.Classes.size(), 2u);
  EXPECT_EQ(report.Classes[0].Label, "kickLFront1Reps");
  EXPECT_EQ(report.Classes[1].Label, "squat1Reps");
  EXPECT_GT(ownDocumentHits, 40u) << "the index finds each query's own recording";
  for (const QueryOutcome& outcome : report.Queries)
  {
    const bool squat = clips[outcome.Query].Label.Label == "squat1Reps";
    EXPECT_EQ(outcome.Scores.Relevant, squat ? 35 : 17) << "its own clip left out";
  }
  const RetrievalScores& squats = report.Classes[1].Mean;
  std::printf("squats P=%.3f R=%.3f AP=%.3f; kicks P=%.3f R=%.3f AP=%.3f\n", squats.Precision,
    squats.Recall, squats.AveragePrecision, report.Classes[0].Mean.Precision,
    report.Classes[0].Mean.Recall, report.Classes[0].Mean.AveragePrecision);
  EXPECT_GT(squats.Precision, 0.5);
  EXPECT_GT(squats.Recall, 0.3);

  // Cross-subject: an HDM_bd query may not retrieve bd recordings, nor count them as relevant.
  EvaluationOptions cross;
  cross.CrossSubject = true;
  EvaluationReport crossReport;
  ASSERT_TRUE(EvaluateRetrieval(database, clips, clips, index, cross, crossReport, diagnostics));
  for (const QueryOutcome& outcome : crossReport.Queries)
  {
    const EvaluationClip& clip = clips[outcome.Query];
    int sameClassOtherSubjects = 0;
    for (const EvaluationClip& other : clips)
    {
      sameClassOtherSubjects +=
        other.Label.Label == clip.Label.Label && other.Label.Subject != clip.Label.Subject;
    }
    EXPECT_EQ(outcome.Scores.Relevant, sameClassOtherSubjects);
  }
}

// Three examples per query: the query and the next two clips of its class, all three left out.
TEST_F(SquatsAndKicks, FurtherExamplesComeFromTheQuerysClassAndAreLeftOut)
{
  const MotionDatabase& database = *Database;
  const std::vector<EvaluationClip>& clips = *Clips;
  Diagnostics diagnostics;
  QueryOptions query;
  query.MinimumRelevance = 0; // every candidate, as eval ranks them
  query.Top = 0;
  const Retriever index = IndexRetriever(database, query);
  std::size_t calls = 0, furtherOfOtherClass = 0, furtherOfOwnDocument = 0;
  std::size_t hitsInExampleDocuments = 0;
  const Retriever spy = [&](const Motion& example, int first, int last,
                          const std::vector<QueryOptions::Example>& more,
                          std::vector<FrameHit>& hits, Diagnostics& errors)
  {
    ++calls;
    EXPECT_EQ(more.size(), 2u);
    for (const QueryOptions::Example& other : more)
    {
      ClipLabel label, own;
      Labels->Find(other.Clip->SourcePath, label);
      Labels->Find(example.SourcePath, own);
      furtherOfOtherClass += label.Label != own.Label;
      furtherOfOwnDocument += other.Clip->SourcePath == example.SourcePath;
    }
    const bool ok = index(example, first, last, more, hits, errors);
    for (const FrameHit& hit : hits)
    {
      for (const QueryOptions::Example& other : more)
      {
        hitsInExampleDocuments += database.Documents[hit.Document].Path == other.Clip->SourcePath;
      }
    }
    return ok;
  };
  EvaluationOptions three;
  three.ExamplesPerQuery = 3;
  EvaluationReport report;
  ASSERT_TRUE(EvaluateRetrieval(database, clips, clips, spy, three, report, diagnostics))
    << diagnostics.Report();
  EXPECT_EQ(calls, clips.size());
  EXPECT_EQ(furtherOfOtherClass, 0u);
  EXPECT_EQ(furtherOfOwnDocument, 0u);
  EXPECT_GT(hitsInExampleDocuments, 0u) << "the index finds the further examples...";
  for (const QueryOutcome& outcome : report.Queries)
  {
    const bool squat = clips[outcome.Query].Label.Label == "squat1Reps";
    EXPECT_EQ(outcome.Scores.Relevant, squat ? 33 : 15) << "...but they are left out";
  }

  // Across subjects the further examples are the query's own subject's.
  three.CrossSubject = true;
  std::size_t otherSubject = 0;
  const Retriever subjects = [&](const Motion& example, int first, int last,
                               const std::vector<QueryOptions::Example>& more,
                               std::vector<FrameHit>& hits, Diagnostics& errors)
  {
    ClipLabel own;
    Labels->Find(example.SourcePath, own);
    for (const QueryOptions::Example& other : more)
    {
      ClipLabel label;
      Labels->Find(other.Clip->SourcePath, label);
      otherSubject += label.Subject != own.Subject;
    }
    return index(example, first, last, more, hits, errors);
  };
  ASSERT_TRUE(EvaluateRetrieval(database, clips, clips, subjects, three, report, diagnostics));
  EXPECT_EQ(otherSubject, 0u);
}

// The baseline with several examples: every example's DTW hits merged by cost, overlaps dropped.
TEST(EvaluationTest, DtwMergesTheHitsOfEveryExampleByCost)
{
  const MotionDatabase database = test::IndexOf({ "hdm05/squat1Reps" });
  std::vector<PoseSequence> poses;
  Diagnostics diagnostics;
  ASSERT_TRUE(LoadDocumentPoses(database, LoadOptions(), 4, poses, diagnostics))
    << diagnostics.Report();
  PoseDtwOptions options;
  options.Top = 10;
  const Retriever dtw = DtwRetriever(poses, 4, options);
  const Motion first = test::LoadFile(database.Documents[0].Path);
  const Motion second = test::LoadFile(database.Documents[20].Path);
  std::vector<FrameHit> alone, other, merged;
  ASSERT_TRUE(dtw(first, 0, -1, {}, alone, diagnostics));
  ASSERT_TRUE(dtw(second, 0, -1, {}, other, diagnostics));
  ASSERT_TRUE(dtw(first, 0, -1, { { &second, 0, -1 } }, merged, diagnostics));
  ASSERT_FALSE(alone.empty());
  ASSERT_FALSE(other.empty());
  ASSERT_EQ(merged.size(), 10u);
  EXPECT_EQ(merged.front().Score, std::min(alone.front().Score, other.front().Score));
  for (std::size_t i = 0; i < merged.size(); ++i)
  {
    EXPECT_TRUE(i == 0 || merged[i - 1].Score <= merged[i].Score) << "cheapest first";
    for (std::size_t j = 0; j < i; ++j)
    {
      const int common = std::min(merged[i].EndFrame, merged[j].EndFrame) -
        std::max(merged[i].StartFrame, merged[j].StartFrame) + 1;
      const int shorter = std::min(merged[i].EndFrame - merged[i].StartFrame,
                            merged[j].EndFrame - merged[j].StartFrame) +
        1;
      EXPECT_FALSE(merged[i].Document == merged[j].Document && common > 0.5 * shorter)
        << "no two hits overlap by more than half";
    }
  }
  // Each example finds its own recording best; merged, both are among the hits.
  const auto finds = [&](std::size_t document)
  {
    return std::any_of(
      merged.begin(), merged.end(), [&](const FrameHit& hit) { return hit.Document == document; });
  };
  EXPECT_TRUE(finds(0));
  EXPECT_TRUE(finds(20));
}

// Issue 32: a query whose class has no other clip has no average precision; it is left out of
// every mean (it counted as AP 0) and counted. Each query's false hits among its first 10 are
// counted by the class they lie on: what tells a user why a class fails.
TEST_F(SquatsAndKicks, QueriesWithoutARelevantClipAreLeftOutAndFalseHitsAreCounted)
{
  const MotionDatabase& database = *Database;
  std::vector<EvaluationClip> clips = *Clips;
  const std::string lonelyPath = clips.front().Path;
  clips.front().Label.Label = "lonely"; // the only clip of its class
  QueryOptions query;
  query.Features = "A.kneeRightAngle,A.kneeLeftAngle,A.torsoBent";
  query.Mismatches = 1;
  query.Top = 0;
  query.MinimumRelevance = 0; // every candidate, as eval ranks them
  EvaluationReport report;
  Diagnostics diagnostics;
  ASSERT_TRUE(EvaluateRetrieval(database, clips, clips, IndexRetriever(database, query),
    EvaluationOptions(), report, diagnostics))
    << diagnostics.Report();
  ASSERT_EQ(report.Classes.size(), 3u);
  const ClassOutcome& lonely = report.Classes[1];
  EXPECT_EQ(lonely.Label, "lonely");
  EXPECT_EQ(lonely.Queries, 0u);
  EXPECT_EQ(lonely.LeftOut, 1u);
  EXPECT_EQ(report.QueriesLeftOut, 1u);
  EXPECT_DOUBLE_EQ(report.MeanAveragePrecisionOfClasses,
    (report.Classes[0].Mean.AveragePrecision + report.Classes[2].Mean.AveragePrecision) / 2);
  std::vector<RetrievalScores> defined;
  for (const QueryOutcome& outcome : report.Queries)
  {
    EXPECT_EQ(outcome.Defined(), clips[outcome.Query].Path != lonelyPath);
    if (outcome.Defined())
    {
      defined.push_back(outcome.Scores);
    }
    // The false hits counted are the first 10 hits that are not relevant, each on a class.
    int notRelevant = 0;
    for (std::size_t r = 0; r < outcome.Hits.size() && r < ConfusionRanks; ++r)
    {
      notRelevant += !outcome.Hits[r].Relevant;
    }
    int counted = 0;
    for (const auto& [label, count] : outcome.FalseHits)
    {
      EXPECT_TRUE(label == "lonely" || label == "squat1Reps" || label == "kickLFront1Reps")
        << label;
      counted += count;
    }
    EXPECT_EQ(counted, notRelevant);
  }
  EXPECT_DOUBLE_EQ(
    report.Overall.AveragePrecision, RetrievalScores::Mean(defined).AveragePrecision);
  // The classes' confusion sums their queries'; knees and torso alone do mistake some.
  int falseHits = 0;
  for (const ClassOutcome& outcome : report.Classes)
  {
    for (const auto& [label, count] : outcome.FalseHits)
    {
      falseHits += count;
    }
  }
  int fromQueries = 0;
  for (const QueryOutcome& outcome : report.Queries)
  {
    for (const auto& [label, count] : outcome.FalseHits)
    {
      fromQueries += count;
    }
  }
  EXPECT_EQ(falseHits, fromQueries);
  EXPECT_GT(falseHits, 0);
}
}
