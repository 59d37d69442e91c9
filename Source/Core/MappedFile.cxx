// SPDX-License-Identifier: BSD-3-Clause
#include "Core/MappedFile.h"

#include "Core/Diagnostics.h"
#include "Core/FileText.h"

#include <cerrno>
#include <cstring>

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

namespace mocap
{

std::shared_ptr<const MappedFile> MappedFile::Open(
  const std::string& path, Diagnostics& diagnostics)
{
  // O_NONBLOCK: opening a FIFO must not wait for a writer; fstat then refuses it by name.
  const int descriptor = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (descriptor < 0)
  {
    ReportCannotOpen(path, diagnostics);
    return nullptr;
  }
  struct stat status = {};
  if (::fstat(descriptor, &status) != 0 || !S_ISREG(status.st_mode))
  {
    ::close(descriptor);
    diagnostics.Expected(path, 0, "a regular file", NonRegularFileKind(status.st_mode));
    return nullptr;
  }
  std::shared_ptr<MappedFile> mapped(new MappedFile());
  mapped->Size = static_cast<std::size_t>(status.st_size);
  if (mapped->Size > 0)
  {
    void* data = ::mmap(nullptr, mapped->Size, PROT_READ, MAP_PRIVATE, descriptor, 0);
    if (data == MAP_FAILED)
    {
      const int error = errno;
      ::close(descriptor);
      diagnostics.Error(path, 0, std::string("cannot map into memory: ") + std::strerror(error));
      return nullptr;
    }
    mapped->Data = static_cast<const char*>(data);
  }
  ::close(descriptor); // the mapping keeps the file
  return mapped;
}

MappedFile::~MappedFile()
{
  if (this->Data)
  {
    ::munmap(const_cast<char*>(this->Data), this->Size);
  }
}

} // namespace mocap
