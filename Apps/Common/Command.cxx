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

} // namespace apps
} // namespace mocap
