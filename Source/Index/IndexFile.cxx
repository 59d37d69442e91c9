// SPDX-License-Identifier: BSD-3-Clause
// Reading an index file (IndexFile.h): mapped, its metadata parsed, its sections placed as views
// and checked on first use (or all at once).
#include "Index/IndexFile.h"

#include "Index/IndexFormat.h"
#include "Index/IndexGroupCheck.h"
#include "Index/IndexStorage.h"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <memory>
#include <unordered_set>
namespace mocap
{
namespace
{
using format::DocumentEntryBytes;
using format::DocumentsLayout;
using format::FailAt;
using format::GroupLayout;
using format::LayOutDocuments;
using format::LayOutGroup;
using format::Magic;
using format::NoRoleAssignment;
using format::PaddingAfter;

class Reader
{
public:
  Reader(std::string_view bytes, std::size_t base, std::string_view path, Diagnostics& diagnostics)
    : Bytes(bytes)
    , Base(base)
    , Path(path)
    , Sink(diagnostics)
  {
  }
  template <typename T>
  bool Get(T& value, std::string_view what)
  {
    this->FieldStart = this->At;
    if (!this->Need(sizeof(T), what))
    {
      return false;
    }
    std::memcpy(&value, this->Bytes.data() + this->At, sizeof(T));
    this->At += sizeof(T);
    return true;
  }
  bool GetString(std::string& text, std::string_view what)
  {
    std::uint32_t size = 0;
    if (!this->Get(size, what) || !this->Need(size, what))
    {
      return false;
    }
    text.assign(this->Bytes.data() + this->At, size);
    this->At += size;
    return true;
  }
  /// A string's bytes, viewed.
  bool GetView(std::string_view& text, std::string_view what)
  {
    std::uint32_t size = 0;
    if (!this->Get(size, what) || !this->Need(size, what))
    {
      return false;
    }
    text = this->Bytes.substr(this->At, size);
    this->At += size;
    return true;
  }
  bool Skip(std::size_t count, std::string_view what)
  {
    this->FieldStart = this->At;
    if (!this->Need(count, what))
    {
      return false;
    }
    this->At += count;
    return true;
  }
  std::string_view Viewed() const { return this->Bytes; }
  /// An error about the value of the field read last, located at its first byte.
  bool Fail(std::string_view expected, std::string_view found)
  {
    return this->FailAt(this->FieldStart, expected, found);
  }
  /// An error located at byte `at` of this reader's bytes.
  bool FailAt(std::size_t at, std::string_view expected, std::string_view found)
  {
    return mocap::FailAt(this->Sink, this->Path, this->Base + at, expected, found);
  }
  bool AtEnd() const { return this->At == this->Bytes.size(); }
  std::size_t Offset() const { return this->At; }
  std::size_t Remaining() const { return this->Bytes.size() - this->At; }

private:
  bool Need(std::size_t count, std::string_view what)
  {
    return this->Bytes.size() - this->At >= count || this->Short(count, what);
  }
  [[gnu::noinline, gnu::cold]] bool Short(std::size_t count, std::string_view what)
  {
    return this->FailAt(this->At, std::string(what) + " (" + std::to_string(count) + " bytes)",
      "end of data after " + std::to_string(this->Bytes.size() - this->At) + " bytes");
  }

  std::string_view Bytes;
  std::size_t Base;
  std::size_t At = 0;
  std::size_t FieldStart = 0;
  std::string_view Path;
  Diagnostics& Sink;
};

// The metadata at the head of the payload: groups, roles, the documents' count and pool size,
// then per group its segment count and the traces flag, from which the sections' places follow
// (DocumentsLayout, GroupLayout).
bool ParseMetadata(Reader& in, MotionDatabase& database,
  std::vector<std::shared_ptr<const RoleAssignment>>& assignments, std::uint32_t& documentCount,
  std::uint64_t& poolBytes, std::vector<std::uint32_t>& segmentCounts, bool& hasTraces)
{
  std::uint8_t variant = 0;
  std::string fingerprint;
  std::uint32_t groupCount = 0;
  if (!in.Get(variant, "the quirk variant"))
  {
    return false;
  }
  if (variant > 1)
  {
    return in.Fail("quirk variant 0 or 1", std::to_string(variant));
  }
  if (!in.GetString(fingerprint, "the feature definitions") ||
    !in.Get(groupCount, "the group count"))
  {
    return false;
  }
  std::vector<std::string> specs;
  for (std::uint32_t g = 0; g < groupCount; ++g)
  {
    std::string name;
    if (!in.GetString(name, "a group name"))
    {
      return false;
    }
    specs.push_back(name);
  }
  Diagnostics configure;
  if (!database.Configure(specs, 'A', static_cast<QuirkVariant>(variant), configure))
  {
    return in.Fail("feature groups this build knows", "'" + configure.FirstError() + "'");
  }
  if (database.Fingerprint() != fingerprint)
  {
    return in.Fail("the feature definitions of this build (the index was built with other "
                   "features or thresholds; rebuild it with mocap index)",
      "different definitions");
  }
  std::uint32_t assignmentCount = 0;
  if (!in.Get(assignmentCount, "the role assignment count"))
  {
    return false;
  }
  for (std::uint32_t a = 0; a < assignmentCount; ++a)
  {
    auto assignment = std::make_shared<RoleAssignment>();
    if (!in.GetString(assignment->Convention, "a role convention"))
    {
      return false;
    }
    for (std::string& joint : assignment->Joints)
    {
      if (!in.GetString(joint, "a role's joint name"))
      {
        return false;
      }
    }
    assignments.push_back(std::move(assignment));
  }
  if (!in.Get(documentCount, "the document count"))
  {
    return false;
  }
  // A document takes at least 68 bytes and a path byte: a count no payload could hold is refused
  // before anything is laid out by it.
  if (documentCount > in.Remaining() / (DocumentEntryBytes + 21))
  {
    return in.Fail("a document count the payload can hold", std::to_string(documentCount));
  }
  if (!in.Get(poolBytes, "the size of the documents' paths"))
  {
    return false;
  }
  if (poolBytes > in.Remaining() || poolBytes < documentCount)
  {
    return in.Fail("a size of the paths from the document count to what the payload can hold",
      std::to_string(poolBytes));
  }
  for (std::size_t g = 0; g < database.Groups.size(); ++g)
  {
    std::uint32_t segments = 0;
    if (!in.Get(segments, "a segment count"))
    {
      return false;
    }
    segmentCounts.push_back(segments);
  }
  std::uint8_t traces = 0;
  if (!in.Get(traces, "the traces flag"))
  {
    return false;
  }
  if (traces > 1)
  {
    return in.Fail("a traces flag of 0 or 1", std::to_string(traces));
  }
  hasTraces = traces == 1;
  return true;
}

// The entries and paths of an index file's documents, each checked, by its blocks and values,
// when its document is built.
class DocumentEntries
{
public:
  DocumentEntries(std::shared_ptr<const IndexStorage> storage, const DocumentsLayout& layout,
    std::vector<std::shared_ptr<const RoleAssignment>> assignments)
    : Storage(std::move(storage))
    , Layout(layout)
    , Assignments(std::move(assignments))
  {
  }

  // Document d's entry, checked, with views of its paths and where they lie in the pool.
  bool View(std::size_t d, std::string_view& path, std::string_view& skeletonPath,
    std::uint64_t& poolAt, std::uint32_t& assignment, RecordingStamp& stamp,
    Diagnostics& diagnostics) const
  {
    const IndexStorage& storage = *this->Storage;
    const std::size_t at = this->Layout.Entries + DocumentEntryBytes * d;
    if (!storage.Verify(at, DocumentEntryBytes, diagnostics))
    {
      return false;
    }
    const char* entry = storage.Bytes().data() + at;
    std::uint32_t pathBytes = 0, skeletonBytes = 0, reserved = 0;
    std::memcpy(&poolAt, entry, 8);
    std::memcpy(&pathBytes, entry + 8, 4);
    std::memcpy(&skeletonBytes, entry + 12, 4);
    std::memcpy(&assignment, entry + 16, 4);
    std::memcpy(&reserved, entry + 20, 4);
    std::memcpy(&stamp.Bytes, entry + 24, 8);
    std::memcpy(&stamp.Modified, entry + 32, 8);
    std::memcpy(&stamp.Hash, entry + 40, 8);
    const std::string document = "document " + std::to_string(d);
    const std::uint64_t pool = this->Layout.End - this->Layout.Pool;
    if (poolAt > pool || pathBytes == 0 || std::uint64_t(pathBytes) + skeletonBytes > pool - poolAt)
    {
      return this->Fail(diagnostics, at,
        "paths within the pool's " + std::to_string(pool) + " bytes, the document's not empty",
        document + " with " + std::to_string(pathBytes) + " and " + std::to_string(skeletonBytes) +
          " bytes at " + std::to_string(poolAt));
    }
    if (assignment != NoRoleAssignment && assignment >= this->Assignments.size())
    {
      return this->Fail(diagnostics, at + 16,
        "a role assignment number below " + std::to_string(this->Assignments.size()),
        document + " with " + std::to_string(assignment));
    }
    if (reserved != 0)
    {
      return this->Fail(diagnostics, at + 20, "reserved bytes 0", std::to_string(reserved));
    }
    const std::size_t pathAt = this->Layout.Pool + static_cast<std::size_t>(poolAt);
    if (!storage.Verify(pathAt, std::size_t(pathBytes) + skeletonBytes, diagnostics))
    {
      return false;
    }
    path = storage.Bytes().substr(pathAt, pathBytes);
    skeletonPath = storage.Bytes().substr(pathAt + pathBytes, skeletonBytes);
    std::uint64_t hash = 0;
    std::memcpy(&hash, storage.Bytes().data() + this->Layout.PathHashes + 8 * d, 8);
    // The checksum proves the bytes are those written, not that a writer told the truth: every
    // value is held to what a build could have produced.
    if (path.find('\0') != std::string_view::npos ||
      skeletonPath.find('\0') != std::string_view::npos || IndexChecksum(path) != hash)
    {
      return this->Fail(diagnostics, pathAt, "a document path without NUL bytes, of its hash",
        document + " " + Quote(path, false));
    }
    return true;
  }

  bool Build(std::size_t d, IndexedDocument& document, Diagnostics& diagnostics) const
  {
    std::string_view path, skeletonPath;
    std::uint64_t poolAt = 0;
    std::uint32_t assignment = 0;
    if (!this->View(d, path, skeletonPath, poolAt, assignment, document.Stamp, diagnostics))
    {
      return false;
    }
    document.Path = path;
    document.SkeletonPath = skeletonPath;
    std::memcpy(
      &document.FrameCount, this->Storage->Bytes().data() + this->Layout.FrameCounts + 4 * d, 4);
    std::memcpy(
      &document.FrameRate, this->Storage->Bytes().data() + this->Layout.FrameRates + 8 * d, 8);
    if (assignment != NoRoleAssignment)
    {
      document.Roles = this->Assignments[assignment];
    }
    return true;
  }

  // Every entry, as a whole open checks them: also the paths laid in the pool one after another,
  // filling it, and no path indexed twice.
  bool CheckAll(std::size_t documents, Diagnostics& diagnostics) const
  {
    std::unordered_set<std::string_view> paths(documents);
    std::uint64_t next = 0;
    for (std::size_t d = 0; d < documents; ++d)
    {
      std::string_view path, skeletonPath;
      std::uint64_t poolAt = 0;
      std::uint32_t assignment = 0;
      RecordingStamp stamp;
      if (!this->View(d, path, skeletonPath, poolAt, assignment, stamp, diagnostics))
      {
        return false;
      }
      if (poolAt != next)
      {
        return this->Fail(diagnostics, this->Layout.Entries + DocumentEntryBytes * d,
          "the paths of document " + std::to_string(d) + " at byte " + std::to_string(next) +
            " of the pool, after those before",
          "byte " + std::to_string(poolAt));
      }
      next += path.size() + skeletonPath.size();
      if (!paths.insert(path).second)
      {
        return this->Fail(diagnostics, this->Layout.Pool + static_cast<std::size_t>(poolAt),
          "a document path, not empty and not indexed before",
          "document " + std::to_string(d) + " " + Quote(path, false));
      }
    }
    if (next != this->Layout.End - this->Layout.Pool)
    {
      return this->Fail(diagnostics, this->Layout.Pool + static_cast<std::size_t>(next),
        "the end of the documents' paths",
        std::to_string(this->Layout.End - this->Layout.Pool - next) + " more bytes");
    }
    return true;
  }

private:
  bool Fail(Diagnostics& diagnostics, std::size_t at, const std::string& expected,
    const std::string& found) const
  {
    return FailAt(diagnostics, this->Storage->Path(), at, expected, found);
  }

  std::shared_ptr<const IndexStorage> Storage;
  DocumentsLayout Layout;
  std::vector<std::shared_ptr<const RoleAssignment>> Assignments;
};

// The documents' section at `layout`: the columns an opening reads verified and held to `limits`,
// each document checked when it is built (every one now, opened whole). The table keeps the
// storage alive.
bool PlaceDocuments(const std::shared_ptr<IndexStorage>& storage, const DocumentsLayout& layout,
  std::uint32_t documents, std::vector<std::shared_ptr<const RoleAssignment>> assignments,
  const InputLimits& limits, IndexOpening opening, std::size_t payloadEnd, MotionDatabase& database,
  std::shared_ptr<const StoredDocuments>& placed, Diagnostics& diagnostics)
{
  if (layout.End > payloadEnd)
  {
    return FailAt(diagnostics, storage->Path(), payloadEnd,
      "the documents up to byte " + std::to_string(layout.End), "the end of the payload");
  }
  if (!storage->Verify(layout.FrameCounts, layout.Entries - layout.FrameCounts, diagnostics))
  {
    return false;
  }
  auto stored = std::make_shared<StoredDocuments>();
  stored->FrameCounts.resize(documents);
  stored->FrameRates.resize(documents);
  const char* bytes = storage->Bytes().data();
  if (documents > 0) // an empty vector's data() may be null, which memcpy must not see
  {
    std::memcpy(stored->FrameCounts.data(), bytes + layout.FrameCounts, 4 * std::size_t(documents));
    std::memcpy(stored->FrameRates.data(), bytes + layout.FrameRates, 8 * std::size_t(documents));
  }
  stored->PathHashes = reinterpret_cast<const std::uint64_t*>(bytes + layout.PathHashes);
  // As the readers held them.
  for (std::uint32_t d = 0; d < documents; ++d)
  {
    const std::int64_t frames = static_cast<std::uint32_t>(stored->FrameCounts[d]);
    const double rate = stored->FrameRates[d];
    if (frames > limits.MaximumFrames || !limits.CheckFrameRate(rate, "").empty())
    {
      return FailAt(diagnostics, storage->Path(),
        frames > limits.MaximumFrames ? layout.FrameCounts + 4 * d : layout.FrameRates + 8 * d,
        "a frame count of " + limits.Describe(limits.MaximumFrames, "frames", InputRanges::Frames) +
          " and a frame rate from " + QuoteNumber(InputLimits::MinimumFrameRate) + " to " +
          QuoteNumber(limits.MaximumFrameRate) + " Hz (" + limits.NameOf(InputRanges::FrameRate) +
          ")",
        "document " + std::to_string(d) + " with " + std::to_string(frames) + " frames at " +
          QuoteNumber(rate) + " Hz");
    }
  }
  const auto entries =
    std::make_shared<const DocumentEntries>(storage, layout, std::move(assignments));
  if (opening == IndexOpening::Whole && !entries->CheckAll(documents, diagnostics))
  {
    return false;
  }
  stored->Build = [entries](std::size_t d, IndexedDocument& document, Diagnostics& diagnostics)
  { return entries->Build(d, document, diagnostics); };
  database.Documents = DocumentTable(stored);
  placed = std::move(stored);
  return true;
}

ArrayView<std::uint32_t> ArrayAt(const IndexStorage& storage, std::size_t offset, std::size_t count)
{
  return { reinterpret_cast<const std::uint32_t*>(storage.Bytes().data() + offset), count };
}

// Places the groups' arrays and the traces after the metadata ending at `offset`, as views of
// `storage`, each group a section checked on first use; false when the file is too short for
// them. Returns where the payload ends.
bool PlaceSections(const std::shared_ptr<IndexStorage>& storage, std::size_t offset,
  const std::shared_ptr<const StoredDocuments>& stored,
  const std::vector<std::uint32_t>& segmentCounts, bool hasTraces, std::size_t payloadEnd,
  IndexOpening opening, MotionDatabase& database, Diagnostics& diagnostics)
{
  const auto documents = static_cast<std::uint32_t>(stored->FrameCounts.size());
  // A copy: the checks live in the storage, which the documents' table keeps alive.
  const auto frameCounts = std::make_shared<const std::vector<int>>(stored->FrameCounts);
  const auto tooShort = [&](std::size_t needed, const std::string& what)
  {
    diagnostics.Error(storage->Path(), 0,
      "byte " + std::to_string(payloadEnd) + ": expected " + what + " up to byte " +
        std::to_string(needed) + ", found the end of the payload");
    return false;
  };
  for (std::size_t g = 0; g < database.Groups.size(); ++g)
  {
    FeatureGroupIndex& group = database.Groups[g];
    const int features = group.Index.FeatureCount();
    const std::uint32_t segments = segmentCounts[g];
    const GroupLayout layout = LayOutGroup(offset, documents, segments, features);
    if (layout.End > payloadEnd)
    {
      return tooShort(layout.End, "the segments of group " + group.Name);
    }
    const ArrayView<std::uint32_t> starts = ArrayAt(*storage, layout.Starts, documents + 1);
    const ArrayView<std::uint32_t> listOffsets =
      ArrayAt(*storage, layout.ListOffsets, (std::size_t(1) << features) + 1);
    group.Index =
      InvertedIndex::View(features, documents, ArrayAt(*storage, layout.Codes, segments),
        ArrayAt(*storage, layout.Frames, segments), ArrayAt(*storage, layout.Documents, segments),
        listOffsets, ArrayAt(*storage, layout.ListEntries, segments));
    group.Starts = starts.Copy();
    group.Section = storage->AddSection(layout.Starts, layout.End - layout.Starts,
      GroupArraysCheck(*storage, storage->Path(), group.Index, starts, listOffsets, frameCounts,
        opening == IndexOpening::Whole ? ListCheck::Exact : ListCheck::Bounds));
    offset = layout.End;
  }
  if (hasTraces)
  {
    offset += PaddingAfter(offset);
    const int features = static_cast<int>(database.TraceFeatures.Features.size());
    database.Traces.reserve(documents);
    for (std::uint32_t d = 0; d < documents; ++d)
    {
      FeatureTrace trace;
      trace.Features = features;
      trace.Columns = TraceColumns((*frameCounts)[d], stored->FrameRates[d]);
      trace.Stride = FeatureTrace::StrideOf(features);
      const std::size_t size = std::size_t(trace.Columns) * trace.Stride;
      if (offset + size > payloadEnd)
      {
        return tooShort(offset + size, "the trace of document " + std::to_string(d));
      }
      trace.Viewed = reinterpret_cast<const std::uint8_t*>(storage->Bytes().data() + offset);
      database.Traces.push_back(trace);
      offset += size;
    }
    // Their envelopes (TraceEnvelopes), each checked when a query reads it.
    offset += PaddingAfter(offset);
    database.Envelopes.reserve(documents);
    for (std::uint32_t d = 0; d < documents; ++d)
    {
      FeatureTrace envelopes;
      envelopes.Features = features;
      envelopes.Columns = 2 * EnvelopeBlocks(database.Traces[d].Columns);
      envelopes.Stride = database.Traces[d].Stride;
      const std::size_t size = std::size_t(envelopes.Columns) * envelopes.Stride;
      if (offset + size > payloadEnd)
      {
        return tooShort(offset + size, "the trace envelopes of document " + std::to_string(d));
      }
      envelopes.Viewed = reinterpret_cast<const std::uint8_t*>(storage->Bytes().data() + offset);
      // Opened whole (verified), they must be what a build writes: a bound from a wrong
      // envelope would drop a hit unseen.
      if (opening == IndexOpening::Whole &&
        !std::equal(envelopes.Viewed, envelopes.Viewed + size,
          TraceEnvelopes(database.Traces[d]).Values.begin()))
      {
        diagnostics.Error(storage->Path(), 0,
          "byte " + std::to_string(offset) + ": expected the envelopes of document " +
            std::to_string(d) + "'s trace, found other values");
        return false;
      }
      database.Envelopes.push_back(envelopes);
      offset += size;
    }
  }
  if (offset != payloadEnd)
  {
    diagnostics.Error(storage->Path(), 0,
      "byte " + std::to_string(offset) + ": expected the end of the payload, found " +
        std::to_string(payloadEnd - offset) + " more bytes");
    return false;
  }
  return true;
}
// Opens the index in `storage`: header, block table and file checksum, then the metadata
// (verified and parsed), then the sections placed; with IndexOpening::Whole every block and
// section is checked too.
bool OpenDatabase(const std::shared_ptr<IndexStorage>& storage, MotionDatabase& database,
  Diagnostics& diagnostics, const InputLimits& limits, IndexOpening opening)
{
  database = MotionDatabase();
  const std::string_view bytes = storage->Bytes();
  const std::string& path = storage->Path();
  Reader header(bytes, 0, path, diagnostics);
  if (bytes.size() < 8 || std::memcmp(bytes.data(), Magic, 8) != 0)
  {
    diagnostics.Error(path, 0,
      "byte 0: expected a mocap index (magic MOCAPIDX), found " +
        Quote(bytes.substr(0, 8), bytes.empty()));
    return false;
  }
  std::uint64_t skipMagic = 0, payloadSize = 0;
  std::uint32_t version = 0, reserved = 0;
  if (!header.Get(skipMagic, "the magic") || !header.Get(version, "the format version"))
  {
    return false;
  }
  if (version != IndexFileVersion)
  {
    return header.Fail("index format version " + std::to_string(IndexFileVersion) +
        " (rebuild the index with this mocap)",
      "version " + std::to_string(version));
  }
  if (!header.Get(reserved, "reserved bytes") || !header.Get(payloadSize, "the payload size"))
  {
    return false;
  }
  // The size must be exactly header, payload, one checksum per block and the table's checksum.
  const std::uint64_t covered = IndexHeaderBytes + payloadSize;
  const std::uint64_t blocks = (covered + IndexBlockBytes - 1) / IndexBlockBytes;
  if (payloadSize > bytes.size() || bytes.size() != covered + 8 * blocks + 8)
  {
    return header.Fail(std::to_string(payloadSize) + " payload bytes, " + std::to_string(blocks) +
        (blocks == 1 ? " block checksum" : " block checksums") + " and a checksum",
      std::to_string(bytes.size() - std::min<std::size_t>(bytes.size(), IndexHeaderBytes)) +
        " bytes after the header (a truncated or padded file)");
  }
  const std::size_t tableAt = static_cast<std::size_t>(covered);
  std::uint64_t checksum = 0;
  std::memcpy(&checksum, bytes.data() + bytes.size() - 8, 8);
  if (checksum != BlockChecksum(bytes.data() + tableAt, 8 * blocks))
  {
    diagnostics.Error(path, 0,
      "byte " + std::to_string(bytes.size() - 8) +
        ": expected the checksum of the block checksums before it, found another (the file is "
        "damaged)");
    return false;
  }
  storage->SetBlockTable(tableAt, static_cast<std::size_t>(blocks), tableAt);
  if (!storage->Verify(0, IndexHeaderBytes, diagnostics))
  {
    return false;
  }
  if (reserved != 0)
  {
    diagnostics.Error(
      path, 0, "byte 12: expected reserved bytes 0, found " + std::to_string(reserved));
    return false;
  }
  // Opened whole, every block is verified before anything is parsed. Opened lazily, the
  // metadata's length follows from what it says: its blocks are verified after the parse, and a
  // damaged block, not the nonsense it may have parsed to, is what a failure reports.
  if (opening == IndexOpening::Whole && !storage->Verify(0, tableAt, diagnostics))
  {
    return false;
  }
  std::vector<std::shared_ptr<const RoleAssignment>> assignments;
  std::uint32_t documentCount = 0;
  std::uint64_t poolBytes = 0;
  std::vector<std::uint32_t> segmentCounts;
  bool hasTraces = false;
  Diagnostics parse;
  Reader in(bytes.substr(IndexHeaderBytes, payloadSize), IndexHeaderBytes, path, parse);
  const bool parsed =
    ParseMetadata(in, database, assignments, documentCount, poolBytes, segmentCounts, hasTraces);
  if (!storage->Verify(0, IndexHeaderBytes + in.Offset() + 1, diagnostics))
  {
    return false;
  }
  diagnostics.Append(parse);
  const DocumentsLayout documents =
    LayOutDocuments(IndexHeaderBytes + in.Offset(), documentCount, poolBytes);
  std::shared_ptr<const StoredDocuments> stored;
  if (!parsed ||
    !PlaceDocuments(storage, documents, documentCount, std::move(assignments), limits, opening,
      tableAt, database, stored, diagnostics) ||
    !PlaceSections(storage, documents.End, stored, segmentCounts, hasTraces, tableAt, opening,
      database, diagnostics))
  {
    return false;
  }
  database.Storage = storage;
  database.FileChecksum = checksum;
  return opening == IndexOpening::Lazy || database.CheckAll(diagnostics);
}
}
bool ParseDatabase(std::string_view bytes, std::string_view path, MotionDatabase& database,
  Diagnostics& diagnostics, const InputLimits& limits)
{
  return OpenDatabase(IndexStorage::Copy(bytes, std::string(path)), database, diagnostics, limits,
    IndexOpening::Whole);
}

bool LoadDatabase(const std::string& path, MotionDatabase& database, Diagnostics& diagnostics,
  IndexLocking locking, const InputLimits& limits, IndexOpening opening)
{
  IndexLock lock;
  if (locking == IndexLocking::Take && !lock.Acquire(path, IndexLockMode::Shared, diagnostics))
  {
    return false;
  }
  const std::shared_ptr<IndexStorage> storage = IndexStorage::Map(path, diagnostics);
  return storage && OpenDatabase(storage, database, diagnostics, limits, opening);
}

} // namespace mocap
