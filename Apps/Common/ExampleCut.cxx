// SPDX-License-Identifier: BSD-3-Clause
#include "Common/ExampleCut.h"

#include "Common/Command.h"
#include "Common/Json.h"

#include <algorithm>
#include <charconv>
#include <cmath>

namespace mocap
{
namespace apps
{
namespace
{
// "120" (a frame) or "1.5s" (seconds); false for anything else.
bool ParseEnd(const std::string& text, ExampleCut::End& end)
{
  end.Seconds = !text.empty() && text.back() == 's';
  const std::string number = end.Seconds ? text.substr(0, text.size() - 1) : text;
  if (number.empty())
  {
    return false;
  }
  const char* begin = number.data();
  const char* stop = begin + number.size();
  if (end.Seconds)
  {
    const auto result = std::from_chars(begin, stop, end.Value);
    return result.ec == std::errc() && result.ptr == stop && std::isfinite(end.Value);
  }
  int frame = 0;
  const auto result = std::from_chars(begin, stop, frame);
  end.Value = frame;
  return result.ec == std::errc() && result.ptr == stop;
}
}

ExampleCut ExampleCut::Parse(const std::string& text, const std::string& option, int exitCode)
{
  ExampleCut cut;
  cut.Path = text;
  cut.Text = text;
  cut.Option = option;
  cut.ExitCode = exitCode;
  const std::size_t colon = text.rfind(':');
  if (colon == std::string::npos)
  {
    return cut;
  }
  const std::string range = text.substr(colon + 1);
  const std::size_t dash = range.find('-');
  End start;
  if (dash == std::string::npos || !ParseEnd(range.substr(0, dash), start))
  {
    // A range of numbers that are neither frames nor seconds ("0.5-1.5") is a cut mistyped, not
    // part of the path.
    const bool numeric = dash != std::string::npos && dash > 0 &&
      range.find_first_not_of("0123456789.s-") == std::string::npos;
    if (numeric)
    {
      throw CommandError(option +
          ": expected FILE:START-END, each end a frame (an integer: 120) or seconds with an s "
          "(1.5s), found '" +
          text + "'",
        exitCode);
    }
    return cut; // a ':' that belongs to the path
  }
  // "START-" runs to the last frame; an END before START (or "0--1") is refused, not read as
  // "to the end". Ends in different units are compared once the rate is known (Frames).
  const std::string finish = range.substr(dash + 1);
  End last;
  const bool toTheEnd = finish.empty();
  if (start.Value < 0 || (!toTheEnd && !ParseEnd(finish, last)) ||
    (!toTheEnd && start.Seconds == last.Seconds && last.Value < start.Value))
  {
    throw CommandError(option +
        ": expected FILE:START-END with 0 <= START <= END, each end a frame (an integer: 120) "
        "or seconds with an s (1.5s), found '" +
        text + "'",
      exitCode);
  }
  cut.Path = text.substr(0, colon);
  cut.Start = start;
  cut.Finish = last;
  cut.ToTheEnd = toTheEnd;
  return cut;
}

void ExampleCut::Frames(double frameRate, int& first, int& last) const
{
  const auto frame = [frameRate](const End& end)
  {
    // Past 2^31 frames is past every recording; the query refuses it with the length.
    return end.Seconds ? static_cast<int>(std::lround(std::min(end.Value * frameRate, 2e9)))
                       : static_cast<int>(end.Value);
  };
  first = frame(this->Start);
  last = this->ToTheEnd ? -1 : frame(this->Finish);
  if (!this->ToTheEnd && last < first)
  {
    throw CommandError(this->Option + ": expected START <= END, found '" + this->Text +
        "' (frames " + std::to_string(first) + "-" + std::to_string(last) + " at " +
        FormatNumber("%g Hz", frameRate) + ")",
      this->ExitCode);
  }
}

} // namespace apps
} // namespace mocap
