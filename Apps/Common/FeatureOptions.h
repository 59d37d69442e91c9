// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file FeatureOptions.h
 * @brief The feature-selection options shared by commands: --set, --group, --features, --quirks,
 * declared from the core's table (FeatureSelectionParameters.h).
 */
#ifndef mocap_apps_FeatureOptions_h
#define mocap_apps_FeatureOptions_h

#include "Common/Command.h"
#include "Features/FeatureSelection.h"

#include <string>

namespace mocap
{
namespace apps
{

/// The options of FeatureSelectionParameters(): the whole table, as given.
struct FeatureOptions
{
  FeatureSelectionOptions Named;

  void AddOptions(po::options_description& options);
  /// Refuses --group with --features (the filter lets names win) and names that are no
  /// features; throws UsageError.
  void Validate() const;
  /// The selection the options name: --features, else --group, else the whole --set.
  FeatureSelection Resolve() const;
};

/// Prints the feature catalog (identifier, group, type, meaning, thresholds) as a table.
void PrintFeatureCatalog(std::ostream& out);

} // namespace apps
} // namespace mocap

#endif
