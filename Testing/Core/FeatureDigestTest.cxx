// SPDX-License-Identifier: BSD-3-Clause
// Fast paths in reading, kinematics and features must not move a single feature bit: every shared
// recording's codes of sets A and B are compared with those of the code before them
// (Data/FeatureDigests.tsv says how that table was made).
#include "Features/FeatureSelection.h"
#include "Features/RelationalFeatures.h"
#include "TestData.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <fstream>
#include <map>
#include <sstream>

namespace mocap
{
namespace
{
std::uint64_t Fnv1a(const std::vector<std::uint64_t>& codes)
{
  std::uint64_t hash = 0xcbf29ce484222325ull;
  for (std::uint64_t code : codes)
  {
    for (int byte = 0; byte < 8; ++byte)
    {
      hash = (hash ^ ((code >> (8 * byte)) & 0xff)) * 0x100000001b3ull;
    }
  }
  return hash;
}

struct Digest
{
  std::string Set, Path;
  int Frames = 0;
  std::uint64_t Hash = 0;
};

std::vector<Digest> ReadDigests()
{
  std::ifstream in(std::string(MOCAP_SOURCE_DIR) + "/Data/FeatureDigests.tsv");
  std::vector<Digest> digests;
  std::string line;
  while (std::getline(in, line))
  {
    if (line.empty() || line[0] == '#')
    {
      continue;
    }
    std::istringstream fields(line);
    Digest digest;
    std::string hash;
    std::getline(fields, digest.Set, '\t');
    std::getline(fields, digest.Path, '\t');
    fields >> digest.Frames >> hash;
    digest.Hash = std::stoull(hash, nullptr, 16);
    digests.push_back(digest);
  }
  return digests;
}
}

TEST(FeatureDigestTest, EverySharedRecordingGivesTheFeatureBitsOfBefore)
{
  const std::vector<Digest> digests = ReadDigests();
  ASSERT_EQ(digests.size(), 950u);
  // Each set's selection once, each recording read once for both sets.
  std::map<std::string, FeatureSelection> selections;
  for (const char* set : { "A", "B" })
  {
    Diagnostics diagnostics;
    FeatureSelectionOptions named;
    named.Set = set;
    ASSERT_TRUE(ResolveFeatureSelection(named, selections[set], diagnostics))
      << diagnostics.Report();
  }
  std::vector<const Digest*> byPath;
  for (const Digest& digest : digests)
  {
    byPath.push_back(&digest);
  }
  std::stable_sort(byPath.begin(), byPath.end(),
    [](const Digest* a, const Digest* b) { return a->Path < b->Path; });
  std::string loadedPath;
  Motion motion;
  int checkedFrames = 0;
  for (const Digest* digest : byPath)
  {
    SCOPED_TRACE(digest->Set + " " + digest->Path);
    if (digest->Path != loadedPath)
    {
      motion = test::Load(digest->Path);
      loadedPath = digest->Path;
    }
    ASSERT_EQ(selections.count(digest->Set), 1u);
    Diagnostics diagnostics;
    FeatureMatrix matrix;
    ASSERT_TRUE(ComputeFeatures(motion, selections[digest->Set], matrix, diagnostics))
      << diagnostics.Report();
    ASSERT_EQ(matrix.FrameCount, digest->Frames);
    EXPECT_EQ(Fnv1a(matrix.Codes), digest->Hash);
    checkedFrames += matrix.FrameCount;
  }
  EXPECT_EQ(checkedFrames, 2 * (45030 + 8510 + 121380 + 31914));
}

} // namespace mocap
