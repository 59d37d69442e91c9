// SPDX-License-Identifier: BSD-3-Clause
#include "Features/FeatureSelection.h"

#include "Core/Diagnostics.h"
#include "Core/Suggestions.h"

#include <algorithm>

namespace mocap
{

std::vector<std::string> FeatureSelection::Ids() const
{
  std::vector<std::string> ids;
  for (const FeatureDefinition* feature : this->Features)
  {
    ids.emplace_back(feature->Id);
  }
  return ids;
}

std::vector<Role> FeatureSelection::RolesUsed() const
{
  std::vector<Role> roles;
  for (const FeatureDefinition* feature : this->Features)
  {
    const std::vector<Role> used = feature->RolesUsed();
    roles.insert(roles.end(), used.begin(), used.end());
  }
  std::sort(roles.begin(), roles.end());
  roles.erase(std::unique(roles.begin(), roles.end()), roles.end());
  return roles;
}

bool ParseFeatureSelection(
  std::string_view text, char defaultSet, FeatureSelection& selection, Diagnostics& diagnostics)
{
  selection.Features.clear();
  const std::vector<const FeatureDefinition*> whole = FeaturesOfGroup(text);
  if (!whole.empty())
  {
    selection.Features = whole;
    return true;
  }
  std::string_view rest = text;
  while (!rest.empty())
  {
    const std::size_t comma = rest.find(',');
    std::string_view item = rest.substr(0, comma);
    rest = comma == std::string_view::npos ? std::string_view() : rest.substr(comma + 1);
    while (!item.empty() && item.front() == ' ')
    {
      item.remove_prefix(1);
    }
    while (!item.empty() && item.back() == ' ')
    {
      item.remove_suffix(1);
    }
    const std::string id = item.size() > 2 && item[1] == '.'
      ? std::string(item)
      : std::string(1, defaultSet) + "." + std::string(item);
    const std::vector<const FeatureDefinition*> group = FeaturesOfGroup(item);
    if (!group.empty())
    {
      selection.Features.insert(selection.Features.end(), group.begin(), group.end());
      continue;
    }
    const auto found = std::find_if(FeatureCatalog().begin(), FeatureCatalog().end(),
      [&](const FeatureDefinition& feature) { return feature.Id == id; });
    if (found == FeatureCatalog().end())
    {
      std::vector<std::string> names = { "A.lower", "A.upper", "A.mix", "B.upper", "B.lower",
        "B.mix" };
      for (const FeatureDefinition& feature : FeatureCatalog())
      {
        names.emplace_back(feature.Id);
      }
      diagnostics.Error("features", 0,
        "expected a feature group (A.lower, A.upper, A.mix, B.upper, B.lower, B.mix), a set (A, "
        "B) or feature identifiers such as A.kneeRightAngle, found '" +
          std::string(item) + "'" + DidYouMean(item, names) +
          " (Features.md, \"Catalog\", lists them all)");
      return false;
    }
    if (std::find(selection.Features.begin(), selection.Features.end(), &*found) ==
      selection.Features.end())
    {
      selection.Features.push_back(&*found);
    }
  }
  if (selection.Features.empty() || selection.Features.size() > 64)
  {
    diagnostics.Error("features", 0,
      "expected 1 to 64 features, found " + std::to_string(selection.Features.size()));
    return false;
  }
  return true;
}

bool ResolveFeatureSelection(
  const FeatureSelectionOptions& options, FeatureSelection& selection, Diagnostics& diagnostics)
{
  const std::string& set = options.Set;
  if (set != "A" && set != "B")
  {
    diagnostics.Error("features", 0, "expected the feature set A or B, found '" + set + "'");
    return false;
  }
  const std::string& text = !options.Names.empty() ? options.Names
    : !options.Group.empty()                       ? options.Group
                                                   : set;
  if (!ParseFeatureSelection(text, set[0], selection, diagnostics))
  {
    return false;
  }
  selection.Variant = options.Variant;
  return true;
}

} // namespace mocap
