// SPDX-License-Identifier: BSD-3-Clause
#include "Index/IndexGroupCheck.h"

#include "Index/IndexFormat.h"
#include "Index/IndexStorage.h"
#include "Index/InvertedIndex.h"

#include <algorithm>
#include <cstring>

namespace mocap
{
namespace
{
using format::FailAt;

// The checks of one group's arrays that a file must pass before a query reads them: every
// number within range and consistent with the documents, as the builder would have written.
class GroupCheck
{
public:
  GroupCheck(const IndexStorage& storage, std::string path, const InvertedIndex& index,
    ArrayView<std::uint32_t> starts, ArrayView<std::uint32_t> listOffsets,
    std::shared_ptr<const std::vector<int>> frameCounts, ListCheck lists)
    : Storage(storage)
    , Path(std::move(path))
    , Index(index)
    , Starts(starts)
    , ListOffsets(listOffsets)
    , FrameCounts(std::move(frameCounts))
    , Lists(lists)
  {
  }

  bool operator()(Diagnostics& diagnostics) const
  {
    return this->Sound() || this->Locate(diagnostics);
  }

private:
  // Every check of Locate, in passes without branches over whole arrays (a query may wait for
  // it): true for the arrays a builder writes.
  bool Sound() const
  {
    const std::uint32_t segments = this->Index.SegmentCount();
    const std::vector<int>& frames = *this->FrameCounts;
    const std::size_t documents = frames.size();
    const std::uint32_t limit = std::uint32_t(1) << this->Index.FeatureCount();
    if (this->Starts.front() != 0 || this->Starts.back() != segments ||
      this->ListOffsets.front() != 0 || this->ListOffsets.back() != segments)
    {
      return false;
    }
    const std::uint32_t* codes = this->Index.SegmentCodes().data();
    const std::uint32_t* starts = this->Index.SegmentStarts().data();
    const std::uint32_t* owners = this->Index.SegmentDocuments().data();
    // Documents never decrease over the segments, so the segments of each document, whose first
    // and last name it, are exactly those its starts give; a document's first segment starts at
    // frame 0 and its last before its end; within it, starts increase and codes change.
    bool bad = false;
    for (std::size_t d = 0; d < documents; ++d)
    {
      const std::uint32_t first = this->Starts[d], end = this->Starts[d + 1];
      bad |= end < first || (end > first) != (frames[d] > 0);
      if (end > first && end <= segments)
      {
        bad |= owners[first] != d || owners[end - 1] != d || starts[first] != 0 ||
          starts[end - 1] >= static_cast<std::uint32_t>(frames[d]);
      }
    }
    std::uint32_t wrong = segments > 0 && codes[0] >= limit;
    for (std::uint32_t s = 1; s < segments; ++s)
    {
      const std::uint32_t same = owners[s] == owners[s - 1];
      wrong |= (owners[s] < owners[s - 1]) | (codes[s] >= limit) |
        (same & ((starts[s] <= starts[s - 1]) | (codes[s] == codes[s - 1])));
    }
    if (bad || wrong)
    {
      return false;
    }
    // Offsets that never decrease, and each segment the next entry of its code's list.
    for (std::uint32_t code = 0; code < limit; ++code)
    {
      wrong |= this->ListOffsets[code + 1] < this->ListOffsets[code];
    }
    if (wrong)
    {
      return false;
    }
    const std::uint32_t* offsets = this->ListOffsets.data();
    const std::uint32_t* entries = this->Index.List(0).data();
    if (this->Lists == ListCheck::Bounds)
    {
      for (std::uint32_t code = 0; code < limit; ++code)
      {
        const std::uint32_t begin = offsets[code], end = offsets[code + 1];
        wrong |= begin < end && entries[begin] >= segments;
        for (std::uint32_t e = begin + 1; e < end; ++e)
        {
          wrong |= (entries[e] >= segments) | (entries[e] <= entries[e - 1]);
        }
      }
      return !wrong;
    }
    std::vector<std::uint32_t> next(this->ListOffsets.begin(), this->ListOffsets.end() - 1);
    for (std::uint32_t s = 0; s < segments; ++s)
    {
      const std::uint32_t code = codes[s];
      const std::uint32_t at = next[code]++;
      wrong |= (at >= offsets[code + 1]) | (entries[std::min(at, segments - 1)] != s);
    }
    return !wrong;
  }

  // The first value a builder would not have written, reported by its byte.
  bool Locate(Diagnostics& diagnostics) const
  {
    const std::uint32_t segments = this->Index.SegmentCount();
    const std::vector<int>& frames = *this->FrameCounts;
    const std::size_t documents = frames.size();
    if (this->Starts.front() != 0 || this->Starts.back() != segments)
    {
      return this->Fail(diagnostics, &this->Starts.front(),
        "document starts from 0 to the segment count " + std::to_string(segments), "other values");
    }
    const ArrayView<std::uint32_t> codes = this->Index.SegmentCodes();
    const ArrayView<std::uint32_t> starts = this->Index.SegmentStarts();
    const ArrayView<std::uint32_t> owners = this->Index.SegmentDocuments();
    const std::uint32_t limit = std::uint32_t(1) << this->Index.FeatureCount();
    // Every start is checked before any is used to index the segment arrays.
    for (std::size_t d = 0; d < documents; ++d)
    {
      // A document has segments exactly when it has frames, and starts never decrease.
      const std::uint32_t first = this->Starts[d], end = this->Starts[d + 1];
      if (end < first || (end > first) != (frames[d] > 0))
      {
        return this->Fail(diagnostics, &this->Starts[d + 1],
          "document starts that never decrease, giving segments to the documents with frames",
          "start " + std::to_string(end) + " after " + std::to_string(first) + " for document " +
            std::to_string(d) + " of " + std::to_string(frames[d]) + " frames");
      }
    }
    for (std::size_t d = 0; d < documents; ++d)
    {
      const std::uint32_t first = this->Starts[d], end = this->Starts[d + 1];
      for (std::uint32_t s = first; s < end; ++s)
      {
        // Segments are maximal runs: the first starts at frame 0, starts increase, and
        // neighbours differ in code.
        const bool head = s == first;
        if (codes[s] >= limit || starts[s] >= static_cast<std::uint32_t>(frames[d]) ||
          (head && starts[s] != 0) ||
          (!head && (starts[s] <= starts[s - 1] || codes[s] == codes[s - 1])) || owners[s] != d)
        {
          return this->Fail(diagnostics, &starts[s],
            "segments of increasing start frames within the document and codes within range, "
            "neighbours differing",
            "segment " + std::to_string(s));
        }
      }
    }
    // The lists hold, code by code, exactly the segments of that code in increasing order: one
    // pass over the segments, each taking the next entry of its code's list (sequential reads,
    // where checking each entry's code would read the codes at random).
    if (this->ListOffsets.front() != 0 || this->ListOffsets.back() != segments)
    {
      return this->Fail(diagnostics, &this->ListOffsets.front(),
        "list offsets from 0 to the segment count " + std::to_string(segments), "other values");
    }
    for (std::uint32_t code = 0; code < limit; ++code)
    {
      if (this->ListOffsets[code + 1] < this->ListOffsets[code])
      {
        return this->Fail(diagnostics, &this->ListOffsets[code + 1],
          "list offsets that never decrease",
          "offset " + std::to_string(this->ListOffsets[code + 1]) + " after " +
            std::to_string(this->ListOffsets[code]));
      }
    }
    const std::uint32_t* entries = this->Index.List(0).data();
    if (this->Lists == ListCheck::Bounds)
    {
      for (std::uint32_t code = 0; code < limit; ++code)
      {
        for (std::uint32_t e = this->ListOffsets[code]; e < this->ListOffsets[code + 1]; ++e)
        {
          if (entries[e] >= segments ||
            (e > this->ListOffsets[code] && entries[e] <= entries[e - 1]))
          {
            return this->Fail(diagnostics, &entries[e],
              "the list of code " + std::to_string(code) + " to hold increasing segments below " +
                std::to_string(segments),
              "segment " + std::to_string(entries[e]));
          }
        }
      }
      return true;
    }
    std::vector<std::uint32_t> next(this->ListOffsets.begin(), this->ListOffsets.end() - 1);
    for (std::uint32_t s = 0; s < segments; ++s)
    {
      const std::uint32_t code = codes[s];
      if (next[code] == this->ListOffsets[code + 1] || entries[next[code]] != s)
      {
        const bool ended = next[code] == this->ListOffsets[code + 1];
        return this->Fail(diagnostics, ended ? &this->ListOffsets[code + 1] : &entries[next[code]],
          "the list of code " + std::to_string(code) + " to hold segment " + std::to_string(s) +
            " next (each list the segments of its code, in order)",
          ended ? "the end of the list" : "segment " + std::to_string(entries[next[code]]));
      }
      ++next[code];
    }
    return true;
  }

  bool Fail(Diagnostics& diagnostics, const void* at, const std::string& expected,
    const std::string& found) const
  {
    return FailAt(diagnostics, this->Path, this->Storage.OffsetOf(at), expected, found);
  }

  const IndexStorage& Storage;
  std::string Path;
  InvertedIndex Index; // views, as the database's
  ArrayView<std::uint32_t> Starts;
  ArrayView<std::uint32_t> ListOffsets;
  std::shared_ptr<const std::vector<int>> FrameCounts;
  ListCheck Lists;
};
}

std::function<bool(Diagnostics&)> GroupArraysCheck(const IndexStorage& storage, std::string path,
  const InvertedIndex& index, ArrayView<std::uint32_t> starts, ArrayView<std::uint32_t> listOffsets,
  std::shared_ptr<const std::vector<int>> frameCounts, ListCheck lists)
{
  return GroupCheck(
    storage, std::move(path), index, starts, listOffsets, std::move(frameCounts), lists);
}

} // namespace mocap
