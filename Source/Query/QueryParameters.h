// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file QueryParameters.h
 * @brief Every user parameter of a query by example (QueryOptions) and of a motion template
 * (TemplateOptions), declared once (ParameterTable.h): `mocap query`, `gallery`, `view`, `eval`
 * and `template` declare their options from them, vtkMocapQueryFilter and vtkMocapTemplateFilter
 * name their properties after them and hold the options as their state, so that a default
 * filter, a default Python query and `mocap query` run one query.
 */
#ifndef mocap_QueryParameters_h
#define mocap_QueryParameters_h

#include "Core/ParameterTable.h"
#include "Query/MotionTemplate.h"
#include "Query/QueryByExample.h"

namespace mocap
{

/// The table of QueryOptions' user parameters, in the order --help lists them. The defaults are
/// QueryOptions' own.
const ParameterTable<QueryOptions>& QueryParameters();

/// The table of TemplateOptions' user parameters (`mocap template learn`, vtkMocapTemplateFilter).
const ParameterTable<TemplateOptions>& TemplateParameters();

} // namespace mocap

#endif
