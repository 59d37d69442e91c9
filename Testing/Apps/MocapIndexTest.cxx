// SPDX-License-Identifier: BSD-3-Clause
// `mocap index` run as a user runs it: what it reports, its progress, --append, --update and
// --verify, and the checks a query makes of what it reads.
#include "TwoClassIndex.h"

#include "Index/IndexFile.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <optional>
#include <sstream>
#include <unistd.h>

namespace mocap::test
{
class MocapIndexTest : public TwoClassIndexTest
{
};

TEST_F(MocapIndexTest, IndexReportsDocumentsFramesSegmentsAndBytes)
{
  EXPECT_NE(Output.find(": 54 documents (54 added)"), std::string::npos) << Output;
  EXPECT_NE(Output.find("  A.lower: 11 features, "), std::string::npos);
  EXPECT_NE(Output.find(" bytes, "), std::string::npos);
  // Appending the same folder adds nothing.
  const auto again =
    RunMocap("index -q --append -o " + Index + " '" + DataPath("hdm05/squat1Reps") + "'");
  EXPECT_EQ(again.ExitCode, 0) << again.Err;
  EXPECT_NE(again.Out.find("54 documents (0 added, 36 already indexed)"), std::string::npos)
    << again.Out;
}

TEST_F(MocapIndexTest, ProgressInALogIsALinePerTenthNotARedrawPerFile)
{
  // Standard error is a pipe here, as in a log: no carriage returns, at most one line per tenth
  // of the files (5 s would add more only on a slow machine), and the last.
  const std::string index = Index + ".progress";
  const auto run = RunMocap("index -o " + index + " '" + DataPath("hdm05/squat1Reps") + "'");
  std::remove(index.c_str());
  ASSERT_EQ(run.ExitCode, 0) << run.Err;
  EXPECT_EQ(run.Err.find('\r'), std::string::npos) << run.Err;
  std::size_t lines = 0;
  for (std::size_t at = run.Err.find("indexing "); at != std::string::npos;
       at = run.Err.find("indexing ", at + 1))
  {
    ++lines;
  }
  EXPECT_GE(lines, 2u) << run.Err;
  EXPECT_LE(lines, 11u) << run.Err;
  EXPECT_NE(run.Err.find("indexing 36/36 files\n"), std::string::npos) << run.Err;
}

// An index has one set of groups: --append under another --set, --groups or --quirks is refused
// and the index left as it was; the index's own groups are accepted.
TEST_F(MocapIndexTest, AppendWithOtherGroupsIsRefused)
{
  const std::string bytes = test::FileBytes(Index);
  const std::string more = "'" + DataPath("hdm05/hopBothLegs1hops") + "'";
  for (const std::string options : { "--set B", "--groups A.lower", "--quirks faithful" })
  {
    const auto run = RunMocap("index -q --append -o " + Index + " " + options + " " + more);
    EXPECT_EQ(run.ExitCode, 2) << options;
    EXPECT_NE(
      run.Err.find(options.substr(0, options.find(' ')) + ": expected the groups of " + Index +
        " to append to (A.lower;A.upper;A.mix;C.travel;C.posture, quirks body-relative), found "),
      std::string::npos)
      << run.Err;
    EXPECT_NE(run.Err.find("nothing was written"), std::string::npos) << run.Err;
    EXPECT_EQ(test::FileBytes(Index), bytes) << options;
  }
  const std::string copy = Index + ".append";
  std::filesystem::copy_file(Index, copy);
  const auto same = RunMocap("index -q --append --set A -o " + copy + " " + more);
  std::remove(copy.c_str());
  EXPECT_EQ(same.ExitCode, 0) << same.Err;
  EXPECT_NE(same.Out.find(" added"), std::string::npos) << same.Out;
}

// mocap index --update: only the new and changed recordings are read, the gone ones dropped,
// and the index is a fresh build's; a query whose hits are in a recording changed since then
// warns, naming it.
TEST(MocapIndexUpdateTest, UpdatesInPlaceAndQueriesWarnOfChangedRecordings)
{
  namespace fs = std::filesystem;
  const fs::path folder =
    fs::temp_directory_path() / ("mocap-update-" + std::to_string(::getpid()));
  fs::remove_all(folder);
  fs::create_directories(folder / "rec");
  const auto copy = [&](const std::string& from, const std::string& to)
  {
    fs::copy_file(DataPath(from), folder / "rec" / to, fs::copy_options::overwrite_existing);
    fs::permissions(folder / "rec" / to, fs::perms::owner_write, fs::perm_options::add);
  };
  for (const char* take : { "07_01", "07_02", "07_03" })
  {
    copy(std::string("cmu-bvh/07/") + take + ".bvh", std::string(take) + ".bvh");
  }
  const std::string index = (folder / "walks.mocapidx").string();
  const std::string rec = "'" + (folder / "rec").string() + "'";
  ASSERT_EQ(RunMocap("index -q -o " + index + " " + rec).ExitCode, 0);
  copy("cmu-bvh/07/07_04.bvh", "07_04.bvh");
  fs::remove(folder / "rec" / "07_02.bvh");
  copy("cmu-bvh/07/07_05.bvh", "07_03.bvh");

  const auto update = RunMocap("index -q --update " + index + " " + rec);
  ASSERT_EQ(update.ExitCode, 0) << update.Err;
  EXPECT_NE(update.Out.find(": 3 documents (1 added, 1 changed and read again, 1 removed, 1 "
                            "unchanged), "),
    std::string::npos)
    << update.Out;
  EXPECT_NE(
    update.Err.find("07_03.bvh changed since it was indexed: read again"), std::string::npos)
    << update.Err;
  EXPECT_NE(update.Err.find("07_02.bvh is gone: dropped from the index"), std::string::npos);
  const std::string fresh = index + ".fresh";
  ASSERT_EQ(RunMocap("index -q -o " + fresh + " " + rec).ExitCode, 0);
  EXPECT_EQ(test::FileBytes(index), test::FileBytes(fresh)) << "an updated index is a fresh build";

  copy("cmu-bvh/07/07_06.bvh", "07_01.bvh");
  const auto query = RunMocap("query " + index + " --example '" + DataPath("cmu-bvh/07/07_02.bvh") +
    "' --min-relevance 0 --top 0");
  ASSERT_EQ(query.ExitCode, 0) << query.Err;
  EXPECT_NE(query.Err.find("07_01.bvh: changed since it was indexed (its size changed from "),
    std::string::npos)
    << query.Err;
  EXPECT_NE(query.Err.find("(mocap index --update " + index + ")"), std::string::npos);
  const auto missing = RunMocap("index --update " + index + ".none " + rec);
  EXPECT_EQ(missing.ExitCode, 1);
  EXPECT_NE(
    missing.Err.find(".none: cannot open: no such file (--update brings"), std::string::npos)
    << missing.Err;
  const auto both = RunMocap("index --update " + index + " --append " + rec);
  EXPECT_EQ(both.ExitCode, 2);
  fs::remove_all(folder);
}

// A query opens the index lazily and checks what it reads: a damaged block in the A.upper index
// stops a query on A.upper features, naming the byte, and not one on A.lower's; --verify reads
// everything and finds it.
TEST_F(MocapIndexTest, QueriesCheckWhatTheyReadAndVerifyChecksEverything)
{
  const auto sound = RunMocap("index --verify " + Index);
  EXPECT_EQ(sound.ExitCode, 0) << sound.Err;
  EXPECT_NE(sound.Out.find(Index + ": sound, "), std::string::npos) << sound.Out;
  EXPECT_NE(sound.Out.find("blocks of " + std::to_string(std::filesystem::file_size(Index)) +
              " bytes matching their checksums, 54 documents and "),
    std::string::npos)
    << sound.Out;

  MotionDatabase database;
  Diagnostics diagnostics;
  ASSERT_TRUE(LoadDatabase(
    Index, database, diagnostics, IndexLocking::Take, InputLimits(), IndexOpening::Lazy))
    << diagnostics.Report();
  ASSERT_EQ(database.Groups[1].Name, "A.upper");
  // A byte of the upper group's in a block that holds nothing of another group's: a section's
  // first and last blocks may be shared with its neighbours (sections are 64-byte aligned).
  const auto [upperOffset, upperSize] = database.Storage->SectionBytes(database.Groups[1].Section);
  const std::size_t at = (upperOffset / IndexBlockBytes + 1) * IndexBlockBytes + 100;
  ASSERT_LE((at / IndexBlockBytes + 1) * IndexBlockBytes, upperOffset + upperSize);
  std::string bytes(database.Storage->Bytes());
  bytes[at] ^= 0x08;
  const std::string damaged = Index + ".damaged";
  std::ofstream(damaged, std::ios::binary) << bytes;
  const std::string block = std::to_string(at / IndexBlockBytes);

  const auto lower = RunMocap("query " + damaged + " --example '" + DataPath(Squat) +
    "' --features A.kneeRightAngle,A.kneeLeftAngle");
  EXPECT_EQ(lower.ExitCode, 0) << lower.Err;
  EXPECT_NE(lower.Out.find("HDM_bd_squat1Reps_001_120.amc"), std::string::npos) << lower.Out;
  const auto upper = RunMocap("query " + damaged + " --example '" + DataPath(Squat) +
    "' --features A.elbowRightAngle,A.handRightLift");
  EXPECT_EQ(upper.ExitCode, 1);
  EXPECT_NE(upper.Err.find(damaged + ": byte " +
              std::to_string(at / IndexBlockBytes * IndexBlockBytes) + ": expected bytes "),
    std::string::npos)
    << upper.Err;
  EXPECT_NE(
    upper.Err.find("to match block " + block + "'s checksum, found other bytes"), std::string::npos)
    << upper.Err;
  const auto verify = RunMocap("index --verify " + damaged);
  EXPECT_NE(verify.ExitCode, 0);
  EXPECT_NE(verify.Err.find("to match block " + block + "'s checksum"), std::string::npos)
    << verify.Err;

  // The example's entry is read, and checked, when the query finds it in the index.
  const std::string squat = std::filesystem::canonical(DataPath(Squat)).string();
  std::string pathBytes(database.Storage->Bytes());
  const std::size_t pathAt = pathBytes.find(squat) + squat.size() / 2;
  ASSERT_LT(pathAt, pathBytes.size());
  pathBytes[pathAt] ^= 0x02;
  std::ofstream(damaged, std::ios::binary) << pathBytes;
  const auto example = RunMocap("query " + damaged + " --example '" + DataPath(Squat) +
    "' --features A.kneeRightAngle,A.kneeLeftAngle");
  EXPECT_EQ(example.ExitCode, 1);
  EXPECT_NE(example.Err.find(damaged + ": byte " +
              std::to_string(pathAt / IndexBlockBytes * IndexBlockBytes) + ": expected bytes "),
    std::string::npos)
    << example.Err;
  std::remove(damaged.c_str());
}

} // namespace mocap::test
