// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file ParameterOptions.h
 * @brief Command-line options declared from a core parameter table (ParameterTable.h): one
 * option per entry, `--<key>` (and `-<letter>`), its meaning as help, the command's default (the
 * options struct it is given, the table's unless the command overrides one), the allowed range;
 * each value given is converted and checked by the table's entry as options are parsed, and
 * refused with UsageError naming the option.
 */
#ifndef mocap_apps_ParameterOptions_h
#define mocap_apps_ParameterOptions_h

#include "Common/Command.h"
#include "Core/ParameterTable.h"

#include <algorithm>
#include <string>
#include <vector>

namespace mocap
{
namespace apps
{

/// The option of a table's key: "--top".
inline std::string OptionOf(const std::string& key)
{
  return "--" + key;
}

/// Help text of an entry: its meaning, the range of a number, the default of an empty text.
template <typename Options>
std::string ParameterHelp(const Parameter<Options>& entry, const Options& defaults)
{
  std::string help = entry.Meaning;
  if (entry.Kind == ParameterKind::Integer || entry.Kind == ParameterKind::Real)
  {
    help += " (" + entry.Allowed() + ")";
  }
  if (entry.Kind == ParameterKind::Text && entry.Get(defaults).empty())
  {
    help += " [Default: " + entry.EmptyDefault + "]";
  }
  if (entry.Kind == ParameterKind::Switch && entry.Get(defaults) == ParameterSwitch(false))
  {
    help += " [Default: off]";
  }
  return help;
}

/// Declares every entry of `table` (or those whose keys `only` lists) as an option of `options`,
/// whose values go into `values` (which must outlive the parse; its contents are the defaults
/// shown).
template <typename Options>
void AddParameterOptions(po::options_description& options, const ParameterTable<Options>& table,
  Options& values, const std::vector<std::string>& only = {})
{
  for (const Parameter<Options>& entry : table)
  {
    if (!only.empty() && std::find(only.begin(), only.end(), entry.Key) == only.end())
    {
      continue;
    }
    const std::string name = entry.Key + (entry.Letter ? std::string(",") + entry.Letter : "");
    const std::string help = ParameterHelp(entry, values);
    const Parameter<Options>* known = &entry;
    Options* into = &values;
    const auto store = [known, into](const std::string& text)
    {
      Diagnostics refused;
      if (!known->Set(*into, text, OptionOf(known->Key), refused))
      {
        throw UsageError(refused.FirstError());
      }
    };
    const std::string initial = entry.Get(values);
    if (entry.Kind == ParameterKind::Switch && initial == ParameterSwitch(false))
    {
      options.add_options()(name.c_str(),
        po::bool_switch()->notifier([store](bool on) { store(ParameterSwitch(on)); }),
        help.c_str());
    }
    else if (initial.empty())
    {
      options.add_options()(name.c_str(), po::value<std::string>()->notifier(store), help.c_str());
    }
    else
    {
      options.add_options()(name.c_str(),
        po::value<std::string>()->default_value(initial)->notifier(store), help.c_str());
    }
  }
}

} // namespace apps
} // namespace mocap

#endif
