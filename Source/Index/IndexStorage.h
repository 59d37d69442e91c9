// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file IndexStorage.h
 * @brief The bytes of an opened index file (memory-mapped, or a copy) and what of them has been
 * verified: each block's checksum is checked the first time a reader asks for bytes in it, and
 * each section's structure the first time it is used, so that opening a large index costs what a
 * query touches, not what the index holds.
 *
 * Blocks are IndexBlockBytes long from the start of the file (the last one shorter); the file
 * stores one BlockChecksum per block, and the table's own checksum last (IndexFile.h). A block is
 * hashed at most once per storage, by whichever thread asks first; the answers are kept in atomic
 * flags, so parallel queries may share one storage.
 */
#ifndef mocap_IndexStorage_h
#define mocap_IndexStorage_h

#include "Core/MappedFile.h"

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace mocap
{
class Diagnostics;

/// Bytes per checksummed block of an index file: a page, so that checking the trace of a hit
/// hashes little more than the trace.
constexpr std::size_t IndexBlockBytes = 4096;

/// A 64-bit checksum of `size` bytes, xxHash64's round over four lanes of 8-byte words (about
/// ten times FNV-1a's speed). Like FNV-1a, every step is a bijection of its lane's state for a
/// fixed input and of its input for a fixed state, so any single changed byte changes the sum.
std::uint64_t BlockChecksum(const char* data, std::size_t size);

class IndexStorage
{
public:
  /// Maps an index file (MappedFile.h).
  static std::shared_ptr<IndexStorage> Map(const std::string& path, Diagnostics& diagnostics);
  /// A copy of bytes, 8-byte aligned, for bytes parsed from memory.
  static std::shared_ptr<IndexStorage> Copy(std::string_view bytes, std::string path);

  std::string_view Bytes() const { return this->View; }
  const std::string& Path() const { return this->FilePath; }

  /// The block checksums: `count` values at byte `tableOffset` of Bytes(), block k covering
  /// bytes [k * IndexBlockBytes, min((k + 1) * IndexBlockBytes, coveredBytes)). Their range must
  /// lie within Bytes().
  void SetBlockTable(std::size_t tableOffset, std::size_t count, std::size_t coveredBytes);
  /// True when every block overlapping [offset, offset + size) matches its checksum; otherwise
  /// reports the first block that does not, by its bytes, and returns false.
  bool Verify(std::size_t offset, std::size_t size, Diagnostics& diagnostics) const;
  /// Byte offset of `pointer`, which points into Bytes().
  std::size_t OffsetOf(const void* pointer) const
  {
    return static_cast<std::size_t>(static_cast<const char*>(pointer) - this->View.data());
  }

  /// A section: bytes [offset, offset + size) whose blocks are verified, then `structure`
  /// checked, the first time CheckSection asks for it. Returns its number.
  std::size_t AddSection(
    std::size_t offset, std::size_t size, std::function<bool(Diagnostics&)> structure);
  /// True when section `k`'s bytes and structure are sound (checked once; a failed check is
  /// repeated on each call, to report it again).
  bool CheckSection(std::size_t k, Diagnostics& diagnostics) const;
  /// Sections added so far.
  std::size_t SectionCount() const { return this->Sections.size(); }
  /// Section `k`'s bytes: its offset and size.
  std::pair<std::size_t, std::size_t> SectionBytes(std::size_t k) const
  {
    return { this->Sections[k].Offset, this->Sections[k].Size };
  }

private:
  IndexStorage() = default;
  struct Section
  {
    std::size_t Offset = 0;
    std::size_t Size = 0;
    std::function<bool(Diagnostics&)> Structure;
    std::unique_ptr<std::atomic<bool>> Sound = std::make_unique<std::atomic<bool>>(false);
  };

  std::shared_ptr<const MappedFile> Mapped;
  std::unique_ptr<std::uint64_t[]> Copied;
  std::string_view View;
  std::string FilePath;
  std::size_t TableOffset = 0;
  std::size_t CoveredBytes = 0;
  std::unique_ptr<std::atomic<bool>[]> BlockSound;
  std::size_t BlockCount = 0;
  std::vector<Section> Sections;
};

} // namespace mocap

#endif
