// SPDX-License-Identifier: BSD-3-Clause
#include "Common/OutputFile.h"

#include "Common/Command.h"
#include "Common/OutputSafety.h"
#include "Core/Diagnostics.h"

#include <cerrno>

namespace mocap
{
namespace apps
{

OutputFile::OutputFile(const std::string& path)
  : Out(&this->Bytes)
{
  Diagnostics diagnostics;
  if (!this->File.Open(path, diagnostics, "the file", CommandInputs()))
  {
    throw CommandError(diagnostics.FirstError());
  }
  this->Bytes.SetFile(this->File.File());
}

OutputFile::~OutputFile() = default;

void OutputFile::Commit()
{
  if (!this->Bytes.Finish())
  {
    errno = this->Bytes.Error();
    this->File.Fail();
  }
  Diagnostics diagnostics;
  if (!this->File.Commit(diagnostics))
  {
    throw CommandError(diagnostics.FirstError());
  }
}

} // namespace apps
} // namespace mocap
