// SPDX-License-Identifier: BSD-3-Clause
#include "Index/IndexFile.h"

#include "Core/FileText.h"

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <memory>
#include <unistd.h>
#include <unordered_set>

namespace mocap
{

std::uint64_t IndexChecksum(std::string_view bytes, std::uint64_t state)
{
  // FNV-1a: each step is a bijection of the state, so any single changed byte changes the sum.
  std::uint64_t hash = state;
  for (char c : bytes)
  {
    hash ^= static_cast<unsigned char>(c);
    hash *= 1099511628211ull;
  }
  return hash;
}

namespace
{
constexpr char Magic[8] = { 'M', 'O', 'C', 'A', 'P', 'I', 'D', 'X' };
// A document without known roles (built from a motion in memory without a mapping).
constexpr std::uint32_t NoRoleAssignment = 0xffffffffu;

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
  void PutArray(const std::vector<std::uint32_t>& values)
  {
    this->Put(static_cast<std::uint32_t>(values.size()));
    this->Bytes.append(reinterpret_cast<const char*>(values.data()), values.size() * 4);
  }
  void PutBytes(const std::uint8_t* values, std::size_t count)
  {
    this->Bytes.append(reinterpret_cast<const char*>(values), count);
  }
  std::string Bytes;
};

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
  bool GetArray(std::vector<std::uint32_t>& values, std::size_t expected, std::string_view what)
  {
    std::uint32_t size = 0;
    if (!this->Get(size, what))
    {
      return false;
    }
    if (size != expected)
    {
      return this->Fail(
        std::string(what) + " of " + std::to_string(expected) + " entries", std::to_string(size));
    }
    if (!this->Need(std::size_t(size) * 4, what))
    {
      return false;
    }
    values.resize(size);
    if (size > 0) // memcpy from or to an empty vector's null data() is undefined
    {
      std::memcpy(values.data(), this->Bytes.data() + this->At, std::size_t(size) * 4);
    }
    this->At += std::size_t(size) * 4;
    return true;
  }
  bool GetBytes(std::vector<std::uint8_t>& values, std::size_t count, std::string_view what)
  {
    this->FieldStart = this->At;
    if (!this->Need(count, what))
    {
      return false;
    }
    values.assign(this->Bytes.data() + this->At, this->Bytes.data() + this->At + count);
    this->At += count;
    return true;
  }
  /// An error about the value of the field read last, located at its first byte.
  bool Fail(std::string_view expected, std::string_view found)
  {
    return this->FailAt(this->FieldStart, expected, found);
  }
  /// An error located at byte `at` of this reader's bytes.
  bool FailAt(std::size_t at, std::string_view expected, std::string_view found)
  {
    this->Sink.Error(this->Path, 0,
      "byte " + std::to_string(this->Base + at) + ": expected " + std::string(expected) +
        ", found " + std::string(found));
    return false;
  }
  bool AtEnd() const { return this->At == this->Bytes.size(); }
  std::size_t Offset() const { return this->At; }

private:
  bool Need(std::size_t count, std::string_view what)
  {
    if (this->Bytes.size() - this->At >= count)
    {
      return true;
    }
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

bool ParsePayload(Reader& in, MotionDatabase& database, const InputLimits& limits)
{
  std::unordered_set<std::string> paths;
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
  std::vector<std::shared_ptr<const RoleAssignment>> assignments;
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
  std::uint32_t documentCount = 0;
  if (!in.Get(documentCount, "the document count"))
  {
    return false;
  }
  for (std::uint32_t d = 0; d < documentCount; ++d)
  {
    IndexedDocument document;
    std::uint32_t frames = 0;
    if (!in.GetString(document.Path, "a document path") ||
      !in.GetString(document.SkeletonPath, "a skeleton path") || !in.Get(frames, "a frame count") ||
      !in.Get(document.FrameRate, "a frame rate"))
    {
      return false;
    }
    std::uint32_t assignment = 0;
    if (!in.Get(assignment, "a role assignment number") ||
      !in.Get(document.Stamp.Bytes, "the recording's size") ||
      !in.Get(document.Stamp.Modified, "the recording's modification time") ||
      !in.Get(document.Stamp.Hash, "the recording's hash"))
    {
      return false;
    }
    if (assignment != NoRoleAssignment && assignment >= assignments.size())
    {
      return in.Fail("a role assignment number below " + std::to_string(assignments.size()),
        "document " + std::to_string(d) + " with " + std::to_string(assignment));
    }
    if (assignment != NoRoleAssignment)
    {
      document.Roles = assignments[assignment];
    }
    // The checksum proves the bytes are those written, not that a writer told the truth: every
    // value is held to what the readers could have produced.
    if (static_cast<std::int64_t>(frames) > limits.MaximumFrames ||
      !limits.CheckFrameRate(document.FrameRate, "").empty())
    {
      return in.Fail("a frame count of " +
          InputLimits::Describe(limits.MaximumFrames, "frames", "--max-frames") +
          " and a frame rate from " + QuoteNumber(InputLimits::MinimumFrameRate) + " to " +
          QuoteNumber(limits.MaximumFrameRate) + " Hz (--max-rate)",
        "document " + std::to_string(d) + " with " + std::to_string(frames) + " frames at " +
          QuoteNumber(document.FrameRate) + " Hz");
    }
    if (document.Path.empty() || document.Path.find('\0') != std::string::npos ||
      !paths.insert(document.Path).second)
    {
      return in.Fail("a document path, not empty and not indexed before",
        "document " + std::to_string(d) + " " + Quote(document.Path, false));
    }
    document.FrameCount = static_cast<int>(frames);
    database.Documents.push_back(std::move(document));
  }
  for (FeatureGroupIndex& group : database.Groups)
  {
    std::uint32_t segments = 0;
    std::vector<std::uint32_t> starts, frames, codes;
    const std::size_t startsAt = in.Offset() + 4 + 4; // after the segment count and array size
    if (!in.Get(segments, "a segment count") ||
      !in.GetArray(starts, documentCount + 1, "document starts") ||
      !in.GetArray(frames, segments, "segment start frames") ||
      !in.GetArray(codes, segments, "segment codes"))
    {
      return false;
    }
    // Every start is checked before any is used to index the segment arrays.
    if (starts.front() != 0 || starts.back() != segments)
    {
      return in.Fail("document starts from 0 to the segment count", "other values");
    }
    for (std::uint32_t d = 0; d < documentCount; ++d)
    {
      // A document has segments exactly when it has frames, and starts never decrease.
      if (starts[d + 1] < starts[d] ||
        (starts[d + 1] > starts[d]) != (database.Documents[d].FrameCount > 0))
      {
        return in.FailAt(startsAt + 4 * (d + 1),
          "document starts that never decrease, giving segments to the documents with frames",
          "start " + std::to_string(starts[d + 1]) + " after " + std::to_string(starts[d]) +
            " for document " + std::to_string(d) + " of " +
            std::to_string(database.Documents[d].FrameCount) + " frames");
      }
    }
    const std::size_t framesAt = startsAt + 4 * (std::size_t(documentCount) + 1) + 4;
    const std::uint32_t limit = std::uint32_t(1) << group.Index.FeatureCount();
    for (std::uint32_t d = 0; d < documentCount; ++d)
    {
      std::vector<Segment> documentSegments;
      for (std::uint32_t s = starts[d]; s < starts[d + 1]; ++s)
      {
        // Segments are maximal runs: the first starts at frame 0, starts increase, and
        // neighbours differ in code.
        const bool first = s == starts[d];
        if (codes[s] >= limit ||
          frames[s] >= static_cast<std::uint32_t>(database.Documents[d].FrameCount) ||
          (first && frames[s] != 0) ||
          (!first && (frames[s] <= frames[s - 1] || codes[s] == codes[s - 1])))
        {
          return in.FailAt(framesAt + 4 * std::size_t(s),
            "segments of increasing start frames within the document and codes within range, "
            "neighbours differing",
            "segment " + std::to_string(s));
        }
        documentSegments.push_back({ static_cast<int>(frames[s]), 0, codes[s] });
      }
      group.Index.AppendDocument(documentSegments);
    }
    group.Starts = starts;
    group.Index.Compact();
  }
  // Traces: a flag, then per document its columns' bytes, every feature of every group (their
  // count follows from the document's frames and rate).
  std::uint8_t hasTraces = 0;
  if (!in.Get(hasTraces, "the traces flag"))
  {
    return false;
  }
  if (hasTraces > 1)
  {
    return in.Fail("a traces flag of 0 or 1", std::to_string(hasTraces));
  }
  const int features = static_cast<int>(database.TraceFeatures.Features.size());
  std::vector<std::uint8_t> bytes;
  for (std::uint32_t d = 0; hasTraces && d < documentCount; ++d)
  {
    const IndexedDocument& document = database.Documents[d];
    FeatureTrace trace =
      FeatureTrace::Zero(features, TraceColumns(document.FrameCount, document.FrameRate));
    if (!in.GetBytes(bytes, std::size_t(trace.Columns) * features, "a trace"))
    {
      return false;
    }
    for (int c = 0; c < trace.Columns; ++c)
    {
      std::copy(bytes.begin() + std::size_t(c) * features,
        bytes.begin() + std::size_t(c + 1) * features, trace.Column(c));
    }
    database.Traces.push_back(std::move(trace));
  }
  if (!in.AtEnd())
  {
    return in.Fail("the end of the payload", "more bytes");
  }
  return true;
}
}

std::string SerializeDatabase(const MotionDatabase& database)
{
  Writer payload;
  payload.Put(static_cast<std::uint8_t>(database.Variant));
  payload.PutString(database.Fingerprint());
  payload.Put(static_cast<std::uint32_t>(database.Groups.size()));
  for (const FeatureGroupIndex& group : database.Groups)
  {
    payload.PutString(group.Name);
  }
  // Each distinct role assignment once (a rig's documents share one), then the documents.
  std::vector<const RoleAssignment*> assignments;
  std::vector<std::uint32_t> assignmentOf;
  for (const IndexedDocument& document : database.Documents)
  {
    std::uint32_t index = NoRoleAssignment;
    if (document.Roles)
    {
      const auto same = std::find_if(assignments.begin(), assignments.end(),
        [&](const RoleAssignment* known) { return *known == *document.Roles; });
      index = static_cast<std::uint32_t>(same - assignments.begin());
      if (same == assignments.end())
      {
        assignments.push_back(document.Roles.get());
      }
    }
    assignmentOf.push_back(index);
  }
  payload.Put(static_cast<std::uint32_t>(assignments.size()));
  for (const RoleAssignment* assignment : assignments)
  {
    payload.PutString(assignment->Convention);
    for (const std::string& joint : assignment->Joints)
    {
      payload.PutString(joint);
    }
  }
  payload.Put(static_cast<std::uint32_t>(database.Documents.size()));
  for (std::size_t d = 0; d < database.Documents.size(); ++d)
  {
    const IndexedDocument& document = database.Documents[d];
    payload.PutString(document.Path);
    payload.PutString(document.SkeletonPath);
    payload.Put(static_cast<std::uint32_t>(document.FrameCount));
    payload.Put(document.FrameRate);
    payload.Put(assignmentOf[d]);
    payload.Put(document.Stamp.Bytes);
    payload.Put(document.Stamp.Modified);
    payload.Put(document.Stamp.Hash);
  }
  for (const FeatureGroupIndex& group : database.Groups)
  {
    payload.Put(group.Index.SegmentCount());
    payload.PutArray(group.Starts);
    payload.PutArray(group.Index.SegmentStarts());
    payload.PutArray(group.Index.SegmentCodes());
  }
  const bool hasTraces = database.HasTraces();
  payload.Put(static_cast<std::uint8_t>(hasTraces));
  for (std::size_t d = 0; hasTraces && d < database.Documents.size(); ++d)
  {
    const FeatureTrace& trace = database.Traces[d];
    for (int c = 0; c < trace.Columns; ++c)
    {
      payload.PutBytes(trace.Column(c), trace.Features);
    }
  }
  Writer file;
  file.Bytes.append(Magic, sizeof(Magic));
  file.Put(IndexFileVersion);
  file.Put(std::uint32_t(0));
  file.Put(static_cast<std::uint64_t>(payload.Bytes.size()));
  file.Bytes += payload.Bytes;
  file.Put(IndexChecksum(file.Bytes));
  return file.Bytes;
}

bool ParseDatabase(std::string_view bytes, std::string_view path, MotionDatabase& database,
  Diagnostics& diagnostics, const InputLimits& limits)
{
  database = MotionDatabase();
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
  constexpr std::size_t headerSize = IndexHeaderBytes;
  if (bytes.size() < headerSize + 8 || payloadSize != bytes.size() - headerSize - 8)
  {
    return header.Fail(std::to_string(payloadSize) + " payload bytes and a checksum",
      std::to_string(bytes.size() - std::min<std::size_t>(bytes.size(), headerSize)) +
        " bytes (a truncated or padded file)");
  }
  const std::size_t checksumAt = headerSize + payloadSize;
  std::uint64_t checksum = 0;
  std::memcpy(&checksum, bytes.data() + checksumAt, 8);
  if (checksum != IndexChecksum(bytes.substr(0, checksumAt)))
  {
    diagnostics.Error(path, 0,
      "byte " + std::to_string(checksumAt) +
        ": expected the checksum of the bytes before it, found another (the file is damaged)");
    return false;
  }
  if (reserved != 0)
  {
    diagnostics.Error(
      path, 0, "byte 12: expected reserved bytes 0, found " + std::to_string(reserved));
    return false;
  }
  const std::string_view payload = bytes.substr(headerSize, payloadSize);
  Reader in(payload, headerSize, path, diagnostics);
  if (!ParsePayload(in, database, limits))
  {
    return false;
  }
  database.FileChecksum = checksum;
  return true;
}

bool SaveDatabase(const MotionDatabase& database, const std::string& requestedPath,
  Diagnostics& diagnostics, IndexLocking locking)
{
  std::string path;
  if (!ResolveOutputPath(requestedPath, path, diagnostics))
  {
    return false;
  }
  IndexLock lock;
  if (locking == IndexLocking::Take && !lock.Acquire(path, IndexLockMode::Exclusive, diagnostics))
  {
    return false;
  }
  RemoveStaleTemporaries(path);
  const std::string bytes = SerializeDatabase(database);
  return WriteFileAtomically(path, bytes, diagnostics, "the index");
}

bool LoadDatabase(const std::string& path, MotionDatabase& database, Diagnostics& diagnostics,
  IndexLocking locking, const InputLimits& limits)
{
  IndexLock lock;
  if (locking == IndexLocking::Take && !lock.Acquire(path, IndexLockMode::Shared, diagnostics))
  {
    return false;
  }
  std::string bytes;
  return ReadFileText(path, bytes, diagnostics) &&
    ParseDatabase(bytes, path, database, diagnostics, limits);
}

} // namespace mocap
