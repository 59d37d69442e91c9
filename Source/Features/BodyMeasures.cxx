// SPDX-License-Identifier: BSD-3-Clause
#include "Features/BodyMeasures.h"

#include "Core/Motion.h"

namespace mocap
{

std::string_view MeasureName(Measure measure)
{
  static constexpr std::string_view names[MeasureCount] = { "", "hl_R", "hl_L", "fl_R", "fl_L",
    "hw", "sw", "cl", "BL", "cm" };
  return names[static_cast<int>(measure)];
}

std::string_view MeasureMeaning(Measure measure)
{
  static constexpr std::string_view meanings[MeasureCount] = { "a plain number",
    "right humerus length |rshoulder - relbow|", "left humerus length |lshoulder - lelbow|",
    "right femur length |rhip - rknee|", "left femur length |lhip - lknee|",
    "hip width |lhip - rhip|", "shoulder width |lshoulder - rshoulder|",
    "chest length |chest - neck|", "body length (shin, femur and root to headtop)",
    "a centimetre" };
  return meanings[static_cast<int>(measure)];
}

BodyMeasures BodyMeasures::FromFirstFrame(const Motion& motion)
{
  BodyMeasures measures;
  const auto distance = [&](Role a, Role b)
  { return (motion.Position(0, a) - motion.Position(0, b)).norm(); };
  auto& v = measures.Values;
  v[static_cast<int>(Measure::None)] = 1.0;
  v[static_cast<int>(Measure::HumerusRight)] = distance(Role::RShoulder, Role::RElbow);
  v[static_cast<int>(Measure::HumerusLeft)] = distance(Role::LShoulder, Role::LElbow);
  v[static_cast<int>(Measure::FemurRight)] = distance(Role::RHip, Role::RKnee);
  v[static_cast<int>(Measure::FemurLeft)] = distance(Role::LHip, Role::LKnee);
  v[static_cast<int>(Measure::HipWidth)] = distance(Role::LHip, Role::RHip);
  v[static_cast<int>(Measure::ShoulderWidth)] = distance(Role::LShoulder, Role::RShoulder);
  v[static_cast<int>(Measure::ChestLength)] = distance(Role::Chest, Role::Neck);
  v[static_cast<int>(Measure::BodyLength)] = distance(Role::RKnee, Role::RAnkle) +
    distance(Role::RHip, Role::RKnee) + distance(Role::Root, Role::Belly) +
    distance(Role::Belly, Role::Chest) + distance(Role::Chest, Role::Neck) +
    distance(Role::Neck, Role::Head) + distance(Role::Head, Role::HeadTop);
  const double lengthUnit = motion.Skel.LengthUnit;
  v[static_cast<int>(Measure::Centimetre)] = motion.Skel.IsAcclaim ? lengthUnit / 2.54 : 1.0;
  return measures;
}

} // namespace mocap
