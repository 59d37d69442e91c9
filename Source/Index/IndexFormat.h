// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file IndexFormat.h
 * @brief The pieces of an index file (IndexFile.h) that both writers of the format put down
 * alike (SerializeDatabase, which holds a whole database, and IndexWriter, which streams one),
 * and where each section lies, as the readers find them.
 */
#ifndef mocap_IndexFormat_h
#define mocap_IndexFormat_h

#include "Core/ArrayView.h"
#include "Core/Diagnostics.h"
#include "Index/MotionDatabase.h"

#include <array>
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>
#include <vector>

namespace mocap
{
namespace format
{
constexpr char Magic[8] = { 'M', 'O', 'C', 'A', 'P', 'I', 'D', 'X' };
/// A document without known roles (built from a motion in memory without a mapping).
constexpr std::uint32_t NoRoleAssignment = 0xffffffffu;
/// Sections (each group's arrays, the traces) start at multiples of this from the start of the
/// file: a mapped file's arrays are then aligned in memory.
constexpr std::size_t SectionAlignment = 64;

inline std::size_t PaddingAfter(std::size_t offset)
{
  return (SectionAlignment - offset % SectionAlignment) % SectionAlignment;
}

/// Bytes in the file's order, little-endian.
class Writer
{
public:
  template <typename T>
  void Put(T value)
  {
    char bytes[sizeof(T)];
    std::memcpy(bytes, &value, sizeof(T)); // little-endian hosts only (x86-64, ARM64)
    this->Bytes.append(bytes, sizeof(T));
  }
  void PutString(const std::string& text)
  {
    this->Put(static_cast<std::uint32_t>(text.size()));
    this->Bytes += text;
  }
  void PutArray(ArrayView<std::uint32_t> values)
  {
    this->Bytes.append(reinterpret_cast<const char*>(values.data()), values.size() * 4);
  }
  void PutBytes(const std::uint8_t* values, std::size_t count)
  {
    this->Bytes.append(reinterpret_cast<const char*>(values), count);
  }
  /// Zeros up to the next multiple of SectionAlignment from the start of the file.
  void Pad() { this->Bytes.append(PaddingAfter(this->Bytes.size()), '\0'); }
  std::string Bytes;
};

/// Magic, version, reserved and a zero payload size (set when sealed), then the metadata's head:
/// quirk variant, feature definitions, group names.
void PutHead(Writer& file, const MotionDatabase& database);

/// The distinct role assignments of documents, numbered in order of first appearance.
class Assignments
{
public:
  /// The number of a document's roles (NoRoleAssignment without).
  std::uint32_t Of(const IndexedDocument& document);
  /// Their count, then each one's convention and joints.
  void Put(Writer& file) const;

private:
  std::vector<std::shared_ptr<const RoleAssignment>> Known;
};

/// Bytes of a document's entry: u64 offset of its paths in the pool, u32 path and skeleton path
/// lengths, u32 role assignment, u32 reserved (0), then its stamp (u64 bytes, i64 modification
/// time, u64 hash).
constexpr std::size_t DocumentEntryBytes = 48;

/// The documents' section, column by column, each at a multiple of SectionAlignment: per
/// document its frame count (u32), frame rate (f64) and path hash (u64, IndexChecksum of the
/// path), which an opening reads; then its entry; then the pool of paths, document after
/// document, each path followed by its skeleton path. A document's entry and paths are read
/// when the document is.
class DocumentColumns
{
public:
  void Put(const IndexedDocument& document, std::uint32_t assignment);
  /// The columns as a section from `file`'s end on, padded.
  void PutAll(Writer& file);
  /// Forgets the columns' bytes (written elsewhere), keeping the pool's size.
  void Clear();
  static constexpr std::size_t Count = 5;
  /// The columns in the file's order.
  std::array<Writer*, Count> InOrder()
  {
    return { &this->FrameCounts, &this->FrameRates, &this->PathHashes, &this->Entries,
      &this->Pool };
  }
  Writer FrameCounts, FrameRates, PathHashes, Entries, Pool;
  std::uint64_t PoolBytes = 0;
};

/// The size in bytes of the documents' section of `documents` over a pool of `poolBytes`, after
/// its padding from `offset`.
std::size_t DocumentsBytes(std::size_t offset, std::uint32_t documents, std::uint64_t poolBytes);

/// The size in bytes of the arrays of a group of `documents` and `segments` over `features`,
/// after its padding from `offset`, and the size of its padding.
std::size_t GroupBytes(
  std::size_t offset, std::uint32_t documents, std::uint32_t segments, int features);
// Where each column of the documents' section lies in the file (byte offsets), after the metadata
// ending at `offset` (IndexFormat.h, DocumentColumns).
struct DocumentsLayout
{
  std::size_t FrameCounts = 0;
  std::size_t FrameRates = 0;
  std::size_t PathHashes = 0;
  std::size_t Entries = 0;
  std::size_t Pool = 0;
  std::size_t End = 0;
};

/// The documents' section of `documents` over a pool of `pool` bytes, after the metadata ending at
/// `offset`.
DocumentsLayout LayOutDocuments(std::size_t offset, std::uint32_t documents, std::uint64_t pool);

// Where each array of a group lies in the file (byte offsets), after the metadata or the group
// before it: document starts (documents + 1), then per segment its start frame, code and
// document, then the lists' offsets (2^features + 1) and entries (one per segment).
struct GroupLayout
{
  std::size_t Starts = 0;
  std::size_t Frames = 0;
  std::size_t Codes = 0;
  std::size_t Documents = 0;
  std::size_t ListOffsets = 0;
  std::size_t ListEntries = 0;
  std::size_t End = 0;
};

/// A group's arrays of `documents` and `segments` over `features`, after `offset`.
GroupLayout LayOutGroup(
  std::size_t offset, std::uint32_t documents, std::uint32_t segments, int features);

/// Reports "byte <at>: expected <expected>, found <found>" about the index file at `path`;
/// returns false.
bool FailAt(Diagnostics& diagnostics, std::string_view path, std::size_t at,
  std::string_view expected, std::string_view found);
} // namespace format
} // namespace mocap

#endif
