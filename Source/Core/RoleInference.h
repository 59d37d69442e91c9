// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file RoleInference.h
 * @brief Maps the 24 roles on any humanoid skeleton: from joint names where they say enough, from
 * the hierarchy and the rest pose where they do not.
 *
 * Two anchors per side carry the mapping, the knee and the elbow. A joint is an anchor when its
 * name reads as one (JointNames.h) and no other joint of its limb reads the same; otherwise the
 * hierarchy supplies it: the pelvis and the shoulder girdle are the two joints from which a pair
 * of like chains (equal joint counts, similar lengths) branches, the pelvis nearer the root, and
 * on each chain the knee (elbow) sits between the two consecutive bones that are longest
 * together (thigh and shin, upper arm and forearm). The rest follows from the anchors: the hip
 * (shoulder) is the knee's (elbow's) parent, the ankle (wrist) its next joint down the chain, the
 * toes (fingers) the farthest end below; the root is where the legs branch; the neck is the
 * topmost joint named as a neck, else the girdle's branch toward the head; belly and chest are
 * the spine joints at a third and two thirds of the way from root to neck. Sides come from names,
 * else from the rest pose: up runs from the pelvis to the girdle, forward from ankles to toes, and
 * left is up x forward (Y up, facing +Z, left +X, as the toolbox assumes).
 */
#ifndef mocap_RoleInference_h
#define mocap_RoleInference_h

#include "Core/Roles.h"

#include <array>
#include <string>

namespace mocap
{

struct Motion;
struct Skeleton;

struct RoleInference
{
  /// Per role, the joint found for it, or -1.
  RoleTable Roles = {};
  /// Per role, why it got its joint, or why none was found.
  std::array<std::string, RoleCount> Rules;
  /// "names", "topology" or "names, topology": what placed the knee and elbow anchors.
  std::string Method;
};

/// Infers every role of `skeleton` without looking at its current mapping. `pose` (world
/// positions of every joint, 3 per joint, e.g. a motion's first frame) tells the sides when the
/// names do not; without it the rest pose does.
RoleInference InferRoles(const Skeleton& skeleton, const double* pose = nullptr);

/// The mapping readers apply: the built-in convention (Roles.h) when one maps every role (so
/// CMU, HDM05 and Bandai keep their exact tables), else the inferred roles when they map more.
/// Sets skeleton.Roles, RoleConventionName ("inferred (names)", ...) and RoleRules.
void AssignRoles(Skeleton& skeleton, const double* pose = nullptr);

/// Empty when the motion's sides look right; otherwise a warning naming the hips: over the
/// frames where the knees bend clearly (knees bend forward, so forward and, with up from the root
/// to the neck, left are known), the joint playing LHip stands on the right in at least 90 % of
/// them (and 20 or more). Names swapped Left for Right give that.
std::string SideContradiction(const Motion& motion);

} // namespace mocap

#endif
