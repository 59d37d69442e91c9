// SPDX-License-Identifier: BSD-3-Clause
#include "Common/MotionInput.h"

#include "Core/Motion.h"
#include "Features/RelationalFeatures.h"
#include "Index/MotionDatabase.h"

#include <cstdint>
#include <filesystem>

#ifndef MOCAP_DEFAULT_DATA_DIR
#define MOCAP_DEFAULT_DATA_DIR ""
#endif

namespace mocap
{
namespace apps
{

std::string DefaultDataDirectory()
{
  return MOCAP_DEFAULT_DATA_DIR;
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
  options.add_options()("skeleton,s", po::value(&this->SkeletonPath),
    "ASF skeleton for AMC files [Default: the ASF found beside each AMC by subject prefix, e.g. "
    "HDM_bd.asf for HDM_bd_*.amc, 07-*.asf for 07_01*.amc]");
  options.add_options()("frame-rate,r", po::value(&this->FrameRate)->default_value(0.0),
    "frame rate override in Hz, from 1 to --max-rate; 0 keeps the BVH Frame Time, or 120 Hz for "
    "AMC");
  options.add_options()("skeleton-index",
    po::value(&this->SkeletonIndex)->default_value(this->SkeletonIndex),
    "which character to read of a scene (FBX, glTF, Collada) that holds several, numbered from 0 "
    "in the order the warning lists them (0 to 10000)");
  options.add_options()("role-map", po::value(&this->RoleMapPath),
    "role map applied over the automatic roles: 'role joint name' per line, '#' comments, "
    "[pattern] sections for some files (DataModel.md, \"Role maps\") [Default: none; roles are "
    "found on any humanoid rig, then a mocap.roles beside the files applies; an indexed file "
    "keeps the roles it was indexed with]");
  // Input limits: corrupt headers and hostile files get an error naming the limit, never an
  // allocation the machine cannot make (Documentation/Readers.md, "Input limits"). Signed
  // values, so that "-5" is refused rather than wrapped to a huge unsigned number. Listed apart
  // under their own heading, the same in every command that reads recordings.
  po::options_description limits(
    "Input limits (the same in every command that reads recordings; Readers.md, \"Input "
    "limits\")");
  limits.add_options()("max-file-mib",
    po::value(&this->MaximumFileMiB)->default_value(this->MaximumFileMiB),
    "largest motion or skeleton file read, in MiB (1 to 1048576)");
  limits.add_options()("max-joints",
    po::value(&this->MaximumJoints)->default_value(this->MaximumJoints),
    "most joints a skeleton may have (1 to 1000000)");
  limits.add_options()("max-depth",
    po::value(&this->MaximumNestingDepth)->default_value(this->MaximumNestingDepth),
    "deepest BVH joint nesting (1 to 1000000)");
  limits.add_options()("max-frames",
    po::value(&this->MaximumFrames)->default_value(this->MaximumFrames),
    "most frames a motion may have or a BVH header may declare (1 to 2147483647)");
  limits.add_options()("max-joint-frames",
    po::value(&this->MaximumJointFrames)->default_value(this->MaximumJointFrames),
    "most joints times frames of one motion, each costs 24 bytes of positions (1 to 10^12)");
  limits.add_options()("max-expansion",
    po::value(&this->MaximumExpansion)->default_value(this->MaximumExpansion),
    "most bytes of motion (positions, channel values) per byte of file, past the first 64 MiB "
    "(1 to 100000)");
  limits.add_options()("max-rate",
    po::value(&this->MaximumFrameRate)->default_value(this->MaximumFrameRate),
    "highest frame rate in Hz a recording may have or -r may set (1 to 1000000)");
  limits.add_options()("max-scene-seconds",
    po::value(&this->MaximumSceneSeconds)->default_value(this->MaximumSceneSeconds),
    "longest a scene (FBX, glTF, Collada) may take to read before it is refused, in seconds "
    "(0.01 to 86400)");
  options.add(limits);
}

void MotionInput::Validate() const
{
  // The values as typed (wide, signed), against the core's ranges, which vtkMocapReader meets.
  RequireRange(InputRanges::FileMiB, static_cast<double>(this->MaximumFileMiB));
  RequireRange(InputRanges::Joints, static_cast<double>(this->MaximumJoints));
  RequireRange(InputRanges::Depth, static_cast<double>(this->MaximumNestingDepth));
  RequireRange(InputRanges::Frames, static_cast<double>(this->MaximumFrames));
  RequireRange(InputRanges::JointFrames, static_cast<double>(this->MaximumJointFrames));
  RequireRange(InputRanges::Expansion, static_cast<double>(this->MaximumExpansion));
  RequireRange(InputRanges::FrameRate, this->MaximumFrameRate);
  RequireRange(InputRanges::SceneSeconds, this->MaximumSceneSeconds);
  RequireRange(InputRanges::SkeletonIndex, static_cast<double>(this->SkeletonIndex));
  if (this->FrameRate != 0.0)
  {
    RequireRange(
      "--frame-rate", this->FrameRate, InputLimits::MinimumFrameRate, this->MaximumFrameRate);
  }
}

std::vector<std::string> MotionInput::With(std::vector<std::string> paths) const
{
  for (const std::string* path : { &this->SkeletonPath, &this->RoleMapPath })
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
  LoadOptions options;
  options.FrameRate = this->FrameRate;
  options.RoleMapPath = this->RoleMapPath;
  options.SkeletonPath = this->SkeletonPath;
  options.SkeletonIndex = static_cast<int>(this->SkeletonIndex);
  options.SkeletonOption = "--skeleton (-s)";
  options.Limits.MaximumFileBytes = static_cast<std::uint64_t>(this->MaximumFileMiB) << 20;
  options.Limits.MaximumJoints = static_cast<int>(this->MaximumJoints);
  options.Limits.MaximumNestingDepth = static_cast<int>(this->MaximumNestingDepth);
  options.Limits.MaximumFrames = this->MaximumFrames;
  options.Limits.MaximumJointFrames = this->MaximumJointFrames;
  options.Limits.MaximumExpansion = static_cast<int>(this->MaximumExpansion);
  options.Limits.MaximumFrameRate = this->MaximumFrameRate;
  options.Limits.MaximumSceneSeconds = this->MaximumSceneSeconds;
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

FrameSpan LoadAndComputeFeatures(const MotionInput& input, const std::string& path,
  const FeatureSelection& selection, Motion& motion, FeatureMatrix& matrix, std::ostream& err)
{
  Diagnostics diagnostics;
  LoadOptions options;
  if (input.MakeLoadOptions(ClipFiles({ path }).front(), options, diagnostics) &&
    LoadMotion(options, motion, diagnostics))
  {
    ComputeFeatures(motion, selection, matrix, diagnostics);
  }
  PrintWarnings(diagnostics, err);
  ThrowIfErrors(diagnostics);
  return FramesNamed(path, motion);
}

} // namespace apps
} // namespace mocap
