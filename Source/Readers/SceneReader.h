// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file SceneReader.h
 * @brief FBX, glTF/GLB and Collada animations through assimp (Debian's libassimp-dev).
 *
 * A scene's node hierarchy and one animation's channels become a skeleton sequence like a BVH's:
 * the joints are the animated nodes and the nodes a mesh skins, with the nodes between them and
 * the node-only leaves below them (end sites; assimp names a BVH end site `EndSite_<joint>`,
 * renamed here `<joint>_Nub` as our BVH reader names it); everything above the skeleton's root is
 * folded into one fixed transform. Every frame is sampled at the file's key rate (or the given
 * rate): positions, rotations and scalings interpolated between keys, the node's own transform
 * where a channel leaves one out. Positions are in the file's units and axes, as for BVH; the
 * skeleton's offsets are the rest pose in world axes, which is what role inference reads. Our own
 * BVH and ASF/AMC readers remain the way to read those formats (several times faster).
 */
#ifndef mocap_SceneReader_h
#define mocap_SceneReader_h

#include "Core/Diagnostics.h"
#include "Core/InputLimits.h"
#include "Core/Motion.h"

#include <string>

namespace mocap
{

/// True for the extensions ReadSceneFile reads: .fbx, .glb, .gltf, .dae.
bool IsSceneFile(const std::string& path);

/// False when the environment variable MOCAP_SCENE_IN_PROCESS is set: scenes are then read in
/// this process (faster, for benchmarks and debuggers; a file that crashes assimp ends the
/// program). Otherwise each read runs in a child process (IsolatedRead.h).
bool SceneReadsInChildProcess();

/// Reads the scene's first animation with channels. `frameRate` > 0 resamples at that rate. A
/// scene of several characters (two or more subtrees of animated nodes under a node that is no
/// joint) gives the one numbered `skeletonIndex` (in scene order) and a warning naming the
/// others; an index past the last is an error.
bool ReadSceneFile(const std::string& path, Motion& motion, Diagnostics& diagnostics,
  double frameRate = 0.0, const InputLimits& limits = InputLimits(), int skeletonIndex = 0);

/// The same for a scene held in memory; `path` names it in messages and its extension tells the
/// format.
bool ReadSceneMemory(const std::string& bytes, const std::string& path, Motion& motion,
  Diagnostics& diagnostics, double frameRate = 0.0, const InputLimits& limits = InputLimits(),
  int skeletonIndex = 0);

/// ReadSceneMemory without the child process, whatever the environment says: for the fuzz target
/// that must see the coverage of our checks after assimp. A file that crashes assimp ends this
/// process.
bool ReadSceneMemoryInThisProcess(const std::string& bytes, const std::string& path, Motion& motion,
  Diagnostics& diagnostics, double frameRate = 0.0, const InputLimits& limits = InputLimits());

} // namespace mocap

#endif
