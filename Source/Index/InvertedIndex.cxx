// SPDX-License-Identifier: BSD-3-Clause
#include "Index/InvertedIndex.h"

namespace mocap
{

InvertedIndex::InvertedIndex(int featureCount)
  : Features(featureCount)
  , Lists(std::size_t(1) << featureCount)
{
}

std::uint32_t InvertedIndex::AppendDocument(const std::vector<Segment>& segments)
{
  const std::uint32_t first = this->SegmentCount();
  for (const Segment& segment : segments)
  {
    const auto code = static_cast<std::uint32_t>(segment.Code);
    this->Lists[code].push_back(this->SegmentCount());
    this->Codes.push_back(code);
    this->Starts.push_back(static_cast<std::uint32_t>(segment.StartFrame));
    this->Documents.push_back(this->DocumentCount);
  }
  ++this->DocumentCount;
  return first;
}

void InvertedIndex::Compact()
{
  this->Codes.shrink_to_fit();
  this->Starts.shrink_to_fit();
  this->Documents.shrink_to_fit();
  for (auto& list : this->Lists)
  {
    list.shrink_to_fit();
  }
}

const std::vector<std::uint32_t>& InvertedIndex::List(std::uint32_t code) const
{
  static const std::vector<std::uint32_t> empty;
  return code < this->Lists.size() ? this->Lists[code] : empty;
}

std::size_t InvertedIndex::MemoryBytes() const
{
  std::size_t bytes =
    (this->Codes.capacity() + this->Starts.capacity() + this->Documents.capacity()) *
    sizeof(std::uint32_t);
  for (const auto& list : this->Lists)
  {
    bytes += list.capacity() * sizeof(std::uint32_t) + sizeof(list);
  }
  return bytes;
}

} // namespace mocap
