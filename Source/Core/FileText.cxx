// SPDX-License-Identifier: BSD-3-Clause
#include "Core/FileText.h"

#include "Core/Diagnostics.h"
#include "Core/InputLimits.h"
#include "Core/TextCursor.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace mocap
{

std::string NonRegularFileKind(unsigned mode)
{
  return S_ISDIR(mode) ? "a directory"
    : S_ISFIFO(mode)   ? "a FIFO (named pipe)"
    : S_ISCHR(mode)    ? "a character device"
    : S_ISBLK(mode)    ? "a block device"
    : S_ISSOCK(mode)   ? "a socket"
                       : "not a regular file";
}

void ReportCannotOpen(const std::string& path, Diagnostics& diagnostics)
{
  diagnostics.Error(path, 0,
    errno == ENOENT ? std::string("cannot open: no such file")
                    : std::string("cannot open: ") + std::strerror(errno));
}

bool ReadFileText(const std::string& path, std::string& text, Diagnostics& diagnostics,
  std::uint64_t maximumBytes, const std::string& limitName)
{
  // O_NONBLOCK: opening a FIFO must not wait for a writer; fstat then refuses it by name.
  const int descriptor = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (descriptor < 0)
  {
    ReportCannotOpen(path, diagnostics);
    return false;
  }
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(::fdopen(descriptor, "rb"), std::fclose);
  if (!file)
  {
    ::close(descriptor);
    diagnostics.Error(path, 0, std::string("cannot open: ") + std::strerror(errno));
    return false;
  }
  struct stat status = {};
  if (::fstat(descriptor, &status) != 0 || !S_ISREG(status.st_mode))
  {
    diagnostics.Expected(path, 0, "a regular file", NonRegularFileKind(status.st_mode));
    return false;
  }
  ::fcntl(descriptor, F_SETFL, ::fcntl(descriptor, F_GETFL) & ~O_NONBLOCK);
  // One allocation of the file's size, then one read; loop for files that grow or lie about it.
  const auto size = static_cast<std::uint64_t>(status.st_size);
  const auto tooLarge = [&](std::uint64_t bytes)
  {
    diagnostics.Expected(path, 0,
      InputLimits::Describe(static_cast<std::int64_t>(maximumBytes), "bytes", limitName),
      "a file of " + std::to_string(bytes) + " bytes");
    return false;
  };
  if (size > maximumBytes)
  {
    return tooLarge(size);
  }
  text.assign(static_cast<std::size_t>(size), '\0');
  std::size_t filled = text.empty() ? 0 : std::fread(text.data(), 1, text.size(), file.get());
  text.resize(filled);
  char buffer[1 << 16];
  std::size_t count = 0;
  while ((count = std::fread(buffer, 1, sizeof(buffer), file.get())) > 0)
  {
    if (text.size() + count > maximumBytes)
    {
      return tooLarge(text.size() + count);
    }
    text.append(buffer, count);
  }
  if (std::ferror(file.get()))
  {
    diagnostics.Error(path, 0, std::string("cannot read: ") + std::strerror(errno));
    return false;
  }
  return true;
}

bool CheckReadableFile(const std::string& path, Diagnostics& diagnostics)
{
  struct stat status = {};
  if (::stat(path.c_str(), &status) != 0)
  {
    ReportCannotOpen(path, diagnostics);
    return false;
  }
  if (!S_ISREG(status.st_mode))
  {
    diagnostics.Expected(path, 0, "a regular file", NonRegularFileKind(status.st_mode));
    return false;
  }
  return true;
}

FileStamp StampOf(const std::string& path)
{
  struct stat status = {};
  if (::stat(path.c_str(), &status) != 0)
  {
    return {};
  }
  return { true, static_cast<std::uint64_t>(status.st_dev),
    static_cast<std::uint64_t>(status.st_ino), static_cast<std::int64_t>(status.st_size),
    static_cast<std::int64_t>(status.st_mtim.tv_sec) * 1000000000 + status.st_mtim.tv_nsec };
}

std::string CanonicalPath(const std::string& path)
{
  std::error_code code;
  const std::filesystem::path canonical = std::filesystem::weakly_canonical(path, code);
  if (!code)
  {
    return canonical.string();
  }
  return std::filesystem::absolute(path, code).lexically_normal().string();
}

bool ResolveOutputPath(const std::string& path, std::string& target, Diagnostics& diagnostics)
{
  namespace fs = std::filesystem;
  struct stat status = {};
  target = path;
  // A dangling link's target does not exist yet, which CanonicalPath cannot resolve: the chain
  // of links is followed by hand (as the kernel does, at most 40 of them).
  for (int hops = 0; ::lstat(target.c_str(), &status) == 0 && S_ISLNK(status.st_mode); ++hops)
  {
    std::error_code code;
    const fs::path next = fs::read_symlink(target, code);
    if (code || hops == 40)
    {
      diagnostics.Expected(path, 0, "a file name or a link that leads to one",
        code ? "a link that cannot be read" : "a loop of links");
      return false;
    }
    target = CanonicalPath(
      next.is_absolute() ? next.string() : (fs::path(target).parent_path() / next).string());
  }
  if (::stat(target.c_str(), &status) == 0 && !S_ISREG(status.st_mode))
  {
    diagnostics.Expected(
      path, 0, "a regular file or a new file name to write", NonRegularFileKind(status.st_mode));
    return false;
  }
  return true;
}

bool WriteAllBytes(int descriptor, std::string_view bytes)
{
  for (std::size_t done = 0; done < bytes.size();)
  {
    const ssize_t wrote = ::write(descriptor, bytes.data() + done, bytes.size() - done);
    if (wrote < 0 && errno == EINTR)
    {
      continue;
    }
    if (wrote <= 0)
    {
      errno = wrote == 0 ? EIO : errno;
      return false;
    }
    done += static_cast<std::size_t>(wrote);
  }
  return true;
}

std::string LowerExtension(const std::string& path)
{
  return ToLower(std::filesystem::path(path).extension().string());
}

} // namespace mocap
