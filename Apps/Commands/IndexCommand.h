// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file IndexCommand.h
 * @brief `mocap index`: builds or extends a persistent inverted-list index of motion files.
 */
#ifndef mocap_apps_IndexCommand_h
#define mocap_apps_IndexCommand_h

#include "Common/Command.h"
#include "Common/MotionInput.h"
#include "Core/FileText.h"
#include "Features/FeatureSelection.h"
#include "Index/IndexBuilder.h"
#include "Index/MotionDatabase.h"

#include <chrono>

#include <vector>

namespace mocap
{
namespace apps
{

class IndexCommand : public Command
{
public:
  std::string Name() const override { return "index"; }
  mocapCommandOverrides();
  void Validate(const po::variables_map& variables) override;
  std::vector<std::string> InputPaths() const override { return this->Input.With(this->Paths); }
  std::vector<NamedOutput> OutputPaths() const override
  {
    return { { this->UpdatePath.empty() ? "-o" : "--update", this->OutputPath } };
  }

private:
  /// --verify: opens the index whole and says whether it is sound.
  int Verify(std::ostream& out) const;
  /// Saves under the exclusive lock, first merging in what another run appended meanwhile (an
  /// --update instead refuses to write over an index another run replaced).
  void Commit(MotionDatabase& database, std::size_t firstNew, const FileStamp& loadedStamp,
    std::ostream& err) const;
  /// --update: the index brought up to date and committed.
  int RunUpdate(const MotionDatabase& indexed, const IndexBuildOptions& options,
    const FileStamp& loadedStamp, std::chrono::steady_clock::time_point started, std::ostream& out,
    std::ostream& err) const;
  /// "F frames, B bytes, T s" and a line per group.
  /// Frames, bytes and seconds, then each group's features and segments.
  void PrintSizes(const MotionDatabase& groups, long frames,
    const std::vector<std::uint32_t>& segments, double seconds, std::ostream& out) const;

  std::vector<std::string> Paths;
  std::string OutputPath;
  std::string UpdatePath; ///< --update: the index to bring up to date, in place
  std::string VerifyPath; ///< --verify: the index to check whole
  /// --set and --quirks of FeatureSelectionParameters() (the groups' default set and quirks).
  FeatureSelectionOptions Named;
  std::string Groups;
  /// Which of --set, --groups and --quirks the command line gave ("--set, --groups"): with
  /// --append they must describe the index's groups.
  std::string GroupOptions;
  bool Append = false;
  bool Quiet = false;
  bool Strict = false;
  bool Prune = false;
  int Threads = 0;
  MotionInput Input;
};

} // namespace apps
} // namespace mocap

#endif
