// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file ChangedRecordings.h
 * @brief Warns when recordings an answer rests on changed since they were indexed: their hits
 *   (and the poses a gallery draws of them) may no longer match the files.
 */
#ifndef mocap_apps_ChangedRecordings_h
#define mocap_apps_ChangedRecordings_h

#include <cstddef>
#include <iosfwd>
#include <string>
#include <vector>

namespace mocap
{
class MotionDatabase;

namespace apps
{

/// For each distinct document of `documents` whose files differ from their stamp by size or
/// time, a warning on `err` naming the file, how it changed and the command that re-indexes it.
/// Unstamped documents (added from memory) are not compared. Returns how many changed.
std::size_t WarnOfChangedRecordings(const MotionDatabase& database,
  const std::vector<std::size_t>& documents, const std::string& indexPath, std::ostream& err);

} // namespace apps
} // namespace mocap

#endif
