// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file MotionInput.h
 * @brief The options every command that reads motions shares, declared from the core's tables:
 * --skeleton, --frame-rate, --skeleton-index, --role-map (ReadParameters.h) and the input limits
 * (--max-*, InputLimitParameters.h) under their own heading.
 */
#ifndef mocap_apps_MotionInput_h
#define mocap_apps_MotionInput_h

#include "Common/Command.h"
#include "Common/MotionBatch.h"
#include "Readers/MotionLoader.h"

#include <string>
#include <vector>

namespace mocap
{
class MotionDatabase;
struct FeatureMatrix;
struct FeatureSelection;
struct Motion;

namespace apps
{

/// The shared real-data folder: the environment's MOCAP_DATA_DIR when set, else the folder
/// configured at build time (MOCAP_DATA_DIR, ../shared/data) when this mocap runs from its build
/// tree, else none (""). It may not exist.
std::string DefaultDataDirectory();
/// The folders `mocap info` and `mocap index` read when given no path: Debian's
/// assimp-testmodels BVH files and DefaultDataDirectory(), those that exist.
std::vector<std::string> DefaultCorpus();

struct MotionInput
{
  /// Every parameter of ReadParameters() and InputLimitParameters() (its Limits), as given.
  LoadOptions Load;

  void AddOptions(po::options_description& options);
  /// Checks what the table's entries cannot alone (the rate against --max-rate); throws
  /// UsageError naming the option.
  void Validate() const;
  /// `paths` and the files these options read (--skeleton, --role-map): a command's inputs.
  std::vector<std::string> With(std::vector<std::string> paths) const;
  /// Load options of these settings, without a path.
  LoadOptions BaseLoadOptions() const;
  /// Load options for one file. For an AMC without --skeleton the ASF is searched here, so the
  /// caller can tell "no skeleton" apart from a malformed file: returns false (with the error in
  /// `diagnostics`) when no skeleton was found.
  /// True when neither --skeleton nor --role-map is given: an indexed file is then read as it
  /// was indexed, with its ASF and its stored roles.
  bool ReadsIndexedFilesAsIndexed() const
  {
    return this->Load.SkeletonPath.empty() && this->Load.RoleMapPath.empty();
  }
  /// With a `database` holding the file and ReadsIndexedFilesAsIndexed(), the file is read as it
  /// was indexed.
  bool MakeLoadOptions(const std::string& path, LoadOptions& options, Diagnostics& diagnostics,
    const MotionDatabase* database = nullptr) const;
};

/// Loads one motion as `input` says; prints the loader's warnings and throws CommandError on
/// failure. `path` may be a clip, FILE:START-END (MotionBatch.h): returns the frames it names.
FrameSpan LoadNamedMotion(
  const MotionInput& input, const std::string& path, Motion& motion, std::ostream& err);

/// Loads one motion as `input` says (LoadNamedMotion) and evaluates the selected features on all of
/// it; prints the loader's warnings and throws CommandError on failure (features, segment). `path`
/// may be a clip, FILE:START-END (MotionBatch.h): returns the frames it names.
FrameSpan LoadAndComputeFeatures(const MotionInput& input, const std::string& path,
  const FeatureSelection& selection, Motion& motion, FeatureMatrix& matrix, std::ostream& err);

} // namespace apps
} // namespace mocap

#endif
