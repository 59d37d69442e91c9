// SPDX-License-Identifier: BSD-3-Clause
#include "Common/Programs.h"

#include <filesystem>
#include <unistd.h>

namespace mocap
{
namespace apps
{
namespace
{
std::filesystem::path ThisProgram()
{
  std::error_code code;
  return std::filesystem::canonical("/proc/self/exe", code);
}
}

std::vector<std::string> DrawingProgramPlaces()
{
  const std::filesystem::path folder = ThisProgram().parent_path();
  return { (folder / "mocap-draw").string(),
    (folder.parent_path() / "libexec" / "mocap" / "mocap-draw").string() };
}

std::string ComputingProgram()
{
  const std::filesystem::path self = ThisProgram();
  if (self.filename() != "mocap-draw")
  {
    return "/proc/self/exe";
  }
  const std::filesystem::path folder = self.parent_path();
  for (const std::filesystem::path& candidate :
    { folder / "mocap", folder.parent_path().parent_path() / "bin" / "mocap" })
  {
    if (::access(candidate.c_str(), X_OK) == 0)
    {
      return candidate.string();
    }
  }
  return "/proc/self/exe"; // mocap-draw computes too
}

} // namespace apps
} // namespace mocap
