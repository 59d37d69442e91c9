// SPDX-License-Identifier: BSD-3-Clause
#include "Common/OutputFile.h"

#include "Common/Command.h"
#include "Core/Diagnostics.h"
#include "Core/FileText.h"

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <unistd.h>

namespace mocap
{
namespace apps
{

namespace
{
// Through a symbolic link, the link's target; the link itself is never replaced.
std::string WrittenPath(const std::string& path)
{
  Diagnostics diagnostics;
  std::string target;
  if (!ResolveOutputPath(path, target, diagnostics))
  {
    throw CommandError(diagnostics.FirstError());
  }
  return target;
}

// Unique per process and call, beside the target (rename is atomic within one file system).
std::string TemporaryName(const std::string& path)
{
  static std::atomic<unsigned> calls{ 0 };
  return path + ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(calls++);
}
}

OutputFile::OutputFile(const std::string& path)
  : FinalPath(WrittenPath(path))
  , TemporaryPath(TemporaryName(this->FinalPath))
  , File(this->TemporaryPath, std::ios::binary | std::ios::trunc)
{
  if (!this->File)
  {
    throw CommandError(path + ": cannot open for writing: " + std::strerror(errno));
  }
}

OutputFile::~OutputFile()
{
  if (!this->Committed)
  {
    this->File.close();
    std::remove(this->TemporaryPath.c_str());
  }
}

void OutputFile::Commit()
{
  this->File.flush();
  this->File.close();
  if (!this->File || std::rename(this->TemporaryPath.c_str(), this->FinalPath.c_str()) != 0)
  {
    throw CommandError(this->FinalPath + ": cannot write: " + std::strerror(errno));
  }
  this->Committed = true;
}

} // namespace apps
} // namespace mocap
