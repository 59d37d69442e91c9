// SPDX-License-Identifier: BSD-3-Clause
#include "Index/IndexLock.h"

#include "Core/FileText.h"

#include <cerrno>
#include <cstring>
#include <filesystem>

#include <fcntl.h>
#include <sys/file.h>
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
    ? ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC | O_NOFOLLOW, 0644)
    : ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NOFOLLOW);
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

namespace
{
// Exactly what SaveDatabase writes, `<name>.tmp-<pid>-<call>`, so that no file of the user's
// that merely starts alike is ever removed.
bool IsTemporaryName(const std::string& name, const std::string& prefix)
{
  if (name.compare(0, prefix.size(), prefix) != 0)
  {
    return false;
  }
  const std::string rest = name.substr(prefix.size());
  const std::size_t dash = rest.find('-');
  const auto digits = [](const std::string& text)
  { return !text.empty() && text.find_first_not_of("0123456789") == std::string::npos; };
  return dash != std::string::npos && digits(rest.substr(0, dash)) && digits(rest.substr(dash + 1));
}
}

int RemoveStaleTemporaries(const std::string& indexPath)
{
  namespace fs = std::filesystem;
  const fs::path target = CanonicalPath(indexPath);
  const std::string prefix = target.filename().string() + ".tmp-";
  std::error_code code;
  int removed = 0;
  for (fs::directory_iterator it(target.parent_path(), code), end; !code && it != end;
       it.increment(code))
  {
    const std::string name = it->path().filename().string();
    if (IsTemporaryName(name, prefix) && it->is_regular_file(code) && fs::remove(it->path(), code))
    {
      ++removed;
    }
  }
  return removed;
}

} // namespace mocap
