// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file IsolatedRead.h
 * @brief Runs a motion read in a child process, so a library that crashes on a malformed file
 * (assimp does: FuzzScene found a GLB that makes its glTF importer dereference null) fails the
 * read with an error instead of ending the program.
 *
 * The child (fork) runs the read and sends the motion's skeleton (names, parents, offsets, end
 * sites), rate, frames, positions and the diagnostics back through a pipe; the parent rebuilds
 * the motion, whose roles the caller maps. A child killed by a signal is reported as
 * `path: expected <expected>, found a file that crashed the reader (signal N, NAME)`; one that
 * has not answered after `seconds` is killed and reported as `... found a reader that did not
 * finish in S s`. Whatever happens in the child (an exception, bad_alloc), it leaves by _exit:
 * it never unwinds into the parent's code it was forked from. Channel values do not cross (scene
 * reads have none). When no process can be started, the read runs in this process.
 */
#ifndef mocap_IsolatedRead_h
#define mocap_IsolatedRead_h

#include "Core/Diagnostics.h"
#include "Core/Motion.h"

#include <cstdint>
#include <functional>
#include <string>

namespace mocap
{

/// Runs `read` in a child process, for at most `seconds` and, with `memoryBytes` > 0, in at most
/// that much address space beyond what the process held when it started (RLIMIT_AS): a library
/// that asks a small hostile file for gigabytes then fails its allocation (`found more memory
/// than the reader could have`) instead of taking the machine's memory. Returns its result with
/// its motion and diagnostics.
bool ReadInChildProcess(const std::function<bool(Motion&, Diagnostics&)>& read,
  const std::string& path, const std::string& expected, Motion& motion, Diagnostics& diagnostics,
  double seconds = 600.0, std::uint64_t memoryBytes = 0,
  const std::string& secondsLimit = "max-scene-seconds");

} // namespace mocap

#endif
