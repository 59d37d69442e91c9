// SPDX-License-Identifier: BSD-3-Clause
#include "Features/FeatureTable.h"

#include <algorithm>
#include <cstdio>

namespace mocap
{
namespace
{
using R = Role;
using M = Measure;

ScalarTerm Term(ScalarKind kind, std::vector<Role> points, double windowMs = 0.0)
{
  ScalarTerm term;
  term.Kind = kind;
  term.Points = std::move(points);
  term.WindowMs = windowMs;
  return term;
}
ScalarTerm Plane(R a, R b, R c, R q)
{
  return Term(ScalarKind::Plane, { a, b, c, q });
}
ScalarTerm NormalPlane(R from, R to, R c, R q)
{
  return Term(ScalarKind::NormalPlane, { from, to, c, q });
}
ScalarTerm Height(R a, R b)
{
  return Term(ScalarKind::HeightDifference, { a, b });
}
ScalarTerm AboveLowest(R a, std::vector<Role> excluded = {})
{
  ScalarTerm term = Term(ScalarKind::HeightAboveLowest, { a });
  term.Excluded = std::move(excluded);
  return term;
}
ScalarTerm JointAngle(R a, R b, R c)
{
  return Term(ScalarKind::JointAngle, { a, b, c });
}
ScalarTerm SegmentAngle(R a, R b, R c, R d)
{
  return Term(ScalarKind::SegmentAngle, { a, b, c, d });
}
ScalarTerm AngleToUp(R from, R to)
{
  return Term(ScalarKind::AngleToUp, { from, to });
}
ScalarTerm Touch(std::vector<Capsule> capsules)
{
  ScalarTerm term = Term(ScalarKind::Capsules, {});
  term.Capsules = std::move(capsules);
  return term;
}
ScalarTerm Speed(R a, double windowMs)
{
  return Term(ScalarKind::Speed, { a }, windowMs);
}
ScalarTerm PlaneVelocity(R a, R b, R c, R q, double windowMs)
{
  return Term(ScalarKind::PlaneVelocity, { a, b, c, q }, windowMs);
}
ScalarTerm NormalVelocity(R from, R to, R c, R q, double windowMs)
{
  return Term(ScalarKind::NormalVelocity, { from, to, c, q }, windowMs);
}
ScalarTerm Extent()
{
  return Term(ScalarKind::VerticalExtent, {});
}
ScalarTerm Diameter(std::vector<Role> points)
{
  return Term(ScalarKind::HorizontalDiameter, std::move(points));
}
ScalarTerm Forward(R q, double windowMs)
{
  return Term(ScalarKind::ForwardVelocity, { q, R::LHip, R::RHip }, windowMs);
}
ScalarTerm Leftward(R q, double windowMs)
{
  return Term(ScalarKind::LeftwardVelocity, { q, R::LHip, R::RHip }, windowMs);
}
ScalarTerm HorizontalSpeed(R q, double windowMs)
{
  return Term(ScalarKind::HorizontalSpeed, { q }, windowMs);
}
ScalarTerm Turn(double windowMs)
{
  return Term(ScalarKind::TurnRate, { R::LHip, R::RHip }, windowMs);
}
ScalarTerm ForwardLean(R from, R to)
{
  return Term(ScalarKind::ForwardLean, { from, to, R::LHip, R::RHip });
}

Threshold Gt(double factor, M of = M::None)
{
  return { Compare::Greater, factor, of };
}
Threshold Ge(double factor, M of = M::None)
{
  return { Compare::GreaterEqual, factor, of };
}
Threshold Lt(double factor, M of = M::None)
{
  return { Compare::Less, factor, of };
}
Threshold Le(double factor, M of = M::None)
{
  return { Compare::LessEqual, factor, of };
}
Rule Hysteresis(Threshold on, Threshold off)
{
  return { on, true, off };
}
Rule Single(Threshold on)
{
  return { on, false, on };
}

FeatureDefinition Feature(std::string_view id, std::string_view group, std::string_view number,
  std::string_view type, std::string_view meaning, std::vector<ScalarTerm> terms, Rule rule,
  Combine how = Combine::Single)
{
  FeatureDefinition feature;
  feature.Id = id;
  feature.Group = group;
  feature.Number = number;
  feature.Type = type;
  feature.Meaning = meaning;
  feature.Terms = std::move(terms);
  feature.Default = rule;
  feature.How = how;
  return feature;
}
FeatureDefinition Absolute(FeatureDefinition feature, double offset = 0.0)
{
  feature.Absolute = true;
  feature.Offset = offset;
  return feature;
}
FeatureDefinition Sharp(FeatureDefinition feature)
{
  feature.SharpTrace = true;
  return feature;
}
FeatureDefinition WithFaithful(FeatureDefinition feature, Rule faithful)
{
  feature.HasFaithful = true;
  feature.Faithful = faithful;
  return feature;
}

// Capsule sets of the touch features, all capped unless the spec says otherwise.
std::vector<Capsule> HandsTouch()
{
  return { { R::RFingers, R::RWrist, R::LFingers }, { R::RFingers, R::RWrist, R::LWrist },
    { R::LFingers, R::LWrist, R::RFingers }, { R::LFingers, R::LWrist, R::RWrist } };
}
std::vector<Capsule> HandLegTouch(R fingers, R wrist)
{
  std::vector<Capsule> capsules;
  for (R q : { fingers, wrist })
  {
    capsules.push_back({ R::LKnee, R::LAnkle, q, 0.5 });
    capsules.push_back({ R::RKnee, R::RAnkle, q, 0.5 });
    capsules.push_back({ R::LAnkle, R::LToes, q, 1.5 });
    capsules.push_back({ R::RAnkle, R::RToes, q, 1.5 });
  }
  return capsules;
}

const std::vector<Role> AllExtremities = { R::LAnkle, R::RAnkle, R::LWrist, R::RWrist, R::HeadTop,
  R::Root };

// clang-format off
std::vector<FeatureDefinition> MakeCatalog()
{
  using K = Combine;
  return {
  // ---- Set A, lower body (A1-A11) ----------------------------------------------------------------
  Feature("A.footRightBack", "A.lower", "A1", "plane", "right toes behind the plane of the left leg",
    { Plane(R::Root, R::LHip, R::LAnkle, R::RToes) }, Hysteresis(Ge(0.25, M::FemurRight), Lt(0))),
  Feature("A.footLeftBack", "A.lower", "A2", "plane", "left toes behind the plane of the right leg",
    { Plane(R::Root, R::RAnkle, R::RHip, R::LToes) }, Hysteresis(Ge(0.25, M::FemurLeft), Lt(0))),
  Feature("A.footRightLift", "A.lower", "A3", "height", "right toes raised towards the root",
    { Height(R::RToes, R::Root) }, Hysteresis(Ge(-1.2, M::FemurRight), Lt(-1.4, M::FemurRight))),
  Feature("A.footLeftLift", "A.lower", "A4", "height", "left toes raised (right femur scale)",
    { Height(R::LToes, R::Root) }, Hysteresis(Ge(-1.2, M::FemurRight), Lt(-1.4, M::FemurRight))),
  Feature("A.footRightSideways", "A.lower", "A5", "normal plane", "right ankle out to the right",
    { NormalPlane(R::LHip, R::RHip, R::RHip, R::RAnkle) },
    Hysteresis(Ge(1.2, M::HipWidth), Lt(1.0, M::HipWidth))),
  Feature("A.footLeftSideways", "A.lower", "A6", "normal plane", "left ankle out to the left",
    { NormalPlane(R::RHip, R::LHip, R::LHip, R::LAnkle) },
    Hysteresis(Ge(1.2, M::HipWidth), Lt(1.0, M::HipWidth))),
  Feature("A.kneeRightAngle", "A.lower", "A7", "angle", "right knee bent",
    { JointAngle(R::RHip, R::RAnkle, R::RKnee) }, Hysteresis(Le(110), Gt(120))),
  Feature("A.kneeLeftAngle", "A.lower", "A8", "angle", "left knee bent",
    { JointAngle(R::LHip, R::LAnkle, R::LKnee) }, Hysteresis(Le(110), Gt(120))),
  Feature("A.footCrossover", "A.lower", "A9", "normal plane", "feet crossed",
    { NormalPlane(R::LHip, R::RHip, R::LAnkle, R::RAnkle) },
    Hysteresis(Le(-0.125, M::HipWidth), Gt(0))),
  WithFaithful(Feature("A.footRightHighVel", "A.lower", "A10", "velocity", "right toes and ankle fast",
    { Speed(R::RToes, 100), Speed(R::RAnkle, 100) },
    Hysteresis(Gt(1.25, M::FemurRight), Le(1.0, M::FemurRight)), K::Min),
    Single(Gt(1.0, M::FemurRight))),
  WithFaithful(Feature("A.footLeftHighVel", "A.lower", "A11", "velocity", "left toes and ankle fast",
    { Speed(R::LToes, 100), Speed(R::LAnkle, 100) },
    Hysteresis(Gt(1.25, M::FemurLeft), Le(1.0, M::FemurLeft)), K::Min),
    Single(Gt(1.0, M::FemurLeft))),
  // ---- Set A, upper body (A12-A23) ---------------------------------------------------------------
  Feature("A.handRightFront", "A.upper", "A12", "plane", "right hand in front of the body",
    { Plane(R::Root, R::LShoulder, R::RShoulder, R::RWrist) },
    Hysteresis(Ge(1.15, M::HumerusRight), Lt(1.0, M::HumerusRight))),
  Feature("A.handLeftFront", "A.upper", "A13", "plane", "left hand in front of the body",
    { Plane(R::Root, R::LShoulder, R::RShoulder, R::LWrist) },
    Hysteresis(Ge(1.15, M::HumerusLeft), Lt(1.0, M::HumerusLeft))),
  Feature("A.handRightLift", "A.upper", "A14", "normal plane", "right hand above the neck",
    { NormalPlane(R::Chest, R::Neck, R::Neck, R::RWrist) },
    Hysteresis(Ge(0.15, M::ChestLength), Lt(-1.0, M::ChestLength))),
  Feature("A.handLeftLift", "A.upper", "A15", "normal plane", "left hand above the neck",
    { NormalPlane(R::Chest, R::Neck, R::Neck, R::LWrist) },
    Hysteresis(Ge(0.15, M::ChestLength), Lt(-1.0, M::ChestLength))),
  Feature("A.handRightSideways", "A.upper", "A16", "normal plane", "right hand out to the right",
    { NormalPlane(R::LShoulder, R::RShoulder, R::RShoulder, R::RWrist) },
    Hysteresis(Ge(0.5, M::ShoulderWidth), Lt(0.4, M::ShoulderWidth))),
  Feature("A.handLeftSideways", "A.upper", "A17", "normal plane", "left hand out to the left",
    { NormalPlane(R::RShoulder, R::LShoulder, R::LShoulder, R::LWrist) },
    Hysteresis(Ge(0.5, M::ShoulderWidth), Lt(0.4, M::ShoulderWidth))),
  Feature("A.elbowRightAngle", "A.upper", "A18", "angle", "right elbow bent",
    { JointAngle(R::RShoulder, R::RWrist, R::RElbow) }, Hysteresis(Le(110), Gt(120))),
  Feature("A.elbowLeftAngle", "A.upper", "A19", "angle", "left elbow bent",
    { JointAngle(R::LShoulder, R::LWrist, R::LElbow) }, Hysteresis(Le(110), Gt(120))),
  Feature("A.handCrossover", "A.upper", "A20", "normal plane", "hands crossed",
    { NormalPlane(R::LShoulder, R::RShoulder, R::LWrist, R::RWrist) },
    Hysteresis(Le(-0.125, M::ShoulderWidth), Gt(0))),
  Feature("A.handTouch", "A.upper", "A21", "touch", "hands touch",
    { Touch(HandsTouch()) }, Hysteresis(Le(0.75), Gt(1.0))),
  Feature("A.handRightHighVel", "A.upper", "A22", "velocity", "right hand fast",
    { Speed(R::RFingers, 100) }, Hysteresis(Gt(1.25, M::HumerusRight), Le(1.0, M::HumerusRight))),
  Feature("A.handLeftHighVel", "A.upper", "A23", "velocity", "left hand fast",
    { Speed(R::LFingers, 100) }, Hysteresis(Gt(1.25, M::HumerusLeft), Le(1.0, M::HumerusLeft))),
  // ---- Set A, mix (A24-A31) ----------------------------------------------------------------------
  Feature("A.handRightAnyLegTouch", "A.mix", "A24", "touch", "right hand touches a leg or foot",
    { Touch(HandLegTouch(R::RFingers, R::RWrist)) }, Single(Le(1.0))),
  Feature("A.handLeftAnyLegTouch", "A.mix", "A25", "touch", "left hand touches a leg or foot",
    { Touch(HandLegTouch(R::LFingers, R::LWrist)) }, Single(Le(1.0))),
  Feature("A.torsoBent", "A.mix", "A26", "angle", "torso bent forward over both thighs",
    { SegmentAngle(R::Neck, R::Root, R::LKnee, R::LHip),
      SegmentAngle(R::Neck, R::Root, R::RKnee, R::RHip) }, Single(Le(110)), K::Max),
  WithFaithful(Feature("A.rootMoving", "A.mix", "A27", "velocity", "root not at rest",
    { Speed(R::Root, 100) }, Single(Gt(1.0, M::HumerusRight))),
    Rule{ Gt(1.0, M::Centimetre), false, Gt(1.0, M::Centimetre), MisScaledWindowMs }),
  Feature("A.handRightHeadTouch", "A.mix", "A28", "touch", "right hand at the head",
    { Touch({ { R::Neck, R::HeadTop, R::RFingers, 1.0, false, true } }) }, Single(Le(1.0))),
  Feature("A.handLeftHeadTouch", "A.mix", "A29", "touch", "left hand at the head",
    { Touch({ { R::Neck, R::HeadTop, R::LFingers, 1.0, false, true } }) }, Single(Le(1.0))),
  Feature("A.handRightHipsTouch", "A.mix", "A30", "touch", "right hand at the hips",
    { Touch({ { R::LHip, R::RHip, R::RFingers } }) }, Single(Le(1.0))),
  Feature("A.handLeftHipsTouch", "A.mix", "A31", "touch", "left hand at the hips",
    { Touch({ { R::LHip, R::RHip, R::LFingers } }) }, Single(Le(1.0))),

  // ---- Set B, upper body (F1-F14) ----------------------------------------------------------------
  Feature("B.handRightToFrontRelTorso", "B.upper", "F1", "velocity", "right hand moves forward",
    { PlaneVelocity(R::Neck, R::RHip, R::LHip, R::RWrist, 250) },
    Hysteresis(Gt(1.8, M::HumerusLeft), Le(1.3, M::HumerusLeft))),
  Feature("B.handLeftToFrontRelTorso", "B.upper", "F2", "velocity", "left hand moves forward",
    { PlaneVelocity(R::Neck, R::RHip, R::LHip, R::LWrist, 250) },
    Hysteresis(Gt(1.8, M::HumerusLeft), Le(1.3, M::HumerusLeft))),
  Feature("B.handRightRaisedRelSpine", "B.upper", "F3", "normal plane", "right hand above the neck",
    { NormalPlane(R::Chest, R::Neck, R::Neck, R::RWrist) },
    Hysteresis(Ge(0.2, M::ChestLength), Lt(0))),
  Feature("B.handLeftRaisedRelSpine", "B.upper", "F4", "normal plane", "left hand above the neck",
    { NormalPlane(R::Chest, R::Neck, R::Neck, R::LWrist) },
    Hysteresis(Ge(0.2, M::ChestLength), Lt(0))),
  Feature("B.handRightToTopRelSpine", "B.upper", "F5", "velocity", "right hand moves up the spine",
    { NormalVelocity(R::Chest, R::Neck, R::Neck, R::RWrist, 250) },
    Hysteresis(Gt(1.8, M::HumerusLeft), Le(1.3, M::HumerusLeft))),
  Feature("B.handLeftToTopRelSpine", "B.upper", "F6", "velocity", "left hand moves up the spine",
    { NormalVelocity(R::Chest, R::Neck, R::Neck, R::LWrist, 250) },
    Hysteresis(Gt(1.8, M::HumerusLeft), Le(1.3, M::HumerusLeft))),
  Feature("B.elbowRightBent", "B.upper", "F7", "angle", "right elbow bent",
    { JointAngle(R::RShoulder, R::RWrist, R::RElbow) }, Hysteresis(Le(110), Gt(120))),
  Feature("B.elbowLeftBent", "B.upper", "F8", "angle", "left elbow bent",
    { JointAngle(R::LShoulder, R::LWrist, R::LElbow) }, Hysteresis(Le(110), Gt(120))),
  Absolute(Feature("B.handsApartRelShoulders", "B.upper", "F9", "normal plane", "hands far apart",
    { NormalPlane(R::LShoulder, R::RShoulder, R::LWrist, R::RWrist) },
    Hysteresis(Ge(2.5, M::ShoulderWidth), Lt(2.0, M::ShoulderWidth)))),
  Feature("B.handsMoveTogether", "B.upper", "F10", "relative velocity", "hands approach each other",
    { NormalVelocity(R::LWrist, R::RWrist, R::RWrist, R::LWrist, 100) },
    Hysteresis(Ge(1.4, M::HumerusRight), Lt(1.2, M::HumerusRight))),
  Feature("B.handRightMoveApartRelRoot", "B.upper", "F11", "relative velocity",
    "right hand moves away from the root",
    { NormalVelocity(R::RWrist, R::Root, R::RWrist, R::Root, 0) },
    Hysteresis(Ge(1.4, M::HumerusRight), Lt(1.2, M::HumerusRight))),
  Feature("B.handLeftMoveApartRelRoot", "B.upper", "F12", "relative velocity",
    "left hand moves away from the root",
    { NormalVelocity(R::LWrist, R::Root, R::LWrist, R::Root, 0) },
    Hysteresis(Ge(1.4, M::HumerusRight), Lt(1.2, M::HumerusRight))),
  Feature("B.handRightHighVel", "B.upper", "F13", "velocity", "right hand fast",
    { Speed(R::RFingers, 100) }, Hysteresis(Ge(2.5, M::HumerusRight), Lt(2.0, M::HumerusRight))),
  Feature("B.handLeftHighVel", "B.upper", "F14", "velocity", "left hand fast",
    { Speed(R::LFingers, 100) }, Hysteresis(Ge(2.5, M::HumerusRight), Lt(2.0, M::HumerusRight))),
  // ---- Set B, lower body (F15-F26) ---------------------------------------------------------------
  Feature("B.footRightBackRelLegLeft", "B.lower", "F15", "plane", "right foot behind the left leg",
    { Plane(R::Root, R::LHip, R::LAnkle, R::RAnkle) },
    Hysteresis(Ge(0.375, M::HumerusRight), Lt(0))),
  Feature("B.footLeftBackRelLegRight", "B.lower", "F16", "plane", "left foot behind the right leg",
    { Plane(R::Root, R::RAnkle, R::RHip, R::LAnkle) },
    Hysteresis(Ge(0.375, M::HumerusRight), Lt(0))),
  Feature("B.footRightRaisedRelYBodyMin", "B.lower", "F17", "height", "right foot off the ground",
    { AboveLowest(R::RToes) }, Hysteresis(Ge(1.2, M::HumerusRight), Lt(1.0, M::HumerusRight))),
  Feature("B.footLeftRaisedRelYBodyMin", "B.lower", "F18", "height", "left foot off the ground",
    { AboveLowest(R::LToes) }, Hysteresis(Ge(1.2, M::HumerusRight), Lt(1.0, M::HumerusRight))),
  Absolute(Feature("B.feetApartRelHips", "B.lower", "F19", "normal plane", "feet far apart",
    { NormalPlane(R::LHip, R::RHip, R::LAnkle, R::RAnkle) },
    Hysteresis(Ge(2.1, M::HumerusRight), Lt(1.8, M::HumerusRight)))),
  Feature("B.kneeRightBent", "B.lower", "F20", "angle", "right knee bent",
    { JointAngle(R::RHip, R::RAnkle, R::RKnee) }, Hysteresis(Le(110), Gt(120))),
  Feature("B.kneeLeftBent", "B.lower", "F21", "angle", "left knee bent",
    { JointAngle(R::LHip, R::LAnkle, R::LKnee) }, Hysteresis(Le(110), Gt(120))),
  Feature("B.footCrossover", "B.lower", "F22", "normal plane", "feet crossed",
    { NormalPlane(R::LHip, R::RHip, R::LAnkle, R::RAnkle) },
    Hysteresis(Le(-0.125, M::HipWidth), Gt(0))),
  // vL - vR of the spec is the velocity of lankle - rankle along the hip axis (smoothing is linear).
  Feature("B.feetMoveTogetherRelHips", "B.lower", "F23", "relative velocity", "feet approach",
    { NormalVelocity(R::LHip, R::RHip, R::RAnkle, R::LAnkle, 100) },
    Hysteresis(Ge(1.5, M::HumerusRight), Lt(1.3, M::HumerusRight))),
  Feature("B.feetMoveApartRelHips", "B.lower", "F24", "relative velocity", "feet move apart",
    { NormalVelocity(R::LHip, R::RHip, R::LAnkle, R::RAnkle, 100) },
    Hysteresis(Ge(1.5, M::HumerusRight), Lt(1.3, M::HumerusRight))),
  Feature("B.footRightHighVel", "B.lower", "F25", "velocity", "right toes and ankle fast",
    { Speed(R::RToes, 100), Speed(R::RAnkle, 100) },
    Hysteresis(Ge(2.5, M::HumerusRight), Lt(2.0, M::HumerusRight)), K::Min),
  Feature("B.footLeftHighVel", "B.lower", "F26", "velocity", "left toes and ankle fast",
    { Speed(R::LToes, 100), Speed(R::LAnkle, 100) },
    Hysteresis(Ge(2.5, M::HumerusRight), Lt(2.0, M::HumerusRight)), K::Min),
  // ---- Set B, mix (F27-F39) ----------------------------------------------------------------------
  Feature("B.humerusRightAbductRelSpine", "B.mix", "F27", "angle", "right upper arm raised",
    { SegmentAngle(R::Neck, R::Root, R::RElbow, R::RShoulder) }, Hysteresis(Lt(150), Ge(155))),
  Feature("B.humerusLeftAbductRelSpine", "B.mix", "F28", "angle", "left upper arm raised",
    { SegmentAngle(R::Neck, R::Root, R::LElbow, R::LShoulder) }, Hysteresis(Lt(150), Ge(155))),
  Feature("B.femurRightAbductRelSpine", "B.mix", "F29", "angle", "right thigh raised",
    { SegmentAngle(R::Neck, R::Root, R::RHip, R::RKnee) }, Hysteresis(Gt(50), Le(45))),
  Feature("B.femurLeftAbductRelSpine", "B.mix", "F30", "angle", "left thigh raised",
    { SegmentAngle(R::Neck, R::Root, R::LHip, R::LKnee) }, Hysteresis(Gt(50), Le(45))),
  Feature("B.rootBehindFeetLeftRightNeck", "B.mix", "F31", "plane", "root behind the feet",
    { Plane(R::LAnkle, R::Neck, R::RAnkle, R::Root) },
    Hysteresis(Lt(-0.5, M::HumerusRight), Ge(-0.35, M::HumerusRight))),
  // 70 <= angle <= 110 on, outside [60, 120] off, as |angle - 90| <= 20 on and > 30 off.
  Absolute(Feature("B.spineHorizontalRelY", "B.mix", "F32", "angle", "spine horizontal",
    { AngleToUp(R::Root, R::Neck) }, Hysteresis(Le(20), Gt(30))), 90.0),
  Feature("B.handRightLowRelYBodyMin", "B.mix", "F33", "height", "right hand near the ground",
    { AboveLowest(R::RFingers, { R::RFingers, R::RWrist }) },
    Hysteresis(Lt(1.2, M::HumerusRight), Ge(1.4, M::HumerusRight))),
  Feature("B.handLeftLowRelYBodyMin", "B.mix", "F34", "height", "left hand near the ground",
    { AboveLowest(R::LFingers, { R::LFingers, R::LWrist }) },
    Hysteresis(Lt(1.2, M::HumerusRight), Ge(1.4, M::HumerusRight))),
  Feature("B.shouldersRotatedRightRelHip", "B.mix", "F35", "plane", "shoulders turned right",
    { Plane(R::RHip, R::LHip, R::Neck, R::LShoulder), Plane(R::RHip, R::LHip, R::Neck, R::RShoulder) },
    Hysteresis(Gt(0.4, M::HumerusLeft), Le(0.35, M::HumerusLeft)), K::Difference),
  Feature("B.shouldersRotatedLeftRelHip", "B.mix", "F36", "plane", "shoulders turned left",
    { Plane(R::RHip, R::LHip, R::Neck, R::LShoulder), Plane(R::RHip, R::LHip, R::Neck, R::RShoulder) },
    Hysteresis(Lt(-0.4, M::HumerusLeft), Ge(-0.35, M::HumerusLeft)), K::Difference),
  Feature("B.bodyExtentRelY", "B.mix", "F37", "extent", "body vertically compact",
    { Extent() }, Hysteresis(Le(0.8, M::BodyLength), Gt(0.9, M::BodyLength))),
  Feature("B.bodyExtentExtremitiesRelXZ", "B.mix", "F38", "extent", "extremities spread out",
    { Diameter(AllExtremities) },
    Hysteresis(Ge(3.25, M::HumerusRight), Lt(3.0, M::HumerusRight))),
  Feature("B.rootHighVel", "B.mix", "F39", "velocity", "root fast",
    { Speed(R::Root, 0) }, Hysteresis(Ge(2.3, M::HumerusRight), Lt(2.0, M::HumerusRight))),
  // ---- Set C, travel in the hips' frame (C1-C7) --------------------------------------------------
  // Body lengths (about the body's height) per second over a second, so that a stride's sway
  // averages out; Bandai's walks travel 0.27-1.33 BL/s forward, walking back -0.30 to -0.75,
  // sideways 0.06-0.43 (Retrieval.md, "Bandai Namco dataset 1 across styles").
  Feature("C.travelForward", "C.travel", "C1", "travel", "the root travels forwards",
    { Forward(R::Root, 1000) }, Hysteresis(Gt(0.15, M::BodyLength), Le(0.1, M::BodyLength))),
  // Which way the body travels or turns is traced sharply (in units of the on-threshold: walks
  // to the left trace 0.87 on average, walks 0.22), how fast it walks forward gently (in body lengths a
  // second: a slow walk and a fast one alike); sharp forward travel and speed cost HDM05's kicks
  // (Retrieval.md, "Set C, sharper").
  Sharp(Feature("C.travelBackward", "C.travel", "C2", "travel", "the root travels backwards",
    { Forward(R::Root, 1000) }, Hysteresis(Lt(-0.15, M::BodyLength), Ge(-0.1, M::BodyLength)))),
  Sharp(Feature("C.travelLeft", "C.travel", "C3", "travel", "the root travels to the body's left",
    { Leftward(R::Root, 1000) }, Hysteresis(Gt(0.1, M::BodyLength), Le(0.06, M::BodyLength)))),
  Sharp(Feature("C.travelRight", "C.travel", "C4", "travel", "the root travels to the body's right",
    { Leftward(R::Root, 1000) }, Hysteresis(Lt(-0.1, M::BodyLength), Ge(-0.06, M::BodyLength)))),
  Feature("C.travelFast", "C.travel", "C5", "travel", "the root travels fast (running)",
    { HorizontalSpeed(R::Root, 1000) }, Hysteresis(Gt(1.5, M::BodyLength), Le(1.2, M::BodyLength))),
  Sharp(Feature("C.turnLeft", "C.travel", "C6", "turn", "the hips turn to the left",
    { Turn(500) }, Hysteresis(Gt(45), Le(30)))),
  Sharp(Feature("C.turnRight", "C.travel", "C7", "turn", "the hips turn to the right",
    { Turn(500) }, Hysteresis(Lt(-45), Ge(-30)))),
  // ---- Set C, the torso's lean in the hips' frame (C8-C9) -----------------------------------------
  // Degrees the spine (root to neck) leans from the vertical towards the hips' forward. The most
  // over each Bandai clip: bows 23-64, waves and walks 4-27, a few guides 31-36 (Retrieval.md,
  // "Set C, sharper"). Ranked by activity and variation like A and B: a bow's lean switches.
  Feature("C.leanForward", "C.posture", "C8", "angle", "the torso leans forwards",
    { ForwardLean(R::Root, R::Neck) }, Hysteresis(Gt(25), Le(18))),
  Feature("C.leanBackward", "C.posture", "C9", "angle", "the torso leans backwards",
    { ForwardLean(R::Root, R::Neck) }, Hysteresis(Lt(-15), Ge(-10))),
  };
}
// clang-format on

const char* CompareSymbol(Compare op)
{
  switch (op)
  {
    case Compare::Greater:
      return ">";
    case Compare::GreaterEqual:
      return ">=";
    case Compare::Less:
      return "<";
    case Compare::LessEqual:
      return "<=";
  }
  return "?";
}

void AddUnique(std::vector<Role>& roles, Role role)
{
  if (std::find(roles.begin(), roles.end(), role) == roles.end())
  {
    roles.push_back(role);
  }
}
}

std::string Threshold::ToString() const
{
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "%s %g", CompareSymbol(this->Op), this->Factor);
  std::string text = buffer;
  if (this->Of != Measure::None)
  {
    text += " " + std::string(MeasureName(this->Of));
  }
  return text;
}

namespace
{
std::string Roles(const std::vector<Role>& roles, std::size_t first, std::size_t count)
{
  std::string text;
  for (std::size_t i = first; i < first + count && i < roles.size(); ++i)
  {
    text += (i > first ? ", " : "") + std::string(RoleName(roles[i]));
  }
  return text;
}

std::string Window(double windowMs, double overrideMs)
{
  const double ms = overrideMs != 0 ? overrideMs : windowMs;
  if (ms == MisScaledWindowMs)
  {
    return "ceil(fs/10) ms";
  }
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%g ms", ms);
  return ms == 0 ? "no smoothing" : buffer;
}

std::string DescribeTerm(const ScalarTerm& term, double windowOverrideMs)
{
  const std::vector<Role>& r = term.Points;
  switch (term.Kind)
  {
    case ScalarKind::Plane:
      return "plane3(" + Roles(r, 0, 3) + "; " + Roles(r, 3, 1) + ")";
    case ScalarKind::NormalPlane:
      return "nplane(" + Roles(r, 0, 1) + "->" + Roles(r, 1, 1) + "; " + Roles(r, 2, 1) + "; " +
        Roles(r, 3, 1) + ")";
    case ScalarKind::HeightDifference:
      return "y(" + Roles(r, 0, 1) + ") - y(" + Roles(r, 1, 1) + ")";
    case ScalarKind::HeightAboveLowest:
      return "y(" + Roles(r, 0, 1) + ") - YBodyMin(" +
        (term.Excluded.empty() ? std::string("all") : "without " + Roles(term.Excluded, 0, 24)) +
        ")";
    case ScalarKind::JointAngle:
      return "angleJoint(" + Roles(r, 0, 2) + "; " + Roles(r, 2, 1) + ")";
    case ScalarKind::SegmentAngle:
      return "angleSeg(" + Roles(r, 0, 2) + "; " + Roles(r, 2, 2) + ")";
    case ScalarKind::AngleToUp:
      return "angleVec(" + Roles(r, 0, 1) + "->" + Roles(r, 1, 1) + "; +Y)";
    case ScalarKind::Capsules:
    {
      std::string text = "touch(";
      for (std::size_t i = 0; i < term.Capsules.size(); ++i)
      {
        const Capsule& c = term.Capsules[i];
        char k[16];
        std::snprintf(k, sizeof(k), "%g", c.K);
        text += (i ? ", " : "") + std::string(RoleName(c.A)) + (c.CapA ? "" : "(open)") + "-" +
          std::string(RoleName(c.B)) + (c.CapB ? "" : "(open)") + ":" + std::string(RoleName(c.Q)) +
          (c.K != 1.0 ? std::string(" k=") + k : "");
      }
      return text + ")";
    }
    case ScalarKind::Speed:
      return "speed(" + Roles(r, 0, 1) + ", " + Window(term.WindowMs, windowOverrideMs) + ")";
    case ScalarKind::PlaneVelocity:
      return "vplane3(" + Roles(r, 0, 3) + "; " + Roles(r, 3, 1) + "; " +
        Window(term.WindowMs, windowOverrideMs) + ")";
    case ScalarKind::NormalVelocity:
      return "vnplane(" + Roles(r, 0, 1) + "->" + Roles(r, 1, 1) + "; " + Roles(r, 2, 1) + "; " +
        Roles(r, 3, 1) + "; " + Window(term.WindowMs, windowOverrideMs) + ")";
    case ScalarKind::VerticalExtent:
      return "YBodyMax - YBodyMin";
    case ScalarKind::HorizontalDiameter:
      return "XZ diameter(" + Roles(r, 0, r.size()) + ")";
    case ScalarKind::ForwardVelocity:
      return "vforward(" + Roles(r, 0, 1) + "; " + Roles(r, 1, 2) + "; " +
        Window(term.WindowMs, windowOverrideMs) + ")";
    case ScalarKind::LeftwardVelocity:
      return "vleft(" + Roles(r, 0, 1) + "; " + Roles(r, 1, 2) + "; " +
        Window(term.WindowMs, windowOverrideMs) + ")";
    case ScalarKind::HorizontalSpeed:
      return "speedXZ(" + Roles(r, 0, 1) + ", " + Window(term.WindowMs, windowOverrideMs) + ")";
    case ScalarKind::TurnRate:
      return "turn(" + Roles(r, 0, 2) + "; " + Window(term.WindowMs, windowOverrideMs) + ")";
    case ScalarKind::ForwardLean:
      return "lean(" + Roles(r, 0, 1) + "->" + Roles(r, 1, 1) + "; " + Roles(r, 2, 2) + ")";
  }
  return "?";
}
}

std::string DescribeScalar(const FeatureDefinition& feature, QuirkVariant variant)
{
  const Rule& rule = feature.RuleFor(variant);
  std::string text;
  for (std::size_t i = 0; i < feature.Terms.size(); ++i)
  {
    text += (i ? (feature.How == Combine::Difference ? " - " : ", ") : "") +
      DescribeTerm(feature.Terms[i], rule.WindowMs);
  }
  if (feature.How == Combine::Min)
  {
    text = "min(" + text + ")";
  }
  else if (feature.How == Combine::Max)
  {
    text = "max(" + text + ")";
  }
  if (feature.Absolute)
  {
    char offset[32];
    std::snprintf(offset, sizeof(offset), " - %g", feature.Offset);
    text = "|" + text + (feature.Offset != 0 ? offset : "") + "|";
  }
  return text;
}

std::string_view QuirkVariantName(QuirkVariant variant)
{
  return variant == QuirkVariant::Faithful ? "faithful" : "body-relative";
}

std::vector<Role> FeatureDefinition::RolesUsed() const
{
  std::vector<Role> roles;
  for (const ScalarTerm& term : this->Terms)
  {
    for (Role role : term.Points)
    {
      AddUnique(roles, role);
    }
    for (const Capsule& capsule : term.Capsules)
    {
      for (Role role : { capsule.A, capsule.B, capsule.Q })
      {
        AddUnique(roles, role);
      }
    }
    if (term.Kind == ScalarKind::HeightAboveLowest || term.Kind == ScalarKind::VerticalExtent)
    {
      for (Role role : AllRoles())
      {
        AddUnique(roles, role);
      }
    }
  }
  return roles;
}

const std::vector<FeatureDefinition>& FeatureCatalog()
{
  static const std::vector<FeatureDefinition> catalog = MakeCatalog();
  return catalog;
}

bool IsTravelFeature(std::string_view id)
{
  const std::vector<FeatureDefinition>& catalog = FeatureCatalog();
  return std::any_of(catalog.begin(), catalog.end(),
    [id](const FeatureDefinition& feature)
    { return feature.Id == id && IsTravelFeature(feature); });
}

std::vector<const FeatureDefinition*> FeaturesOfGroup(std::string_view group)
{
  std::vector<const FeatureDefinition*> features;
  for (const FeatureDefinition& feature : FeatureCatalog())
  {
    if (feature.Group == group || feature.Id.substr(0, 1) == group)
    {
      features.push_back(&feature);
    }
  }
  return features;
}

} // namespace mocap
