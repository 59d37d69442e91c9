// SPDX-License-Identifier: BSD-3-Clause
#include "Index/InvertedIndex.h"

namespace mocap
{

InvertedIndex::InvertedIndex(int featureCount)
  : Features(featureCount)
  , OwnedLists(std::size_t(1) << featureCount)
{
}

InvertedIndex::InvertedIndex(const InvertedIndex& other)
{
  *this = other;
}

InvertedIndex& InvertedIndex::operator=(const InvertedIndex& other)
{
  if (this != &other)
  {
    this->Features = other.Features;
    this->Viewed = other.Viewed;
    this->Codes = other.Codes;
    this->Starts = other.Starts;
    this->Documents = other.Documents;
    this->ListOffsets = other.ListOffsets;
    this->ListEntries = other.ListEntries;
    this->DocumentCount = other.DocumentCount;
    this->OwnedCodes = other.OwnedCodes;
    this->OwnedStarts = other.OwnedStarts;
    this->OwnedDocuments = other.OwnedDocuments;
    this->OwnedLists = other.OwnedLists;
    if (!this->Viewed)
    {
      this->ViewOwned();
    }
  }
  return *this;
}

InvertedIndex InvertedIndex::View(int featureCount, std::uint32_t documentCount,
  ArrayView<std::uint32_t> codes, ArrayView<std::uint32_t> starts,
  ArrayView<std::uint32_t> documents, ArrayView<std::uint32_t> listOffsets,
  ArrayView<std::uint32_t> listEntries)
{
  InvertedIndex index;
  index.Features = featureCount;
  index.Viewed = true;
  index.Codes = codes;
  index.Starts = starts;
  index.Documents = documents;
  index.ListOffsets = listOffsets;
  index.ListEntries = listEntries;
  index.DocumentCount = documentCount;
  return index;
}

void InvertedIndex::Own()
{
  this->OwnedCodes = this->Codes.Copy();
  this->OwnedStarts = this->Starts.Copy();
  this->OwnedDocuments = this->Documents.Copy();
  this->OwnedLists.assign(std::size_t(1) << this->Features, {});
  for (std::size_t code = 0; code + 1 < this->ListOffsets.size(); ++code)
  {
    this->OwnedLists[code].assign(this->ListEntries.begin() + this->ListOffsets[code],
      this->ListEntries.begin() + this->ListOffsets[code + 1]);
  }
  this->Viewed = false;
  this->ListOffsets = {};
  this->ListEntries = {};
  this->ViewOwned();
}

void InvertedIndex::ViewOwned()
{
  this->Codes = this->OwnedCodes;
  this->Starts = this->OwnedStarts;
  this->Documents = this->OwnedDocuments;
}

std::uint32_t InvertedIndex::AppendDocument(const std::vector<Segment>& segments)
{
  if (this->Viewed)
  {
    this->Own();
  }
  const std::uint32_t first = this->SegmentCount();
  for (const Segment& segment : segments)
  {
    const auto code = static_cast<std::uint32_t>(segment.Code);
    this->OwnedLists[code].push_back(static_cast<std::uint32_t>(this->OwnedCodes.size()));
    this->OwnedCodes.push_back(code);
    this->OwnedStarts.push_back(static_cast<std::uint32_t>(segment.StartFrame));
    this->OwnedDocuments.push_back(this->DocumentCount);
  }
  ++this->DocumentCount;
  this->ViewOwned();
  return first;
}

void InvertedIndex::Compact()
{
  this->OwnedCodes.shrink_to_fit();
  this->OwnedStarts.shrink_to_fit();
  this->OwnedDocuments.shrink_to_fit();
  for (auto& list : this->OwnedLists)
  {
    list.shrink_to_fit();
  }
  if (!this->Viewed)
  {
    this->ViewOwned();
  }
}

ArrayView<std::uint32_t> InvertedIndex::List(std::uint32_t code) const
{
  if (this->Viewed)
  {
    return code + 1 < this->ListOffsets.size()
      ? ArrayView<std::uint32_t>(this->ListEntries.data() + this->ListOffsets[code],
          this->ListOffsets[code + 1] - this->ListOffsets[code])
      : ArrayView<std::uint32_t>();
  }
  return code < this->OwnedLists.size() ? ArrayView<std::uint32_t>(this->OwnedLists[code])
                                        : ArrayView<std::uint32_t>();
}

void InvertedIndex::Lists(
  std::vector<std::uint32_t>& offsets, std::vector<std::uint32_t>& entries) const
{
  const std::size_t codes = std::size_t(1) << this->Features;
  offsets.assign(1, 0);
  entries.clear();
  entries.reserve(this->SegmentCount());
  for (std::size_t code = 0; code < codes; ++code)
  {
    const ArrayView<std::uint32_t> list = this->List(static_cast<std::uint32_t>(code));
    entries.insert(entries.end(), list.begin(), list.end());
    offsets.push_back(static_cast<std::uint32_t>(entries.size()));
  }
}

std::size_t InvertedIndex::MemoryBytes() const
{
  std::size_t bytes =
    (this->OwnedCodes.capacity() + this->OwnedStarts.capacity() + this->OwnedDocuments.capacity()) *
    sizeof(std::uint32_t);
  for (const auto& list : this->OwnedLists)
  {
    bytes += list.capacity() * sizeof(std::uint32_t) + sizeof(list);
  }
  return bytes;
}

} // namespace mocap
