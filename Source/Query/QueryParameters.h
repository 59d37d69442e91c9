// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file QueryParameters.h
 * @brief Every user parameter of a query by example (QueryOptions), declared once
 * (ParameterTable.h): `mocap query`, `gallery`, `view`, `eval` and `template` declare their
 * options from it, vtkMocapQueryFilter names its properties after it and holds a QueryOptions as
 * its state, so that a default filter, a default Python query and `mocap query` run one query.
 */
#ifndef mocap_QueryParameters_h
#define mocap_QueryParameters_h

#include "Core/ParameterTable.h"
#include "Query/QueryEngine.h"

namespace mocap
{

/// The table of QueryOptions' user parameters, in the order --help lists them. The defaults are
/// QueryOptions' own.
const ParameterTable<QueryOptions>& QueryParameters();

} // namespace mocap

#endif
