// SPDX-License-Identifier: BSD-3-Clause
#include "Commands/FeatureCsvCommand.h"

namespace mocap
{
namespace apps
{

void FeatureCsvCommand::AddSharedOptions(po::options_description& options,
  po::positional_options_description& positional,
  const std::function<void(po::options_description&)>& more)
{
  options.add_options()("file", po::value(&this->Paths)->multitoken(),
    "motion files, folders (walked as mocap index walks them) or clips FILE:START-END")("threads,j",
    po::value(&this->Threads)->default_value(0),
    "worker threads over many recordings; 0 uses every hardware thread")("csv",
    po::value(&this->CsvPath),
    "CSV file to write (temporary name, then renamed) [Default: standard output]");
  if (more)
  {
    more(options);
  }
  this->Selection.AddOptions(options);
  this->Input.AddOptions(options);
  positional.add("file", -1);
}

void FeatureCsvCommand::ValidateShared(const po::variables_map& variables, bool fileOptional)
{
  if (!fileOptional && !variables.count("file"))
  {
    throw UsageError("expected a motion FILE");
  }
  RequireRange("--threads", this->Threads, 0, 1024);
  this->Selection.Validate();
  this->Input.Validate();
}

} // namespace apps
} // namespace mocap
