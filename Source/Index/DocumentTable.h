// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file DocumentTable.h
 * @brief The documents of a database: held in memory, or, for an index file, read from the
 * file's table only when one is asked for.
 *
 * A query on a large index names a few documents (its example, its hits), yet the table holds
 * one entry per recording: tens of thousands of paths. A table over stored documents keeps per
 * document just its frame count, rate and path hash (which placing the index's arrays and finding
 * a path need) and checks and builds a document the first time it is read, once, from any thread.
 * A stored document may be damaged: readers of a lazily opened index Check the documents they read
 * (reading a damaged one unchecked throws std::logic_error, a programming error). Editing a stored
 * table first copies every document into memory. Its reading side mimics std::vector's.
 */
#ifndef mocap_DocumentTable_h
#define mocap_DocumentTable_h

#include "Core/Diagnostics.h"
#include "Core/Roles.h"
#include "Index/RecordingStamp.h"

#include <atomic>
#include <cstddef>
#include <deque>
#include <functional>
#include <iterator>
#include <memory>
#include <mutex>
#include <string>
#include <string_view>
#include <vector>

namespace mocap
{

struct IndexedDocument
{
  std::string Path;         ///< canonical absolute path (CanonicalPath) since format 2's builds
  std::string SkeletonPath; ///< canonical path of the ASF used for an AMC, else empty
  int FrameCount = 0;
  double FrameRate = 0;
  /// The roles the document was indexed with, shared by the documents of one rig (an index
  /// file stores each distinct assignment once). Null when unknown.
  std::shared_ptr<const RoleAssignment> Roles;
  /// The files as they were read (format 5): tells a changed or vanished recording.
  RecordingStamp Stamp;
};

/// Documents kept elsewhere (an index file's table): their count, frame counts, rates and path
/// hashes, already checked, and how to check and build one.
struct StoredDocuments
{
  std::vector<int> FrameCounts;
  std::vector<double> FrameRates;
  /// IndexChecksum of each path (IndexFile.h), kept valid by Build's captures.
  const std::uint64_t* PathHashes = nullptr;
  /// Checks document d's entry and builds it; false, the damage reported, when it is unsound.
  std::function<bool(std::size_t, IndexedDocument&, Diagnostics&)> Build;
};

class DocumentTable
{
public:
  DocumentTable() = default;
  /// A table of the documents `stored` describes, each built when first read.
  explicit DocumentTable(std::shared_ptr<const StoredDocuments> stored);
  // Copies share a stored table's documents (built once, for all).
  DocumentTable(const DocumentTable& other);
  DocumentTable& operator=(const DocumentTable& other);
  DocumentTable(DocumentTable&&) noexcept;
  DocumentTable& operator=(DocumentTable&&) noexcept;
  ~DocumentTable();

  std::size_t size() const
  {
    return this->Stored ? this->Stored->FrameCounts.size() : this->Owned.size();
  }
  bool empty() const { return this->size() == 0; }
  /// True when document `d` is sound (built now, if not before); else reports the damage.
  bool Check(std::size_t d, Diagnostics& diagnostics) const;
  /// The document with this path, or -1; a stored document whose hash matches is returned even
  /// if damaged (its reader's Check reports it).
  int Find(std::string_view path) const;
  const IndexedDocument& operator[](std::size_t d) const;
  /// As operator[]; throws std::out_of_range past the end.
  const IndexedDocument& at(std::size_t d) const;
  const IndexedDocument& back() const { return (*this)[this->size() - 1]; }

  /// A document's frame count and rate, without building it, and its path.
  int FrameCount(std::size_t d) const
  {
    return this->Stored ? this->Stored->FrameCounts[d] : this->Owned[d].FrameCount;
  }
  double FrameRate(std::size_t d) const
  {
    return this->Stored ? this->Stored->FrameRates[d] : this->Owned[d].FrameRate;
  }
  std::string_view Path(std::size_t d) const { return (*this)[d].Path; }

  /// Documents built from the stored table so far (all, for a table held in memory).
  std::size_t BuiltCount() const;

  /// Document `d`, to change: the table holds every document in memory from now on.
  IndexedDocument& Edit(std::size_t d);
  void push_back(IndexedDocument document);
  void reserve(std::size_t count);
  void clear();

  class const_iterator
  {
  public:
    using iterator_category = std::forward_iterator_tag;
    using value_type = IndexedDocument;
    using difference_type = std::ptrdiff_t;
    using pointer = const IndexedDocument*;
    using reference = const IndexedDocument&;
    const_iterator(const DocumentTable* table, std::size_t at)
      : Table(table)
      , At(at)
    {
    }
    reference operator*() const { return (*this->Table)[this->At]; }
    pointer operator->() const { return &**this; }
    const_iterator& operator++()
    {
      ++this->At;
      return *this;
    }
    bool operator==(const const_iterator& other) const { return this->At == other.At; }
    bool operator!=(const const_iterator& other) const { return this->At != other.At; }

  private:
    const DocumentTable* Table;
    std::size_t At;
  };
  const_iterator begin() const { return { this, 0 }; }
  const_iterator end() const { return { this, this->size() }; }

private:
  // The stored documents built so far, shared by the copies of one table.
  struct Cached
  {
    explicit Cached(std::size_t count);
    std::unique_ptr<std::atomic<const IndexedDocument*>[]> Documents;
    std::mutex Building;
    std::deque<IndexedDocument> Held; // stable addresses
  };
  // The stored document d, built if it is sound; null, the damage reported, if not.
  const IndexedDocument* Built(std::size_t d, Diagnostics& diagnostics) const;
  // Builds every stored document into Owned.
  void Own();

  std::vector<IndexedDocument> Owned;
  std::shared_ptr<const StoredDocuments> Stored;
  std::shared_ptr<Cached> Cache;
};

} // namespace mocap

#endif
