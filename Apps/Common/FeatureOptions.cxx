// SPDX-License-Identifier: BSD-3-Clause
#include "Common/FeatureOptions.h"

#include "Core/Diagnostics.h"
#include "Features/BodyMeasures.h"

#include <ostream>

namespace mocap
{
namespace apps
{

void FeatureOptions::AddOptions(po::options_description& options)
{
  options.add_options()("set", po::value(&this->Set)->default_value("A"),
    "feature set: A (31 features of the 2005 papers) or B (39 motion-template features)")("group,g",
    po::value(&this->Group),
    "feature group: A.lower, A.upper, A.mix, B.upper, B.lower, B.mix [Default: the whole set]")(
    "features,f", po::value(&this->Features),
    "comma-separated feature identifiers, e.g. A.kneeRightAngle,A.kneeLeftAngle (names without "
    "a set prefix are taken from --set) [Default: the group or set]")("quirks",
    po::value(&this->Quirks)->default_value("body-relative"),
    "A10, A11, A27: body-relative (intended hysteresis, relative threshold) or faithful (as the "
    "authors' toolbox computes them)");
}

void FeatureOptions::Validate() const
{
  if (!this->Group.empty() && !this->Features.empty())
  {
    throw UsageError("--group and --features both name features; give one of them");
  }
  if (this->Quirks != "body-relative" && this->Quirks != "faithful")
  {
    throw UsageError("--quirks: expected body-relative or faithful, found '" + this->Quirks + "'");
  }
  this->Resolve();
}

FeatureSelection FeatureOptions::Resolve() const
{
  FeatureSelection selection;
  Diagnostics diagnostics;
  const std::string text = !this->Features.empty() ? this->Features
    : !this->Group.empty()                         ? this->Group
                                                   : this->Set;
  if (!ParseFeatureSelection(text, this->Set[0], selection, diagnostics))
  {
    throw UsageError(diagnostics.FirstError());
  }
  selection.Variant =
    this->Quirks == "faithful" ? QuirkVariant::Faithful : QuirkVariant::BodyRelative;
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
