// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file Json.h
 * @brief The little JSON the commands print (quoted strings, finite numbers), their number
 * formatting, and words quoted for a shell (the command lines reports carry).
 */
#ifndef mocap_apps_Json_h
#define mocap_apps_Json_h

#include <string>
#include <string_view>

namespace mocap
{
namespace apps
{
/// A JSON string literal, with quotes, escapes and invalid UTF-8 bytes replaced by U+FFFD.
std::string JsonString(std::string_view text);
/// A JSON number; non-finite values become null.
std::string JsonNumber(double value);
/// A word for a POSIX shell: as it is when it is safe so, else in single quotes.
std::string ShellWord(std::string_view text);
/// One number through a printf format ("%.3f", "%.1f ms"), for tables and reports.
std::string FormatNumber(const char* format, double value);
}
}

#endif
