// SPDX-License-Identifier: BSD-3-Clause
#include "Features/FeatureSelectionParameters.h"

namespace mocap
{
namespace
{
namespace p = parameters;
using O = FeatureSelectionOptions;

ParameterTable<O> MakeTable()
{
  return {
    p::Choice<O, std::string>("set", "FeatureSet", 0,
      "feature set: A (31 features of the 2005 papers) or B (39 motion-template features)",
      { "A", "B" }, { "A", "B" }, [](O& o) -> std::string& { return o.Set; }),
    p::Text<O>("group", "FeatureGroup", 'g',
      "feature group: A.lower, A.upper, A.mix, B.upper, B.lower, B.mix", "the whole set",
      [](O& o) -> std::string& { return o.Group; }),
    p::Text<O>("features", "FeatureNames", 'f',
      "comma-separated feature identifiers, e.g. A.kneeRightAngle,A.kneeLeftAngle (names without "
      "a set prefix are taken from the set)",
      "the group or set", [](O& o) -> std::string& { return o.Names; }),
    p::Choice<O, QuirkVariant>("quirks", "QuirkVariant", 0,
      "A10, A11, A27: body-relative (intended hysteresis, relative threshold) or faithful (as the "
      "authors' toolbox computes them)",
      { "body-relative", "faithful" }, { QuirkVariant::BodyRelative, QuirkVariant::Faithful },
      [](O& o) -> QuirkVariant& { return o.Variant; }),
  };
}
}

const ParameterTable<FeatureSelectionOptions>& FeatureSelectionParameters()
{
  static const ParameterTable<FeatureSelectionOptions> table = MakeTable();
  return table;
}

} // namespace mocap
