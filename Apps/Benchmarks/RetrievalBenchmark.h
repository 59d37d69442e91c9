// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file RetrievalBenchmark.h
 * @brief `mocap bench retrieval`: whole ranked queries by example through the index against the
 * DTW baseline, query after query in one process, so both see the same machine.
 */
#ifndef mocap_apps_RetrievalBenchmark_h
#define mocap_apps_RetrievalBenchmark_h

#include "Readers/MotionLoader.h"

#include <cstddef>
#include <functional>
#include <iosfwd>
#include <vector>

namespace mocap
{
namespace apps
{

struct RetrievalBenchmarkOptions
{
  /// Queries: the whole recordings of this many documents, evenly spread; more: every document.
  int Queries = 10000;
  /// Hears of each query done, when set.
  std::function<void(std::size_t, std::size_t)> Progress;
  /// Worker threads, each answering one example by the index and then by DTW (so each ratio
  /// compares queries run alike); 0: every hardware thread.
  int Threads = 0;
};

/// Indexes the motions (set A's default groups) and their normalised poses, then times, for each
/// query recording in turn, the automatic query (features, search, ranking of every hit) and the
/// DTW baseline at the full frame rate; prints a markdown table to `out`.
void RunRetrievalBenchmark(const std::vector<LoadOptions>& loads,
  const RetrievalBenchmarkOptions& options, std::ostream& out, std::ostream& err);

} // namespace apps
} // namespace mocap

#endif
