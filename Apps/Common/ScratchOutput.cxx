// SPDX-License-Identifier: BSD-3-Clause
#include "Common/ScratchOutput.h"

#include "Common/Command.h"
#include "Common/OutputFile.h"
#include "Core/AtomicOutput.h"
#include "Core/Diagnostics.h"

#include <cstdio>
#include <fstream>
#include <unistd.h>

namespace mocap
{
namespace apps
{

ScratchOutput::ScratchOutput(std::string path)
  : Path(std::move(path))
{
  Diagnostics diagnostics;
  std::string target;
  if (!ResolveOutputPath(this->Path, target, diagnostics) ||
    !MakeTemporaryFolder(target, this->Folder, diagnostics, true))
  {
    throw CommandError(diagnostics.FirstError());
  }
  this->ScratchPath = this->Folder + "/scratch" + LowerExtension(this->Path);
}

ScratchOutput::~ScratchOutput()
{
  ::unlink(this->ScratchPath.c_str());
  ::rmdir(this->Folder.c_str());
}

void ScratchOutput::Commit(const std::string& what)
{
  std::ifstream written(this->ScratchPath, std::ios::binary);
  if (!written || written.peek() == std::ifstream::traits_type::eof())
  {
    throw CommandError(this->Path + ": the " + what + " was not written");
  }
  OutputFile file(this->Path);
  file.Stream() << written.rdbuf();
  file.Commit();
}

} // namespace apps
} // namespace mocap
