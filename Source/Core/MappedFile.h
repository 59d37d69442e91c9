// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file MappedFile.h
 * @brief A file's bytes mapped read-only into memory: opening costs no reading, and the pages a
 * reader touches are read then (from the page cache when the file was read before).
 *
 * The mapping keeps the file it opened: a writer that replaces the file by renaming another onto
 * its name (WriteFileAtomically) leaves the mapped bytes as they were. A file truncated in place
 * by another program while mapped would fault on the lost pages; mocap never writes in place.
 */
#ifndef mocap_MappedFile_h
#define mocap_MappedFile_h

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>

namespace mocap
{
class Diagnostics;

class MappedFile
{
public:
  /// Maps a regular file (the same checks and messages as ReadFileText); null on failure.
  static std::shared_ptr<const MappedFile> Open(const std::string& path, Diagnostics& diagnostics);
  ~MappedFile();
  MappedFile(const MappedFile&) = delete;
  MappedFile& operator=(const MappedFile&) = delete;

  /// The file's bytes, page-aligned; empty for an empty file.
  std::string_view Bytes() const { return { this->Data, this->Size }; }

private:
  MappedFile() = default;
  const char* Data = nullptr;
  std::size_t Size = 0;
};

} // namespace mocap

#endif
