// SPDX-License-Identifier: BSD-3-Clause
#include "Common/OutputFile.h"

#include "Common/Command.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <unistd.h>

namespace mocap
{
namespace apps
{

OutputFile::OutputFile(std::string path)
  : FinalPath(std::move(path))
  , TemporaryPath(this->FinalPath + ".tmp-" + std::to_string(::getpid()))
  , File(this->TemporaryPath, std::ios::binary | std::ios::trunc)
{
  if (!this->File)
  {
    throw CommandError(this->FinalPath + ": cannot open for writing: " + std::strerror(errno));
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
