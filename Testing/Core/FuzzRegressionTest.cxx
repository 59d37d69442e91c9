// SPDX-License-Identifier: BSD-3-Clause
// Replays every fuzz seed (Testing/Fuzz/Corpus) and every past finding (Testing/Fuzz/Regressions)
// through the fuzz targets' own checks; under .ci/sanitize the sanitizers watch them too.
#include "FuzzChecks.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>

namespace mocap
{
namespace
{
struct FuzzTarget
{
  const char* Name;
  const char* CorpusFolder;
  std::string (*Check)(std::string_view);
};

void PrintTo(const FuzzTarget& target, std::ostream* out)
{
  *out << target.Name;
}

class FuzzRegressionTest : public testing::TestWithParam<FuzzTarget>
{
};

TEST_P(FuzzRegressionTest, SeedsAndPastFindingsPass)
{
  const FuzzTarget& target = GetParam();
  const std::filesystem::path fuzz = std::filesystem::path(MOCAP_SOURCE_DIR) / "Testing/Fuzz";
  int replayed = 0;
  for (const std::filesystem::path folder :
    { fuzz / "Corpus" / target.CorpusFolder, fuzz / "Regressions" / target.Name })
  {
    if (!std::filesystem::is_directory(folder))
    {
      continue;
    }
    for (const auto& entry : std::filesystem::directory_iterator(folder))
    {
      std::ifstream in(entry.path(), std::ios::binary);
      const std::string input(
        (std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
      EXPECT_EQ(target.Check(input), "") << entry.path();
      ++replayed;
    }
  }
  EXPECT_GT(replayed, 0) << "no seeds or findings for " << target.Name;
}

INSTANTIATE_TEST_SUITE_P(Targets, FuzzRegressionTest,
  testing::Values(FuzzTarget{ "Asf", "asf", fuzz::CheckAsf },
    FuzzTarget{ "Amc", "amc", fuzz::CheckAmc }, FuzzTarget{ "Bvh", "bvh", fuzz::CheckBvh },
    FuzzTarget{ "Index", "index", fuzz::CheckIndex },
    FuzzTarget{ "Scene", "scene", fuzz::CheckScene },
    FuzzTarget{ "SceneInProcess", "scene", fuzz::CheckSceneInProcess },
    FuzzTarget{ "NamePattern", "namepattern", fuzz::CheckNamePattern },
    FuzzTarget{ "Template", "template", fuzz::CheckTemplate }),
  [](const testing::TestParamInfo<FuzzTarget>& info) { return std::string(info.param.Name); });
}
}
