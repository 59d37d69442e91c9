// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file ParameterTable.h
 * @brief The user parameters of one stage, declared once beside its options struct (PDAL's
 * `addArgs`): a neutral key, the VTK property's name, one line of meaning, the default (the
 * struct's own), the range or the allowed spellings, and how to read and write the value as text.
 *
 * The command line declares its options from a table (the key is the long option, `--top`), the
 * VTK filters hold the struct itself and name their properties and messages after the table, and
 * documentation is checked against it; conversion and validation happen once, here. Messages name
 * a parameter by its key or its property (ParameterSpelling), never by a command-line flag.
 */
#ifndef mocap_ParameterTable_h
#define mocap_ParameterTable_h

#include "Core/Diagnostics.h"
#include "Core/ParameterRange.h"

#include <functional>
#include <string>
#include <type_traits>
#include <vector>

namespace mocap
{

enum class ParameterKind
{
  Integer, ///< a whole number within [Low, High]
  Real,    ///< a number within [Low, High]
  Switch,  ///< on or off
  Choice,  ///< one of Choices
  Text     ///< free text, checked by the stage's own setter
};

/// Text of values as tables print them: integers in full, reals as "%.10g", switches "on"/"off".
std::string ParameterInteger(long long value);
std::string ParameterReal(double value);
std::string ParameterSwitch(bool value);
/// Parses `text` as an integer / a real / a switch (on, off, true, false, 1, 0), reporting
/// "<name>: expected ..., found '<text>'".
bool ParseParameterInteger(
  const std::string& text, const std::string& name, long long& value, Diagnostics& diagnostics);
bool ParseParameterReal(
  const std::string& text, const std::string& name, double& value, Diagnostics& diagnostics);
bool ParseParameterSwitch(
  const std::string& text, const std::string& name, bool& value, Diagnostics& diagnostics);
/// "a, b or c".
std::string ParameterChoices(const std::vector<std::string>& choices);

template <typename Options>
struct Parameter
{
  std::string Key;      ///< neutral key, the long option's name: "top"
  std::string Property; ///< the VTK filters' property: "Top"
  char Letter = 0;      ///< the command line's short option, 0 for none
  std::string Meaning;  ///< what it does, for --help and the pages
  ParameterKind Kind = ParameterKind::Real;
  double Low = 0;  ///< Integer, Real: the least value allowed
  double High = 0; ///< Integer, Real: the greatest
  /// Choice: the spellings, in the order of the values they stand for.
  std::vector<std::string> Choices;
  /// How --help reads the default when it is empty text ("chosen from the example").
  std::string EmptyDefault;
  /// The value of `options` as text (ParameterInteger, ParameterReal, ...; a choice's spelling).
  std::function<std::string(const Options&)> Get;
  /// Parses, checks and stores `text`; errors name the parameter `name`.
  std::function<bool(Options&, const std::string& text, const std::string& name, Diagnostics&)> Set;

  const std::string& Name(ParameterSpelling spelling) const
  {
    return spelling == ParameterSpelling::Property ? this->Property : this->Key;
  }
  /// The default's text: that of a default-constructed Options.
  std::string Default() const { return this->Get(Options()); }
  /// "0 to 1000000", "exact, fuzzy or adaptive", "on or off", or "" for text.
  std::string Allowed() const
  {
    switch (this->Kind)
    {
      case ParameterKind::Integer:
      case ParameterKind::Real:
        return RangeNumber(this->Low) + " to " + RangeNumber(this->High);
      case ParameterKind::Switch:
        return "on or off";
      case ParameterKind::Choice:
        return ParameterChoices(this->Choices);
      case ParameterKind::Text:
        break;
    }
    return "";
  }
};

template <typename Options>
using ParameterTable = std::vector<Parameter<Options>>;

/// The entry of `key` (or of `property`, as `spelling` says), or null.
template <typename Options>
const Parameter<Options>* FindParameter(
  const ParameterTable<Options>& table, const std::string& name, ParameterSpelling spelling)
{
  for (const Parameter<Options>& entry : table)
  {
    if (entry.Name(spelling) == name)
    {
      return &entry;
    }
  }
  return nullptr;
}

/// Sets the parameter named `name` (a key or a property, as `spelling` says) from text; an
/// unknown name is an error listing the table's names.
template <typename Options>
bool SetParameter(const ParameterTable<Options>& table, Options& options, const std::string& name,
  const std::string& text, ParameterSpelling spelling, Diagnostics& diagnostics)
{
  const Parameter<Options>* entry = FindParameter(table, name, spelling);
  if (!entry)
  {
    std::vector<std::string> names;
    for (const Parameter<Options>& each : table)
    {
      names.push_back(each.Name(spelling));
    }
    diagnostics.Expected("parameter", 0, ParameterChoices(names), "'" + name + "'");
    return false;
  }
  return entry->Set(options, text, entry->Name(spelling), diagnostics);
}

/// SetParameter, and whether the value changed (as its text reads), for a VTK filter's Modified.
template <typename Options>
bool SetParameterChanged(const ParameterTable<Options>& table, Options& options,
  const std::string& name, const std::string& text, ParameterSpelling spelling, bool& changed,
  Diagnostics& diagnostics)
{
  Options updated = options;
  if (!SetParameter(table, updated, name, text, spelling, diagnostics))
  {
    return false;
  }
  const Parameter<Options>* entry = FindParameter(table, name, spelling);
  changed = entry->Get(updated) != entry->Get(options);
  options = std::move(updated);
  return true;
}

/// True when every value of `options` is one its entry accepts (its range, its spellings),
/// otherwise false with the first that is not, named as `spelling` says.
template <typename Options>
bool CheckParameters(const ParameterTable<Options>& table, const Options& options,
  ParameterSpelling spelling, Diagnostics& diagnostics)
{
  Options copy = options;
  for (const Parameter<Options>& entry : table)
  {
    if (!entry.Set(copy, entry.Get(options), entry.Name(spelling), diagnostics))
    {
      return false;
    }
  }
  return true;
}

namespace parameters
{
/// Builders of entries over a member (`access` returns a reference to it in an Options).
/// A whole number (`kind` Integer) or any (Real) within [low, high].
template <typename Options, typename Access>
Parameter<Options> Number(ParameterKind kind, std::string key, std::string property, char letter,
  std::string meaning, double low, double high, Access access)
{
  Parameter<Options> entry{ std::move(key), std::move(property), letter, std::move(meaning), kind,
    low, high, {}, {}, {}, {} };
  const bool whole = kind == ParameterKind::Integer;
  entry.Get = [access, whole](const Options& options)
  {
    const auto value = access(const_cast<Options&>(options));
    return whole ? ParameterInteger(static_cast<long long>(value))
                 : ParameterReal(static_cast<double>(value));
  };
  entry.Set = [access, whole, low, high](Options& options, const std::string& text,
                const std::string& name, Diagnostics& diagnostics)
  {
    long long integer = 0;
    double value = 0;
    if (whole ? !ParseParameterInteger(text, name, integer, diagnostics)
              : !ParseParameterReal(text, name, value, diagnostics))
    {
      return false;
    }
    value = whole ? static_cast<double>(integer) : value;
    if (!ParameterRange{ name.c_str(), name.c_str(), low, high }.Check(
          value, ParameterSpelling::Key, diagnostics))
    {
      return false;
    }
    access(options) = static_cast<std::decay_t<decltype(access(options))>>(value);
    return true;
  };
  return entry;
}

template <typename Options, typename Access>
Parameter<Options> Integer(std::string key, std::string property, char letter, std::string meaning,
  double low, double high, Access access)
{
  return Number<Options>(ParameterKind::Integer, std::move(key), std::move(property), letter,
    std::move(meaning), low, high, access);
}

template <typename Options, typename Access>
Parameter<Options> Real(std::string key, std::string property, char letter, std::string meaning,
  double low, double high, Access access)
{
  return Number<Options>(ParameterKind::Real, std::move(key), std::move(property), letter,
    std::move(meaning), low, high, access);
}

/// A number within a range the core declares (ParameterRange): its key, property and bounds.
template <typename Options, typename Access>
Parameter<Options> Number(
  ParameterKind kind, const ParameterRange& range, char letter, std::string meaning, Access access)
{
  return Number<Options>(
    kind, range.Key, range.Property, letter, std::move(meaning), range.Low, range.High, access);
}

template <typename Options, typename Access>
Parameter<Options> Switch(
  std::string key, std::string property, char letter, std::string meaning, Access access)
{
  Parameter<Options> entry{ std::move(key), std::move(property), letter, std::move(meaning),
    ParameterKind::Switch, 0, 1, {}, {}, {}, {} };
  entry.Get = [access](const Options& options)
  { return ParameterSwitch(access(const_cast<Options&>(options))); };
  entry.Set = [access](Options& options, const std::string& text, const std::string& name,
                Diagnostics& diagnostics)
  {
    bool value = false;
    if (!ParseParameterSwitch(text, name, value, diagnostics))
    {
      return false;
    }
    access(options) = value;
    return true;
  };
  return entry;
}

/// Free text (a path, a list the stage parses later); `emptyDefault` says what empty means.
template <typename Options, typename Access>
Parameter<Options> Text(std::string key, std::string property, char letter, std::string meaning,
  std::string emptyDefault, Access access)
{
  Parameter<Options> entry{ std::move(key), std::move(property), letter, std::move(meaning),
    ParameterKind::Text, 0, 0, {}, std::move(emptyDefault), {}, {} };
  entry.Get = [access](const Options& options) { return access(const_cast<Options&>(options)); };
  entry.Set = [access](Options& options, const std::string& text, const std::string&, Diagnostics&)
  {
    access(options) = text;
    return true;
  };
  return entry;
}

/// A choice among `spellings`, standing for `values` in the same order.
template <typename Options, typename Value, typename Access>
Parameter<Options> Choice(std::string key, std::string property, char letter, std::string meaning,
  std::vector<std::string> spellings, std::vector<Value> values, Access access)
{
  Parameter<Options> entry{ std::move(key), std::move(property), letter, std::move(meaning),
    ParameterKind::Choice, 0, static_cast<double>(spellings.size()) - 1, spellings, {}, {}, {} };
  entry.Get = [access, spellings, values](const Options& options)
  {
    const Value value = access(const_cast<Options&>(options));
    for (std::size_t k = 0; k < values.size(); ++k)
    {
      if (values[k] == value)
      {
        return spellings[k];
      }
    }
    if constexpr (std::is_convertible_v<Value, std::string>)
    {
      return std::string(value); // no spelling: CheckParameters refuses it by its own text
    }
    else
    {
      return std::to_string(static_cast<int>(value));
    }
  };
  entry.Set = [access, spellings, values](Options& options, const std::string& text,
                const std::string& name, Diagnostics& diagnostics)
  {
    for (std::size_t k = 0; k < spellings.size(); ++k)
    {
      if (spellings[k] == text)
      {
        access(options) = values[k];
        return true;
      }
    }
    diagnostics.Expected(name, 0, ParameterChoices(spellings), "'" + text + "'");
    return false;
  };
  return entry;
}
} // namespace parameters

} // namespace mocap

#endif
