// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file JointNames.h
 * @brief What a joint's name says about it, across rig naming conventions.
 *
 * Rigs spell the same joint many ways: `mixamorig:LeftLeg`, `lShin`, `f_avg_L_Knee`, `calf_l`,
 * `Bip01 L Calf`, `KneeLeft`, `RightLowerLeg`. A name is cut into words (namespaces dropped, then
 * split at separators, lower-to-upper case changes and digits), the words naming a side are taken
 * out, words every rig adds (`mixamorig`, `avg`, `bip`, `joint`, `dummy`, ...) dropped, and what
 * is left is looked up among the body-part words of the common conventions.
 */
#ifndef mocap_JointNames_h
#define mocap_JointNames_h

#include <string>
#include <string_view>
#include <vector>

namespace mocap
{

enum class BodySide
{
  None,
  Left,
  Right,
};

/// The body parts a name can tell apart. A name gives the part of the bone that *starts* at the
/// joint (BVH joints are bone origins): `LeftLeg` starts the shin, so it is the knee.
enum class BodyPart
{
  Other,
  Knee,
  Elbow,
  Neck,
  Head,
  /// Twist and roll helpers, which lie beside the main chain of a limb.
  Twist,
};

struct JointNameMeaning
{
  BodySide Side = BodySide::None;
  BodyPart Part = BodyPart::Other;
  /// The body-part words left after normalisation, joined ("upleg", "forearm", "knee").
  std::string PartWords;
};

/// The lower-case words of a name: `mixamorig:LeftUpLeg` -> left, up, leg; `f_avg_L_Knee` -> f,
/// avg, l, knee; `Bip01 L Thigh` -> bip, 01, l, thigh; `lShldr` -> l, shldr.
std::vector<std::string> NameWords(std::string_view name);

/// Side and part of a joint name.
JointNameMeaning ReadJointName(std::string_view name);

std::string_view BodyPartName(BodyPart part);

} // namespace mocap

#endif
