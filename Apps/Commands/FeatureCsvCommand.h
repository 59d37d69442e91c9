// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file FeatureCsvCommand.h
 * @brief What `mocap features` and `mocap segment` share: recordings (files, folders, clips)
 * read on worker threads, a feature selection, CSV to a file or standard output.
 */
#ifndef mocap_apps_FeatureCsvCommand_h
#define mocap_apps_FeatureCsvCommand_h

#include "Common/Command.h"
#include "Common/FeatureOptions.h"
#include "Common/MotionBatch.h"
#include "Common/MotionInput.h"

#include <string>
#include <vector>

namespace mocap
{
namespace apps
{

class FeatureCsvCommand : public Command
{
public:
  std::vector<std::string> InputPaths() const override
  {
    return this->Input.With(ClipFiles(this->Paths)); // a clip FILE:START-END reads FILE
  }
  std::vector<NamedOutput> OutputPaths() const override { return { { "--csv", this->CsvPath } }; }

protected:
  /// FILE... (--file), -j, --csv, the feature selection's options and the input options, with
  /// `more` (the command's own) after --csv.
  void AddSharedOptions(po::options_description& options,
    po::positional_options_description& positional,
    const std::function<void(po::options_description&)>& more = {});
  /// Refuses a command line without FILE (unless `fileOptional`) and out-of-range threads;
  /// validates the selection and the input options.
  void ValidateShared(const po::variables_map& variables, bool fileOptional = false);

  std::vector<std::string> Paths;
  std::string CsvPath;
  int Threads = 0;
  FeatureOptions Selection;
  MotionInput Input;
};

} // namespace apps
} // namespace mocap

#endif
