// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file IndexBuilder.h
 * @brief Adds motion files and folders to a database: reads them on worker threads (reading and
 * features dominate the cost), appends them in file order so builds are deterministic.
 */
#ifndef mocap_IndexBuilder_h
#define mocap_IndexBuilder_h

#include "Core/Diagnostics.h"
#include "Index/MotionDatabase.h"
#include "Readers/MotionLoader.h"

#include <functional>
#include <string>
#include <vector>

namespace mocap
{

struct IndexBuildOptions
{
  std::vector<std::string> Paths;
  /// How each file is read: every field but Path (an empty SkeletonPath finds the ASF beside
  /// each AMC).
  LoadOptions Load;
  int Threads = 0; ///< 0: one per hardware thread
  /// Fail the whole call, appending nothing, at the first file that cannot be indexed; by
  /// default such files are skipped and listed, and the rest indexed.
  bool Strict = false;
  /// For an update: drop the recordings that are gone even when their folder is missing or more
  /// than half of them are gone at once (a moved folder or a lost mount would otherwise empty
  /// the index). Without it such an update is an error that changes nothing.
  bool Prune = false;
  /// How messages name Prune: its key ("prune"), or as the caller spells it ("--prune").
  std::string PruneName = "prune";
  /// Called from the calling thread as files complete: (files done, files in all).
  std::function<void(std::size_t, std::size_t)> Progress;
};

/// A file that could not be indexed, and why: its first error, `path:line: expected ..., found
/// ...` (an AMC without its ASF, a malformed file, a skeleton lacking roles, naming each).
struct SkippedFile
{
  std::string Path;
  std::string Reason;
};

struct IndexBuildReport
{
  std::size_t Added = 0;
  std::size_t AlreadyIndexed = 0;
  std::vector<SkippedFile> Skipped;
};

/// Reads every motion under the paths and appends the new ones (by path) to `database`. A file
/// that cannot be indexed is skipped and listed in the report (or, with options.Strict, fails the
/// whole call with its error, leaving `database` as it was): one bad recording never stops a
/// build. Paths that do not exist are errors.
bool AddMotionFiles(MotionDatabase& database, const IndexBuildOptions& options,
  IndexBuildReport& report, Diagnostics& diagnostics);

class IndexWriter;

/// A fresh index of every motion under the paths, streamed to `writer` (opened; the caller
/// finishes it) as the recordings are read, in file order: the build holds the recordings in
/// flight, not the index. `configuration` gives the groups. Skips and options.Strict as
/// AddMotionFiles; a strict failure appends nothing more and returns false.
bool BuildIndexFile(IndexWriter& writer, const MotionDatabase& configuration,
  const IndexBuildOptions& options, IndexBuildReport& report, Diagnostics& diagnostics);

/// What an update found: per recording, kept as indexed, read again or new, or gone.
struct IndexUpdateReport
{
  std::size_t Added = 0;            ///< new recordings read (skipped ones included)
  std::size_t AddedSkipped = 0;     ///< of those, how many could not be indexed
  std::size_t Unchanged = 0;        ///< kept as indexed: same size and time, or same bytes
  std::vector<std::string> Changed; ///< read again: their bytes changed
  std::vector<std::string> Removed; ///< dropped: their file is gone
  std::vector<SkippedFile> Skipped; ///< new or changed ones that could not be indexed
};

/// `indexed` brought up to date as `updated`: the recordings under the paths in a fresh build's
/// order, then the indexed ones outside them; each kept as indexed when its files have the size
/// and modification time stored with it (or, with another time, the same bytes), read again
/// when they changed, read when new, dropped when gone. The result equals a fresh build of the
/// same recordings with the same options. Errors: a path that does not exist; with
/// options.Strict, the first recording that cannot be indexed; without options.Prune, indexed
/// recordings whose common folder is gone, or more than half of them gone. A recording is stamped
/// before it is read and checked after: one that changed meanwhile is read again (three tries).
bool UpdateMotionFiles(const MotionDatabase& indexed, const IndexBuildOptions& options,
  MotionDatabase& updated, IndexUpdateReport& report, Diagnostics& diagnostics);

} // namespace mocap

#endif
