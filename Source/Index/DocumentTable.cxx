// SPDX-License-Identifier: BSD-3-Clause
#include "Index/DocumentTable.h"

#include "Index/IndexFile.h"

#include <cstring>
#include <stdexcept>

namespace mocap
{

DocumentTable::Cached::Cached(std::size_t count)
  : Documents(new std::atomic<const IndexedDocument*>[count])
{
  for (std::size_t d = 0; d < count; ++d)
  {
    this->Documents[d].store(nullptr, std::memory_order_relaxed);
  }
}

DocumentTable::DocumentTable(std::shared_ptr<const StoredDocuments> stored)
  : Stored(std::move(stored))
  , Cache(std::make_shared<Cached>(this->Stored->FrameCounts.size()))
{
}

DocumentTable::DocumentTable(const DocumentTable& other) = default;
DocumentTable& DocumentTable::operator=(const DocumentTable& other) = default;
DocumentTable::DocumentTable(DocumentTable&&) noexcept = default;
DocumentTable& DocumentTable::operator=(DocumentTable&&) noexcept = default;
DocumentTable::~DocumentTable() = default;

const IndexedDocument* DocumentTable::Built(std::size_t d, Diagnostics& diagnostics) const
{
  std::atomic<const IndexedDocument*>& slot = this->Cache->Documents[d];
  if (const IndexedDocument* built = slot.load(std::memory_order_acquire))
  {
    return built;
  }
  const std::lock_guard<std::mutex> lock(this->Cache->Building);
  if (const IndexedDocument* built = slot.load(std::memory_order_relaxed))
  {
    return built; // another thread built it meanwhile
  }
  IndexedDocument document;
  if (!this->Stored->Build(d, document, diagnostics))
  {
    return nullptr;
  }
  this->Cache->Held.push_back(std::move(document));
  slot.store(&this->Cache->Held.back(), std::memory_order_release);
  return &this->Cache->Held.back();
}

bool DocumentTable::Check(std::size_t d, Diagnostics& diagnostics) const
{
  return !this->Stored || this->Built(d, diagnostics);
}

int DocumentTable::Find(std::string_view path) const
{
  if (!this->Stored)
  {
    for (std::size_t d = 0; d < this->Owned.size(); ++d)
    {
      if (this->Owned[d].Path == path)
      {
        return static_cast<int>(d);
      }
    }
    return -1;
  }
  const std::uint64_t hash = IndexChecksum(path);
  for (std::size_t d = 0; d < this->size(); ++d)
  {
    std::uint64_t stored;
    std::memcpy(&stored, this->Stored->PathHashes + d, sizeof(stored));
    if (stored == hash)
    {
      Diagnostics damage;
      const IndexedDocument* document = this->Built(d, damage);
      if (!document || document->Path == path)
      {
        return static_cast<int>(d);
      }
    }
  }
  return -1;
}

const IndexedDocument& DocumentTable::operator[](std::size_t d) const
{
  if (!this->Stored)
  {
    return this->Owned[d];
  }
  Diagnostics diagnostics;
  if (const IndexedDocument* built = this->Built(d, diagnostics))
  {
    return *built;
  }
  throw std::logic_error(
    "document " + std::to_string(d) + " read unchecked: " + diagnostics.FirstError());
}

const IndexedDocument& DocumentTable::at(std::size_t d) const
{
  if (d >= this->size())
  {
    throw std::out_of_range(
      "document " + std::to_string(d) + " of " + std::to_string(this->size()));
  }
  return (*this)[d];
}

std::size_t DocumentTable::BuiltCount() const
{
  if (!this->Stored)
  {
    return this->Owned.size();
  }
  const std::lock_guard<std::mutex> lock(this->Cache->Building);
  return this->Cache->Held.size();
}

IndexedDocument& DocumentTable::Edit(std::size_t d)
{
  this->Own();
  return this->Owned[d];
}

void DocumentTable::push_back(IndexedDocument document)
{
  this->Own();
  this->Owned.push_back(std::move(document));
}

void DocumentTable::reserve(std::size_t count)
{
  this->Own();
  this->Owned.reserve(count);
}

void DocumentTable::clear()
{
  this->Owned.clear();
  this->Stored.reset();
  this->Cache.reset();
}

void DocumentTable::Own()
{
  if (!this->Stored)
  {
    return;
  }
  std::vector<IndexedDocument> owned;
  owned.reserve(this->size());
  for (std::size_t d = 0; d < this->size(); ++d)
  {
    owned.push_back((*this)[d]);
  }
  this->Owned = std::move(owned);
  this->Stored.reset();
  this->Cache.reset();
}

} // namespace mocap
