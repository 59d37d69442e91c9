// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file MemoryBenchmark.h
 * @brief `mocap bench memory`: the peak resident memory of reading one recording, measured in a
 * child process per file (getrusage of the child), for the largest real recordings and for
 * hostile files written for the purpose (an AMC of 3x10^6 bare frame numbers, a BVH of joints
 * without channels), against the documented bound.
 */
#ifndef mocap_apps_MemoryBenchmark_h
#define mocap_apps_MemoryBenchmark_h

#include "Readers/MotionLoader.h"

#include <cstdint>
#include <iosfwd>
#include <vector>

namespace mocap
{
namespace apps
{

/// The documented bound on reading one file (Readers.md, "Input limits"): peak resident memory
/// above the process's own, at most this many times the file's size plus MemoryBoundSlackMiB.
constexpr double MemoryBoundFactor = 48.0;
constexpr double MemoryBoundSlackMiB = 128.0;

/// Reads each of `loads` (and the hostile files, made in a temporary folder; the AMC needs
/// `hdm05Skeleton`, skipped when empty) in a child process of its own and prints a markdown
/// table of file size, outcome, peak memory and its ratio to the size. Returns false when a
/// file's memory exceeds the bound.
bool RunMemoryBenchmark(const std::vector<LoadOptions>& loads, const std::string& hdm05Skeleton,
  std::ostream& out, std::ostream& err);

} // namespace apps
} // namespace mocap

#endif
