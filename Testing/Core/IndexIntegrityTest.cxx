// SPDX-License-Identifier: BSD-3-Clause
// Index integrity: every truncation and every single-byte change of a small real index is
// refused with a message naming a byte; a write that fails midway leaves the previous index
// intact and no temporary file; readers keep reading whole indexes while new ones replace them.
#include "TestData.h"

#include "Core/FileText.h"
#include "Index/IndexBuilder.h"
#include "Index/IndexFile.h"

#include <gtest/gtest.h>

#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <regex>
#include <sys/resource.h>
#include <thread>

namespace mocap
{
namespace
{
// Two real HDM05 motions in one small group: a few hundred bytes, every section present.
MotionDatabase SmallDatabase(const std::vector<std::string>& files)
{
  MotionDatabase database;
  Diagnostics diagnostics;
  EXPECT_TRUE(database.Configure(
    { "A.kneeRightAngle,A.kneeLeftAngle" }, 'A', QuirkVariant::BodyRelative, diagnostics));
  IndexBuildOptions options;
  for (const std::string& file : files)
  {
    options.Paths.push_back(test::DataPath(file));
  }
  options.Threads = 1;
  IndexBuildReport report;
  EXPECT_TRUE(AddMotionFiles(database, options, report, diagnostics)) << diagnostics.Report();
  return database;
}

const std::vector<std::string> SquatFiles = { "hdm05/squat1Reps/HDM_bd_squat1Reps_001_120.amc",
  "hdm05/squat1Reps/HDM_bd_squat1Reps_002_120.amc" };
const std::vector<std::string> KickFiles = {
  "hdm05/kickLFront1Reps/HDM_bd_kickLFront1Reps_001_120.amc"
};

std::string FileBytes(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

std::size_t FileCount(const std::string& folder)
{
  return static_cast<std::size_t>(std::distance(
    std::filesystem::directory_iterator(folder), std::filesystem::directory_iterator()));
}

// "<path>: byte N: expected ..., found ..." with N inside the file.
void ExpectByteError(const Diagnostics& diagnostics, std::size_t fileSize, const std::string& what)
{
  static const std::regex form("db\\.mocapidx: byte ([0-9]+): expected .+, found .+");
  std::smatch match;
  const std::string error = diagnostics.FirstError();
  ASSERT_TRUE(std::regex_match(error, match, form)) << what << ": " << error;
  EXPECT_LE(std::stoul(match[1]), fileSize) << what << ": " << error;
}
}

TEST(IndexIntegrityTest, EveryTruncationIsRefused)
{
  const std::string bytes = SerializeDatabase(SmallDatabase(SquatFiles));
  ASSERT_LT(bytes.size(), 20000u) << "keep the exhaustive tests small";
  std::printf("small index: %zu bytes\n", bytes.size());
  for (std::size_t size = 0; size < bytes.size(); ++size)
  {
    MotionDatabase database;
    Diagnostics diagnostics;
    ASSERT_FALSE(ParseDatabase(bytes.substr(0, size), "db.mocapidx", database, diagnostics))
      << "truncated to " << size << " bytes";
    ExpectByteError(diagnostics, bytes.size(), "truncated to " + std::to_string(size));
  }
}

TEST(IndexIntegrityTest, EverySingleByteChangeIsRefused)
{
  const std::string bytes = SerializeDatabase(SmallDatabase(SquatFiles));
  MotionDatabase intact;
  Diagnostics diagnostics;
  ASSERT_TRUE(ParseDatabase(bytes, "db.mocapidx", intact, diagnostics)) << diagnostics.Report();
  std::string changed = bytes;
  std::size_t refusals = 0;
  for (std::size_t at = 0; at < bytes.size(); ++at)
  {
    for (int delta = 1; delta < 256; ++delta)
    {
      changed[at] = static_cast<char>(static_cast<unsigned char>(bytes[at]) ^ delta);
      MotionDatabase database;
      Diagnostics errors;
      if (ParseDatabase(changed, "db.mocapidx", database, errors))
      {
        FAIL() << "byte " << at << " xor " << delta << " was accepted";
      }
      ++refusals;
      if (delta == 1 || delta == 255)
      {
        ExpectByteError(errors, bytes.size(), "byte " + std::to_string(at));
      }
    }
    changed[at] = bytes[at];
  }
  EXPECT_EQ(refusals, bytes.size() * 255);
}

TEST(IndexIntegrityTest, AWriteFailingMidwayLeavesThePreviousIndex)
{
  const std::string folder = test::MakeTemporaryFolder("index-interrupted");
  const std::string path = folder + "/db.mocapidx";
  Diagnostics diagnostics;
  ASSERT_TRUE(SaveDatabase(SmallDatabase(KickFiles), path, diagnostics));
  const std::string previous = FileBytes(path);
  const std::string next = SerializeDatabase(SmallDatabase(SquatFiles));
  ASSERT_GT(next.size(), previous.size() / 2 + 64);

  // A file-size limit makes the write fail for real partway through, as a full disk would.
  rlimit saved{};
  ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &saved), 0);
  const auto oldHandler = std::signal(SIGXFSZ, SIG_IGN);
  rlimit small = saved;
  small.rlim_cur = next.size() / 2;
  ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &small), 0);
  Diagnostics failure;
  const bool saved2 = SaveDatabase(SmallDatabase(SquatFiles), path, failure);
  ::setrlimit(RLIMIT_FSIZE, &saved);
  std::signal(SIGXFSZ, oldHandler);

  EXPECT_FALSE(saved2);
  EXPECT_EQ(failure.FirstError(), path + ": cannot write the index: File too large");
  EXPECT_EQ(FileBytes(path), previous) << "the previous index is untouched";
  EXPECT_EQ(FileCount(folder), 2u) << "the index and its lock file, no temporary file";
  MotionDatabase loaded;
  EXPECT_TRUE(LoadDatabase(path, loaded, diagnostics)) << diagnostics.Report();
  EXPECT_EQ(loaded.Documents.size(), KickFiles.size());
  std::filesystem::remove_all(folder);
}

TEST(IndexIntegrityTest, ReadersKeepWorkingWhileANewIndexIsWritten)
{
  const std::string folder = test::MakeTemporaryFolder("index-concurrent");
  const std::string path = folder + "/db.mocapidx";
  const MotionDatabase kicks = SmallDatabase(KickFiles);
  const MotionDatabase squats = SmallDatabase(SquatFiles);
  const std::string kickBytes = SerializeDatabase(kicks);
  const std::string squatBytes = SerializeDatabase(squats);
  Diagnostics diagnostics;
  ASSERT_TRUE(SaveDatabase(kicks, path, diagnostics));

  // A reader half way through the old file finishes reading the old file, whole.
  std::ifstream reader(path, std::ios::binary);
  std::string firstHalf(kickBytes.size() / 2, '\0');
  reader.read(firstHalf.data(), static_cast<std::streamsize>(firstHalf.size()));
  ASSERT_TRUE(SaveDatabase(squats, path, diagnostics));
  const std::string rest(
    (std::istreambuf_iterator<char>(reader)), std::istreambuf_iterator<char>());
  EXPECT_EQ(firstHalf + rest, kickBytes);
  EXPECT_EQ(FileBytes(path), squatBytes);

  // Readers loading in a loop while a writer replaces the index: every load sees one whole
  // index, old or new, never a mixture or a missing file.
  constexpr int writes = 60;
  std::atomic<bool> writing{ true };
  std::thread writer(
    [&]
    {
      Diagnostics writeDiagnostics;
      for (int i = 0; i < writes; ++i)
      {
        SaveDatabase(i % 2 ? squats : kicks, path, writeDiagnostics);
      }
      EXPECT_FALSE(writeDiagnostics.HasErrors()) << writeDiagnostics.Report();
      writing = false;
    });
  int loads = 0;
  while (writing || loads < 10)
  {
    MotionDatabase loaded;
    Diagnostics readDiagnostics;
    ASSERT_TRUE(LoadDatabase(path, loaded, readDiagnostics)) << readDiagnostics.Report();
    const std::string seen = SerializeDatabase(loaded);
    ASSERT_TRUE(seen == kickBytes || seen == squatBytes);
    ++loads;
  }
  writer.join();
  EXPECT_EQ(FileCount(folder), 2u) << "the index and its lock file, no temporary file";
  std::filesystem::remove_all(folder);
}
}

namespace mocap
{
namespace
{
// A writer that lies: the checksum is right, the values are not what any reader produces.
TEST(IndexIntegrityTest, DeclaredValuesAreValidatedEvenWithAValidChecksum)
{
  const auto refused = [](const MotionDatabase& database)
  {
    Diagnostics diagnostics;
    MotionDatabase loaded;
    EXPECT_FALSE(ParseDatabase(SerializeDatabase(database), "lie.mocapidx", loaded, diagnostics));
    return diagnostics.FirstError();
  };
  MotionDatabase frames = SmallDatabase(KickFiles);
  frames.Documents.Edit(0).FrameCount = INT32_MAX;
  EXPECT_NE(refused(frames).find("expected a frame count of at most 10000000 frames (raise with "
                                 "max-frames) and a frame rate from '1' to '10000' Hz"),
    std::string::npos)
    << refused(frames);
  MotionDatabase rate = SmallDatabase(KickFiles);
  rate.Documents.Edit(0).FrameRate = 1e300;
  EXPECT_NE(refused(rate).find("found document 0 with "), std::string::npos) << refused(rate);
  MotionDatabase twice = SmallDatabase(KickFiles);
  MotionDatabase renamed = SmallDatabase(KickFiles);
  renamed.Documents.Edit(0).Path += ".copy";
  ASSERT_EQ(twice.AppendDocumentsOf(renamed, 0), 1u);
  twice.Documents.Edit(1).Path = twice.Documents[0].Path;
  EXPECT_NE(refused(twice).find("expected a document path, not empty and not indexed before"),
    std::string::npos)
    << refused(twice);
  Diagnostics diagnostics;
  MotionDatabase loaded;
  EXPECT_TRUE(ParseDatabase(
    SerializeDatabase(SmallDatabase(KickFiles)), "good.mocapidx", loaded, diagnostics))
    << diagnostics.Report();
}
}
}
