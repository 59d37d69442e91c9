// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file MotionBatch.h
 * @brief Many recordings through one command (`mocap features`, `segment`, `export` over files
 * and folders): each read and turned into text on a worker thread, the texts written in the
 * order of the files, so the output is the serial run's whatever the thread count.
 */
#ifndef mocap_apps_MotionBatch_h
#define mocap_apps_MotionBatch_h

#include "Readers/MotionLoader.h"

#include <functional>
#include <iosfwd>
#include <string>
#include <vector>

namespace mocap
{
class Diagnostics;
struct Motion;

namespace apps
{
struct MotionInput;

/// True when `paths` name more than one recording: several paths, or a folder.
bool NamesManyMotions(const std::vector<std::string>& paths);

/// The frames of a recording a command reports, inclusive.
struct FrameSpan
{
  int First = 0;
  int Last = 0;
};

/// `paths` as files and folders to walk: a clip of a recording, "FILE:START-END" (frames, or
/// seconds with an s, as --example takes them; ExampleCut.h), stands for FILE. A malformed clip
/// is a UsageError.
std::vector<std::string> ClipFiles(const std::vector<std::string>& paths);
/// A recording `paths` name, as CollectMotionFiles walks them, and the path that named it: a
/// clip ("FILE:START-END") for a file named so, else the file's own path.
struct NamedRecording
{
  MotionFileEntry File;
  std::string NamedAs;
  bool IsClip() const { return this->NamedAs != this->File.Path; }
};
/// The recordings under `paths` (ClipFiles walked); errors as CollectMotionFiles reports them.
std::vector<NamedRecording> CollectRecordings(
  const std::vector<std::string>& paths, Diagnostics& diagnostics);
/// The frames of `motion` that `path`, as given, names: all of them, or its clip's; frames
/// beyond the recording are an error (exit 1) naming them and its length.
FrameSpan FramesNamed(const std::string& path, const Motion& motion);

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
/// `progress(done, count)` hears of each recording done. A path that is a clip
/// ("FILE:START-END") renders its frames only: `render` gets the recording, its file and the
/// frames to report.
MotionBatchReport RenderMotions(const std::vector<std::string>& paths, const MotionInput& input,
  int threads,
  const std::function<std::string(const Motion&, const std::string&, const FrameSpan&)>& render,
  std::ostream& out, std::ostream& err,
  const std::function<void(std::size_t, std::size_t)>& progress = {});

} // namespace apps
} // namespace mocap

#endif
