// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file InvertedIndex.h
 * @brief The inverted-list index of one feature group (the paper, §3.1): for every feature vector v
 * the sorted list L(v) of the segments that exhibit it.
 *
 * Segments are numbered globally, document after document, so the segments of one document are
 * consecutive and a document is a range [FirstSegment, FirstSegment + SegmentCount). Per segment
 * the index keeps its start frame and code; L(v) holds segment numbers in increasing order.
 * Appending a document appends to the lists, which stay sorted: an index grows without rebuild.
 * Memory: 16 bytes per segment (start, code, document, one list entry) plus one list head per
 * code.
 *
 * An index read from a file views the file's arrays in place (View): the lists as one array of
 * entries with an offset per code, nothing copied. Appending to such an index first copies it
 * into memory.
 */
#ifndef mocap_InvertedIndex_h
#define mocap_InvertedIndex_h

#include "Core/ArrayView.h"
#include "Segmentation/Segment.h"

#include <cstdint>
#include <string>
#include <vector>

namespace mocap
{

/// Where each document's segments start in an index: DocumentStarts[d] is the first global
/// segment of document d; the last entry is the index's segment count.
using DocumentStarts = std::vector<std::uint32_t>;

/// The widest feature group an index takes: 2^16 lists.
constexpr int MaximumIndexFeatures = 16;

class InvertedIndex
{
public:
  InvertedIndex() = default;
  /// An empty index over `featureCount` features (1..MaximumIndexFeatures).
  explicit InvertedIndex(int featureCount);
  // Copies view their own arrays; moves keep the arrays' buffers, so views stay.
  InvertedIndex(const InvertedIndex& other);
  InvertedIndex& operator=(const InvertedIndex& other);
  InvertedIndex(InvertedIndex&&) = default;
  InvertedIndex& operator=(InvertedIndex&&) = default;

  /// The arrays of an index of `documentCount` documents stored elsewhere (an index file),
  /// viewed in place: per segment its
  /// code, start frame and document; the lists' entries, code after code, and where each
  /// code's list begins (2^featureCount + 1 offsets, the last the entry count). The caller
  /// keeps the arrays alive and has checked them (IndexFile.cxx).
  static InvertedIndex View(int featureCount, std::uint32_t documentCount,
    ArrayView<std::uint32_t> codes, ArrayView<std::uint32_t> starts,
    ArrayView<std::uint32_t> documents, ArrayView<std::uint32_t> listOffsets,
    ArrayView<std::uint32_t> listEntries);

  int FeatureCount() const { return this->Features; }
  std::uint32_t SegmentCount() const { return static_cast<std::uint32_t>(this->Codes.size()); }

  /// Appends one document's segmentation; returns its first global segment number.
  std::uint32_t AppendDocument(const std::vector<Segment>& segments);

  /// Releases the spare capacity appending leaves (after a build or a load).
  void Compact();

  /// L(v): segments with code v, increasing. Empty for codes with no segment.
  ArrayView<std::uint32_t> List(std::uint32_t code) const;
  /// Every list, code after code, and where each begins (as View takes them).
  void Lists(std::vector<std::uint32_t>& offsets, std::vector<std::uint32_t>& entries) const;
  std::uint32_t Code(std::uint32_t segment) const { return this->Codes[segment]; }
  /// Hints the memory system that a segment's code and document are about to be read.
  void Prefetch(std::uint32_t segment) const
  {
    __builtin_prefetch(this->Codes.data() + segment);
    __builtin_prefetch(this->Documents.data() + segment);
  }
  /// The document (0-based, in append order) a segment belongs to.
  std::uint32_t Document(std::uint32_t segment) const { return this->Documents[segment]; }
  std::uint32_t StartFrame(std::uint32_t segment) const { return this->Starts[segment]; }

  ArrayView<std::uint32_t> SegmentCodes() const { return this->Codes; }
  ArrayView<std::uint32_t> SegmentStarts() const { return this->Starts; }
  /// Per segment, its document.
  ArrayView<std::uint32_t> SegmentDocuments() const { return this->Documents; }
  /// Bytes held for segments and lists (what grows with the database); 0 for a view.
  std::size_t MemoryBytes() const;

private:
  // Copies a viewed index into memory, to append to it.
  void Own();
  // Points the views at the owned arrays.
  void ViewOwned();

  int Features = 0;
  bool Viewed = false;
  ArrayView<std::uint32_t> Codes;
  ArrayView<std::uint32_t> Starts;
  ArrayView<std::uint32_t> Documents;   // per segment, so hit search needs no search for it
  ArrayView<std::uint32_t> ListOffsets; // of a view
  ArrayView<std::uint32_t> ListEntries;
  std::uint32_t DocumentCount = 0;
  std::vector<std::uint32_t> OwnedCodes;
  std::vector<std::uint32_t> OwnedStarts;
  std::vector<std::uint32_t> OwnedDocuments;
  std::vector<std::vector<std::uint32_t>> OwnedLists; // indexed by code, 2^Features entries
};

} // namespace mocap

#endif
