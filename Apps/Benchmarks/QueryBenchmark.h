// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file QueryBenchmark.h
 * @brief `mocap bench query`: the paper's Table 1 on this project's data, with baselines run in
 * the same process (a linear scan, the paper's list algorithms, subsequence DTW on positions).
 */
#ifndef mocap_apps_QueryBenchmark_h
#define mocap_apps_QueryBenchmark_h

#include "Readers/MotionLoader.h"

#include <cstddef>
#include <functional>
#include <iosfwd>
#include <vector>

namespace mocap
{
namespace apps
{

struct QueryBenchmarkOptions
{
  int Queries = 10000; ///< random queries per scenario
  /// Of those, the first this many are answered by the baseline too (the paper's list algorithms
  /// take tens of milliseconds a query at 14.5 M frames); the speed-up compares those.
  int BaselineQueries = 1000;
  /// Hears of each scenario done, when set.
  std::function<void(std::size_t, std::size_t)> Progress;
  long TargetFrames = 1300000; ///< the paper's D180 scale: the copies of the corpus that reach it
  /// Database sizes measured, as copies of the corpus; empty: those reaching TargetFrames and
  /// ten times as many.
  std::vector<int> Scales;
  unsigned Seed = 2005;
  /// Worker threads answering a scenario's queries (each query and its baseline on one thread,
  /// so their ratio compares like with like); 0: every hardware thread. The queries and every
  /// count are the serial run's.
  int Threads = 0;
};

/// Runs the benchmark over the given motions and prints markdown tables to `out`.
void RunQueryBenchmark(const std::vector<LoadOptions>& loads, const QueryBenchmarkOptions& options,
  std::ostream& out, std::ostream& err);

} // namespace apps
} // namespace mocap

#endif
