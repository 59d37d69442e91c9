// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file Csv.h
 * @brief CSV output after RFC 4180: a field holding a comma, a double quote or a line break is
 * enclosed in double quotes, its quotes doubled, so a file name survives a round trip. Control
 * characters other than line breaks and tabs are written as `\xNN` (PrintableText.h). Lines
 * end in LF (RFC 4180 writes CRLF; every reader we know takes both).
 */
#ifndef mocap_apps_Csv_h
#define mocap_apps_Csv_h

#include <string>
#include <string_view>

namespace mocap
{
namespace apps
{
/// One CSV field: `text` as it is, or quoted when it must be.
std::string CsvField(std::string_view text);
}
}

#endif
