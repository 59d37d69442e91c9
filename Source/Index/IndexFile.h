// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file IndexFile.h
 * @brief The persistent index file (`.mocapidx`): magic, format version, the exact feature
 * definitions used, documents, per group the segments (start frame, code), and a checksum.
 *
 * Layout, little-endian: "MOCAPIDX", u32 version, u32 reserved (0), u64 payload bytes, payload,
 * one BlockChecksum (IndexStorage.h) per IndexBlockBytes of the file before them, and last the
 * BlockChecksum of that table, the file's checksum. Strings are u32 length + bytes. The payload
 * begins with the metadata (feature definitions, roles, the document count and the size of their
 * paths, each group's segment count); then, each at a multiple of 64 bytes, the documents' columns
 * (format::DocumentColumns: frame counts, rates, path hashes, entries, the paths), every group's
 * arrays (document starts, per segment its
 * start frame, code and document, the inverted lists as offsets per code and entries) and the
 * documents' traces, laid out as they lie in memory: an index is memory-mapped and read in place.
 *
 * Opening checks the size, the file's checksum, the metadata's blocks and values and the
 * documents' frame counts, rates and path hashes; then either
 * every block and every group's values (IndexOpening::Whole, the default), or each group's
 * blocks and values when a query first uses it and each trace's blocks when a hit needs it
 * (IndexOpening::Lazy: opening costs what a query touches). Either way nothing is used unchecked;
 * a lazy open holds the lists to increasing segments of the index, where a whole one proves each
 * holds exactly its code's segments, and leaves the test for a path indexed twice. Documents are
 * built from the file's table when first read, their entry and paths checked then
 * (DocumentTable.h; a lazy open's readers Check them).
 * Writing goes to a temporary file beside the target, flushed to disk and renamed onto it, so a
 * failed or interrupted write leaves the previous index, and readers that opened it keep reading
 * it whole. Writers hold the index's exclusive lock, readers a shared one (IndexLock.h).
 */
#ifndef mocap_IndexFile_h
#define mocap_IndexFile_h

#include "Core/Diagnostics.h"
#include "Core/InputLimits.h"
#include "Index/IndexLock.h"
#include "Index/MotionDatabase.h"

#include <string>
#include <string_view>

namespace mocap
{

/// 2: the checksum covers the header too, and reserved bytes must be 0. 3: each group may carry
/// its documents' feature traces (FeatureTrace.h), for ranking. 4: each document carries the
/// roles it was indexed with (RoleAssignment). 5: and the stamp of its files (RecordingStamp:
/// u64 bytes, i64 modification time, u64 hash), for `mocap index --update`. 6: block checksums,
/// and arrays (lists too) stored as they are used, for memory-mapping. 7: the documents' table
/// in columns, their paths apart, so that an opening reads 20 bytes a document. 8: traces of
/// sets A, B and C (77 features; set C's travel ranks too). 9: 79 features (set C's lean), the
/// travel read in the hips' mean frame and traced in units of its thresholds. 10: each trace's
/// envelopes after the traces (TraceEnvelopes), which bound a hit's ranking cost unread.
constexpr std::uint32_t IndexFileVersion = 10;
/// Magic, version, reserved, payload size.
constexpr std::size_t IndexHeaderBytes = 24;

/// FNV-1a's starting state.
constexpr std::uint64_t IndexChecksumStart = 14695981039346656037ull;
/// FNV-1a of `bytes` (recordings' content hashes, templates' checksums); from another state, the
/// checksum of what came before `bytes` continued over them (a file read in chunks).
std::uint64_t IndexChecksum(std::string_view bytes, std::uint64_t state = IndexChecksumStart);

/// The file's bytes for a database.
std::string SerializeDatabase(const MotionDatabase& database);

/// Header and payload with the payload size set, the block checksums and the file's checksum
/// appended: what a writer does last, for tests and tools that edit an index by hand.
std::string SealIndex(std::string_view headerAndPayload);
/// The header and payload of index bytes (what SealIndex takes), by the payload size stored.
std::string_view IndexHeaderAndPayload(std::string_view bytes);

/// How much LoadDatabase checks before it returns.
enum class IndexOpening
{
  Whole, ///< every byte's block and every group's values
  Lazy,  ///< the metadata; the rest as it is used (MotionDatabase::CheckGroup, CheckTraces)
};

/// Parses a file's bytes; errors name `path`, the byte offset and what was expected. The stored
/// feature definitions must equal those this build computes, or the index is refused, and every
/// document's frame count and rate must lie within `limits`, as the readers would have held them.
bool ParseDatabase(std::string_view bytes, std::string_view path, MotionDatabase& database,
  Diagnostics& diagnostics, const InputLimits& limits = InputLimits());

/// Writes the index under the exclusive lock of `path` (IndexLock.h; `Held`: the caller holds
/// it), removing temporaries that dead writers left. Through a symbolic link, the link's target
/// is replaced and the link kept.
bool SaveDatabase(const MotionDatabase& database, const std::string& path, Diagnostics& diagnostics,
  IndexLocking locking = IndexLocking::Take);
/// Opens an index under its shared lock (`Held`: the caller holds a lock), memory-mapped.
bool LoadDatabase(const std::string& path, MotionDatabase& database, Diagnostics& diagnostics,
  IndexLocking locking = IndexLocking::Take, const InputLimits& limits = InputLimits(),
  IndexOpening opening = IndexOpening::Whole);

} // namespace mocap

#endif
