// SPDX-License-Identifier: BSD-3-Clause
// Writing an index file (IndexFile.h): the database serialized, sealed with its block checksums,
// and saved atomically.
#include "Index/IndexFile.h"

#include "Core/AtomicOutput.h"
#include "Index/IndexFormat.h"

#include <algorithm>
#include <cstring>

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
using format::Writer;

// Header, payload and the block checksums: the file's checksum, of the table, appended.
std::string Sealed(std::string bytes)
{
  const std::size_t covered = bytes.size();
  const std::size_t blocks = (covered + IndexBlockBytes - 1) / IndexBlockBytes;
  std::string table(8 * blocks, '\0');
  for (std::size_t k = 0; k < blocks; ++k)
  {
    const std::size_t begin = k * IndexBlockBytes;
    const std::uint64_t sum =
      BlockChecksum(bytes.data() + begin, std::min(IndexBlockBytes, covered - begin));
    std::memcpy(&table[8 * k], &sum, 8);
  }
  const std::uint64_t root = BlockChecksum(table.data(), table.size());
  bytes += table;
  bytes.append(reinterpret_cast<const char*>(&root), 8);
  return bytes;
}
}

std::string SealIndex(std::string_view headerAndPayload)
{
  std::string bytes(headerAndPayload);
  if (bytes.size() >= IndexHeaderBytes)
  {
    const std::uint64_t payload = bytes.size() - IndexHeaderBytes;
    std::memcpy(&bytes[16], &payload, 8);
  }
  return Sealed(std::move(bytes));
}

std::string_view IndexHeaderAndPayload(std::string_view bytes)
{
  std::uint64_t payload = 0;
  if (bytes.size() < IndexHeaderBytes)
  {
    return bytes;
  }
  std::memcpy(&payload, bytes.data() + 16, 8);
  return bytes.substr(0, std::min<std::uint64_t>(bytes.size(), IndexHeaderBytes + payload));
}

std::string SerializeDatabase(const MotionDatabase& database)
{
  Writer file;
  format::PutHead(file, database);
  // Each distinct role assignment once (a rig's documents share one), then the documents.
  format::Assignments assignments;
  std::vector<std::uint32_t> assignmentOf;
  for (const IndexedDocument& document : database.Documents)
  {
    assignmentOf.push_back(assignments.Of(document));
  }
  assignments.Put(file);
  format::DocumentColumns documents;
  for (std::size_t d = 0; d < database.Documents.size(); ++d)
  {
    documents.Put(database.Documents[d], assignmentOf[d]);
  }
  file.Put(static_cast<std::uint32_t>(database.Documents.size()));
  file.Put(documents.PoolBytes);
  for (const FeatureGroupIndex& group : database.Groups)
  {
    file.Put(group.Index.SegmentCount());
  }
  const bool hasTraces = database.HasTraces();
  file.Put(static_cast<std::uint8_t>(hasTraces));
  documents.PutAll(file);
  std::vector<std::uint32_t> listOffsets, listEntries;
  for (const FeatureGroupIndex& group : database.Groups)
  {
    // As LayOutGroup places them.
    file.Pad();
    file.PutArray(group.Starts);
    file.PutArray(group.Index.SegmentStarts());
    file.PutArray(group.Index.SegmentCodes());
    file.PutArray(group.Index.SegmentDocuments());
    group.Index.Lists(listOffsets, listEntries);
    file.PutArray(listOffsets);
    file.PutArray(listEntries);
  }
  if (hasTraces)
  {
    file.Pad();
    for (const FeatureTrace& trace : database.Traces)
    {
      file.PutBytes(trace.Data(), std::size_t(trace.Columns) * trace.Stride);
    }
    // Each trace's envelopes after the traces, as PlaceSections finds them.
    file.Pad();
    for (const FeatureTrace& envelopes : database.Envelopes)
    {
      file.PutBytes(envelopes.Data(), std::size_t(envelopes.Columns) * envelopes.Stride);
    }
  }
  return SealIndex(file.Bytes);
}

bool SaveDatabase(const MotionDatabase& database, const std::string& requestedPath,
  Diagnostics& diagnostics, IndexLocking locking)
{
  // An index is never saved over what it indexes (Python's vtkMocapIndex.Save("x.bvh")),
  // refused before its lock file is made beside the recording.
  ProtectedFiles recordings;
  for (const IndexedDocument& document : database.Documents)
  {
    recordings.Add(document.Path);
    if (!document.SkeletonPath.empty())
    {
      recordings.Add(document.SkeletonPath);
    }
  }
  std::string path;
  if (!ResolveCheckedOutput(requestedPath, recordings, path, diagnostics))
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
  return WriteFileAtomically(path, bytes, diagnostics, "the index", recordings);
}

} // namespace mocap
