// SPDX-License-Identifier: BSD-3-Clause
#include "Common/ScratchOutput.h"

#include "Common/Command.h"
#include "Common/OutputFile.h"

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
  const std::size_t dot = this->Path.rfind('.');
  const std::string extension = dot == std::string::npos ? "" : this->Path.substr(dot);
  this->ScratchPath = this->Path + ".tmp-" + std::to_string(::getpid()) + "-scratch" + extension;
}

ScratchOutput::~ScratchOutput()
{
  std::remove(this->ScratchPath.c_str());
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
