// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file IndexFile.h
 * @brief The persistent index file (`.mocapidx`): magic, format version, the exact feature
 * definitions used, documents, per group the segments (start frame, code), and a checksum.
 *
 * Layout, little-endian: "MOCAPIDX", u32 version, u32 reserved, u64 payload bytes, payload,
 * u64 FNV-1a checksum of the payload. Strings are u32 length + bytes. The inverted lists are
 * rebuilt from the segments at load, in one linear pass. Writing goes to a temporary name that
 * is renamed onto the target, so a failed write never leaves a partial index.
 */
#ifndef mocap_IndexFile_h
#define mocap_IndexFile_h

#include "Core/Diagnostics.h"
#include "Index/MotionDatabase.h"

#include <string>
#include <string_view>

namespace mocap
{

constexpr std::uint32_t IndexFileVersion = 1;

/// The file's bytes for a database.
std::string SerializeDatabase(const MotionDatabase& database);

/// Parses a file's bytes; errors name `path`, the byte offset and what was expected. The stored
/// feature definitions must equal those this build computes, or the index is refused.
bool ParseDatabase(std::string_view bytes, std::string_view path, MotionDatabase& database,
  Diagnostics& diagnostics);

bool SaveDatabase(
  const MotionDatabase& database, const std::string& path, Diagnostics& diagnostics);
bool LoadDatabase(const std::string& path, MotionDatabase& database, Diagnostics& diagnostics);

} // namespace mocap

#endif
