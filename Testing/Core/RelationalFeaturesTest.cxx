// SPDX-License-Identifier: BSD-3-Clause
// Relational features on labelled real recordings of ../shared/data: invariance, the neutral
// standing pose, and what squats, kicks, hops, walks and arm motions switch on.
#include "TestData.h"

#include "Features/BodyMeasures.h"
#include "Features/FeatureSelection.h"
#include "Features/FeatureTrace.h"
#include "Features/Primitives.h"
#include "Features/RelationalFeatures.h"
#include "Readers/MotionLoader.h"
#include "Segmentation/Segment.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <set>

namespace mocap
{
namespace
{
FeatureMatrix Features(const Motion& motion, const std::string& selectionText,
  QuirkVariant variant = QuirkVariant::BodyRelative)
{
  FeatureSelection selection;
  Diagnostics diagnostics;
  EXPECT_TRUE(ParseFeatureSelection(selectionText, 'A', selection, diagnostics))
    << diagnostics.Report();
  selection.Variant = variant;
  FeatureMatrix matrix;
  EXPECT_TRUE(ComputeFeatures(motion, selection, matrix, diagnostics)) << diagnostics.Report();
  return matrix;
}

std::vector<std::string> ClassFiles(const std::string& motionClass)
{
  std::vector<std::string> files;
  for (const auto& entry :
    std::filesystem::directory_iterator(test::DataPath("hdm05/" + motionClass)))
  {
    files.push_back("hdm05/" + motionClass + "/" + entry.path().filename().string());
  }
  std::sort(files.begin(), files.end());
  return files;
}

// The Bandai recordings of a class (15 styles; 30 walks), in name order.
std::vector<std::string> BandaiFiles(const std::string& content)
{
  std::vector<std::string> files;
  for (const auto& entry : std::filesystem::directory_iterator(test::DataPath("bandai-ds1/data")))
  {
    const std::string name = entry.path().filename().string();
    if (name.rfind("dataset-1_" + content + "_", 0) == 0 && entry.path().extension() == ".bvh")
    {
      files.push_back("bandai-ds1/data/" + name);
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

const FeatureDefinition& CatalogFeature(std::string_view id)
{
  const std::vector<FeatureDefinition>& catalog = FeatureCatalog();
  return *std::find_if(catalog.begin(), catalog.end(),
    [id](const FeatureDefinition& feature) { return feature.Id == id; });
}

// The mean of one feature's trace over a recording, 0 to 1.
double MeanTrace(const Motion& motion, const std::string& id)
{
  FeatureSelection selection;
  Diagnostics diagnostics;
  EXPECT_TRUE(ParseFeatureSelection(id, 'A', selection, diagnostics)) << diagnostics.Report();
  FeatureMatrix matrix;
  FeatureTrace trace;
  EXPECT_TRUE(ComputeFeatures(motion, selection, matrix, diagnostics, &trace))
    << diagnostics.Report();
  double sum = 0;
  for (int c = 0; c < trace.Columns; ++c)
  {
    sum += trace.Column(c)[0];
  }
  return trace.Columns > 0 ? sum / (255.0 * trace.Columns) : 0.0;
}

int CountOn(const std::vector<std::uint8_t>& column)
{
  int count = 0;
  for (std::uint8_t value : column)
  {
    count += value;
  }
  return count;
}

// Runs of 1s as (first, last) frame pairs.
std::vector<std::pair<int, int>> OnRuns(const std::vector<std::uint8_t>& column)
{
  std::vector<std::pair<int, int>> runs;
  for (int t = 0; t < static_cast<int>(column.size()); ++t)
  {
    if (column[t] && (t == 0 || !column[t - 1]))
    {
      runs.emplace_back(t, t);
    }
    if (column[t])
    {
      runs.back().second = t;
    }
  }
  return runs;
}

// Applies p -> scale * R p + shift to every joint position.
Motion Transformed(Motion motion, double yawDegrees, double scale, const Eigen::Vector3d& shift)
{
  const Eigen::Matrix3d rotation =
    Eigen::AngleAxisd(yawDegrees * M_PI / 180.0, Eigen::Vector3d::UnitY()).toRotationMatrix();
  for (std::size_t i = 0; i < motion.Positions.size(); i += 3)
  {
    Eigen::Map<Eigen::Vector3d> p(motion.Positions.data() + i);
    p = scale * (rotation * p) + shift;
  }
  return motion;
}
}

TEST(RelationalFeaturesTest, InvariantUnderYawTranslationAndUniformScale)
{
  const char* motions[] = { "hdm05/kickLFront1Reps/HDM_bd_kickLFront1Reps_001_120.amc",
    "hdm05/throwBasketball/HDM_dg_throwBasketball_007_120.amc", "cmu-bvh/07/07_03.bvh",
    "bandai-ds1/data/dataset-1_dash_normal_001.bvh" };
  for (const char* path : motions)
  {
    SCOPED_TRACE(path);
    const Motion motion = test::Load(path);
    const Motion moved = Transformed(motion, 137.0, 2.5, Eigen::Vector3d(120.0, -7.0, 33.0));
    for (const char* set : { "A", "B" })
    {
      const FeatureMatrix original = Features(motion, set);
      const FeatureMatrix transformed = Features(moved, set);
      int differences = 0;
      for (std::size_t i = 0; i < original.Bits.size(); ++i)
      {
        differences += original.Bits[i] != transformed.Bits[i] ? 1 : 0;
      }
      EXPECT_EQ(differences, 0) << set;
      // The matrix is not trivially constant: the motion switches features on and off.
      EXPECT_GT(SegmentCodes(original.Codes).size(), 10u) << set;
    }
  }
}

// Frames of a neutral upright stance, chosen from the data by what neutral means: every canonical
// joint still (below 0.3 humerus lengths per second, about 8 cm/s), the spine within 10 degrees
// of vertical, knees above 150 and elbows above 135 degrees, hands below the hips and at most
// `armOutward` shoulder widths outside the shoulders, ankles side by side under the hips (less
// than a quarter humerus apart front to back).
std::vector<int> NeutralFrames(const Motion& motion, double armOutward)
{
  const auto p = [&](int t, Role role) { return Eigen::Vector3d(motion.Position(t, role)); };
  const double humerus = (p(0, Role::RShoulder) - p(0, Role::RElbow)).norm();
  std::vector<std::vector<Eigen::Vector3d>> velocity(RoleCount);
  for (int role = 0; role < RoleCount; ++role)
  {
    std::vector<Eigen::Vector3d> trajectory;
    for (int t = 0; t < motion.FrameCount; ++t)
    {
      trajectory.push_back(p(t, static_cast<Role>(role)));
    }
    velocity[role] = SmoothedVelocity(trajectory, motion.FrameRate, 100);
  }
  const auto angle = [&](int t, Role a, Role vertex, Role b)
  {
    const Eigen::Vector3d u = (p(t, a) - p(t, vertex)).normalized();
    const Eigen::Vector3d v = (p(t, b) - p(t, vertex)).normalized();
    return std::acos(std::clamp(u.dot(v), -1.0, 1.0)) * 180 / M_PI;
  };
  std::vector<int> frames;
  for (int t = 0; t < motion.FrameCount; ++t)
  {
    bool still = true;
    for (int role = 0; role < RoleCount; ++role)
    {
      still = still && velocity[role][t].norm() < 0.3 * humerus;
    }
    const bool upright =
      (p(t, Role::Neck) - p(t, Role::Root)).normalized().y() > std::cos(M_PI / 18);
    const bool straight = angle(t, Role::RHip, Role::RKnee, Role::RAnkle) > 150 &&
      angle(t, Role::LHip, Role::LKnee, Role::LAnkle) > 150 &&
      angle(t, Role::RShoulder, Role::RElbow, Role::RWrist) > 135 &&
      angle(t, Role::LShoulder, Role::LElbow, Role::LWrist) > 135;
    const Eigen::Vector3d shoulders = p(t, Role::RShoulder) - p(t, Role::LShoulder);
    const double width = shoulders.norm();
    const bool armsDown = p(t, Role::RWrist).y() < p(t, Role::RHip).y() &&
      p(t, Role::LWrist).y() < p(t, Role::LHip).y() &&
      shoulders.dot(p(t, Role::RWrist) - p(t, Role::RShoulder)) / width < armOutward * width &&
      -shoulders.dot(p(t, Role::LWrist) - p(t, Role::LShoulder)) / width < armOutward * width;
    const Eigen::Vector3d hips = p(t, Role::RHip) - p(t, Role::LHip);
    const Eigen::Vector3d forward = Eigen::Vector3d::UnitY().cross(hips).normalized();
    const Eigen::Vector3d feet = p(t, Role::RAnkle) - p(t, Role::LAnkle);
    const double apart = feet.dot(hips.normalized()) / hips.norm();
    const bool feetUnderHips =
      std::abs(feet.dot(forward)) < 0.25 * humerus && apart > 0.3 && apart < 2.0;
    if (still && upright && straight && armsDown && feetUnderHips)
    {
      frames.push_back(t);
    }
  }
  return frames;
}

// Y up, facing +Z: in a neutral upright standing pose every set B feature, and every set A
// feature but A27, A30 and A31, must be 0. The HDM05 cut clips never stand still; CMU subject 02's
// takes end in a neutral stance, and so do Bandai clips (bow, bye, guide, ...). Bandai's rig has
// narrow shoulders (sw = 20.5 cm between UpperArm joints) and its actors' arms hang in an A-pose
// 0.4-0.6 sw outside them, so there the arm criterion is 0.7 sw and the three shoulder-width
// features (A16, A17, B9), which fire at 0.5 sw and 2.5 sw by definition, are not asserted.
TEST(RelationalFeaturesTest, NeutralStandingFramesSwitchNothingOn)
{
  struct Corpus
  {
    std::string Folder;
    double ArmOutward;
    std::set<std::string> Exempt;
    int MinimumFrames;
  };
  const std::set<std::string> always = { "A.rootMoving", "A.handRightHipsTouch",
    "A.handLeftHipsTouch" };
  const Corpus corpora[] = { { "cmu-bvh", 0.3, {}, 25 },
    { "bandai-ds1", 0.7,
      { "A.handRightSideways", "A.handLeftSideways", "B.handsApartRelShoulders" }, 30 } };
  for (const Corpus& corpus : corpora)
  {
    int neutralFrames = 0;
    std::set<std::string> clips;
    Diagnostics diagnostics;
    for (const MotionFileEntry& entry :
      CollectMotionFiles({ test::DataPath(corpus.Folder) }, diagnostics))
    {
      LoadOptions options;
      options.Path = entry.Path;
      Motion motion;
      ASSERT_TRUE(LoadMotion(options, motion, diagnostics));
      const std::vector<int> frames = NeutralFrames(motion, corpus.ArmOutward);
      if (frames.empty())
      {
        continue;
      }
      clips.insert(entry.Path);
      neutralFrames += static_cast<int>(frames.size());
      for (const char* set : { "A", "B" })
      {
        const FeatureMatrix matrix = Features(motion, set);
        for (int t : frames)
        {
          for (int i = 0; i < matrix.FeatureCount(); ++i)
          {
            const bool exempt = always.count(matrix.Ids[i]) || corpus.Exempt.count(matrix.Ids[i]);
            EXPECT_TRUE(exempt || matrix.Bit(t, i) == 0)
              << entry.Path << " frame " << t << " " << matrix.Ids[i];
          }
        }
      }
    }
    EXPECT_GE(neutralFrames, corpus.MinimumFrames) << corpus.Folder;
    EXPECT_GE(clips.size(), 2u) << corpus.Folder;
  }
}
}

namespace mocap
{
// Squatting: both knees bend over one contiguous middle stretch and are straight at both ends.
TEST(RelationalFeaturesSemanticsTest, SquatsBendBothKneesOnceInTheMiddle)
{
  for (const std::string& path : ClassFiles("squat1Reps"))
  {
    SCOPED_TRACE(path);
    const FeatureMatrix m = Features(test::Load(path), "A.kneeRightAngle,A.kneeLeftAngle");
    for (int knee = 0; knee < 2; ++knee)
    {
      const auto runs = OnRuns(m.Column(knee));
      ASSERT_EQ(runs.size(), 1u) << m.Ids[knee];
      EXPECT_GT(runs[0].first, 0);
      EXPECT_LT(runs[0].second, m.FrameCount - 1);
      EXPECT_GT(runs[0].second - runs[0].first, m.FrameCount / 4) << "a long stretch";
    }
    // Set B's knee features (same thresholds) agree frame by frame.
    const FeatureMatrix b = Features(test::Load(path), "B.kneeRightBent,B.kneeLeftBent");
    EXPECT_EQ(b.Bits, m.Bits);
  }
}

// A left front kick raises the left foot and moves it fast, while the right foot stays on the
// ground. The actors step into and out of the kick, so the right foot is sometimes fast, and a
// few pivot on it during the kick; over all clips it is fast in under 5 % of the left-up frames.
TEST(RelationalFeaturesSemanticsTest, LeftKicksRaiseAndSpeedTheLeftFootOnly)
{
  int leftUp = 0, rightFastWhileLeftUp = 0;
  for (const std::string& path : ClassFiles("kickLFront1Reps"))
  {
    SCOPED_TRACE(path);
    const FeatureMatrix m = Features(test::Load(path),
      "A.footLeftLift,A.footRightLift,A.footLeftHighVel,A.footRightHighVel,"
      "B.footLeftRaisedRelYBodyMin,B.footRightRaisedRelYBodyMin");
    EXPECT_GT(CountOn(m.Column(0)), 30) << "left foot lifted";
    EXPECT_EQ(CountOn(m.Column(1)), 0) << "right foot never lifted";
    EXPECT_GT(CountOn(m.Column(2)), 60) << "left foot fast";
    EXPECT_GT(CountOn(m.Column(4)), 30) << "left foot raised above the lowest point";
    EXPECT_EQ(CountOn(m.Column(5)), 0) << "right foot stays lowest";
    for (int t = 0; t < m.FrameCount; ++t)
    {
      leftUp += m.Bit(t, 0);
      rightFastWhileLeftUp += m.Bit(t, 0) && m.Bit(t, 3) ? 1 : 0;
    }
  }
  std::printf(
    "kicks: left foot up %d frames, right foot fast in %d of them\n", leftUp, rightFastWhileLeftUp);
  EXPECT_LT(rightFastWhileLeftUp, 0.05 * leftUp);
}

// Hopping on both legs moves both feet fast together: the two foot-speed features are on
// together for most of the time either is on, in every clip.
TEST(RelationalFeaturesSemanticsTest, HopsMoveBothFeetTogether)
{
  int allBoth = 0, allEither = 0;
  for (const std::string& path : ClassFiles("hopBothLegs1hops"))
  {
    SCOPED_TRACE(path);
    const FeatureMatrix m = Features(test::Load(path), "A.footRightHighVel,A.footLeftHighVel");
    int both = 0, either = 0;
    for (int t = 0; t < m.FrameCount; ++t)
    {
      both += m.Bit(t, 0) && m.Bit(t, 1) ? 1 : 0;
      either += m.Bit(t, 0) || m.Bit(t, 1) ? 1 : 0;
    }
    EXPECT_GT(both, 0.6 * either);
    allBoth += both;
    allEither += either;
  }
  EXPECT_GT(allBoth, 0.85 * allEither);
}

// Walking with the paper's F2 = (F^r, F^l), right/left foot in front of the other leg's plane
// (the negations of B15/B16): the feature sequence alternates (10), (11), (01), (11), ... with
// no (00), and F^r and F^l are both on (double support) twice per gait cycle, i.e. between every
// two single-support phases (the paper, Fig. 4/5).
TEST(RelationalFeaturesSemanticsTest, WalkingAlternatesTheFeetWithDoubleSupportBetween)
{
  Diagnostics diagnostics;
  int cycles = 0;
  for (const MotionFileEntry& entry :
    CollectMotionFiles({ test::DataPath("cmu-amc/amc") }, diagnostics))
  {
    if (std::filesystem::path(entry.Path).filename().string().rfind("07_", 0) != 0)
    {
      continue;
    }
    SCOPED_TRACE(entry.Path);
    LoadOptions options;
    options.Path = entry.Path;
    Motion motion;
    ASSERT_TRUE(LoadMotion(options, motion, diagnostics)) << diagnostics.Report();
    const FeatureMatrix back =
      Features(motion, "B.footRightBackRelLegLeft,B.footLeftBackRelLegRight");
    std::vector<std::uint64_t> f2(back.FrameCount);
    for (int t = 0; t < back.FrameCount; ++t)
    {
      const int right = back.Bit(t, 0) ? 0 : 1, left = back.Bit(t, 1) ? 0 : 1;
      f2[t] = (right << 1) | left; // (F^r F^l) as a two-bit number: 2 = (10), 3 = (11)
    }
    const std::vector<std::uint64_t> sequence = FeatureSequence(SegmentCodes(f2));
    ASSERT_GE(sequence.size(), 5u);
    for (std::size_t k = 0; k < sequence.size(); ++k)
    {
      EXPECT_NE(sequence[k], 0u) << "no (00) at segment " << k;
      if (k > 0 && sequence[k] != 3 && sequence[k - 1] != 3)
      {
        ADD_FAILURE() << "single support phases " << sequence[k - 1] << " and " << sequence[k]
                      << " without double support between, segment " << k;
      }
      if (k >= 2 && sequence[k - 1] == 3 && sequence[k] != 3)
      {
        EXPECT_NE(sequence[k], sequence[k - 2]) << "the other foot steps next, segment " << k;
      }
    }
    cycles += static_cast<int>(std::count(sequence.begin(), sequence.end(), 3u));
  }
  EXPECT_GE(cycles, 40) << "double-support phases over the 11 walks";
}

// Rotating both arms backwards lifts both hands above the neck and raises both upper arms, on
// the left and right alike; the elbows stay straight.
TEST(RelationalFeaturesSemanticsTest, ArmCirclesRaiseBothArmsSymmetrically)
{
  for (const std::string& path : ClassFiles("rotateArmsBothBackward1Reps"))
  {
    SCOPED_TRACE(path);
    const FeatureMatrix m = Features(test::Load(path),
      "A.handRightLift,A.handLeftLift,B.humerusRightAbductRelSpine,B.humerusLeftAbductRelSpine,"
      "A.elbowRightAngle,A.elbowLeftAngle");
    for (int i = 0; i < 4; ++i)
    {
      EXPECT_GT(CountOn(m.Column(i)), m.FrameCount / 3) << m.Ids[i];
    }
    EXPECT_NEAR(CountOn(m.Column(0)), CountOn(m.Column(1)), 0.25 * m.FrameCount);
    EXPECT_EQ(CountOn(m.Column(4)) + CountOn(m.Column(5)), 0) << "elbows straight";
  }
}

// A basketball throw brings the right hand above the head with the elbow bent, then extends it:
// the elbow feature switches off while the hand is still up.
TEST(RelationalFeaturesSemanticsTest, ThrowsLiftTheHandAndExtendTheElbow)
{
  int extensions = 0;
  const auto files = ClassFiles("throwBasketball");
  for (const std::string& path : files)
  {
    SCOPED_TRACE(path);
    const FeatureMatrix m = Features(test::Load(path), "A.handRightLift,A.elbowRightAngle");
    EXPECT_GT(CountOn(m.Column(0)), 40) << "right hand lifted";
    for (int t = 1; t < m.FrameCount; ++t)
    {
      extensions += m.Bit(t - 1, 1) && !m.Bit(t, 1) && m.Bit(t, 0) ? 1 : 0;
    }
  }
  EXPECT_GE(extensions, static_cast<int>(files.size()) - 2);
}
}

namespace mocap
{
namespace
{
// The feature's bits as thresholding its scalars (FeatureScalar, the path that computes every
// value) decides them; `nearALimit` counts the frames whose scalar is within 1e-8 of a limit.
std::vector<std::uint8_t> ThresholdedScalars(
  const Motion& motion, const FeatureDefinition& feature, int& nearALimit)
{
  const Rule& rule = feature.RuleFor(QuirkVariant::BodyRelative);
  const BodyMeasures measures = BodyMeasures::FromFirstFrame(motion);
  const double on = rule.On.Limit(measures), off = rule.Off.Limit(measures);
  std::vector<std::uint8_t> strict, lenient, bits;
  nearALimit = 0;
  for (double value : FeatureScalar(motion, feature))
  {
    strict.push_back(rule.On.HoldsAt(value, on));
    lenient.push_back(rule.Hysteresis && !rule.Off.HoldsAt(value, off));
    nearALimit +=
      std::abs(value - on) < 1e-8 || (rule.Hysteresis && std::abs(value - off) < 1e-8) ? 1 : 0;
  }
  ApplyHysteresis(strict, lenient, bits);
  return bits;
}

// ComputeFeatures' bits of the `index`-th feature of set A, `id`, on `motion` are those of
// thresholding its scalars, with more than `nearALimit` frames within 1e-8 of a limit (where the
// fast paths do not decide) and both values present.
void ExpectTheBitsOfTheScalars(
  const Motion& motion, std::size_t index, const std::string& id, int nearALimit)
{
  const FeatureDefinition& feature = *FeaturesOfGroup("A")[index];
  ASSERT_EQ(feature.Id, id);
  int atALimit = 0;
  const std::vector<std::uint8_t> expected = ThresholdedScalars(motion, feature, atALimit);
  EXPECT_GT(atALimit, nearALimit) << "frames within the band where the fast path does not decide";
  EXPECT_EQ(Features(motion, id).Column(0), expected);
  EXPECT_NE(std::count(expected.begin(), expected.end(), 1), 0);
  EXPECT_NE(std::count(expected.begin(), expected.end(), 0), 0);
}

Eigen::Map<Eigen::Vector3d> PositionOf(Motion& motion, int frame, int joint)
{
  return Eigen::Map<Eigen::Vector3d>(
    motion.Positions.data() + (static_cast<std::size_t>(frame) * motion.JointCount() + joint) * 3);
}
}

// Angle features are thresholded on cosines, with the angle itself computed only near a limit.
// The right knee is bent to angles a hair on either side of both limits (110 and 120 degrees,
// down to 1e-13 degrees off), and the bits must be those of thresholding the angles themselves.
// Set C, travel in the body's frame (issue 32): what sets A and B cannot see. On every Bandai
// recording of a class (15 styles, 30 walks), the fraction of frames each feature holds.
TEST(RelationalFeaturesSemanticsTest, TravelInTheBodysFrame)
{
  const std::string selection = "C.travelForward,C.travelBackward,C.travelLeft,C.travelRight,"
                                "C.travelFast,C.turnLeft,C.turnRight";
  const auto fractions = [&](const std::string& pattern)
  {
    std::vector<std::vector<double>> all;
    for (const std::string& path : BandaiFiles(pattern))
    {
      const FeatureMatrix m = Features(test::Load(path), selection);
      std::vector<double> on(7);
      for (int f = 0; f < 7; ++f)
      {
        on[f] = CountOn(m.Column(f)) / static_cast<double>(m.FrameCount);
      }
      all.push_back(on);
    }
    return all;
  };
  enum
  {
    Forward,
    Backward,
    Left,
    Right,
    Fast,
    TurnLeft,
    TurnRight
  };
  const auto walks = fractions("walk"), back = fractions("walk-back"),
             left = fractions("walk-left"), right = fractions("walk-right"),
             dashes = fractions("dash");
  ASSERT_EQ(walks.size(), 30u);
  ASSERT_EQ(back.size(), 15u);
  double fastWalking = 0;
  for (const auto& on : walks)
  {
    EXPECT_GT(on[Forward], 0.95);
    EXPECT_EQ(on[Backward], 0.0);
    fastWalking += on[Fast] / walks.size();
  }
  EXPECT_LT(fastWalking, 0.05) << "one energetic style walks fast";
  for (const auto& on : back)
  {
    EXPECT_GT(on[Backward], 0.95);
    EXPECT_EQ(on[Forward], 0.0);
  }
  for (std::size_t k = 0; k < left.size(); ++k)
  {
    EXPECT_GT(left[k][Left], 0.5);
    EXPECT_LT(left[k][Right], 0.05);
    EXPECT_GT(right[k][Right], 0.5);
    EXPECT_LT(right[k][Left], 0.05);
  }
  for (const auto& on : dashes)
  {
    EXPECT_GT(on[Fast], 0.95);
  }
  // HDM05's jogs in a left circle turn left, right only while they start and stop.
  for (const std::string& path : ClassFiles("jogLeftCircle4StepsRstart"))
  {
    SCOPED_TRACE(path);
    const FeatureMatrix m = Features(test::Load(path), selection);
    EXPECT_GT(CountOn(m.Column(TurnLeft)), m.FrameCount / 5);
    EXPECT_GT(CountOn(m.Column(TurnLeft)), 3 * CountOn(m.Column(TurnRight)));
  }
}

// Travel is read in the hips' frame averaged over the velocity's window (Features.md, "Set C"):
// in the frame of the moment a straight walk swings from side to side with every stride (about 0.1
// body lengths a second on Bandai's walks), as much as a slow walk to the left travels sideways.
// Averaged, the sideways speed of a Bandai walk varies less over its frames (the median over the
// walks 0.05 against 0.078, the most 0.10 against 0.27), and the sideways walks' traces tell them
// from walks sharply.
TEST(RelationalFeaturesSemanticsTest, AStraightWalkTravelsStraightAndASidewaysOneTracesSharply)
{
  const FeatureDefinition& leftward = CatalogFeature("C.travelLeft");
  double walksTrace = 0;
  std::vector<double> deviations; // of each walk's sideways speed over its frames, BL/s
  for (const std::string& path : BandaiFiles("walk"))
  {
    SCOPED_TRACE(path);
    const Motion walk = test::Load(path);
    const double bodyLength = BodyMeasures::FromFirstFrame(walk)[Measure::BodyLength];
    const std::vector<double> sideways = FeatureScalar(walk, leftward);
    double sum = 0, squares = 0;
    for (double v : sideways)
    {
      sum += v / bodyLength;
      squares += v * v / (bodyLength * bodyLength);
    }
    const double mean = sum / sideways.size();
    const double deviation = std::sqrt(std::max(0.0, squares / sideways.size() - mean * mean));
    deviations.push_back(deviation);
    walksTrace += MeanTrace(walk, "C.travelLeft") / 30;
  }
  // In the frame of the moment: median 0.078 over the walks, the most 0.273; averaged, 0.05 and
  // 0.10.
  std::sort(deviations.begin(), deviations.end());
  ASSERT_EQ(deviations.size(), 30u);
  EXPECT_LT(deviations[15], 0.06);
  EXPECT_LT(deviations.back(), 0.12);
  double leftTrace = 0, rightTrace = 0;
  for (const std::string& path : BandaiFiles("walk-left"))
  {
    leftTrace += MeanTrace(test::Load(path), "C.travelLeft") / 15;
  }
  for (const std::string& path : BandaiFiles("walk-right"))
  {
    rightTrace += MeanTrace(test::Load(path), "C.travelRight") / 15;
  }
  // Traced in units of the on-threshold (SharpTrace): 0.87, 0.89 and 0.22; in body lengths a
  // second 0.59, 0.59 and 0.46.
  EXPECT_GT(leftTrace, 0.75);
  EXPECT_GT(rightTrace, 0.75);
  EXPECT_LT(walksTrace, 0.25);
}

// Set C's lean (Features.md, "Set C: the torso's lean"): a bow leans forwards, a one-hand wave
// never; walks lean only when the style stoops (an old walk).
TEST(RelationalFeaturesSemanticsTest, ABowLeansForwardAWaveDoesNot)
{
  const std::string selection = "C.leanForward,C.leanBackward";
  int leaningBows = 0;
  for (const std::string& path : BandaiFiles("bow"))
  {
    SCOPED_TRACE(path);
    const FeatureMatrix m = Features(test::Load(path), selection);
    leaningBows += CountOn(m.Column(0)) > m.FrameCount / 10;
    EXPECT_EQ(CountOn(m.Column(1)), 0) << "no bow leans backwards";
  }
  EXPECT_GE(leaningBows, 13) << "of 15 bows";
  for (const std::string& path : BandaiFiles("bye"))
  {
    SCOPED_TRACE(path);
    EXPECT_EQ(CountOn(Features(test::Load(path), selection).Column(0)), 0);
  }
  int leaningWalks = 0;
  for (const std::string& path : BandaiFiles("walk"))
  {
    leaningWalks += CountOn(Features(test::Load(path), selection).Column(0)) > 0;
  }
  EXPECT_LE(leaningWalks, 2) << "of 30 walks";
  // The scalar is the lean in degrees: a bow reaches past 25 where a wave stays under 25.
  const Motion bow = test::Load("bandai-ds1/data/dataset-1_bow_normal_001.bvh");
  const std::vector<double> lean = FeatureScalar(bow, CatalogFeature("C.leanForward"));
  EXPECT_GT(*std::max_element(lean.begin(), lean.end()), 25.0);
}

TEST(RelationalFeaturesTest, AnglesAtAHairFromTheirLimitsSwitchAsTheirDegreesSay)
{
  const Motion walk = test::Load("hdm05/kickLFront1Reps/HDM_bd_kickLFront1Reps_001_120.amc");
  const int hip = walk.Skel.RoleJoint(Role::RHip);
  const int knee = walk.Skel.RoleJoint(Role::RKnee);
  const int ankle = walk.Skel.RoleJoint(Role::RAnkle);
  const auto at = [&](const Motion& motion, int frame, int joint)
  {
    return Eigen::Map<const Eigen::Vector3d>(motion.Positions.data() +
      (static_cast<std::size_t>(frame) * motion.JointCount() + joint) * 3);
  };
  // Down from 130 degrees through both limits, up again, and down once more.
  std::vector<double> angles = { 130 };
  for (const double limit : { 120.0, 110.0 })
  {
    for (const double off :
      { 1e-6, 1e-8, 1e-10, 1e-11, 1e-12, 1e-13, 0.0, -1e-13, -1e-12, -1e-11, -1e-10, -1e-8, -1e-6 })
    {
      angles.push_back(limit + off);
    }
  }
  for (std::size_t i = angles.size() - 1; i-- > 1;)
  {
    angles.push_back(angles[i]);
  }
  angles.insert(angles.end(), angles.begin(), angles.end());
  Motion motion = walk;
  motion.FrameCount = static_cast<int>(angles.size());
  motion.Positions.resize(angles.size() * walk.JointCount() * 3);
  const Eigen::Vector3d thigh = at(walk, 0, hip) - at(walk, 0, knee);
  const Eigen::Vector3d shin = at(walk, 0, ankle) - at(walk, 0, knee);
  const Eigen::Vector3d along = thigh.normalized();
  const Eigen::Vector3d across = (shin - shin.dot(along) * along).normalized();
  for (std::size_t frame = 0; frame < angles.size(); ++frame)
  {
    std::copy(walk.Positions.begin(), walk.Positions.begin() + walk.JointCount() * 3,
      motion.Positions.begin() + frame * walk.JointCount() * 3);
    const double radians = angles[frame] * M_PI / 180.0;
    Eigen::Map<Eigen::Vector3d>(motion.Positions.data() + (frame * walk.JointCount() + ankle) * 3) =
      at(walk, 0, knee) + shin.norm() * (std::cos(radians) * along + std::sin(radians) * across);
  }

  ExpectTheBitsOfTheScalars(motion, 6, "A.kneeRightAngle", 40);
}

// The greatest of two angles is thresholded on cosines too: A.torsoBent (the spine against
// either thigh, at most 110 degrees) with the left thigh a hair on either side of the limit while
// the right one is bent further, or less, and the other way round.
TEST(RelationalFeaturesTest, TheGreatestOfTwoAnglesSwitchesAsItsDegreesSay)
{
  const Motion walk = test::Load("hdm05/kickLFront1Reps/HDM_bd_kickLFront1Reps_001_120.amc");
  Motion pose = walk;
  pose.FrameCount = 1;
  pose.Positions.resize(walk.JointCount() * 3);
  const int neck = walk.Skel.RoleJoint(Role::Neck), root = walk.Skel.RoleJoint(Role::Root);
  const Eigen::Vector3d spine =
    (PositionOf(pose, 0, neck) - PositionOf(pose, 0, root)).normalized();
  const Eigen::Vector3d across = spine.unitOrthogonal();
  // The thigh from the hip to the knee at `degrees` from the spine, turned by `turn` radians
  // about it.
  const auto bend = [&](Role hipRole, Role kneeRole, double degrees, double turn)
  {
    const int hip = walk.Skel.RoleJoint(hipRole), knee = walk.Skel.RoleJoint(kneeRole);
    const double length = (PositionOf(pose, 0, knee) - PositionOf(pose, 0, hip)).norm();
    const double radians = degrees * M_PI / 180.0;
    const Eigen::Vector3d out = Eigen::AngleAxisd(turn, spine) * across;
    const Eigen::Vector3d hipAt = PositionOf(pose, 0, hip);
    PositionOf(pose, 0, knee) =
      hipAt + length * (std::cos(radians) * spine + std::sin(radians) * out);
  };
  // At 110 degrees a single cosine rounds to the other side of its limit than its angle does
  // (one unit in the last place below the limit's); a thigh at the limit turned about the spine
  // in 500 steps comes upon it through the rounding of the positions. A hair off the limit and
  // a few further out too.
  Motion motion = walk;
  motion.Positions.clear();
  for (const bool leftNear : { true, false })
  {
    for (const double other : { 100.0, 120.0 })
    {
      for (const double off : { 1e-6, 1e-10, 1e-13, 0.0, -1e-13, -1e-10, -1e-6 })
      {
        for (int step = 0; step < (off == 0 ? 500 : 1); ++step)
        {
          const double turn = 0.4 + step * 1e-3;
          bend(Role::LHip, Role::LKnee, leftNear ? 110.0 + off : other, turn);
          bend(Role::RHip, Role::RKnee, leftNear ? other : 110.0 + off, -turn);
          motion.Positions.insert(
            motion.Positions.end(), pose.Positions.begin(), pose.Positions.end());
        }
      }
    }
  }
  motion.FrameCount = static_cast<int>(motion.Positions.size() / (walk.JointCount() * 3));

  ExpectTheBitsOfTheScalars(motion, 25, "A.torsoBent", 1000);
}

// Touch features are decided on squared distances without a division, with the ratio itself
// computed only near a limit or a capsule's end. The left hand is moved, rigidly, to distances
// a hair on either side of both limits of A.handTouch (0.75 and 1 right-hand lengths) from the
// right hand's axis, from its end at the wrist and from right where the axis meets the end's
// sphere; the bits must be those of thresholding the ratios themselves.
TEST(RelationalFeaturesTest, TouchesAtAHairFromTheirLimitsSwitchAsTheirRatiosSay)
{
  const Motion walk = test::Load("hdm05/kickLFront1Reps/HDM_bd_kickLFront1Reps_001_120.amc");
  const int rightWrist = walk.Skel.RoleJoint(Role::RWrist);
  const int rightFingers = walk.Skel.RoleJoint(Role::RFingers);
  const int leftWrist = walk.Skel.RoleJoint(Role::LWrist);
  const int leftFingers = walk.Skel.RoleJoint(Role::LFingers);
  Motion pose = walk;
  pose.FrameCount = 1;
  pose.Positions.resize(walk.JointCount() * 3);
  const Eigen::Vector3d wrist = PositionOf(pose, 0, rightWrist);
  const Eigen::Vector3d hand = PositionOf(pose, 0, rightFingers) - wrist;
  const double length = hand.norm();
  const Eigen::Vector3d along = hand / length;
  const Eigen::Vector3d across = along.unitOrthogonal();
  const double leftLength =
    (PositionOf(pose, 0, leftFingers) - PositionOf(pose, 0, leftWrist)).norm();
  // Where the left fingers go (the left wrist a hand's length further out, away from the right
  // hand), as a point of the right hand's axis plus an offset of the given length.
  struct Place
  {
    Eigen::Vector3d From;
    Eigen::Vector3d Out;
  };
  const std::vector<Place> places = {
    { wrist + 0.5 * hand, across }, // beside the middle of the hand
    { wrist, -along },              // beyond the wrist, on the axis
    { wrist, across },              // beside the wrist, where the axis ends
  };
  Motion motion = walk;
  motion.Positions.clear();
  for (const Place& place : places)
  {
    for (const double limit : { 0.75, 1.0 })
    {
      for (const double off : { 1e-6, 1e-9, 1e-12, 1e-14, 0.0, -1e-14, -1e-12, -1e-9, -1e-6 })
      {
        const Eigen::Vector3d fingers = place.From + limit * (1 + off) * length * place.Out;
        PositionOf(pose, 0, leftFingers) = fingers;
        PositionOf(pose, 0, leftWrist) = fingers + leftLength * place.Out;
        motion.Positions.insert(
          motion.Positions.end(), pose.Positions.begin(), pose.Positions.end());
      }
    }
  }
  motion.FrameCount = static_cast<int>(motion.Positions.size() / (walk.JointCount() * 3));

  ExpectTheBitsOfTheScalars(motion, 20, "A.handTouch", 20);
}
}
