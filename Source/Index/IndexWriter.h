// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file IndexWriter.h
 * @brief Writes an index file document by document, so that building an index needs memory for
 * the recordings being read, not for the index.
 *
 * The file is byte for byte what SerializeDatabase writes for the same documents (IndexFile.h).
 * Held in memory: per group a count per code, the distinct role assignments, and a bounded
 * buffer for assembling the lists. The documents' entries, every group's arrays and the traces
 * go to unnamed temporary files in the target's folder as documents arrive; Finish writes the
 * file through a temporary name from them, the lists a run of codes at a time (each run a pass
 * over the group's codes), and renames it onto the target. Nothing is left behind on failure.
 */
#ifndef mocap_IndexWriter_h
#define mocap_IndexWriter_h

#include "Core/Diagnostics.h"
#include "Index/IndexLock.h"
#include "Index/MotionDatabase.h"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace mocap
{

class IndexWriter
{
public:
  /// List entries assembled in memory at once: 16 MiB.
  static constexpr std::size_t DefaultListBufferEntries = std::size_t(1) << 22;

  /// For the groups, quirk variant and trace features of `configuration` (its documents are not
  /// written).
  explicit IndexWriter(
    const MotionDatabase& configuration, std::size_t listBufferEntries = DefaultListBufferEntries);
  ~IndexWriter();
  IndexWriter(const IndexWriter&) = delete;
  IndexWriter& operator=(const IndexWriter&) = delete;

  /// Prepares the temporary files beside the index `path` will name.
  bool Open(const std::string& path, Diagnostics& diagnostics);
  /// Appends a document with its segmentation per group and its trace (MotionDatabase::Segment);
  /// an empty trace leaves the index without traces, as MotionDatabase::Append.
  bool Append(const IndexedDocument& document, const std::vector<std::vector<Segment>>& perGroup,
    const FeatureTrace& trace, Diagnostics& diagnostics);
  /// Writes the index under the exclusive lock of its path (`Held`: the caller holds it).
  bool Finish(Diagnostics& diagnostics, IndexLocking locking = IndexLocking::Take);

  std::size_t DocumentCount() const;
  long FrameCount() const;
  std::uint32_t SegmentCount(std::size_t group) const;

private:
  struct State;
  std::unique_ptr<State> Impl;
};

} // namespace mocap

#endif
