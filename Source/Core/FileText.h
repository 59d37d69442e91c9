// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file FileText.h
 * @brief Reads a whole file into memory, reporting failures through Diagnostics.
 */
#ifndef mocap_FileText_h
#define mocap_FileText_h

#include <cstdint>
#include <string>

namespace mocap
{
class Diagnostics;

/// Reads the file's bytes into `text`; on failure reports "path: cannot open ..." and returns
/// false. A file larger than `maximumBytes` is refused before anything is allocated;
/// `limitOption` names the option that raises the limit in that message.
bool ReadFileText(const std::string& path, std::string& text, Diagnostics& diagnostics,
  std::uint64_t maximumBytes = UINT64_MAX, const char* limitOption = "");

/// Lower-cased file extension with its dot ("x/y.AMC" -> ".amc"); empty when there is none.
std::string LowerExtension(const std::string& path);
}

#endif
