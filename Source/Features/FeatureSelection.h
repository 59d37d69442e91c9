// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file FeatureSelection.h
 * @brief Which features of the catalog (FeatureTable.h) a feature function evaluates, and how a
 * selection is named: a group ("A.lower"), a set ("A"), or feature identifiers.
 */
#ifndef mocap_FeatureSelection_h
#define mocap_FeatureSelection_h

#include "Features/FeatureTable.h"

#include <string>
#include <string_view>
#include <vector>

namespace mocap
{
class Diagnostics;

/// An ordered subset of the catalog, as a feature function evaluates it.
struct FeatureSelection
{
  std::vector<const FeatureDefinition*> Features;
  QuirkVariant Variant = QuirkVariant::BodyRelative;

  std::vector<std::string> Ids() const;
  std::vector<Role> RolesUsed() const;
};

/// Parses a selection: a group ("A.lower"), a set ("A", "B") or comma-separated feature
/// identifiers ("A.kneeRightAngle,B.kneeRightBent"); names without a set prefix are looked up in
/// `defaultSet`. At most 64 features (codes are 64-bit). Reports unknown names and returns false.
bool ParseFeatureSelection(
  std::string_view text, char defaultSet, FeatureSelection& selection, Diagnostics& diagnostics);

/// How a user names a selection, as the command line and vtkMocapFeatureFilter take it (their
/// parameters: FeatureSelectionParameters.h).
struct FeatureSelectionOptions
{
  std::string Set = "A"; ///< "A" or "B"; names without a set prefix are looked up in it
  std::string Group;     ///< a group ("A.lower"); empty: the whole set
  std::string Names;     ///< comma-separated feature identifiers; empty: the group or the set
  QuirkVariant Variant = QuirkVariant::BodyRelative;
};

/// The selection `options` name: names win over the group, the group over the set.
bool ResolveFeatureSelection(
  const FeatureSelectionOptions& options, FeatureSelection& selection, Diagnostics& diagnostics);

} // namespace mocap

#endif
