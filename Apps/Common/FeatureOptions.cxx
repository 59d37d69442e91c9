// SPDX-License-Identifier: BSD-3-Clause
#include "Common/FeatureOptions.h"

#include "Common/ParameterOptions.h"
#include "Features/FeatureSelectionParameters.h"

#include "Core/Diagnostics.h"
#include "Features/BodyMeasures.h"

#include <ostream>

namespace mocap
{
namespace apps
{

void FeatureOptions::AddOptions(po::options_description& options)
{
  AddParameterOptions(options, FeatureSelectionParameters(), this->Named);
}

void FeatureOptions::Validate() const
{
  if (!this->Named.Group.empty() && !this->Named.Names.empty())
  {
    throw UsageError("--group and --features both name features; give one of them");
  }
  this->Resolve();
}

FeatureSelection FeatureOptions::Resolve() const
{
  FeatureSelection selection;
  Diagnostics diagnostics;
  if (!ResolveFeatureSelection(this->Named, selection, diagnostics))
  {
    throw UsageError(diagnostics.FirstError());
  }
  return selection;
}

void PrintFeatureCatalog(std::ostream& out)
{
  out << "id\tgroup\tnumber\ttype\tscalar\ton\toff\tmeaning\troles\n";
  for (const FeatureDefinition& feature : FeatureCatalog())
  {
    out << feature.Id << '\t' << feature.Group << '\t' << feature.Number << '\t' << feature.Type
        << '\t' << DescribeScalar(feature) << '\t' << feature.Default.On.ToString() << '\t'
        << (feature.Default.Hysteresis ? feature.Default.Off.ToString() : "-") << '\t'
        << feature.Meaning << '\t';
    const std::vector<Role> roles = feature.RolesUsed();
    if (roles.size() == RoleCount)
    {
      out << "all 24";
    }
    for (std::size_t i = 0; roles.size() != RoleCount && i < roles.size(); ++i)
    {
      out << (i ? "," : "") << RoleName(roles[i]);
    }
    out << '\n';
  }
  // The columns' abbreviations, once, after the table ('#' lines, as comments of a TSV).
  out << "# on, off: a feature switches on when `on` holds and off when `off` holds (\"-\": one "
         "threshold, no hysteresis); thresholds are multiples of body measures from the first "
         "frame:";
  for (int m = static_cast<int>(Measure::HumerusRight); m < MeasureCount; ++m)
  {
    out << (m > 1 ? "," : "") << ' ' << MeasureName(static_cast<Measure>(m)) << ' '
        << MeasureMeaning(static_cast<Measure>(m));
  }
  out << "; speeds per second, angles in degrees\n"
         "# scalar: plane3(a, b, c; q) distance of q from the plane through a, b, c; "
         "nplane(a->b; c; q) distance of q from the plane through c normal to a->b; "
         "angleJoint(a, b; c) the angle at c; angleSeg, |angleVec| angles between segments; "
         "touch(...) the smallest distance over capsules; speed(j, W) j's speed smoothed over W; "
         "y(j) height; vforward, vleft, speedXZ, turn the root's travel in the hips' frame; "
         "lean(a->b; lhip, rhip) how far b - a leans forwards from the vertical; "
         "Documentation/Features.md has them all\n";
}

} // namespace apps
} // namespace mocap
