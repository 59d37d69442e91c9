// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file SceneFiles.h
 * @brief The files a recording depends on besides itself and its skeleton: a .gltf's external
 * buffers and images (its `uri` strings other than `data:`), which carry its animation and so
 * belong in what an index remembers of it (RecordingStamp.h).
 */
#ifndef mocap_SceneFiles_h
#define mocap_SceneFiles_h

#include <string>
#include <vector>

namespace mocap
{

/// The existing files a .gltf names by `uri`, resolved from its folder (percent escapes decoded),
/// each once, in the order named; empty for other formats and for a .gltf that cannot be read.
/// Found by scanning the JSON text for `"uri"` members, which names more than assimp opens at
/// worst (a uri inside an extension): a change to any of them then reads the scene again.
std::vector<std::string> SceneDependencies(const std::string& path);
/// The same for a .gltf whose text the caller has read already.
std::vector<std::string> SceneDependencies(const std::string& path, const std::string& text);

} // namespace mocap

#endif
