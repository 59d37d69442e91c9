// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file GrowthBenchmark.h
 * @brief `mocap bench growth`: how an index and its queries grow with the corpus, measured on real
 * indexes of 1x to 500x copies of it (hard links of its files, so each copy is a corpus of its
 * own paths at no disk cost). Per scale, child processes of this mocap build the index, verify
 * it whole and answer two queries as a user runs them; wait4 gives each one's wall time and peak
 * resident memory. Prints a markdown table and draws it log-log (vtkMocapGrowthPlot).
 */
#ifndef mocap_apps_GrowthBenchmark_h
#define mocap_apps_GrowthBenchmark_h

#include <functional>
#include <iosfwd>
#include <string>
#include <vector>

namespace mocap
{
namespace apps
{

struct GrowthBenchmarkOptions
{
  std::vector<std::string> Corpus; ///< folders (or files) copied at each scale
  std::vector<int> Scales;         ///< copies of the corpus, increasing
  /// Where the copies and indexes go; empty: a temporary folder, removed at the end.
  std::string WorkDirectory;
  std::string PlotPath;      ///< the PNG to draw; empty: none
  std::string DataDirectory; ///< the shared data, whose HDM05 recordings are the examples
  int Threads = 0;           ///< mocap index -j
  int Repeat = 3;            ///< runs per query; the median is reported
  std::function<void(std::size_t, std::size_t)> Progress;
};

void RunGrowthBenchmark(
  const GrowthBenchmarkOptions& options, std::ostream& out, std::ostream& err);

} // namespace apps
} // namespace mocap

#endif
