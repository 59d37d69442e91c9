// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file OutputSafety.h
 * @brief No command writes over what it reads: outputs are checked against the inputs by file
 * identity (device and inode, so links and `../` spellings count) before any work is done.
 */
#ifndef mocap_apps_OutputSafety_h
#define mocap_apps_OutputSafety_h

#include "Common/Command.h"
#include "Core/AtomicOutput.h"

#include <string>
#include <vector>

namespace mocap
{
namespace apps
{

/// Throws UsageError naming the option when an output (through any symbolic link) exists and
/// is not a regular file, is a recording or skeleton (IsRecordingOrSkeleton), is the same file as
/// one of `inputs`, or is the same file as another output; a folder output must be new or hold
/// only an earlier run's frames. Keeps `inputs` as CommandInputs.
void CheckOutputs(const std::vector<NamedOutput>& outputs, const std::vector<std::string>& inputs);

/// The inputs of this run, as the last CheckOutputs saw them: every file the command writes
/// (OutputFile, AnimationOutput) is checked against them again when it is written.
const ProtectedFiles& CommandInputs();

} // namespace apps
} // namespace mocap

#endif
