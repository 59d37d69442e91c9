// SPDX-License-Identifier: BSD-3-Clause
// The retrieval proof on all of ../shared/data/hdm05 (189 clips, 11 classes, 3 actors), run as
// a user runs `mocap eval`: leave-one-out and cross-subject average precision of the fixed
// feature groups, of automatic feature selection and of the DTW baseline, each asserted just
// under what Documentation/Retrieval.md records; automatic selection beats every fixed group.
#include "RunMocap.h"
#include "TestData.h"
#include "TwoClassIndex.h"

#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>
#include <unistd.h>

namespace mocap
{
using test::DataPath;
using test::RunMocap;

namespace
{
struct ClassScores
{
  std::map<std::string, double> AveragePrecision; ///< per class
  double Overall = 0;                             ///< mean AP over all queries
  double ClassMean = 0;                           ///< mean of the classes' AP
  double Precision = 0, Recall = 0;               ///< of the returned sets, over all queries
};

class MocapEvalTest : public ::testing::Test
{
protected:
  static void SetUpTestSuite()
  {
    const std::string stem = "/tmp/mocap-eval-test-" + std::to_string(::getpid());
    IndexA = stem + "-A.mocapidx";
    IndexB = stem + "-B.mocapidx";
    for (const auto& [index, set] : { std::pair{ IndexA, "A" }, { IndexB, "B" } })
    {
      const auto run = RunMocap(
        "index -q --set " + std::string(set) + " -o " + index + " '" + DataPath("hdm05") + "'");
      ASSERT_EQ(run.ExitCode, 0) << run.Err;
    }
  }
  static void TearDownTestSuite()
  {
    std::remove(IndexA.c_str());
    std::remove(IndexB.c_str());
  }

  static ClassScores Evaluate(const std::string& index, const std::string& arguments)
  {
    const auto run = RunMocap(
      "eval -q " + index + " --labels '" + DataPath("labels.tsv") + "' --format csv " + arguments);
    EXPECT_EQ(run.ExitCode, 0) << run.Err;
    ClassScores scores;
    std::istringstream lines(run.Out);
    std::string line;
    std::getline(lines, line); // header
    while (std::getline(lines, line))
    {
      std::vector<std::string> fields;
      std::istringstream row(line);
      for (std::string field; std::getline(row, field, ',');)
      {
        fields.push_back(field);
      }
      const double ap = std::stod(fields.at(5));
      if (fields[0] == "overall")
      {
        scores.Overall = ap;
        scores.Precision = std::stod(fields.at(2));
        scores.Recall = std::stod(fields.at(3));
      }
      else
      {
        scores.AveragePrecision[fields[0]] = ap;
        scores.ClassMean += ap;
      }
    }
    EXPECT_EQ(scores.AveragePrecision.size(), 11u) << arguments;
    scores.ClassMean /= std::max<std::size_t>(1, scores.AveragePrecision.size());
    return scores;
  }

  static void ExpectFloors(const ClassScores& scores, const std::map<std::string, double>& floors)
  {
    for (const auto& [label, floor] : floors)
    {
      EXPECT_GE(scores.AveragePrecision.at(label), floor) << label;
    }
  }

  static std::string IndexA;
  static std::string IndexB;
};
std::string MocapEvalTest::IndexA;
std::string MocapEvalTest::IndexB;
}

TEST_F(MocapEvalTest, AutomaticSelectionBeatsEveryFixedGroupOnHdm05)
{
  // Mean AP of the classes, measured 2026-12-13, for mismatches 0, 1, 2 (hits ranked on every
  // feature).
  const std::map<std::string, std::array<double, 3>> fixedFloors = {
    { "A.lower", { 0.11, 0.13, 0.15 } }, { "A.upper", { 0.01, 0.04, 0.07 } },
    { "A.mix", { 0.26, 0.29, 0.32 } }, { "B.lower", { 0.11, 0.14, 0.17 } },
    { "B.upper", { 0.0, 0.0, 0.0 } }, { "B.mix", { 0.03, 0.05, 0.08 } }
  };
  double bestClassMean = 0, bestOverall = 0;
  std::string best;
  for (const auto& [group, floors] : fixedFloors)
  {
    for (int m = 0; m < 3; ++m)
    {
      const ClassScores fixed = Evaluate(group[0] == 'A' ? IndexA : IndexB,
        "--features " + group + " --mismatches " + std::to_string(m));
      EXPECT_GE(fixed.ClassMean, floors[m]) << group << " m=" << m;
      if (fixed.ClassMean > bestClassMean)
      {
        bestClassMean = fixed.ClassMean;
        best = group + " m=" + std::to_string(m);
      }
      bestOverall = std::max(bestOverall, fixed.Overall);
    }
  }

  // Measured 2026-12-17 with four searches ranked on the traces of sets A and B (since 2026-12-24
  // A, B and C: grabHighR 0.989), weighed by
  // activity and variation (Retrieval.md: 0.967); before the traces, 0.743, and by steadiness on
  // codes, 0.569.
  const ClassScores automatic = Evaluate(IndexA, "");
  EXPECT_GE(automatic.ClassMean, 0.95);
  EXPECT_GE(automatic.Overall, 0.95);
  ExpectFloors(automatic,
    { { "depositFloorR", 0.90 }, { "elbowToKnee1RepsLelbowStart", 0.97 }, { "grabHighR", 0.98 },
      { "hopBothLegs1hops", 0.93 }, { "jogLeftCircle4StepsRstart", 0.99 },
      { "kickLFront1Reps", 0.91 }, { "lieDownFloor", 0.95 },
      { "rotateArmsBothBackward1Reps", 0.99 }, { "sneak2StepsLStart", 0.99 },
      { "squat1Reps", 0.99 }, { "throwBasketball", 0.95 } });
  const ClassScores steadiness = Evaluate(IndexA, "--auto-order steadiness");
  EXPECT_GE(steadiness.ClassMean, 0.94);
  EXPECT_GT(automatic.ClassMean, steadiness.ClassMean) << "activity beats steadiness";
  EXPECT_GT(automatic.ClassMean, bestClassMean) << "best fixed group: " << best;
  EXPECT_GT(automatic.Overall, bestOverall);

  // Across actors: the best fixed group stays behind too.
  const ClassScores crossAutomatic = Evaluate(IndexA, "--cross-subject");
  const ClassScores crossFixed =
    Evaluate(IndexA, "--features A.mix --mismatches 2 --cross-subject");
  EXPECT_GE(crossAutomatic.ClassMean, 0.94);
  EXPECT_GE(crossFixed.ClassMean, 0.29);
  EXPECT_GT(crossAutomatic.ClassMean, crossFixed.ClassMean);

  // Ranking is what lifts them: on the chosen features' codes alone the same candidates score
  // 0.489, on every feature's codes 0.898; one search finds fewer (0.778).
  const ClassScores chosenRanking = Evaluate(IndexA, "--rank chosen");
  EXPECT_GE(chosenRanking.ClassMean, 0.48);
  EXPECT_GT(automatic.ClassMean, chosenRanking.ClassMean + 0.2);
  const ClassScores codes = Evaluate(IndexA, "--rank all");
  EXPECT_GE(codes.ClassMean, 0.89);
  EXPECT_GT(automatic.ClassMean, codes.ClassMean + 0.04) << "traces beat codes";
  const ClassScores oneSearch = Evaluate(IndexA, "--searches 1");
  EXPECT_GT(automatic.ClassMean, oneSearch.ClassMean + 0.1) << "four searches beat one";
}

// Several examples of the class per query: features decisive in all of them are kept, so what
// one take does by chance drops out. Three examples beat one, and the generic knees + torso.
TEST_F(MocapEvalTest, SeveralExamplesPerQueryRaiseAveragePrecision)
{
  const ClassScores one = Evaluate(IndexA, "");
  const ClassScores three = Evaluate(IndexA, "--examples 3");
  const ClassScores generic =
    Evaluate(IndexA, "--features A.kneeRightAngle,A.kneeLeftAngle,A.torsoBent --mismatches 1");
  EXPECT_GE(three.ClassMean, 0.97);
  EXPECT_GE(three.Overall, 0.97);
  EXPECT_GT(three.ClassMean, one.ClassMean + 0.01);
  EXPECT_GT(three.ClassMean, generic.ClassMean);
  EXPECT_GT(three.Overall, generic.Overall);
  ExpectFloors(three,
    { { "depositFloorR", 0.98 }, { "elbowToKnee1RepsLelbowStart", 0.99 }, { "grabHighR", 0.99 },
      { "hopBothLegs1hops", 0.95 }, { "jogLeftCircle4StepsRstart", 0.99 },
      { "kickLFront1Reps", 0.95 }, { "lieDownFloor", 0.97 },
      { "rotateArmsBothBackward1Reps", 0.99 }, { "sneak2StepsLStart", 0.99 },
      { "squat1Reps", 0.99 }, { "throwBasketball", 0.97 } });
  const ClassScores crossThree = Evaluate(IndexA, "--examples 3 --cross-subject");
  EXPECT_GE(crossThree.ClassMean, 0.96);

  const auto zero =
    RunMocap("eval -q " + IndexA + " --labels '" + DataPath("labels.tsv") + "' --examples 0");
  EXPECT_NE(zero.ExitCode, 0);
  EXPECT_NE(zero.Err.find("--examples: expected 1 to 1000, found 0"), std::string::npos)
    << zero.Err;
  const auto fixed = RunMocap("eval -q " + IndexA + " --labels '" + DataPath("labels.tsv") +
    "' --examples 2 --features A.lower");
  EXPECT_NE(fixed.ExitCode, 0);
  EXPECT_NE(fixed.Err.find("--examples: expected no --features"), std::string::npos) << fixed.Err;
}

// The numerical baseline at 30 Hz (every 4th frame: the full rate takes 16 times longer and
// scores within 0.01, Retrieval.md).
// Progress for people, silence for logs: in a pipe a line per tenth of the queries (and the
// last), no redraws; -q none.
TEST_F(MocapEvalTest, ProgressIsALinePerTenthAndQuietSilencesIt)
{
  const std::string labels = " --labels '" + DataPath("labels.tsv") + "' --format csv";
  const auto shown = RunMocap("eval " + IndexA + labels);
  ASSERT_EQ(shown.ExitCode, 0) << shown.Err;
  EXPECT_EQ(shown.Err.find('\r'), std::string::npos);
  EXPECT_NE(shown.Err.find("querying 189/189\n"), std::string::npos) << shown.Err;
  std::size_t lines = 0;
  for (std::size_t at = shown.Err.find("querying "); at != std::string::npos;
       at = shown.Err.find("querying ", at + 1))
  {
    ++lines;
  }
  EXPECT_LE(lines, 11u) << shown.Err;
  const auto quiet = RunMocap("eval -q " + IndexA + labels);
  EXPECT_EQ(quiet.Err.find("querying"), std::string::npos) << quiet.Err;
  EXPECT_NE(quiet.Out.find("\noverall,189,"), std::string::npos) << quiet.Out;
}

// Queries run on every core; the report is the serial one: every judged hit in the same order
// with the same scores, and the same figures but for the times (the last column).
TEST_F(MocapEvalTest, TwoThreadsGiveTheSerialReport)
{
  const auto withoutTimes = [](const std::string& csv)
  {
    std::string kept;
    std::istringstream lines(csv);
    for (std::string line; std::getline(lines, line);)
    {
      kept += line.substr(0, line.rfind(',')) + "\n";
    }
    return kept;
  };
  const std::string stem = "/tmp/mocap-eval-threads-" + std::to_string(::getpid());
  for (const std::string& method : { std::string("--method index"),
         "--method dtw --dtw-step 8 --queries '" + DataPath("hdm05/squat1Reps") + "' '" +
           DataPath("hdm05/kickLFront1Reps") + "'" })
  {
    std::string reports[2], judged[2];
    for (int threads : { 1, 2 })
    {
      const std::string judgements = stem + "-" + std::to_string(threads) + ".csv";
      const auto run =
        RunMocap("eval -q -j " + std::to_string(threads) + " " + IndexA + " --labels '" +
          DataPath("labels.tsv") + "' --format csv --judgements " + judgements + " " + method);
      ASSERT_EQ(run.ExitCode, 0) << method << "\n" << run.Err;
      reports[threads - 1] = withoutTimes(run.Out);
      judged[threads - 1] = test::FileBytes(judgements);
      std::remove(judgements.c_str());
    }
    EXPECT_GT(judged[0].size(), 1000u) << method;
    EXPECT_EQ(judged[1], judged[0]) << method;
    EXPECT_EQ(reports[1], reports[0]) << method;
  }
}

TEST_F(MocapEvalTest, DtwBaselineOnHdm05)
{
  const ClassScores dtw = Evaluate(IndexA, "--method dtw --dtw-step 4");
  EXPECT_GE(dtw.ClassMean, 0.55);
  ExpectFloors(dtw,
    { { "depositFloorR", 0.28 }, { "elbowToKnee1RepsLelbowStart", 0.43 }, { "grabHighR", 0.90 },
      { "hopBothLegs1hops", 0.52 }, { "jogLeftCircle4StepsRstart", 0.93 },
      { "kickLFront1Reps", 0.16 }, { "lieDownFloor", 0.24 },
      { "rotateArmsBothBackward1Reps", 0.92 }, { "sneak2StepsLStart", 0.64 },
      { "squat1Reps", 0.83 }, { "throwBasketball", 0.22 } });
  // Across actors DTW loses the kicks and throws entirely, which the index still finds.
  const ClassScores cross = Evaluate(IndexA, "--method dtw --dtw-step 4 --cross-subject");
  EXPECT_GE(cross.ClassMean, 0.43);
  EXPECT_LT(cross.AveragePrecision.at("kickLFront1Reps"), 0.01);
  const ClassScores crossAutomatic = Evaluate(IndexA, "--cross-subject");
  EXPECT_GT(crossAutomatic.AveragePrecision.at("kickLFront1Reps"), 0.05);
  EXPECT_GT(crossAutomatic.AveragePrecision.at("throwBasketball"), 0.05);
  EXPECT_GT(crossAutomatic.ClassMean, cross.ClassMean) << "and beats DTW across actors";
}

// The distractor protocol (Retrieval.md, "Distractors"): HDM05 queried across actors with every
// other shared recording searched as unlabelled motion. labels.tsv labels the CMU and Bandai
// recordings too; as distractors they are neither queried nor relevant. Floors sit just under
// the figures Retrieval.md records for automatic selection.
TEST_F(MocapEvalTest, DistractorsAreSearchedButNeverRelevant)
{
  const std::string distractors = " --distractors '" + DataPath("cmu-bvh") + "' '" +
    DataPath("cmu-amc") + "' '" + DataPath("bandai-ds1") + "'";
  const auto run = RunMocap("eval -q '" + DataPath("hdm05") + "' --labels '" +
    DataPath("labels.tsv") + "' --cross-subject --format csv" + distractors);
  ASSERT_EQ(run.ExitCode, 0) << run.Err;
  EXPECT_NE(run.Err.find("eval: 189 labelled recordings, 286 unlabelled ones searched as "
                         "distractors"),
    std::string::npos)
    << run.Err;
  EXPECT_NE(run.Out.find("\noverall,189,"), std::string::npos) << run.Out;
  const ClassScores with = Evaluate(DataPath("hdm05"), "--cross-subject" + distractors);
  const ClassScores without = Evaluate(IndexA, "--cross-subject");
  // Set C's lean and sharper travel, then trivial matches dropped (Retrieval.md, "Set C, sharper",
  // "Trivial matches"): 0.880, depositFloorR 0.84, grabHighR 0.93, hopBothLegs1hops 0.94,
  // kickLFront1Reps 0.77, sneak2StepsLStart 0.72, throwBasketball 0.62: no class under 0.6.
  EXPECT_GT(with.ClassMean, 0.873);
  ExpectFloors(with,
    { { "depositFloorR", 0.82 }, { "elbowToKnee1RepsLelbowStart", 0.95 }, { "grabHighR", 0.90 },
      { "hopBothLegs1hops", 0.91 }, { "jogLeftCircle4StepsRstart", 0.90 },
      { "kickLFront1Reps", 0.75 }, { "lieDownFloor", 0.93 },
      { "rotateArmsBothBackward1Reps", 0.99 }, { "sneak2StepsLStart", 0.70 },
      { "squat1Reps", 0.99 }, { "throwBasketball", 0.60 } });
  // Distractors can only push true hits down the ranking.
  EXPECT_LT(with.ClassMean, without.ClassMean);
  // The length penalty, on by default (Retrieval.md, "Distractors": 0.776 without, 0.838 with),
  // ranks snippets lower.
  const ClassScores unpenalised =
    Evaluate(DataPath("hdm05"), "--cross-subject --length-penalty 0" + distractors);
  EXPECT_GT(with.ClassMean, unpenalised.ClassMean + 0.01);
  EXPECT_GT(unpenalised.ClassMean, 0.77);
  // The variation weighting, on by default (Retrieval.md, "Distractors"): the kick's 0.663
  // without it, 0.708 with.
  const ClassScores unvaried =
    Evaluate(DataPath("hdm05"), "--cross-subject --variation-weighting 0" + distractors);
  EXPECT_GT(with.AveragePrecision.at("kickLFront1Reps"),
    unvaried.AveragePrecision.at("kickLFront1Reps") + 0.03);
  // Three examples, ranked against their motion template: the goal's 0.85 (Retrieval.md: 0.918),
  // every class at least 0.6, the kick 0.903.
  const ClassScores three =
    Evaluate(DataPath("hdm05"), "--cross-subject --examples 3" + distractors);
  EXPECT_GT(three.ClassMean, 0.91);
  EXPECT_GT(three.AveragePrecision.at("kickLFront1Reps"), 0.88);
  for (const auto& [label, ap] : three.AveragePrecision)
  {
    EXPECT_GT(ap, 0.6) << label;
  }
  // A template learnt from the three, searched with its own codes (Retrieval.md: 0.896).
  const ClassScores learnt =
    Evaluate(DataPath("hdm05"), "--cross-subject --examples 3 --method template" + distractors);
  EXPECT_GT(learnt.ClassMean, 0.89);
  // The calibrated cut-off: every candidate is returned without it (precision 0.02), while at
  // 0.5 the returned hits are mostly relevant, among distractors and where the class is common
  // (Retrieval.md, "Calibrated scores": 0.69 / 0.73, and 0.99 / 0.73 on HDM05 alone).
  EXPECT_LT(with.Precision, 0.05);
  const ClassScores likely =
    Evaluate(DataPath("hdm05"), "--cross-subject --min-relevance 0.5" + distractors);
  EXPECT_GT(likely.Precision, 0.65);
  EXPECT_GT(likely.Recall, 0.7);
  const ClassScores likelyAlone = Evaluate(IndexA, "--min-relevance 0.5");
  EXPECT_GT(likelyAlone.Precision, 0.95);
  EXPECT_GT(likelyAlone.Recall, 0.7);
}

// Issue 32: a class of one clip has no relevant clip once its query is left out: its scores are
// n/a, it is in no mean, and the report says how many queries were left out; the first 10 hits'
// false ones are told by class, in the table and in JSON.
TEST_F(MocapEvalTest, ClassesWithoutARelevantClipAreNotApplicableAndConfusionIsShown)
{
  const std::string paths = "'" + DataPath("hdm05/squat1Reps") + "' '" +
    DataPath("hdm05/kickLFront1Reps/HDM_bd_kickLFront1Reps_001_120.amc") + "'";
  const std::string protocol =
    " --label-pattern 'HDM_<subject>_<label>_<take>_<rate>' --features A.kneeRightAngle";
  const auto table = RunMocap("eval -q " + paths + protocol);
  ASSERT_EQ(table.ExitCode, 0) << table.Err;
  EXPECT_NE(
    table.Out.find("kickLFront1Reps                       0        n/a     n/a"), std::string::npos)
    << table.Out;
  EXPECT_NE(table.Out.find("overall                              36 "), std::string::npos)
    << table.Out;
  EXPECT_NE(
    table.Out.find("1 of 37 queries left out of the means: no relevant clip"), std::string::npos)
    << table.Out;
  EXPECT_NE(table.Out.find("false hits among the first 10 of each query, by the class they lie "
                           "on:\nkickLFront1Reps                10 squat1Reps\n"),
    std::string::npos)
    << table.Out;
  const auto json = RunMocap("eval -q " + paths + protocol + " --format json");
  ASSERT_EQ(json.ExitCode, 0) << json.Err;
  EXPECT_NE(json.Out.find("{\"label\": \"kickLFront1Reps\", \"queries\": 0, "
                          "\"queries_left_out\": 1, \"precision\": null"),
    std::string::npos)
    << json.Out.substr(0, 600);
  EXPECT_NE(
    json.Out.find("\"overall\": {\"queries\": 36, \"queries_left_out\": 1"), std::string::npos);
  EXPECT_NE(json.Out.find("\"false_hits_in_first_10\": {\"squat1Reps\": 10}"), std::string::npos);
}

// Issue 32: Bandai Namco dataset 1 across styles, the protocol the default was not tuned on, with
// every other shared recording unlabelled in the index. Floors just under Retrieval.md's figures
// ("Trivial matches": 0.540; walk back 0.89, walk 0.69, dash 0.67, walk left 0.55, walk right
// 0.60, bow 0.39); DTW reaches 0.217.
TEST_F(MocapEvalTest, BandaiAcrossStylesWithEverythingElseInTheIndex)
{
  const std::string index = "/tmp/mocap-eval-bandai-" + std::to_string(::getpid()) + ".mocapidx";
  ASSERT_EQ(
    RunMocap("index -q -o " + index + " '" + DataPath("hdm05") + "' '" + DataPath("cmu-bvh") +
      "' '" + DataPath("cmu-amc") + "' '" + DataPath("bandai-ds1") + "'")
      .ExitCode,
    0);
  const auto run = RunMocap("eval -q " + index +
    " --label-pattern 'dataset-1_<label>_<subject>_<take>' --cross-subject --format csv");
  std::remove(index.c_str());
  ASSERT_EQ(run.ExitCode, 0) << run.Err;
  std::map<std::string, std::string> ap;
  std::istringstream lines(run.Out);
  for (std::string line; std::getline(lines, line);)
  {
    const std::size_t comma = line.find(',');
    std::size_t field = comma;
    for (int k = 0; k < 4 && field != std::string::npos; ++k)
    {
      field = line.find(',', field + 1);
    }
    if (comma != std::string::npos && field != std::string::npos)
    {
      ap[line.substr(0, comma)] = line.substr(field + 1, line.find(',', field + 1) - field - 1);
    }
  }
  double mean = 0;
  int classes = 0;
  for (const char* label : { "bow", "bye", "byebye", "dash", "guide", "run", "walk", "walk-back",
         "walk-left", "walk-right" })
  {
    ASSERT_NE(ap.count(label), 0u) << label << "\n" << run.Out;
    mean += std::stod(ap[label]);
    ++classes;
  }
  mean /= classes;
  EXPECT_GT(mean, 0.53) << run.Out;
  EXPECT_GT(std::stod(ap["walk-back"]), 0.86);
  EXPECT_GT(std::stod(ap["dash"]), 0.64);
  EXPECT_GT(std::stod(ap["walk"]), 0.66);
  EXPECT_GT(std::stod(ap["walk-left"]), 0.52) << "0.34 before the sharper travel";
  EXPECT_GT(std::stod(ap["walk-right"]), 0.57) << "0.40 before the sharper travel";
  EXPECT_GT(std::stod(ap["bow"]), 0.36) << "0.22 before set C's lean";
  for (const char* single : { "call", "dance-short", "kick", "punch", "respond", "slash" })
  {
    EXPECT_EQ(ap[single], "n/a") << single << ": one or two clips, none across styles";
  }
}

namespace
{
using test::Kick;
using test::Squat;
}

namespace
{
class MocapEvalOnTwoClassesTest : public test::TwoClassIndexTest
{
};
}

// `mocap eval` on the two-class index: leave-one-out scores per class in every format, and the
// same figures from labels.tsv as from the file-name pattern.
TEST_F(MocapEvalOnTwoClassesTest, EvalScoresEveryClassInEveryFormat)
{
  const std::string features = " --features A.kneeRightAngle,A.kneeLeftAngle,A.torsoBent";
  const auto table = RunMocap("eval -q " + Index + " --labels '" + DataPath("labels.tsv") + "'" +
    features + " --mismatches 1");
  ASSERT_EQ(table.ExitCode, 0) << table.Err;
  EXPECT_NE(
    table.Out.find("class                           queries  precision  recall"), std::string::npos)
    << table.Out;
  EXPECT_NE(table.Out.find("\nkickLFront1Reps                      18  "), std::string::npos);
  EXPECT_NE(table.Out.find("\nsquat1Reps                           36  "), std::string::npos);
  EXPECT_NE(table.Out.find("\noverall                              54  "), std::string::npos);

  const auto csv = RunMocap("eval -q " + Index +
    " --label-pattern 'HDM_<subject>_<label>_<t>_<r>'" + features + " --mismatches 1 --format csv");
  ASSERT_EQ(csv.ExitCode, 0) << csv.Err;
  EXPECT_EQ(csv.Out.substr(0, csv.Out.find('\n')),
    "class,queries,precision,recall,f1,average_precision,precision_at_1,precision_at_5,"
    "precision_at_10,r_precision,milliseconds_per_query");
  // The table's figures again (the time column differs run to run).
  const std::size_t squat = csv.Out.find("squat1Reps,36,");
  ASSERT_NE(squat, std::string::npos) << csv.Out;
  const std::string squatRow = csv.Out.substr(squat, csv.Out.find('\n', squat) - squat);
  const std::string precision = squatRow.substr(14, 6);
  EXPECT_NE(table.Out.find(precision.substr(0, 5)), std::string::npos) << squatRow;

  const auto json =
    RunMocap("eval -q " + Index + " --label-pattern 'HDM_<subject>_<label>_<t>_<r>'" + features +
      " --cross-subject --format json");
  ASSERT_EQ(json.ExitCode, 0) << json.Err;
  EXPECT_NE(json.Out.find("\"cross_subject\": true"), std::string::npos);
  EXPECT_NE(json.Out.find("\"label\": \"squat1Reps\", \"queries\": 36"), std::string::npos);
  EXPECT_NE(json.Out.find("\"subject\": \"bd\""), std::string::npos);
  // The figures at the top of the list: a squat example finds a squat first (P@1 of the class
  // mean over its queries is well above chance, 36 of 54 clips) and the CSV agrees with the
  // table's columns.
  const std::size_t squatJson = json.Out.find("\"label\": \"squat1Reps\"");
  ASSERT_NE(squatJson, std::string::npos) << json.Out;
  const std::size_t at1 = json.Out.find("\"precision_at_1\": ", squatJson);
  ASSERT_NE(at1, std::string::npos) << json.Out;
  EXPECT_GT(std::stod(json.Out.substr(at1 + 19, 8)), 0.8) << json.Out.substr(squatJson, 400);
  EXPECT_NE(json.Out.find("\"r_precision\": ", squatJson), std::string::npos);
  EXPECT_NE(table.Out.find("P@1    P@5   P@10  R-prec"), std::string::npos) << table.Out;

  const std::string plot = Index + ".png";
  const auto plotted = RunMocap("eval -q " + Index +
    " --label-pattern 'HDM_<subject>_<label>_<t>_<r>' --method dtw --dtw-step 8 --plot " + plot);
  ASSERT_EQ(plotted.ExitCode, 0) << plotted.Err;
  std::ifstream png(plot, std::ios::binary);
  char signature[8] = {};
  png.read(signature, 8);
  EXPECT_EQ(std::string(signature + 1, 3), "PNG") << "a PNG of the curves";
  std::remove(plot.c_str());

  const auto unlabelled = RunMocap("eval -q " + Index + " --label-pattern 'walk_<label>'");
  EXPECT_EQ(unlabelled.ExitCode, 1);
  EXPECT_NE(unlabelled.Err.find("no labelled recording in the database"), std::string::npos)
    << unlabelled.Err;
}

} // namespace mocap
