// SPDX-License-Identifier: BSD-3-Clause
#include "Common/Command.h"

#include "Core/Diagnostics.h"

#include <ostream>

namespace mocap
{
namespace apps
{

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
