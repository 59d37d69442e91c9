// SPDX-License-Identifier: BSD-3-Clause
#include "Common/Command.h"

#include "Core/Diagnostics.h"

#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>
#include <ostream>
#include <unistd.h>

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
  // On a terminal the line redraws in place; in a log or a pipe a "\r" per step would leave
  // thousands of fragments, so there a line is written per tenth of the work or per 5 s.
  const bool terminal = &err == &std::cerr && ::isatty(STDERR_FILENO);
  using Clock = std::chrono::steady_clock;
  auto lastLine = std::make_shared<Clock::time_point>(Clock::now());
  auto lastTenth = std::make_shared<std::size_t>(0);
  return [&err, verb, unit, terminal, lastLine, lastTenth](std::size_t done, std::size_t total)
  {
    const std::string text = verb + " " + std::to_string(done) + "/" + std::to_string(total) +
      (unit.empty() ? "" : " ") + unit;
    if (terminal)
    {
      err << "\r" << text << (done == total ? "\n" : "") << std::flush;
      return;
    }
    const std::size_t tenth = total > 0 ? 10 * done / total : 10;
    const auto now = Clock::now();
    if (done == total || tenth > *lastTenth || now - *lastLine >= std::chrono::seconds(5))
    {
      err << text << "\n" << std::flush;
      *lastTenth = tenth;
      *lastLine = now;
    }
  };
}

} // namespace apps
} // namespace mocap
