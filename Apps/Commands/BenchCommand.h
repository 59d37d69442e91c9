// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file BenchCommand.h
 * @brief `mocap bench read`: read + forward-kinematics throughput beside two baselines measured
 * in the same run (a from_chars tokenizer pass over the same bytes, and Debian's `assimp info`).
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
  static long ReadAll(const Corpus& corpus, bool bvhOnly, std::vector<Motion>* motions);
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
  std::string WorkDirectory; ///< --work (growth)
  std::string PlotPath;      ///< --plot (growth)
  int Threads = 0;           ///< -j (growth)
  std::string Assimp;
  MotionInput Input;
};

} // namespace apps
} // namespace mocap

#endif
