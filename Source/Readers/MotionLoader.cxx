// SPDX-License-Identifier: BSD-3-Clause
#include "Readers/MotionLoader.h"

#include "Core/FileText.h"
#include "Core/RoleInference.h"
#include "Readers/AmcReader.h"
#include "Readers/AsfReader.h"
#include "Readers/BvhReader.h"
#include "Readers/SceneReader.h"

#include <algorithm>
#include <filesystem>

namespace fs = std::filesystem;

namespace mocap
{

bool IsMotionFile(const std::string& path)
{
  const std::string extension = LowerExtension(path);
  return extension == ".bvh" || extension == ".amc" || IsSceneFile(path);
}

bool ResolveSkeletonPath(LoadOptions& options, Diagnostics& diagnostics)
{
  if (LowerExtension(options.Path) != ".amc" || !options.SkeletonPath.empty())
  {
    return true;
  }
  // A missing AMC is reported as missing, not as an AMC without a skeleton.
  if (!CheckReadableFile(options.Path, diagnostics))
  {
    return false;
  }
  options.SkeletonPath = FindSkeletonFile(options.Path, diagnostics, options.SkeletonOption);
  return !options.SkeletonPath.empty();
}

bool LoadMotion(const LoadOptions& options, Motion& motion, Diagnostics& diagnostics)
{
  // The readers take a rate <= 0 for none; a negative or NaN one is a caller's mistake.
  const std::string badRate = options.FrameRate == 0.0
    ? std::string()
    : options.Limits.CheckFrameRate(options.FrameRate, "a frame rate override");
  if (!badRate.empty())
  {
    diagnostics.Expected(options.Path, 0, badRate, QuoteNumber(options.FrameRate) + " Hz");
    return false;
  }
  const std::string extension = LowerExtension(options.Path);
  bool ok = false;
  if (extension == ".bvh")
  {
    ok = ReadBvhFile(options.Path, motion, diagnostics, options.FrameRate, options.Limits);
  }
  else if (extension == ".amc")
  {
    LoadOptions resolved = options;
    motion = Motion();
    ok = ResolveSkeletonPath(resolved, diagnostics) &&
      ReadAsfFile(resolved.SkeletonPath, motion.Skel, diagnostics, options.Limits) &&
      ReadAmcFile(options.Path, motion, diagnostics, options.FrameRate, options.Limits);
  }
  else if (IsSceneFile(options.Path))
  {
    ok = ReadSceneFile(
      options.Path, motion, diagnostics, options.FrameRate, options.Limits, options.SkeletonIndex);
  }
  else
  {
    diagnostics.Expected(options.Path, 0,
      "a motion file ending in .bvh, .amc, .fbx, .glb, .gltf or .dae",
      extension.empty() ? "no extension" : "'" + extension + "'");
  }
  if (!ok)
  {
    return false;
  }
  if (!options.StoredRoles.Empty())
  {
    return ApplyRoleAssignment(options.StoredRoles, options.Path, motion.Skel, diagnostics);
  }
  const fs::path file(options.Path);
  const std::string fileName = file.filename().string();
  bool mapped = !options.RoleMapPath.empty();
  if (options.FolderRoleMap)
  {
    std::error_code code;
    const fs::path folderMap = file.parent_path() / FolderRoleMapName;
    if (fs::is_regular_file(folderMap, code))
    {
      if (!ApplyRoleMapFile(folderMap.string(), motion.Skel, diagnostics, fileName))
      {
        return false;
      }
      mapped = true;
    }
  }
  // Sides told by names can be wrong; a role map settles them.
  const std::string sides = mapped ? std::string() : SideContradiction(motion);
  if (!sides.empty())
  {
    diagnostics.Warning(options.Path, 0, sides);
  }
  return options.RoleMapPath.empty() ||
    ApplyRoleMapFile(options.RoleMapPath, motion.Skel, diagnostics, fileName);
}

std::string FindSkeletonFile(
  const std::string& amcPath, Diagnostics& diagnostics, const std::string& skeletonOption)
{
  const std::string explicitly = skeletonOption.empty()
    ? "pass the skeleton explicitly"
    : "name the skeleton with " + skeletonOption;
  const fs::path amc(amcPath);
  const std::string stem = amc.stem().string();
  std::vector<fs::path> folders;
  std::error_code code;
  fs::path folder = fs::absolute(amc, code).parent_path();
  for (int level = 0; level < 3; ++level)
  {
    folders.push_back(folder);
    folders.push_back(folder / "asf");
    folder = folder.parent_path();
  }
  std::string searched;
  for (const fs::path& candidateFolder : folders)
  {
    if (!fs::is_directory(candidateFolder, code))
    {
      continue;
    }
    searched += (searched.empty() ? "" : ", ") + candidateFolder.string();
    std::vector<fs::path> best;
    std::size_t bestLength = 0;
    for (const fs::directory_entry& entry : fs::directory_iterator(candidateFolder, code))
    {
      if (LowerExtension(entry.path().string()) != ".asf")
      {
        continue;
      }
      const std::string asfStem = entry.path().stem().string();
      const std::string subject = asfStem.substr(0, asfStem.find('-'));
      const bool matches = stem.size() > subject.size() &&
        stem.compare(0, subject.size(), subject) == 0 &&
        (stem[subject.size()] == '_' || stem[subject.size()] == '-');
      if (!matches || subject.size() < bestLength)
      {
        continue;
      }
      if (subject.size() > bestLength)
      {
        best.clear();
        bestLength = subject.size();
      }
      best.push_back(entry.path());
    }
    if (best.size() == 1)
    {
      return best.front().string();
    }
    if (best.size() > 1)
    {
      std::sort(best.begin(), best.end());
      diagnostics.Error(amcPath, 0,
        "expected one skeleton (ASF) for subject of " + Quote(stem) + ", found " +
          best[0].string() + " and " + best[1].string() + "; " + explicitly);
      return {};
    }
  }
  // Names the search accepts for this AMC: its name up to a '_' or '-', optionally followed by
  // '-' and anything (HDM_bd.asf; 49.asf, 49-walk.asf).
  std::string examples;
  int listed = 0;
  for (std::size_t cut = stem.find_first_of("_-", 1); cut != std::string::npos && listed < 2;
       cut = stem.find_first_of("_-", cut + 1), ++listed)
  {
    examples += (examples.empty() ? "" : ", ") + stem.substr(0, cut) + ".asf";
  }
  diagnostics.Error(amcPath, 0,
    "expected a skeleton (ASF) named after the subject prefix of " + Quote(stem) +
      (examples.empty() ? std::string()
                        : " (" + examples + ", or such a name with '-' and more before .asf)") +
      ", found none in " + (searched.empty() ? std::string("its folder") : searched) + "; " +
      explicitly + " (any ASF with the same bone names will do)");
  return {};
}

std::vector<MotionFileEntry> CollectMotionFiles(
  const std::vector<std::string>& paths, Diagnostics& diagnostics)
{
  std::vector<MotionFileEntry> files;
  for (const std::string& path : paths)
  {
    std::error_code code;
    if (fs::is_directory(path, code))
    {
      std::vector<std::string> found;
      for (auto it = fs::recursive_directory_iterator(
             path, fs::directory_options::skip_permission_denied, code);
           it != fs::recursive_directory_iterator(); it.increment(code))
      {
        if (it->is_regular_file(code) && IsMotionFile(it->path().string()))
        {
          found.push_back(it->path().string());
        }
      }
      std::sort(found.begin(), found.end());
      for (std::string& file : found)
      {
        files.push_back({ std::move(file), true });
      }
    }
    else if (fs::exists(path, code))
    {
      files.push_back({ path, false });
    }
    else
    {
      diagnostics.Error(path, 0, "expected a motion file or folder, found nothing at this path");
    }
  }
  return files;
}

} // namespace mocap
