// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file BenchCommand.h
 * @brief `mocap bench`: each stage measures beside baselines run in the same process and minute
 * (read: read + FK against a from_chars pass and Debian's assimp; features; query: the paper's
 * Table 1 scenarios, QueryBenchmark.h; retrieval, RetrievalBenchmark.h; memory,
 * MemoryBenchmark.h; growth, GrowthBenchmark.h), on every core unless -j says otherwise.
 */
#ifndef mocap_apps_BenchCommand_h
#define mocap_apps_BenchCommand_h

#include "Common/Command.h"
#include "Common/MotionInput.h"

#include <vector>

namespace mocap
{
struct Motion;
}

namespace mocap
{
namespace apps
{

class BenchCommand : public Command
{
public:
  std::string Name() const override { return "bench"; }
  /// --plot draws the growth table.
  bool Draws(const std::vector<std::string>& arguments) const override
  {
    return GivesOption(arguments, "plot");
  }
  mocapCommandOverrides();
  void Validate(const po::variables_map& variables) override;

private:
  struct Corpus
  {
    std::vector<LoadOptions> Loads;
    std::vector<std::string> BvhFiles;
    double Bytes = 0;
    double BvhBytes = 0;
    int Skipped = 0;
  };
  Corpus CollectCorpus(const std::vector<std::string>& defaults, std::ostream& err) const;
  int RunRead(const Corpus& corpus, std::ostream& out, std::ostream& err);
  int RunFeatures(const Corpus& corpus, std::ostream& out, std::ostream& err);
  /// Reads the corpus (or its BVH files) on the worker threads; returns the frames, and the
  /// motions in corpus order when asked.
  long ReadAll(const Corpus& corpus, bool bvhOnly, std::vector<Motion>* motions) const;
  /// The best of --repeat runs of `work`, in seconds, its runs shown as progress of `what`.
  double Measure(
    const std::string& what, std::ostream& err, const std::function<void()>& work) const;
  static void PrintRow(std::ostream& out, const std::string& name, double seconds, double bytes,
    long frames, const std::string& ratio);

  std::string Stage;
  std::vector<std::string> Paths;
  int Repeat = 3;
  bool Quiet = false;
  std::string ScalesText;  ///< --scales as given
  std::vector<int> Scales; ///< --scales: copies of the corpus (query)
  int Queries = 10000;
  int BaselineQueries = 1000; ///< --baseline-queries (query)
  std::string WorkDirectory;  ///< --work (growth)
  std::string PlotPath;       ///< --plot (growth)
  int Threads = 0;            ///< -j: worker threads of every stage
  std::string Assimp;
  MotionInput Input;
};

} // namespace apps
} // namespace mocap

#endif
