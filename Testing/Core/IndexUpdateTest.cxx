// SPDX-License-Identifier: BSD-3-Clause
// UpdateMotionFiles: after adds, deletes and edits (of a recording and of an AMC's ASF) and a
// touch, the updated index is byte for byte a fresh build of the same folder, having read only
// what was new or changed.
#include "Index/IndexBuilder.h"
#include "Index/IndexFile.h"
#include "TestData.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <thread>

namespace mocap
{
namespace
{
namespace fs = std::filesystem;

MotionDatabase Build(const std::string& folder)
{
  MotionDatabase database;
  Diagnostics diagnostics;
  EXPECT_TRUE(database.Configure(
    MotionDatabase::DefaultGroups('A'), 'A', QuirkVariant::BodyRelative, diagnostics));
  IndexBuildOptions options;
  options.Paths = { folder };
  IndexBuildReport report;
  EXPECT_TRUE(AddMotionFiles(database, options, report, diagnostics)) << diagnostics.Report();
  EXPECT_TRUE(report.Skipped.empty());
  return database;
}

void Copy(const std::string& from, const fs::path& to)
{
  fs::copy_file(test::DataPath(from), to, fs::copy_options::overwrite_existing);
  fs::permissions(to, fs::perms::owner_read | fs::perms::owner_write, fs::perm_options::add);
}
}

TEST(IndexUpdateTest, AnUpdatedIndexIsAFreshBuild)
{
  const fs::path folder = test::MakeTemporaryFolder("index-update");
  for (const char* take : { "07_01", "07_02", "07_03", "07_04" })
  {
    Copy(std::string("cmu-bvh/07/") + take + ".bvh", folder / (std::string(take) + ".bvh"));
  }
  Copy("hdm05/squat1Reps/HDM_bd_squat1Reps_001_120.amc", folder / "HDM_bd_squat1Reps_001_120.amc");
  Copy("hdm05/HDM_bd.asf", folder / "HDM_bd.asf");
  const MotionDatabase indexed = Build(folder.string());
  ASSERT_EQ(indexed.Documents.size(), 5u);

  Copy("cmu-bvh/07/07_05.bvh", folder / "07_05.bvh"); // added
  fs::remove(folder / "07_02.bvh");                   // gone
  Copy("cmu-bvh/07/07_06.bvh", folder / "07_03.bvh"); // edited
  Copy("hdm05/HDM_bk.asf", folder / "HDM_bd.asf");    // the AMC's skeleton edited
  fs::last_write_time(folder / "07_04.bvh",           // touched, same bytes
    fs::last_write_time(folder / "07_04.bvh") + std::chrono::seconds(5));

  IndexBuildOptions options;
  options.Paths = { folder.string() };
  MotionDatabase updated;
  IndexUpdateReport report;
  Diagnostics diagnostics;
  ASSERT_TRUE(UpdateMotionFiles(indexed, options, updated, report, diagnostics))
    << diagnostics.Report();
  EXPECT_EQ(report.Added, 1u);
  EXPECT_EQ(report.Unchanged, 2u) << "07_01 unread, 07_04 hashed and kept";
  ASSERT_EQ(report.Changed.size(), 2u);
  EXPECT_EQ(fs::path(report.Changed[0]).filename(), "07_03.bvh");
  EXPECT_EQ(fs::path(report.Changed[1]).filename(), "HDM_bd_squat1Reps_001_120.amc");
  ASSERT_EQ(report.Removed.size(), 1u);
  EXPECT_EQ(fs::path(report.Removed[0]).filename(), "07_02.bvh");
  EXPECT_EQ(SerializeDatabase(updated), SerializeDatabase(Build(folder.string())));

  // Updating again reads nothing; the index's own documents are the default.
  MotionDatabase again;
  IndexUpdateReport none;
  ASSERT_TRUE(UpdateMotionFiles(updated, IndexBuildOptions(), again, none, diagnostics));
  EXPECT_EQ(none.Unchanged, 5u);
  EXPECT_EQ(none.Added + none.Changed.size() + none.Removed.size(), 0u);
  EXPECT_EQ(SerializeDatabase(again), SerializeDatabase(updated));
  fs::remove_all(folder);
}

TEST(IndexUpdateTest, StampsTellChangesBySizeAndTime)
{
  const fs::path folder = test::MakeTemporaryFolder("index-stamp");
  const fs::path file = folder / "07_01.bvh";
  Copy("cmu-bvh/07/07_01.bvh", file);
  RecordingStamp stamp;
  Diagnostics diagnostics;
  ASSERT_TRUE(StampRecording(file.string(), "", stamp, diagnostics));
  EXPECT_EQ(stamp.Bytes, fs::file_size(file));
  EXPECT_EQ(DescribeChange(file.string(), "", stamp), "");
  Copy("cmu-bvh/07/07_02.bvh", file);
  EXPECT_EQ(DescribeChange(file.string(), "", stamp).rfind("its size changed from ", 0), 0u);
  fs::remove(file);
  EXPECT_EQ(DescribeChange(file.string(), "", stamp), "it is gone");
  fs::remove_all(folder);
}

// Issue 31, finding 5: the stamp is taken before the read and checked after it, so a recording
// rewritten while it is read is read again; one that keeps changing is skipped saying so, never
// kept with segments older than its stamp (6 of 6 trials kept them when the stamp came after).
TEST(IndexUpdateTest, ARecordingThatChangesWhileItIsReadIsNotKept)
{
  const fs::path folder = test::MakeTemporaryFolder("index-changing");
  const fs::path file = folder / "01_06.bvh"; // 3.9 MB, the longest shared BVH
  Copy("cmu-bvh/01/01_06.bvh", file);
  // Its modification time moves on for as long as the build runs: every read sees a change.
  std::atomic<bool> stop{ false };
  std::atomic<int> touches{ 0 };
  std::thread toucher(
    [&]
    {
      const auto start = fs::last_write_time(file);
      for (int step = 1; !stop; ++step)
      {
        fs::last_write_time(file, start + std::chrono::microseconds(step));
        ++touches;
      }
    });
  while (touches == 0)
  {
    std::this_thread::yield();
  }
  MotionDatabase database;
  Diagnostics diagnostics;
  ASSERT_TRUE(database.Configure(
    MotionDatabase::DefaultGroups('A'), 'A', QuirkVariant::BodyRelative, diagnostics));
  IndexBuildOptions options;
  options.Paths = { folder.string() };
  IndexBuildReport report;
  const bool built = AddMotionFiles(database, options, report, diagnostics);
  stop = true;
  toucher.join();
  ASSERT_TRUE(built) << diagnostics.Report();
  EXPECT_TRUE(database.Documents.empty());
  ASSERT_EQ(report.Skipped.size(), 1u);
  EXPECT_EQ(report.Skipped[0].Reason,
    file.string() +
      ": expected a file that stays as it is while it is read, found it changed three times");

  // Left alone, it is read once and stamped as it is.
  IndexBuildReport calm;
  ASSERT_TRUE(AddMotionFiles(database, options, calm, diagnostics)) << diagnostics.Report();
  ASSERT_EQ(database.Documents.size(), 1u);
  RecordingStamp now;
  ASSERT_TRUE(StampRecording(file.string(), "", now, diagnostics));
  EXPECT_EQ(database.Documents[0].Stamp, now);
  fs::remove_all(folder);
}

} // namespace mocap
