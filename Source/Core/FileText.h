// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file FileText.h
 * @brief Reads a whole file into memory, reporting failures through Diagnostics.
 */
#ifndef mocap_FileText_h
#define mocap_FileText_h

#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>

namespace mocap
{
class Diagnostics;

/// Reads the file's bytes into `text`; on failure reports "path: cannot open ..." and returns
/// false. Only regular files are read: a FIFO, device, socket or directory is refused by name
/// without blocking. A file larger than `maximumBytes` is refused before anything is allocated;
/// `limitName` names what raises the limit in that message (InputLimits::NameOf).
bool ReadFileText(const std::string& path, std::string& text, Diagnostics& diagnostics,
  std::uint64_t maximumBytes = UINT64_MAX, const std::string& limitName = "");

/// Reports "path: cannot open: no such file" or the system's reason, from errno.
void ReportCannotOpen(const std::string& path, Diagnostics& diagnostics);

/// True when `path` names an existing regular file (following links); otherwise reports "cannot
/// open: no such file" or what it is instead, and returns false. For reporting a missing file as
/// missing before looking for its companions (an AMC's ASF).
bool CheckReadableFile(const std::string& path, Diagnostics& diagnostics);

/// What a non-regular file is ("a FIFO (named pipe)", "a directory", ...), for messages.
std::string NonRegularFileKind(unsigned mode);

/// The absolute path with `.`, `..` and symbolic links resolved (as far as the path exists):
/// one spelling per file, so `db`, `./db` and `$PWD/db` name the same documents.
std::string CanonicalPath(const std::string& path);

/// The file a write to `path` replaces: `path` itself or, for a symbolic link, the file it leads
/// to (also when that does not exist yet), so that writing through a link updates its target and
/// keeps the link. False, with an error naming `path`, when that exists and is not a regular file
/// (a directory, FIFO or device) or the links loop.
bool ResolveOutputPath(const std::string& path, std::string& target, Diagnostics& diagnostics);

/// Writes every byte to the descriptor, resuming after interruptions and short writes; false,
/// with errno set, on a failure.
bool WriteAllBytes(int descriptor, std::string_view bytes);

/// What identifies one version of a file (following links): its device and inode, which say
/// whether two paths name the same file, and its size and modification time, which change when
/// it is rewritten (a rename gives a new inode too).
struct FileStamp
{
  bool Exists = false;
  std::uint64_t Device = 0;
  std::uint64_t Inode = 0;
  std::int64_t Size = 0;
  std::int64_t ModifiedNanoseconds = 0;

  /// Same device and inode: two names of one existing file.
  bool SameFile(const FileStamp& other) const
  {
    return this->Exists && other.Exists && this->Device == other.Device &&
      this->Inode == other.Inode;
  }
  bool operator==(const FileStamp& other) const
  {
    return this->Exists == other.Exists && this->Device == other.Device &&
      this->Inode == other.Inode && this->Size == other.Size &&
      this->ModifiedNanoseconds == other.ModifiedNanoseconds;
  }
};

/// The stamp of `path` now; Exists is false when it cannot be stat'ed.
FileStamp StampOf(const std::string& path);

/// Lower-cased file extension with its dot ("x/y.AMC" -> ".amc"); empty when there is none.
std::string LowerExtension(const std::string& path);
}

#endif
