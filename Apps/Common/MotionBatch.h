// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file MotionBatch.h
 * @brief Many recordings through one command (`mocap features`, `segment`, `export` over files
 * and folders): each read and turned into text on a worker thread, the texts written in the
 * order of the files, so the output is the serial run's whatever the thread count.
 */
#ifndef mocap_apps_MotionBatch_h
#define mocap_apps_MotionBatch_h

#include <functional>
#include <iosfwd>
#include <string>
#include <vector>

namespace mocap
{
struct Motion;

namespace apps
{
struct MotionInput;

/// True when `paths` name more than one recording: several paths, or a folder.
bool NamesManyMotions(const std::vector<std::string>& paths);

/// What RenderMotions did.
struct MotionBatchReport
{
  std::size_t Written = 0; ///< recordings whose text was written
  std::size_t Skipped = 0; ///< recordings that could not be read, each warned of
  long long Frames = 0;    ///< frames of the recordings written
};

/// Reads every recording under `paths` (files as named, folders walked as `mocap index` walks
/// them) on `threads` worker threads (0: every hardware thread), turns each into text with
/// `render`, and writes the texts to `out` in the order of the files, each as soon as those
/// before it are written, so that at most the recordings in flight are held. A recording that
/// cannot be read is skipped with a warning naming it and why; none readable is an error.
/// `progress(done, count)` hears of each recording done.
MotionBatchReport RenderMotions(const std::vector<std::string>& paths, const MotionInput& input,
  int threads, const std::function<std::string(const Motion&, const std::string&)>& render,
  std::ostream& out, std::ostream& err,
  const std::function<void(std::size_t, std::size_t)>& progress = {});

} // namespace apps
} // namespace mocap

#endif
