// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file MotionLoader.h
 * @brief One entry point for every motion format: picks the reader by extension, finds the ASF
 * beside an AMC, applies frame-rate overrides and role maps.
 */
#ifndef mocap_MotionLoader_h
#define mocap_MotionLoader_h

#include "Core/Diagnostics.h"
#include "Core/InputLimits.h"
#include "Core/Motion.h"

#include <string>
#include <vector>

namespace mocap
{

struct LoadOptions
{
  /// A .bvh, .amc, .fbx, .glb, .gltf or .dae file (any letter case).
  std::string Path;
  /// ASF for an AMC; empty: FindSkeletonFile.
  std::string SkeletonPath;
  /// Overrides the file's rate (BVH) or the 120 Hz AMC default when > 0.
  double FrameRate = 0.0;
  /// Role map applied over the automatic roles (and a folder's `mocap.roles`); empty: none.
  std::string RoleMapPath;
  /// Apply the `mocap.roles` beside the file, when there is one, over the automatic roles.
  bool FolderRoleMap = true;
  /// Roles an index stored for this document; when set they replace every other mapping.
  RoleAssignment StoredRoles;
  /// Which character of a scene that holds several (SceneReader.h); other formats hold one.
  int SkeletonIndex = 0;
  /// Bounds on file size, joints and frames (InputLimits.h).
  InputLimits Limits;
  /// How the caller lets a user name the skeleton ("--skeleton" for the command line,
  /// "SkeletonFileName" for vtkMocapReader), for the message when none is found.
  std::string SkeletonOption;
};

/// True for the extensions LoadMotion reads: .bvh, .amc and the scene formats of SceneReader.h.
bool IsMotionFile(const std::string& path);

/// Fills options.SkeletonPath for an AMC that has none with FindSkeletonFile; false (with that
/// error) when none is found. Other files and given skeletons are left as they are.
bool ResolveSkeletonPath(LoadOptions& options, Diagnostics& diagnostics);

/// The name of the role map a folder's files take automatically.
constexpr const char* FolderRoleMapName = "mocap.roles";

/// Reads any supported motion and maps its roles: automatically (RoleInference.h), then the
/// folder's `mocap.roles`, then RoleMapPath, each over the last; or the StoredRoles alone.
/// Returns false after reporting one error.
bool LoadMotion(const LoadOptions& options, Motion& motion, Diagnostics& diagnostics);

/// The ASF for an AMC, found by subject prefix: an ASF whose name up to its first '-' (the
/// subject, e.g. `07` of `07-walk.asf`, `HDM_bd` of `HDM_bd.asf`) begins the AMC's name followed
/// by '_' or '-' (`07_01-walk.amc`, `HDM_bd_kick_001_120.amc`). Looks in the AMC's folder, its
/// parent and grandparent, and an `asf` folder in each, nearest first; the longest subject wins.
/// Reports an error (no match, or two ASFs equally good) and returns "" on failure; the error
/// gives names the search would accept for this AMC (`HDM_bd.asf` for `HDM_bd_kick_001_120.amc`,
/// `49.asf` or `49-*.asf` for `49_08_cartwheel.amc`) and, when given, the option that names one.
std::string FindSkeletonFile(const std::string& amcPath, Diagnostics& diagnostics,
  const std::string& skeletonOption = std::string());

struct MotionFileEntry
{
  std::string Path;
  /// True when found by walking a folder rather than named directly.
  bool FoundInFolder = false;
};

/// Motion files under each path (files as given, folders walked recursively, sorted per folder).
/// A path that does not exist is an error.
std::vector<MotionFileEntry> CollectMotionFiles(
  const std::vector<std::string>& paths, Diagnostics& diagnostics);

} // namespace mocap

#endif
