// SPDX-License-Identifier: BSD-3-Clause
#include "Index/IndexStorage.h"

#include "Core/Diagnostics.h"

#include <algorithm>
#include <cstring>

namespace mocap
{
namespace
{
constexpr std::uint64_t Prime1 = 11400714785074694791ull;
constexpr std::uint64_t Prime2 = 14029467366897019727ull;
constexpr std::uint64_t Prime3 = 1609587929392839161ull;
constexpr std::uint64_t Prime4 = 9650029242287828579ull;

std::uint64_t RotateLeft(std::uint64_t x, int bits)
{
  return (x << bits) | (x >> (64 - bits));
}

// xxHash64's round: for a fixed lane a bijection of the word, for a fixed word of the lane.
std::uint64_t Round(std::uint64_t lane, std::uint64_t word)
{
  return RotateLeft(lane + word * Prime2, 31) * Prime1;
}
}

std::uint64_t BlockChecksum(const char* data, std::size_t size)
{
  std::uint64_t lanes[4] = { Prime1 + Prime2, Prime2, 0, 0 - Prime1 };
  std::size_t at = 0;
  for (; at + 32 <= size; at += 32)
  {
    for (int k = 0; k < 4; ++k)
    {
      std::uint64_t word;
      std::memcpy(&word, data + at + 8 * k, 8); // little-endian hosts only, as the file
      lanes[k] = Round(lanes[k], word);
    }
  }
  for (; at < size; ++at)
  {
    lanes[0] = Round(lanes[0], static_cast<unsigned char>(data[at]));
  }
  std::uint64_t hash = size;
  for (const std::uint64_t lane : lanes)
  {
    hash = RotateLeft(hash ^ Round(0, lane), 27) * Prime1 + Prime4;
  }
  // xxHash64's avalanche: bijections, so the sum still tells every single changed byte.
  hash ^= hash >> 33;
  hash *= Prime2;
  hash ^= hash >> 29;
  hash *= Prime3;
  hash ^= hash >> 32;
  return hash;
}

std::shared_ptr<IndexStorage> IndexStorage::Map(const std::string& path, Diagnostics& diagnostics)
{
  std::shared_ptr<const MappedFile> mapped = MappedFile::Open(path, diagnostics);
  if (!mapped)
  {
    return nullptr;
  }
  std::shared_ptr<IndexStorage> storage(new IndexStorage());
  storage->Mapped = std::move(mapped);
  storage->View = storage->Mapped->Bytes();
  storage->FilePath = path;
  return storage;
}

std::shared_ptr<IndexStorage> IndexStorage::Copy(std::string_view bytes, std::string path)
{
  std::shared_ptr<IndexStorage> storage(new IndexStorage());
  // Words, so that the arrays inside, at offsets aligned in the file, are aligned in memory.
  storage->Copied.reset(new std::uint64_t[bytes.size() / 8 + 1]);
  char* data = reinterpret_cast<char*>(storage->Copied.get());
  if (!bytes.empty())
  {
    std::memcpy(data, bytes.data(), bytes.size());
  }
  storage->View = std::string_view(data, bytes.size());
  storage->FilePath = std::move(path);
  return storage;
}

void IndexStorage::SetBlockTable(
  std::size_t tableOffset, std::size_t count, std::size_t coveredBytes)
{
  this->TableOffset = tableOffset;
  this->BlockCount = count;
  this->CoveredBytes = coveredBytes;
  this->BlockSound.reset(new std::atomic<bool>[count]);
  for (std::size_t k = 0; k < count; ++k)
  {
    this->BlockSound[k].store(false, std::memory_order_relaxed);
  }
}

bool IndexStorage::Verify(std::size_t offset, std::size_t size, Diagnostics& diagnostics) const
{
  if (size == 0)
  {
    return true;
  }
  const std::size_t first = offset / IndexBlockBytes;
  const std::size_t last = std::min((offset + size - 1) / IndexBlockBytes, this->BlockCount - 1);
  for (std::size_t k = first; k <= last && k < this->BlockCount; ++k)
  {
    if (this->BlockSound[k].load(std::memory_order_acquire))
    {
      continue;
    }
    const std::size_t begin = k * IndexBlockBytes;
    const std::size_t end = std::min(begin + IndexBlockBytes, this->CoveredBytes);
    std::uint64_t stored;
    std::memcpy(&stored, this->View.data() + this->TableOffset + 8 * k, 8);
    if (BlockChecksum(this->View.data() + begin, end - begin) != stored)
    {
      diagnostics.Error(this->FilePath, 0,
        "byte " + std::to_string(begin) + ": expected bytes " + std::to_string(begin) + "-" +
          std::to_string(end - 1) + " to match block " + std::to_string(k) +
          "'s checksum, found other bytes (the file is damaged; rebuild the index)");
      return false;
    }
    this->BlockSound[k].store(true, std::memory_order_release);
  }
  return true;
}

std::size_t IndexStorage::AddSection(
  std::size_t offset, std::size_t size, std::function<bool(Diagnostics&)> structure)
{
  Section section;
  section.Offset = offset;
  section.Size = size;
  section.Structure = std::move(structure);
  this->Sections.push_back(std::move(section));
  return this->Sections.size() - 1;
}

bool IndexStorage::CheckSection(std::size_t k, Diagnostics& diagnostics) const
{
  const Section& section = this->Sections[k];
  if (section.Sound->load(std::memory_order_acquire))
  {
    return true;
  }
  if (!this->Verify(section.Offset, section.Size, diagnostics) ||
    (section.Structure && !section.Structure(diagnostics)))
  {
    return false;
  }
  section.Sound->store(true, std::memory_order_release);
  return true;
}

} // namespace mocap
