// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file PrintableText.h
 * @brief Control characters (C0 and DEL) written as `\xNN`, so that a file named with an escape
 * sequence or a carriage return cannot rewrite a terminal or fake a line of a table.
 */
#ifndef mocap_apps_PrintableText_h
#define mocap_apps_PrintableText_h

#include <string>
#include <string_view>

namespace mocap
{
namespace apps
{
/// `text` with every control character not in `kept` ("\t\n" keeps tabs and line ends) as
/// `\xNN`; other bytes (UTF-8 included) as they are.
std::string EscapeControls(std::string_view text, std::string_view kept);
/// True when `text` holds a control character not in `kept`.
bool HasControls(std::string_view text, std::string_view kept);
}
}

#endif
