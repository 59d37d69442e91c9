// SPDX-License-Identifier: BSD-3-Clause
#include "Common/Command.h"

#include "Core/Diagnostics.h"
#include "Core/ParameterRange.h"

#include <algorithm>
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
  Diagnostics problem;
  if (!ParameterRange{ option, option, low, high }.Check(value, ParameterSpelling::Key, problem))
  {
    throw UsageError(problem.FirstError());
  }
}

void RequireRange(const ParameterRange& range, double value)
{
  RequireRange(("--" + std::string(range.Key)).c_str(), value, range.Low, range.High);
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

namespace
{
// Writes progress texts: on a terminal one line redrawn in place; in a log or a pipe, where a
// "\r" per step would leave thousands of fragments, a line per tenth of the work or per 5 s.
std::function<void(const std::string&, std::size_t, std::size_t)> ProgressWriter(std::ostream& err)
{
  const bool terminal = &err == &std::cerr && ::isatty(STDERR_FILENO);
  using Clock = std::chrono::steady_clock;
  auto lastLine = std::make_shared<Clock::time_point>(Clock::now());
  auto lastTenth = std::make_shared<std::size_t>(0);
  return [&err, terminal, lastLine, lastTenth](
           const std::string& text, std::size_t done, std::size_t total)
  {
    if (terminal)
    {
      // The carriage return goes past the escapes standard error gets (mocap.cxx), which a
      // file name's would meet.
      err << std::flush;
      std::fputs("\r", stderr);
      err << text << (done == total ? "\n" : "") << std::flush;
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
}

std::function<void(std::size_t, std::size_t)> ProgressLine(
  std::ostream& err, const std::string& verb, const std::string& unit)
{
  auto write = ProgressWriter(err);
  return [write, verb, unit](std::size_t done, std::size_t total)
  {
    write(verb + " " + std::to_string(done) + "/" + std::to_string(total) +
        (unit.empty() ? "" : " ") + unit,
      done, total);
  };
}

std::function<void(double)> ProgressPercent(std::ostream& err, const std::string& verb)
{
  auto write = ProgressWriter(err);
  auto shown = std::make_shared<int>(-1);
  return [write, verb, shown](double fraction)
  {
    const int percent = static_cast<int>(100 * std::clamp(fraction, 0.0, 1.0));
    if (percent != *shown)
    {
      *shown = percent;
      write(verb + " " + std::to_string(percent) + "%", percent, 100);
    }
  };
}

void ReportWritten(std::ostream& err, const std::string& path, const std::string& what)
{
  err << "wrote " << path << ": " << what << '\n';
}

std::string Counted(long long count, const std::string& noun)
{
  const auto endsIn = [&noun](const char* end)
  { return noun.size() >= 2 && noun.compare(noun.size() - 2, 2, end) == 0; };
  const bool sibilant = noun.back() == 's' || noun.back() == 'x' || endsIn("ch") || endsIn("sh");
  const bool consonantY = noun.size() >= 2 && noun.back() == 'y' &&
    std::string_view("aeiou").find(noun[noun.size() - 2]) == std::string_view::npos;
  if (count != 1 && consonantY)
  {
    return std::to_string(count) + " " + noun.substr(0, noun.size() - 1) + "ies";
  }
  return std::to_string(count) + " " + noun + (count == 1 ? "" : sibilant ? "es" : "s");
}

bool GivesOption(const std::vector<std::string>& arguments, const std::string& name, char letter)
{
  for (const std::string& argument : arguments)
  {
    if (argument == "--")
    {
      break; // what follows are values
    }
    // `--name`, `--name=value`, or a beginning of the name (the parser takes an unambiguous one).
    const std::string typed =
      argument.rfind("--", 0) == 0 ? argument.substr(2, argument.find('=') - 2) : std::string();
    if ((!typed.empty() && name.rfind(typed, 0) == 0) ||
      (letter && argument.size() >= 2 && argument[0] == '-' && argument[1] == letter))
    {
      return true;
    }
  }
  return false;
}

} // namespace apps
} // namespace mocap
