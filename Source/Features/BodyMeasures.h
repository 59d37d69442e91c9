// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file BodyMeasures.h
 * @brief The body-relative lengths that scale feature thresholds (Features.md, "How a feature is
 * computed").
 */
#ifndef mocap_BodyMeasures_h
#define mocap_BodyMeasures_h

#include <array>
#include <cstdint>
#include <string_view>

namespace mocap
{
struct Motion;

/// What a threshold is a multiple of.
enum class Measure : std::uint8_t
{
  None,          ///< a plain number (angles in degrees)
  HumerusRight,  ///< hl_R = |rshoulder - relbow|
  HumerusLeft,   ///< hl_L
  FemurRight,    ///< fl_R = |rhip - rknee|
  FemurLeft,     ///< fl_L
  HipWidth,      ///< hw = |lhip - rhip|
  ShoulderWidth, ///< sw = |lshoulder - rshoulder|
  ChestLength,   ///< cl = |chest - neck|
  BodyLength,    ///< BL: shin + femur + root-belly-chest-neck-head-headtop chain
  Centimetre,    ///< the toolbox's absolute length unit (A27's faithful variant)
};
constexpr int MeasureCount = 10;

std::string_view MeasureName(Measure measure);
/// What the measure is, for legends: "right femur length |rhip - rknee|".
std::string_view MeasureMeaning(Measure measure);

/// Body measures of one motion, from its first frame, in file units.
struct BodyMeasures
{
  std::array<double, MeasureCount> Values{};

  double operator[](Measure measure) const { return this->Values[static_cast<int>(measure)]; }

  /// Measures from frame 0 of `motion`, whose roles must all be mapped. One centimetre is
  /// LengthUnit / 2.54 file units for ASF skeletons (Acclaim lengths are inches times the
  /// `:units length` multiplier) and one file unit otherwise (BVH taken as centimetres).
  static BodyMeasures FromFirstFrame(const Motion& motion);
};

} // namespace mocap

#endif
