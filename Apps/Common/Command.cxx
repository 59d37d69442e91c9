// SPDX-License-Identifier: BSD-3-Clause
#include "Common/Command.h"

#include "Core/Diagnostics.h"

#include <cstdio>
#include <ostream>

namespace mocap
{
namespace apps
{

void RequireRange(const char* option, double value, double low, double high)
{
  if (!(value >= low && value <= high))
  {
    const auto text = [](double number)
    {
      char buffer[32];
      std::snprintf(buffer, sizeof(buffer), "%g", number);
      return std::string(buffer);
    };
    throw UsageError(std::string(option) + ": expected " + text(low) + " to " + text(high) +
      ", found " + text(value));
  }
}

void RequireRange(const char* option, long long value, long long low, long long high)
{
  if (value < low || value > high)
  {
    throw UsageError(std::string(option) + ": expected " + std::to_string(low) + " to " +
      std::to_string(high) + ", found " + std::to_string(value));
  }
}

void ThrowIfErrors(const Diagnostics& diagnostics)
{
  if (!diagnostics.HasErrors())
  {
    return;
  }
  std::string text;
  for (const Diagnostic& entry : diagnostics.Entries())
  {
    if (entry.Level == Severity::Error)
    {
      text += (text.empty() ? "" : "\n") + entry.ToString();
    }
  }
  throw CommandError(text);
}

void PrintWarnings(const Diagnostics& diagnostics, std::ostream& err)
{
  for (const Diagnostic& entry : diagnostics.Entries())
  {
    if (entry.Level == Severity::Warning)
    {
      err << "warning: " << entry.ToString() << '\n';
    }
  }
}

std::function<void(std::size_t, std::size_t)> ProgressLine(
  std::ostream& err, const std::string& verb, const std::string& unit)
{
  return [&err, verb, unit](std::size_t done, std::size_t total)
  {
    err << "\r" << verb << " " << done << "/" << total << (unit.empty() ? "" : " ") << unit
        << (done == total ? "\n" : "") << std::flush;
  };
}

} // namespace apps
} // namespace mocap
