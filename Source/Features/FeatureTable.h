// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file FeatureTable.h
 * @brief The catalog of boolean relational features: set A (31 features of the 2005 papers),
 * set B (39 motion-template features), one row per feature (Features.md, "Catalog"), and set C (7
 * features of travel in the body's own frame: direction, speed, turning; Features.md, "Set C").
 *
 * Every feature is a scalar of the pose (a plane distance, an angle, a speed, ...) compared with
 * body-relative thresholds: it switches on when the On test holds and, with hysteresis, stays on
 * until the Off test holds (Features.md, "How a feature is computed"). Identifiers are
 * `<set>.<name>`, groups `A.lower`, `A.upper`, `A.mix`, `B.upper`, `B.lower`, `B.mix`, `C.travel`.
 */
#ifndef mocap_FeatureTable_h
#define mocap_FeatureTable_h

#include "Core/Roles.h"
#include "Features/BodyMeasures.h"

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace mocap
{

/// How a feature's scalar is computed from joint positions (Features.md, "How a feature is
/// computed").
enum class ScalarKind : std::uint8_t
{
  Plane,              ///< plane3(a, b, c; q): signed distance of q to the plane through a, b, c
  NormalPlane,        ///< nplane(a->b; c; q): (q - c) . normalize(b - a)
  HeightDifference,   ///< y(a) - y(b)
  HeightAboveLowest,  ///< y(a) - min y over the 24 roles, leaving out `Excluded`
  JointAngle,         ///< angle in degrees at c between a - c and b - c
  SegmentAngle,       ///< angle in degrees between a - b and c - d
  AngleToUp,          ///< angle in degrees between b - a and +Y
  Capsules,           ///< min over `Capsules` of distance(q, segment) / (k * |segment|)
  Speed,              ///< |smoothed velocity of a|, per second
  PlaneVelocity,      ///< smoothed velocity of q - c along the current plane3(a, b, c) normal
  NormalVelocity,     ///< smoothed velocity of q - c along the current normalize(b - a)
  VerticalExtent,     ///< max y - min y over the 24 roles
  HorizontalDiameter, ///< largest XZ distance between any two of `Points`
  // Travel in the hips' frame (set C): left is the horizontal lhip - rhip, forward left x up.
  ForwardVelocity,  ///< smoothed horizontal velocity of q along forward (q, lhip, rhip)
  LeftwardVelocity, ///< smoothed horizontal velocity of q along left (q, lhip, rhip)
  HorizontalSpeed,  ///< |smoothed horizontal velocity of q| (q)
  TurnRate,         ///< degrees per second forward turns towards left, smoothed (lhip, rhip)
  ForwardLean,      ///< degrees b - a leans from +Y towards forward (a, b, lhip, rhip)
};

struct Capsule
{
  Role A;
  Role B;
  Role Q;
  double K = 1.0;
  bool CapA = true; ///< a point projecting before A counts with its distance to A (else never)
  bool CapB = true;
};

struct ScalarTerm
{
  ScalarKind Kind;
  std::vector<Role> Points; ///< the roles a, b, c, d, q of the kind, in the order listed above
  double WindowMs = 0.0;    ///< velocity smoothing window; 0 = plain forward difference
  std::vector<Capsule> Capsules;
  std::vector<Role> Excluded;
};

/// A window computed as ceil(fs / 10) and read as milliseconds: A27's faithful quirk.
constexpr double MisScaledWindowMs = -1.0;

/// Several terms combine into one scalar.
enum class Combine : std::uint8_t
{
  Single,     ///< the one term
  Min,        ///< all terms above a threshold (both feet fast)
  Max,        ///< all terms below a threshold (both femurs bent forward)
  Difference, ///< first minus second
};

enum class Compare : std::uint8_t
{
  Greater,
  GreaterEqual,
  Less,
  LessEqual,
};

struct Threshold
{
  Compare Op;
  double Factor;
  Measure Of = Measure::None;

  /// The limit in file units (Factor times the measure).
  double Limit(const BodyMeasures& measures) const { return this->Factor * measures[this->Of]; }
  bool Holds(double scalar, const BodyMeasures& measures) const
  {
    return this->HoldsAt(scalar, this->Limit(measures));
  }
  /// The comparison against a limit already resolved with Limit.
  bool HoldsAt(double scalar, double limit) const
  {
    switch (this->Op)
    {
      case Compare::Greater:
        return scalar > limit;
      case Compare::GreaterEqual:
        return scalar >= limit;
      case Compare::Less:
        return scalar < limit;
      case Compare::LessEqual:
        return scalar <= limit;
    }
    return false;
  }
  /// "> 1.25 hl_R".
  std::string ToString() const;
};

/// The thresholding of a feature: On switches it on; with hysteresis Off switches it off.
struct Rule
{
  Threshold On;
  bool Hysteresis = false;
  Threshold Off{ Compare::Greater, 0.0 };
  double WindowMs = 0.0; ///< overrides every velocity term's window when nonzero (quirks only)
};

enum class QuirkVariant : std::uint8_t
{
  /// Default: A10/A11 with their intended hysteresis (on > 1.25 fl/s, off <= 1.0 fl/s); A27 body
  /// relative (> 1 hl_R/s, 100 ms window).
  BodyRelative,
  /// As the toolbox code runs: A10/A11 single threshold > 1.0 fl/s; A27 > 1 cm/s absolute with a
  /// window of ceil(fs/10) read as milliseconds (2 frames at 120 Hz).
  Faithful,
};

std::string_view QuirkVariantName(QuirkVariant variant);

struct FeatureDefinition
{
  std::string_view Id;      ///< "A.kneeRightAngle"
  std::string_view Group;   ///< "A.lower"
  std::string_view Number;  ///< the spec's row: "A7", "F20"
  std::string_view Type;    ///< "plane", "normal plane", "angle", "touch", "velocity", ...
  std::string_view Meaning; ///< what a 1 means
  std::vector<ScalarTerm> Terms;
  Combine How = Combine::Single;
  bool Absolute = false; ///< compare |scalar|
  double Offset = 0.0;   ///< compare |scalar - Offset| when Absolute (B32's interval)
  Rule Default;
  bool HasFaithful = false; ///< the quirk features A10, A11, A27
  /// The trace's margin in units of the on-threshold itself rather than of its body measure:
  /// which way the body travels or turns decides, not how far beyond (set C's directions: on
  /// `C.travelLeft`, Bandai's walks to the left trace 0.87 on average and its walks 0.22, where a
  /// body length a second gave 0.59 and 0.46).
  bool SharpTrace = false;
  Rule Faithful;

  const Rule& RuleFor(QuirkVariant variant) const
  {
    return this->HasFaithful && variant == QuirkVariant::Faithful ? this->Faithful : this->Default;
  }
  /// The feature's name without the set prefix ("kneeRightAngle").
  std::string_view Name() const { return this->Id.substr(2); }
  /// Every role the feature reads, each once.
  std::vector<Role> RolesUsed() const;
};

/// The scalar a feature thresholds, in the spec's notation: "angleJoint(rhip, rankle; rknee)",
/// "min(speed(rtoes, 100 ms), speed(rankle, 100 ms))".
std::string DescribeScalar(
  const FeatureDefinition& feature, QuirkVariant variant = QuirkVariant::BodyRelative);

/// All 79 features, set A in the order A1..A31, set B in paper order F1..F39, then set C (C1..C9).
const std::vector<FeatureDefinition>& FeatureCatalog();

/// Set C's travel and turn: they hold steady through a walk, so the ranking weighs them by how
/// the example travels and an automatic query searches on them apart (QueryByExample.h).
inline constexpr std::string_view TravelGroup = "C.travel";
inline bool IsTravelFeature(const FeatureDefinition& feature)
{
  return feature.Group == TravelGroup;
}
/// The same for a feature identifier ("C.travelLeft"); false for one not in the catalog.
bool IsTravelFeature(std::string_view id);

/// The features of a group, a whole set ("A", "B") or nothing when the name is neither.
std::vector<const FeatureDefinition*> FeaturesOfGroup(std::string_view group);

} // namespace mocap

#endif
