// SPDX-License-Identifier: BSD-3-Clause
#include "Index/IndexLock.h"

#include "Core/FileText.h"

#include <cerrno>
#include <cstring>

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

namespace mocap
{

IndexLock::~IndexLock()
{
  this->Release();
}

std::string IndexLock::LockPath(const std::string& indexPath)
{
  return CanonicalPath(indexPath) + ".lock";
}

bool IndexLock::Acquire(const std::string& indexPath, IndexLockMode mode, Diagnostics& diagnostics)
{
  this->Release();
  const std::string path = LockPath(indexPath);
  // Readers never create the lock file (reading a missing index must not leave one behind);
  // every writer creates it before it writes.
  int descriptor = mode == IndexLockMode::Exclusive
    ? ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC | O_NOFOLLOW | O_NONBLOCK, 0644)
    : ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NOFOLLOW | O_NONBLOCK);
  if (descriptor < 0 && mode == IndexLockMode::Shared)
  {
    return true; // no writer yet, or a folder readers cannot write: see the header
  }
  if (descriptor < 0)
  {
    diagnostics.Error(
      path, 0, std::string("cannot open the index's lock file: ") + std::strerror(errno));
    return false;
  }
  struct stat status = {};
  if (::fstat(descriptor, &status) != 0 || !S_ISREG(status.st_mode))
  {
    diagnostics.Expected(
      path, 0, "a regular file as the index's lock file", NonRegularFileKind(status.st_mode));
    ::close(descriptor);
    return false;
  }
  int result = 0;
  do
  {
    result = ::flock(descriptor, mode == IndexLockMode::Exclusive ? LOCK_EX : LOCK_SH);
  } while (result != 0 && errno == EINTR);
  if (result != 0)
  {
    diagnostics.Error(path, 0, std::string("cannot lock the index: ") + std::strerror(errno));
    ::close(descriptor);
    return false;
  }
  this->Descriptor = descriptor;
  return true;
}

void IndexLock::Release()
{
  if (this->Descriptor >= 0)
  {
    ::close(this->Descriptor); // closing the last descriptor releases the flock
    this->Descriptor = -1;
  }
}

} // namespace mocap
