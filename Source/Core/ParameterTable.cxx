// SPDX-License-Identifier: BSD-3-Clause
#include "Core/ParameterTable.h"

#include <cerrno>
#include <cstdio>
#include <cstdlib>

namespace mocap
{

std::string ParameterInteger(long long value)
{
  return std::to_string(value);
}

std::string ParameterReal(double value)
{
  char buffer[40];
  std::snprintf(buffer, sizeof(buffer), "%.10g", value);
  return buffer;
}

std::string ParameterSwitch(bool value)
{
  return value ? "on" : "off";
}

bool ParseParameterInteger(
  const std::string& text, const std::string& name, long long& value, Diagnostics& diagnostics)
{
  char* end = nullptr;
  errno = 0;
  value = std::strtoll(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0' || errno == ERANGE)
  {
    diagnostics.Expected(name, 0, "an integer", "'" + text + "'");
    return false;
  }
  return true;
}

bool ParseParameterReal(
  const std::string& text, const std::string& name, double& value, Diagnostics& diagnostics)
{
  char* end = nullptr;
  value = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0') // NaN and infinities parse, and fall outside every range
  {
    diagnostics.Expected(name, 0, "a number", "'" + text + "'");
    return false;
  }
  return true;
}

bool ParseParameterSwitch(
  const std::string& text, const std::string& name, bool& value, Diagnostics& diagnostics)
{
  if (text == "on" || text == "true" || text == "1")
  {
    value = true;
    return true;
  }
  if (text == "off" || text == "false" || text == "0")
  {
    value = false;
    return true;
  }
  diagnostics.Expected(name, 0, "on or off", "'" + text + "'");
  return false;
}

std::string ParameterChoices(const std::vector<std::string>& choices)
{
  std::string text;
  for (std::size_t k = 0; k < choices.size(); ++k)
  {
    text += (k == 0 ? "" : k + 1 == choices.size() ? " or " : ", ") + choices[k];
  }
  return text;
}

} // namespace mocap
