// SPDX-License-Identifier: BSD-3-Clause
#include "Core/AtomicOutput.h"

#include "Core/Diagnostics.h"

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstring>
#include <filesystem>

#include <dirent.h>
#include <fcntl.h>
#include <sys/random.h>
#include <sys/stat.h>
#include <unistd.h>

namespace mocap
{
namespace
{
namespace fs = std::filesystem;

// `<target>.tmp-<pid>-<16 hex digits>`: unguessable, so nobody can plant a link under it first.
std::string TemporaryName(const std::string& target)
{
  std::uint64_t random = 0;
  if (::getrandom(&random, sizeof(random), 0) != sizeof(random))
  {
    static std::uint64_t counter = 0;
    random =
      static_cast<std::uint64_t>(std::chrono::steady_clock::now().time_since_epoch().count()) *
        0x9E3779B97F4A7C15ull +
      ++counter;
  }
  char hex[17];
  std::snprintf(hex, sizeof(hex), "%016llx", static_cast<unsigned long long>(random));
  return target + ".tmp-" + std::to_string(::getpid()) + "-" + hex;
}

// Calls create(name) with fresh temporary names of `target` until one is created (true) or it
// fails for another reason than the name's being taken (false, errno set).
template <typename Create>
bool CreateTemporary(const std::string& target, std::string& name, Create create)
{
  for (int attempt = 0; attempt < 16; ++attempt)
  {
    name = TemporaryName(target);
    if (create(name))
    {
      return true;
    }
    if (errno != EEXIST)
    {
      break;
    }
  }
  return false;
}

std::string Reason(int error)
{
  return std::strerror(error != 0 ? error : EIO);
}

// The pid of a temporary's name (`<prefix><pid>-...`), or 0.
long PidOf(const std::string& name, const std::string& prefix)
{
  return std::strtol(name.c_str() + prefix.size(), nullptr, 10);
}

// The folder's files, none of which may be a link or a folder: false naming the first that is.
bool OwnFilesOf(const std::string& folder, AtomicFolder::FileFilter isOwnFile,
  std::vector<std::string>& names, std::string& stranger)
{
  DIR* directory = ::opendir(folder.c_str());
  if (!directory)
  {
    stranger = Reason(errno);
    return false;
  }
  bool own = true;
  while (const dirent* entry = ::readdir(directory))
  {
    const std::string name = entry->d_name;
    if (name == "." || name == "..")
    {
      continue;
    }
    struct stat status = {};
    const std::string path = folder + "/" + name;
    if (::lstat(path.c_str(), &status) != 0 || !S_ISREG(status.st_mode) || !isOwnFile(name))
    {
      stranger = name;
      own = false;
      break;
    }
    names.push_back(name);
  }
  ::closedir(directory);
  return own;
}

void RemoveFolder(const std::string& folder, const std::vector<std::string>& names)
{
  for (const std::string& name : names)
  {
    ::unlink((folder + "/" + name).c_str());
  }
  ::rmdir(folder.c_str());
}
}

bool IsRecordingOrSkeleton(const std::string& path)
{
  const std::string extension = LowerExtension(path);
  for (const char* kind : { ".bvh", ".amc", ".asf", ".c3d", ".fbx", ".glb", ".gltf", ".dae" })
  {
    if (extension == kind)
    {
      return true;
    }
  }
  return false;
}

bool IsTemporaryName(const std::string& name, const std::string& prefix)
{
  if (name.size() <= prefix.size() || name.compare(0, prefix.size(), prefix) != 0)
  {
    return false;
  }
  const std::string rest = name.substr(prefix.size());
  const std::size_t dash = rest.find('-');
  if (dash == std::string::npos || dash == 0 || dash > 10)
  {
    return false;
  }
  const std::string pid = rest.substr(0, dash), tail = rest.substr(dash + 1);
  return pid.find_first_not_of("0123456789") == std::string::npos && !tail.empty() &&
    tail.size() <= 16 && tail.find_first_not_of("0123456789abcdef") == std::string::npos;
}

int RemoveStaleTemporaries(const std::string& target)
{
  const fs::path canonical = CanonicalPath(target);
  const std::string prefix = canonical.filename().string() + ".tmp-";
  std::error_code code;
  int removed = 0;
  for (fs::directory_iterator it(canonical.parent_path(), code), end; !code && it != end;
       it.increment(code))
  {
    const std::string name = it->path().filename().string();
    std::error_code kind;
    const fs::file_status status = it->symlink_status(kind);
    // Files and links only: removing a link removes the link, never what it leads to.
    if (IsTemporaryName(name, prefix) && (fs::is_regular_file(status) || fs::is_symlink(status)) &&
      fs::remove(it->path(), kind))
    {
      ++removed;
    }
  }
  return removed;
}

bool MakeTemporaryFolder(
  const std::string& target, std::string& folder, Diagnostics& diagnostics, bool privateFolder)
{
  const auto make = [&](const std::string& name)
  { return ::mkdir(name.c_str(), privateFolder ? 0700 : 0777) == 0; };
  if (CreateTemporary(target, folder, make))
  {
    return true;
  }
  const int error = errno;
  folder.clear();
  diagnostics.Error(target, 0, "cannot make a folder beside it: " + Reason(error));
  return false;
}

void ProtectedFiles::Add(const std::string& path)
{
  this->Stamps.push_back(StampOf(path));
  this->Names.push_back(path);
}

const std::string* ProtectedFiles::Find(const FileStamp& stamp) const
{
  for (std::size_t i = 0; i < this->Stamps.size(); ++i)
  {
    if (this->Stamps[i].SameFile(stamp))
    {
      return &this->Names[i];
    }
  }
  return nullptr;
}

bool ResolveCheckedOutput(const std::string& path, const ProtectedFiles& inputs,
  std::string& target, Diagnostics& diagnostics)
{
  if (path.find('\0') != std::string::npos)
  {
    diagnostics.Expected(path, 0, "a file name", "a NUL byte in it");
    return false;
  }
  if (!ResolveOutputPath(path, target, diagnostics))
  {
    return false;
  }
  const FileStamp stamp = StampOf(target);
  if (!stamp.Exists)
  {
    return true;
  }
  if (IsRecordingOrSkeleton(target))
  {
    diagnostics.Expected(path, 0, "a new file or one mocap wrote",
      "the recording or skeleton " + target + " (mocap never overwrites one)");
    return false;
  }
  if (const std::string* input = inputs.Find(stamp))
  {
    diagnostics.Expected(path, 0, "a file other than the inputs",
      *input == path ? std::string("one of them") : "the same file as " + *input);
    return false;
  }
  return true;
}

AtomicFile::~AtomicFile()
{
  this->Discard();
}

void AtomicFile::Discard()
{
  if (this->Stream)
  {
    std::fclose(this->Stream);
    this->Stream = nullptr;
  }
  if (!this->Committed && !this->TemporaryPath.empty())
  {
    ::unlink(this->TemporaryPath.c_str());
  }
}

bool AtomicFile::Open(const std::string& path, Diagnostics& diagnostics, std::string_view what,
  const ProtectedFiles& inputs)
{
  this->Discard();
  this->TemporaryPath.clear();
  this->Error = 0;
  this->Committed = false;
  this->What = what;
  this->Inputs = inputs;
  if (!ResolveCheckedOutput(path, inputs, this->TargetPath, diagnostics))
  {
    return false;
  }
  int descriptor = -1;
  const auto create = [&descriptor](const std::string& name)
  {
    descriptor = ::open(name.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
    return descriptor >= 0;
  };
  CreateTemporary(this->TargetPath, this->TemporaryPath, create);
  if (descriptor < 0 || !(this->Stream = ::fdopen(descriptor, "wb")))
  {
    const int error = errno;
    if (descriptor >= 0)
    {
      ::close(descriptor);
      ::unlink(this->TemporaryPath.c_str());
    }
    this->TemporaryPath.clear();
    diagnostics.Error(path, 0, "cannot write " + this->What + ": " + Reason(error));
    return false;
  }
  return true;
}

void AtomicFile::Fail()
{
  if (this->Error == 0)
  {
    this->Error = errno != 0 ? errno : EIO;
  }
}

bool AtomicFile::Commit(Diagnostics& diagnostics)
{
  if (!this->Stream)
  {
    diagnostics.Error(this->TargetPath, 0, "cannot write " + this->What + ": not open");
    return false;
  }
  errno = 0;
  if (std::ferror(this->Stream) || std::fflush(this->Stream) != 0)
  {
    this->Fail();
  }
  // On disk before the rename makes it visible: a crash leaves the old file or the new one.
  if (this->Error == 0 && ::fsync(::fileno(this->Stream)) != 0 && errno != EINVAL)
  {
    this->Fail();
  }
  const int closed = std::fclose(this->Stream);
  this->Stream = nullptr;
  if (closed != 0)
  {
    this->Fail();
  }
  if (this->Error == 0)
  {
    // Checked again at the last moment: the name may have come to name an input meanwhile.
    if (const std::string* input = this->Inputs.Find(StampOf(this->TargetPath)))
    {
      diagnostics.Expected(this->TargetPath, 0, "a file other than the inputs",
        "the same file as " + *input + " (it changed while the output was written)");
      this->Discard();
      return false;
    }
    if (std::rename(this->TemporaryPath.c_str(), this->TargetPath.c_str()) != 0)
    {
      this->Fail();
    }
  }
  if (this->Error != 0)
  {
    diagnostics.Error(
      this->TargetPath, 0, "cannot write " + this->What + ": " + Reason(this->Error));
    this->Discard();
    return false;
  }
  this->Committed = true;
  return true;
}

bool WriteFileAtomically(const std::string& path, std::string_view bytes, Diagnostics& diagnostics,
  std::string_view what, const ProtectedFiles& inputs)
{
  return WriteFileAtomically(
    path,
    [bytes](std::FILE* file)
    { return std::fwrite(bytes.data(), 1, bytes.size(), file) == bytes.size(); },
    diagnostics, what, inputs);
}

bool WriteFileAtomically(const std::string& path, const std::function<bool(std::FILE*)>& write,
  Diagnostics& diagnostics, std::string_view what, const ProtectedFiles& inputs)
{
  AtomicFile file;
  if (!file.Open(path, diagnostics, what, inputs))
  {
    return false;
  }
  errno = 0;
  if (!write(file.File()))
  {
    file.Fail();
  }
  return file.Commit(diagnostics);
}

AtomicFolder::~AtomicFolder()
{
  if (!this->Committed && !this->TemporaryPath.empty())
  {
    std::vector<std::string> names;
    std::string stranger;
    OwnFilesOf(
      this->TemporaryPath, [](const std::string&) { return true; }, names, stranger);
    RemoveFolder(this->TemporaryPath, names);
  }
}

namespace
{
// AtomicFolder::CheckTarget, giving the files an existing folder holds.
bool CheckFolderTarget(const std::string& path, AtomicFolder::FileFilter isOwnFile,
  Diagnostics& diagnostics, const ProtectedFiles& inputs, std::vector<std::string>& names)
{
  struct stat status = {};
  if (::stat(path.c_str(), &status) != 0)
  {
    return true; // a new folder
  }
  const std::string expected = "a new folder or one of frames mocap wrote";
  if (!S_ISDIR(status.st_mode))
  {
    diagnostics.Expected(path, 0, expected,
      S_ISREG(status.st_mode) ? std::string("a file") : NonRegularFileKind(status.st_mode));
    return false;
  }
  std::string stranger;
  if (!OwnFilesOf(path, isOwnFile, names, stranger))
  {
    diagnostics.Expected(path, 0, expected, "a folder holding '" + stranger + "'");
    return false;
  }
  for (const std::string& name : names)
  {
    if (const std::string* input = inputs.Find(StampOf(path + "/" + name)))
    {
      diagnostics.Expected(path, 0, expected, "a folder holding " + *input + ", an input");
      return false;
    }
  }
  return true;
}

// Removes the temporary folders of `target` whose run died (its process is gone), if they hold
// only own files: a live run's folder, or one holding anything else, is left alone.
void RemoveDeadRunsFolders(const std::string& target, AtomicFolder::FileFilter isOwnFile)
{
  const fs::path path(target);
  const std::string prefix = path.filename().string() + ".tmp-";
  const fs::path parent = path.has_parent_path() ? path.parent_path() : fs::path(".");
  std::error_code code;
  for (fs::directory_iterator it(parent, code), end; !code && it != end; it.increment(code))
  {
    const std::string name = it->path().filename().string();
    std::error_code kind;
    const long pid = IsTemporaryName(name, prefix) ? PidOf(name, prefix) : 0;
    std::vector<std::string> names;
    std::string stranger;
    if (pid > 0 && fs::is_directory(it->symlink_status(kind)) && ::kill(pid, 0) != 0 &&
      errno == ESRCH && OwnFilesOf(it->path().string(), isOwnFile, names, stranger))
    {
      RemoveFolder(it->path().string(), names);
    }
  }
}
}

bool AtomicFolder::CheckTarget(const std::string& path, FileFilter isOwnFile,
  Diagnostics& diagnostics, const ProtectedFiles& inputs)
{
  std::vector<std::string> names;
  return CheckFolderTarget(path, isOwnFile, diagnostics, inputs, names);
}

bool AtomicFolder::Open(const std::string& path, FileFilter isOwnFile, Diagnostics& diagnostics,
  const ProtectedFiles& inputs)
{
  if (path.find('\0') != std::string::npos)
  {
    diagnostics.Expected(path, 0, "a folder name", "a NUL byte in it");
    return false;
  }
  struct stat status = {};
  this->TargetPath =
    ::lstat(path.c_str(), &status) == 0 && S_ISLNK(status.st_mode) ? CanonicalPath(path) : path;
  this->IsOwnFile = isOwnFile;
  this->Inputs = inputs;
  if (!CheckTarget(this->TargetPath, isOwnFile, diagnostics, inputs))
  {
    return false;
  }
  RemoveDeadRunsFolders(this->TargetPath, isOwnFile);
  return MakeTemporaryFolder(this->TargetPath, this->TemporaryPath, diagnostics);
}

bool AtomicFolder::Write(const std::string& name, std::string_view bytes, Diagnostics& diagnostics)
{
  const std::string path = this->TemporaryPath + "/" + name;
  const int descriptor =
    ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
  bool written = descriptor >= 0 && WriteAllBytes(descriptor, bytes);
  const int error = errno;
  written = descriptor >= 0 && ::close(descriptor) == 0 && written;
  if (!written)
  {
    diagnostics.Error(
      this->TargetPath + "/" + name, 0, "cannot write: " + Reason(error != 0 ? error : errno));
  }
  return written;
}

bool AtomicFolder::Commit(Diagnostics& diagnostics)
{
  struct stat status = {};
  std::vector<std::string> earlier;
  std::string aside;
  if (::lstat(this->TargetPath.c_str(), &status) == 0)
  {
    if (!CheckFolderTarget(this->TargetPath, this->IsOwnFile, diagnostics, this->Inputs, earlier))
    {
      return false;
    }
    aside = TemporaryName(this->TargetPath);
    if (std::rename(this->TargetPath.c_str(), aside.c_str()) != 0)
    {
      diagnostics.Error(this->TargetPath, 0, "cannot replace the folder: " + Reason(errno));
      return false;
    }
  }
  if (std::rename(this->TemporaryPath.c_str(), this->TargetPath.c_str()) != 0)
  {
    const int error = errno;
    if (!aside.empty())
    {
      std::rename(aside.c_str(), this->TargetPath.c_str());
    }
    diagnostics.Error(this->TargetPath, 0, "cannot write the folder: " + Reason(error));
    return false;
  }
  this->Committed = true;
  if (!aside.empty())
  {
    RemoveFolder(aside, earlier);
  }
  return true;
}

} // namespace mocap
