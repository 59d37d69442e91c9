// SPDX-License-Identifier: BSD-3-Clause
#include "Readers/SceneFileSystem.h"

#include "Core/FileText.h"

#include <assimp/MemoryIOWrapper.h>

#include <cstring>

#include <sys/stat.h>

namespace mocap
{

SceneFileSystem::SceneFileSystem(std::string scenePath, std::uint64_t maximumBytes,
  std::uint64_t alreadyRead, std::string limitName)
  : ScenePath(std::move(scenePath))
  , MaximumBytes(maximumBytes)
  , Total(alreadyRead)
  , LimitName(std::move(limitName))
{
}

bool SceneFileSystem::Exists(const char* path) const
{
  // assimp's own test opens the file, which blocks on a FIFO: a stat says as much.
  struct stat status = {};
  return path && ::stat(path, &status) == 0;
}

Assimp::IOStream* SceneFileSystem::Open(const char* path, const char* mode)
{
  if (!path || !mode || std::strchr(mode, 'w') || std::strchr(mode, 'a') || std::strchr(mode, '+'))
  {
    return nullptr; // a reader writes nothing
  }
  const std::uint64_t left =
    this->Total < this->MaximumBytes ? this->MaximumBytes - this->Total : 0;
  std::string& bytes = this->Contents.emplace_back();
  Diagnostics diagnostics;
  if (!ReadFileText(
        path, bytes, diagnostics, left, this->LimitName + ", for the scene's files together"))
  {
    // A missing file is assimp's to report (it tries several names); anything else is ours.
    struct stat status = {};
    if (::stat(path, &status) == 0)
    {
      this->Refused.Error(this->ScenePath, 0, "the file it names, " + diagnostics.FirstError());
    }
    this->Contents.pop_back();
    return nullptr;
  }
  this->Total += bytes.size();
  return new Assimp::MemoryIOStream(
    reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
}

} // namespace mocap
