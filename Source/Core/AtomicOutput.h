// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file AtomicOutput.h
 * @brief The one way mocap writes a file or a folder of frames: checked against what it reads,
 * written under an exclusive temporary name and renamed into place whole.
 *
 * A temporary is `<target>.tmp-<pid>-<16 hex digits>` beside its target (rename is atomic only
 * within one file system), created with O_CREAT | O_EXCL | O_NOFOLLOW: a link or file planted
 * under that name is never opened, and the random part makes the name unguessable. Stale
 * temporaries of a dead run are recognised by exactly that form (IsTemporaryName).
 */
#ifndef mocap_AtomicOutput_h
#define mocap_AtomicOutput_h

#include "Core/FileText.h"

#include <cstdio>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace mocap
{
class Diagnostics;

/// True for the extensions of recordings and skeletons (.bvh, .amc, .asf, .c3d, .fbx, .glb,
/// .gltf, .dae): mocap never writes over an existing one.
bool IsRecordingOrSkeleton(const std::string& path);

/// True when `name` (a file name, no folder) is `<prefix><pid>-<n>` with decimal pid and a
/// lower-case hexadecimal n of 1 to 16 digits: the temporaries AtomicFile and AtomicFolder
/// create (`prefix` is `<target name>.tmp-`), and the decimal ones of earlier versions.
bool IsTemporaryName(const std::string& name, const std::string& prefix);

/// Removes the stale temporaries of `target` (files and links beside it named as
/// IsTemporaryName says, nothing else); returns how many. Call under the target's lock.
int RemoveStaleTemporaries(const std::string& target);

/// Makes the folder `<target>.tmp-<pid>-<16 hex digits>` (mkdir is exclusive and never follows
/// a link), readable by its owner only when `privateFolder`; false, with an error naming
/// `target`, when it cannot.
bool MakeTemporaryFolder(const std::string& target, std::string& folder, Diagnostics& diagnostics,
  bool privateFolder = false);

/// What a write to `path` must not replace, checked when the target is resolved and again just
/// before the rename: the files a command reads (their stamps, so any spelling or link counts).
struct ProtectedFiles
{
  std::vector<FileStamp> Stamps;
  std::vector<std::string> Names; ///< as given, for messages

  void Add(const std::string& path);
  /// The name of the protected file `stamp` is; null when none.
  const std::string* Find(const FileStamp& stamp) const;
};

/// Resolves `path` as ResolveOutputPath does (through a link, its target) and refuses a target
/// that exists and is a recording or skeleton, or is one of `inputs`; the error names `path`.
bool ResolveCheckedOutput(const std::string& path, const ProtectedFiles& inputs,
  std::string& target, Diagnostics& diagnostics);

/// Writes `bytes` to `path` through an AtomicFile: flushed to disk and renamed into place, so a
/// crash leaves the old file or the new one, never a part.
bool WriteFileAtomically(const std::string& path, std::string_view bytes, Diagnostics& diagnostics,
  std::string_view what = "the file", const ProtectedFiles& inputs = {});
/// As above, the bytes `write` writes to the open temporary file (false on a failed write, with
/// errno set): files too large to hold in memory.
bool WriteFileAtomically(const std::string& path, const std::function<bool(std::FILE*)>& write,
  Diagnostics& diagnostics, std::string_view what = "the file", const ProtectedFiles& inputs = {});

/// A file written under an exclusive temporary name beside its target, flushed to disk and
/// renamed onto the target by Commit; without Commit the temporary is removed. Writes through
/// the FILE* and checks every write: Commit fails on any earlier failed write, flush or close.
class AtomicFile
{
public:
  AtomicFile() = default;
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  /// Resolves and checks `path` (ResolveCheckedOutput) and creates its temporary; false with
  /// an error naming `path` when it cannot. `what` names the content in messages ("the index").
  bool Open(const std::string& path, Diagnostics& diagnostics, std::string_view what = "the file",
    const ProtectedFiles& inputs = {});
  std::FILE* File() const { return this->Stream; }
  /// The temporary's path.
  const std::string& Temporary() const { return this->TemporaryPath; }
  /// Records a failed write (errno) so that Commit reports it.
  void Fail();
  /// Flushes, fsyncs, closes and renames onto the target; false with the first failure's reason.
  bool Commit(Diagnostics& diagnostics);

private:
  void Discard();

  std::FILE* Stream = nullptr;
  std::string TargetPath;
  std::string TemporaryPath;
  std::string What;
  ProtectedFiles Inputs;
  int Error = 0;
  bool Committed = false;
};

/// A folder of files (an animation's frames) written under an exclusive temporary folder beside
/// its target and renamed into place whole by Commit: an earlier run's folder is replaced with
/// all its files, nothing outside the folder is touched, and without Commit nothing is left.
/// An existing target must be a folder holding only what `IsOwnFile` accepts (what an earlier
/// run wrote), so that a user's folder is never replaced.
class AtomicFolder
{
public:
  using FileFilter = bool (*)(const std::string& name);

  AtomicFolder() = default;
  ~AtomicFolder();
  AtomicFolder(const AtomicFolder&) = delete;
  AtomicFolder& operator=(const AtomicFolder&) = delete;

  /// False with an error naming `path` when the target exists and is not a folder of own files
  /// (CheckTarget), or the temporary folder cannot be made.
  bool Open(const std::string& path, FileFilter isOwnFile, Diagnostics& diagnostics,
    const ProtectedFiles& inputs = {});
  /// Refuses an existing `path` that is not a folder holding only files `isOwnFile` accepts,
  /// or that holds one of `inputs`.
  static bool CheckTarget(const std::string& path, FileFilter isOwnFile, Diagnostics& diagnostics,
    const ProtectedFiles& inputs = {});
  /// Writes `bytes` as the folder's file `name`; false with the reason on failure.
  bool Write(const std::string& name, std::string_view bytes, Diagnostics& diagnostics);
  /// Renames the folder into place (an earlier one moved aside, then removed).
  bool Commit(Diagnostics& diagnostics);

private:
  std::string TargetPath;
  std::string TemporaryPath;
  FileFilter IsOwnFile = nullptr;
  ProtectedFiles Inputs;
  bool Committed = false;
};

} // namespace mocap

#endif
