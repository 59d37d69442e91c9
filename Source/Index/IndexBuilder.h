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
  /// Called from the calling thread as files complete: (files done, files in all).
  std::function<void(std::size_t, std::size_t)> Progress;
};

struct IndexBuildReport
{
  std::size_t Added = 0;
  std::size_t AlreadyIndexed = 0;
  /// Files found in folders that cannot be indexed: AMC files without a skeleton, skeletons
  /// without the roles the features read.
  std::vector<std::string> Skipped;
};

/// Reads every motion under the paths and appends the new ones (by path) to `database`. A file
/// that fails to read or to evaluate fails the whole call with its error, leaving `database` as
/// it was; files walked from folders that cannot be indexed (an AMC without its ASF, a skeleton
/// lacking roles) are skipped and listed, as `mocap info` skips the former.
bool AddMotionFiles(MotionDatabase& database, const IndexBuildOptions& options,
  IndexBuildReport& report, Diagnostics& diagnostics);

} // namespace mocap

#endif
