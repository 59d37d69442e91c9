// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file OutputSafety.h
 * @brief No command writes over what it reads: outputs are checked against the inputs by file
 * identity (device and inode, so links and `../` spellings count) before any work is done.
 */
#ifndef mocap_apps_OutputSafety_h
#define mocap_apps_OutputSafety_h

#include "Common/Command.h"

#include <string>
#include <vector>

namespace mocap
{
namespace apps
{

/// True for the extensions of recordings and skeletons (.bvh, .amc, .asf, .c3d, .fbx, .glb,
/// .gltf, .dae): mocap never writes one, so an existing file of that kind is never an output.
bool IsRecordingOrSkeleton(const std::string& path);

/// Throws UsageError naming the option when an output (through any symbolic link) exists and
/// is not a regular file, is a recording or skeleton, is the same file as one of `inputs`, or
/// is the same file as another output.
void CheckOutputs(const std::vector<NamedOutput>& outputs, const std::vector<std::string>& inputs);

} // namespace apps
} // namespace mocap

#endif
