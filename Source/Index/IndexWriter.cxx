// SPDX-License-Identifier: BSD-3-Clause
#include "Index/IndexWriter.h"

#include "Core/AtomicOutput.h"
#include "Core/FileText.h"
#include "Index/IndexFile.h"
#include "Index/IndexFormat.h"
#include "Index/IndexStorage.h"

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include <fcntl.h>
#include <unistd.h>

namespace mocap
{
namespace
{
constexpr std::size_t ChunkBytes = std::size_t(1) << 16;

// An unnamed file in a folder, gone when closed (or its process dies): a stream of bytes to
// write now and read back once or more later.
class Spill
{
public:
  Spill() = default;
  Spill(const Spill&) = delete;
  Spill& operator=(const Spill&) = delete;
  ~Spill()
  {
    if (this->File)
    {
      std::fclose(this->File);
    }
  }
  bool Open(const std::string& folder)
  {
    int descriptor = ::open(folder.c_str(), O_TMPFILE | O_RDWR | O_CLOEXEC, 0600);
    if (descriptor < 0)
    {
      // File systems without O_TMPFILE: a named file, unlinked at once.
      std::string name = folder + "/.mocap-spill-XXXXXX";
      descriptor = ::mkstemp(name.data());
      if (descriptor >= 0)
      {
        ::unlink(name.c_str());
      }
    }
    this->File = descriptor >= 0 ? ::fdopen(descriptor, "w+b") : nullptr;
    if (!this->File && descriptor >= 0)
    {
      ::close(descriptor);
    }
    return this->File != nullptr;
  }
  bool Write(const void* data, std::size_t bytes)
  {
    this->Size += bytes;
    return bytes == 0 || std::fwrite(data, 1, bytes, this->File) == bytes;
  }
  template <typename T>
  bool WriteAll(const std::vector<T>& values)
  {
    return this->Write(values.data(), values.size() * sizeof(T));
  }
  /// Calls take(data, bytes) over the whole content, in chunks; false on a failed read.
  template <typename Take>
  bool ReadAll(std::vector<char>& chunk, const Take& take)
  {
    if (std::fflush(this->File) != 0 || std::fseek(this->File, 0, SEEK_SET) != 0)
    {
      return false;
    }
    chunk.resize(ChunkBytes);
    for (std::size_t left = this->Size; left > 0;)
    {
      const std::size_t count = std::min(left, chunk.size());
      if (std::fread(chunk.data(), 1, count, this->File) != count || !take(chunk.data(), count))
      {
        return false;
      }
      left -= count;
    }
    return std::fseek(this->File, 0, SEEK_END) == 0;
  }
  std::size_t Size = 0;

private:
  std::FILE* File = nullptr;
};

// The index file as it is written: its bytes go out a block at a time, each block's checksum
// kept for the table that ends the file (IndexFile.h).
class Sink
{
public:
  explicit Sink(std::FILE* file)
    : File(file)
  {
  }
  bool Write(const void* data, std::size_t bytes)
  {
    const char* from = static_cast<const char*>(data);
    while (bytes > 0 && this->Ok)
    {
      const std::size_t count = std::min(bytes, IndexBlockBytes - this->Filled);
      std::memcpy(this->Block + this->Filled, from, count);
      this->Filled += count;
      from += count;
      bytes -= count;
      if (this->Filled == IndexBlockBytes)
      {
        this->Flush();
      }
    }
    return this->Ok;
  }
  bool Zeros(std::size_t bytes)
  {
    const char zeros[format::SectionAlignment] = {};
    for (; bytes > 0 && this->Ok; bytes -= std::min(bytes, sizeof(zeros)))
    {
      this->Write(zeros, std::min(bytes, sizeof(zeros)));
    }
    return this->Ok;
  }
  std::size_t Offset() const { return this->Written + this->Filled; }
  /// The last block, the table of block checksums and its checksum.
  bool Close()
  {
    if (this->Filled > 0)
    {
      this->Flush();
    }
    const std::uint64_t root =
      BlockChecksum(reinterpret_cast<const char*>(this->Table.data()), 8 * this->Table.size());
    return this->Ok &&
      std::fwrite(this->Table.data(), 8, this->Table.size(), this->File) == this->Table.size() &&
      std::fwrite(&root, 8, 1, this->File) == 1;
  }

private:
  void Flush()
  {
    this->Table.push_back(BlockChecksum(this->Block, this->Filled));
    this->Ok = this->Ok && std::fwrite(this->Block, 1, this->Filled, this->File) == this->Filled;
    this->Written += this->Filled;
    this->Filled = 0;
  }

  std::FILE* File;
  char Block[IndexBlockBytes];
  std::size_t Filled = 0;
  std::size_t Written = 0;
  std::vector<std::uint64_t> Table;
  bool Ok = true;
};

// Per group: the first segment of each document, and per segment its start frame, code and
// document, in the file's order; the segments per code.
struct GroupSpills
{
  Spill Starts, Frames, Codes, Owners;
  std::vector<std::uint32_t> PerCode;
  std::uint32_t Segments = 0;
};
}

struct IndexWriter::State
{
  const MotionDatabase& Configuration;
  std::size_t ListBufferEntries;
  std::string Path;
  std::string Folder;
  // The documents' columns (format::DocumentColumns), each spilled as documents arrive.
  format::DocumentColumns Columns;
  std::array<Spill, format::DocumentColumns::Count> ColumnSpills;
  Spill Traces;
  Spill Envelopes; // TraceEnvelopes of each trace, after the traces
  std::vector<GroupSpills> Groups;
  format::Assignments Assignments;
  std::size_t DocumentCount = 0;
  long Frames = 0;
  bool Traced = true; // every document so far with its trace
  std::vector<char> Chunk;

  State(const MotionDatabase& configuration, std::size_t listBufferEntries)
    : Configuration(configuration)
    , ListBufferEntries(std::max<std::size_t>(1, listBufferEntries))
    , Groups(configuration.Groups.size())
  {
  }

  bool Failed(Diagnostics& diagnostics, const std::string& doing)
  {
    diagnostics.Error(this->Path, 0,
      "cannot " + doing + " (temporary files in " + this->Folder +
        "): " + std::strerror(errno != 0 ? errno : EIO));
    return false;
  }
  bool Copy(Spill& spill, Sink& sink)
  {
    return spill.ReadAll(
      this->Chunk, [&](const char* data, std::size_t bytes) { return sink.Write(data, bytes); });
  }
  bool PutLists(GroupSpills& group, Sink& sink);
  bool PutFile(std::FILE* file);
};

// The offsets of group's lists, then their entries: the segments of each code in order, for a
// run of codes whose entries fit the buffer at a time, from one pass over the codes; a code with
// more entries than the buffer goes out as the pass finds them.
bool IndexWriter::State::PutLists(GroupSpills& group, Sink& sink)
{
  const std::size_t codes = group.PerCode.size();
  std::vector<std::uint32_t> offsets(codes + 1, 0);
  for (std::size_t c = 0; c < codes; ++c)
  {
    offsets[c + 1] = offsets[c] + group.PerCode[c];
  }
  if (!sink.Write(offsets.data(), 4 * offsets.size()))
  {
    return false;
  }
  std::vector<std::uint32_t> buffer, next(codes);
  for (std::size_t first = 0; first < codes;)
  {
    std::size_t end = first + 1;
    while (end < codes && offsets[end + 1] - offsets[first] <= this->ListBufferEntries)
    {
      ++end;
    }
    const std::uint32_t entries = offsets[end] - offsets[first];
    if (entries == 0)
    {
      first = end;
      continue;
    }
    const bool streamed = entries > this->ListBufferEntries; // one code, in order as found
    buffer.assign(streamed ? 0 : entries, 0);
    for (std::size_t c = first; c < end; ++c)
    {
      next[c] = offsets[c] - offsets[first];
    }
    std::uint32_t segment = 0;
    const bool read = group.Codes.ReadAll(this->Chunk,
      [&](const char* data, std::size_t bytes)
      {
        for (std::size_t at = 0; at < bytes; at += 4, ++segment)
        {
          std::uint32_t code;
          std::memcpy(&code, data + at, 4);
          if (code < first || code >= end)
          {
            continue;
          }
          if (streamed)
          {
            if (!sink.Write(&segment, 4))
            {
              return false;
            }
          }
          else
          {
            buffer[next[code]++] = segment;
          }
        }
        return true;
      });
    if (!read || (!streamed && !sink.Write(buffer.data(), 4 * buffer.size())))
    {
      return false;
    }
    first = end;
  }
  return true;
}

// The whole file, as SerializeDatabase lays it out, its payload size known beforehand.
bool IndexWriter::State::PutFile(std::FILE* file)
{
  format::Writer head;
  format::PutHead(head, this->Configuration);
  this->Assignments.Put(head);
  head.Put(static_cast<std::uint32_t>(this->DocumentCount));
  head.Put(this->Columns.PoolBytes);
  for (const GroupSpills& group : this->Groups)
  {
    head.Put(group.Segments);
  }
  head.Put(static_cast<std::uint8_t>(this->Traced));
  std::size_t end = head.Bytes.size();
  end += format::DocumentsBytes(
    end, static_cast<std::uint32_t>(this->DocumentCount), this->Columns.PoolBytes);
  for (std::size_t g = 0; g < this->Groups.size(); ++g)
  {
    end += format::GroupBytes(end, static_cast<std::uint32_t>(this->DocumentCount),
      this->Groups[g].Segments, this->Configuration.Groups[g].Index.FeatureCount());
  }
  if (this->Traced)
  {
    end += format::PaddingAfter(end) + this->Traces.Size;
    end += format::PaddingAfter(end) + this->Envelopes.Size;
  }
  const std::uint64_t payload = end - IndexHeaderBytes;
  std::memcpy(&head.Bytes[16], &payload, 8);

  Sink sink(file);
  if (!sink.Write(head.Bytes.data(), head.Bytes.size()))
  {
    return false;
  }
  for (Spill& column : this->ColumnSpills)
  {
    if (!sink.Zeros(format::PaddingAfter(sink.Offset())) || !this->Copy(column, sink))
    {
      return false;
    }
  }
  for (GroupSpills& group : this->Groups)
  {
    const std::uint32_t segments = group.Segments;
    if (!sink.Zeros(format::PaddingAfter(sink.Offset())) || !this->Copy(group.Starts, sink) ||
      !sink.Write(&segments, 4) || !this->Copy(group.Frames, sink) ||
      !this->Copy(group.Codes, sink) || !this->Copy(group.Owners, sink) ||
      !this->PutLists(group, sink))
    {
      return false;
    }
  }
  if (this->Traced &&
    (!sink.Zeros(format::PaddingAfter(sink.Offset())) || !this->Copy(this->Traces, sink) ||
      !sink.Zeros(format::PaddingAfter(sink.Offset())) || !this->Copy(this->Envelopes, sink)))
  {
    return false;
  }
  return sink.Offset() == end && sink.Close();
}

IndexWriter::IndexWriter(const MotionDatabase& configuration, std::size_t listBufferEntries)
  : Impl(std::make_unique<State>(configuration, listBufferEntries))
{
  for (std::size_t g = 0; g < configuration.Groups.size(); ++g)
  {
    this->Impl->Groups[g].PerCode.assign(
      std::size_t(1) << configuration.Groups[g].Index.FeatureCount(), 0);
  }
}

IndexWriter::~IndexWriter() = default;

bool IndexWriter::Open(const std::string& path, Diagnostics& diagnostics)
{
  State& state = *this->Impl;
  if (!ResolveOutputPath(path, state.Path, diagnostics))
  {
    return false;
  }
  const std::filesystem::path parent = std::filesystem::path(state.Path).parent_path();
  state.Folder = parent.empty() ? "." : parent.string();
  errno = 0;
  bool opened = state.Traces.Open(state.Folder) && state.Envelopes.Open(state.Folder);
  for (Spill& column : state.ColumnSpills)
  {
    opened = opened && column.Open(state.Folder);
  }
  for (GroupSpills& group : state.Groups)
  {
    opened = opened && group.Starts.Open(state.Folder) && group.Frames.Open(state.Folder) &&
      group.Codes.Open(state.Folder) && group.Owners.Open(state.Folder);
  }
  return opened || state.Failed(diagnostics, "write the index");
}

bool IndexWriter::Append(const IndexedDocument& document,
  const std::vector<std::vector<Segment>>& perGroup, const FeatureTrace& trace,
  Diagnostics& diagnostics)
{
  State& state = *this->Impl;
  format::DocumentColumns& columns = state.Columns;
  columns.Put(document, state.Assignments.Of(document));
  errno = 0;
  bool written = true;
  for (std::size_t c = 0; c < columns.Count; ++c)
  {
    const std::string& bytes = columns.InOrder()[c]->Bytes;
    written = written && state.ColumnSpills[c].Write(bytes.data(), bytes.size());
  }
  columns.Clear();
  const auto owner = static_cast<std::uint32_t>(state.DocumentCount);
  std::vector<std::uint32_t> frames, codes;
  for (std::size_t g = 0; g < state.Groups.size() && written; ++g)
  {
    GroupSpills& group = state.Groups[g];
    frames.clear();
    codes.clear();
    for (const Segment& segment : perGroup[g])
    {
      frames.push_back(static_cast<std::uint32_t>(segment.StartFrame));
      codes.push_back(static_cast<std::uint32_t>(segment.Code));
      ++group.PerCode[codes.back()];
    }
    const std::vector<std::uint32_t> owners(codes.size(), owner);
    written = group.Starts.Write(&group.Segments, 4) && group.Frames.WriteAll(frames) &&
      group.Codes.WriteAll(codes) && group.Owners.WriteAll(owners);
    group.Segments += static_cast<std::uint32_t>(codes.size());
  }
  // As MotionDatabase::HasTraces: every document's trace, of the trace features, at TraceRate.
  state.Traced = state.Traced &&
    trace.Features == static_cast<int>(state.Configuration.TraceFeatures.Features.size()) &&
    trace.Columns == TraceColumns(document.FrameCount, document.FrameRate);
  if (state.Traced && written)
  {
    const FeatureTrace envelopes = TraceEnvelopes(trace);
    written = state.Traces.Write(trace.Data(), std::size_t(trace.Columns) * trace.Stride) &&
      state.Envelopes.Write(envelopes.Data(), std::size_t(envelopes.Columns) * envelopes.Stride);
  }
  ++state.DocumentCount;
  state.Frames += document.FrameCount;
  return written || state.Failed(diagnostics, "write the index");
}

bool IndexWriter::Finish(Diagnostics& diagnostics, IndexLocking locking)
{
  State& state = *this->Impl;
  IndexLock lock;
  if (locking == IndexLocking::Take &&
    !lock.Acquire(state.Path, IndexLockMode::Exclusive, diagnostics))
  {
    return false;
  }
  RemoveStaleTemporaries(state.Path);
  return WriteFileAtomically(
    state.Path, [&](std::FILE* file) { return state.PutFile(file); }, diagnostics, "the index");
}

std::size_t IndexWriter::DocumentCount() const
{
  return this->Impl->DocumentCount;
}

long IndexWriter::FrameCount() const
{
  return this->Impl->Frames;
}

std::uint32_t IndexWriter::SegmentCount(std::size_t group) const
{
  return this->Impl->Groups[group].Segments;
}

} // namespace mocap
