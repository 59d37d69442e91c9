// SPDX-License-Identifier: BSD-3-Clause
// Query by example on HDM05 (11 classes, labels in the file names): one clip per class, a
// feature choice for the class, precision and recall over documents; the floors sit just under
// what Documentation/Retrieval.md records, so a regression fails.
#include "TestData.h"

#include "Query/QueryByExample.h"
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
  return test::Hdm05Database();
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

} // namespace mocap
