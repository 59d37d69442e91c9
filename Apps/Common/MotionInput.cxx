// SPDX-License-Identifier: BSD-3-Clause
#include "Common/MotionInput.h"

#include "Common/ParameterOptions.h"
#include "Core/InputLimitParameters.h"

#include "Core/Motion.h"
#include "Features/RelationalFeatures.h"
#include "Index/MotionDatabase.h"
#include "Readers/ReadParameters.h"

#include <cstdint>
#include <cstdlib>
#include <filesystem>

#ifndef MOCAP_DEFAULT_DATA_DIR
#define MOCAP_DEFAULT_DATA_DIR ""
#endif
#ifndef MOCAP_BUILD_BIN_DIR
#define MOCAP_BUILD_BIN_DIR ""
#endif

namespace mocap
{
namespace apps
{

namespace
{
// True when this process's executable is one of the build's own (in its bin folder), not an
// installed copy.
bool RunsFromBuildTree()
{
  std::error_code code;
  const std::filesystem::path self = std::filesystem::canonical("/proc/self/exe", code);
  const std::string built = MOCAP_BUILD_BIN_DIR;
  return !code && !built.empty() &&
    self.parent_path() == std::filesystem::weakly_canonical(built, code) && !code;
}
}

std::string DefaultDataDirectory()
{
  if (const char* named = std::getenv("MOCAP_DATA_DIR"))
  {
    return named;
  }
  // The build machine's folder means nothing to an installed copy.
  return RunsFromBuildTree() ? MOCAP_DEFAULT_DATA_DIR : "";
}

std::vector<std::string> DefaultCorpus()
{
  std::vector<std::string> corpus;
  for (const std::string& candidate :
    { std::string("/usr/share/assimp/models/BVH"), DefaultDataDirectory() })
  {
    std::error_code code;
    if (!candidate.empty() && std::filesystem::is_directory(candidate, code))
    {
      corpus.emplace_back(candidate);
    }
  }
  return corpus;
}

void MotionInput::AddOptions(po::options_description& options)
{
  AddParameterOptions(options, ReadParameters(), this->Load);
  // Input limits: corrupt headers and hostile files get an error naming the limit, never an
  // allocation the machine cannot make (Documentation/Readers.md, "Input limits"). Listed apart
  // under their own heading, the same in every command that reads recordings.
  po::options_description limits(
    "Input limits (the same in every command that reads recordings; Readers.md, \"Input "
    "limits\")");
  AddParameterOptions(limits, InputLimitParameters(), this->Load.Limits);
  options.add(limits);
}

void MotionInput::Validate() const
{
  if (this->Load.FrameRate != 0.0)
  {
    RequireRange("--frame-rate", this->Load.FrameRate, InputLimits::MinimumFrameRate,
      this->Load.Limits.MaximumFrameRate);
  }
}

std::vector<std::string> MotionInput::With(std::vector<std::string> paths) const
{
  for (const std::string* path : { &this->Load.SkeletonPath, &this->Load.RoleMapPath })
  {
    if (!path->empty())
    {
      paths.push_back(*path);
    }
  }
  return paths;
}

LoadOptions MotionInput::BaseLoadOptions() const
{
  LoadOptions options = this->Load;
  options.SkeletonOption = "--skeleton (-s)";
  // The core names a limit by its key; here a key is an option.
  options.Limits.Naming = ParameterSpelling::Key;
  options.Limits.KeyPrefix = "--";
  return options;
}

bool MotionInput::MakeLoadOptions(const std::string& path, LoadOptions& options,
  Diagnostics& diagnostics, const MotionDatabase* database) const
{
  options = this->BaseLoadOptions();
  options.Path = path;
  const int document =
    database && this->ReadsIndexedFilesAsIndexed() ? database->FindDocument(path) : -1;
  if (document >= 0)
  {
    if (!database->Documents.Check(document, diagnostics))
    {
      return false;
    }
    options = DocumentLoadOptions(database->Documents[document], options);
  }
  return ResolveSkeletonPath(options, diagnostics);
}

FrameSpan LoadNamedMotion(
  const MotionInput& input, const std::string& path, Motion& motion, std::ostream& err)
{
  Diagnostics diagnostics;
  LoadOptions options;
  if (input.MakeLoadOptions(ClipFiles({ path }).front(), options, diagnostics))
  {
    LoadMotion(options, motion, diagnostics);
  }
  PrintWarnings(diagnostics, err);
  ThrowIfErrors(diagnostics);
  return FramesNamed(path, motion);
}

FrameSpan LoadAndComputeFeatures(const MotionInput& input, const std::string& path,
  const FeatureSelection& selection, Motion& motion, FeatureMatrix& matrix, std::ostream& err)
{
  const FrameSpan span = LoadNamedMotion(input, path, motion, err);
  Diagnostics diagnostics;
  ComputeFeatures(motion, selection, matrix, diagnostics);
  PrintWarnings(diagnostics, err);
  ThrowIfErrors(diagnostics);
  return span;
}

} // namespace apps
} // namespace mocap
