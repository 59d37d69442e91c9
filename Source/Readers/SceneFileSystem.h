// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file SceneFileSystem.h
 * @brief The files assimp opens for a scene (a .gltf's buffers and images, a Collada file's
 * images), read through our own checks instead of assimp's fopen: only regular files (a FIFO or
 * device is refused before anything opens it for reading, so nothing blocks), and all of a
 * scene's files together within the file-size limit, so that its memory bound counts every byte
 * it depends on.
 */
#ifndef mocap_SceneFileSystem_h
#define mocap_SceneFileSystem_h

#include "Core/Diagnostics.h"

#include <assimp/DefaultIOSystem.h>

#include <cstdint>
#include <deque>
#include <string>

namespace mocap
{

class SceneFileSystem : public Assimp::DefaultIOSystem
{
public:
  /// Files beyond `alreadyRead` bytes (the scene's own file, read before) may add up to at most
  /// `maximumBytes`; refusals name the scene `scenePath` and then the file.
  /// `limitName` names the limit that raises `maximumBytes` (InputLimits::NameOf).
  SceneFileSystem(std::string scenePath, std::uint64_t maximumBytes, std::uint64_t alreadyRead,
    std::string limitName);

  bool Exists(const char* path) const override;
  Assimp::IOStream* Open(const char* path, const char* mode = "rb") override;

  /// The scene's file and every file opened, in bytes.
  std::uint64_t TotalBytes() const { return this->Total; }
  /// Why a file was refused (not a regular file, over the limit); empty when none was.
  const Diagnostics& Refusals() const { return this->Refused; }

private:
  std::string ScenePath;
  std::uint64_t MaximumBytes;
  std::uint64_t Total;
  std::string LimitName;
  /// The files' bytes, which assimp's streams read where they lie (the importer owns this file
  /// system, so they live as long as its streams).
  std::deque<std::string> Contents;
  Diagnostics Refused;
};

} // namespace mocap

#endif
