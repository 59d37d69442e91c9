// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file Json.h
 * @brief The little JSON the commands print (quoted strings, finite numbers) and their number
 * formatting.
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
/// One number through a printf format ("%.3f", "%.1f ms"), for tables and reports.
std::string FormatNumber(const char* format, double value);
}
}

#endif
