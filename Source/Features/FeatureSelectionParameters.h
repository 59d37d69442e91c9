// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file FeatureSelectionParameters.h
 * @brief How a user names the features to evaluate (FeatureSelectionOptions) as user parameters,
 * declared once (ParameterTable.h): the commands that evaluate features declare --set, --group,
 * --features and --quirks from this table (`mocap index` its --set and --quirks), and
 * vtkMocapFeatureFilter's properties carry its names and defaults.
 */
#ifndef mocap_FeatureSelectionParameters_h
#define mocap_FeatureSelectionParameters_h

#include "Core/ParameterTable.h"
#include "Features/FeatureSelection.h"

namespace mocap
{

/// The table of FeatureSelectionOptions, in the order --help lists them; the defaults are its own.
const ParameterTable<FeatureSelectionOptions>& FeatureSelectionParameters();

} // namespace mocap

#endif
