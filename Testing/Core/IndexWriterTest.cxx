// SPDX-License-Identifier: BSD-3-Clause
// The streamed index writer: its file is the bytes SerializeDatabase writes for the same
// documents, whatever the threads and however small its buffer for the lists; a build that
// fails writes nothing and leaves nothing behind.
#include "TestData.h"

#include "Index/IndexBuilder.h"
#include "Index/IndexFile.h"
#include "Index/IndexWriter.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace mocap
{
namespace
{
MotionDatabase Configured()
{
  MotionDatabase database;
  Diagnostics diagnostics;
  EXPECT_TRUE(database.Configure(
    MotionDatabase::DefaultGroups('A'), 'A', QuirkVariant::BodyRelative, diagnostics));
  return database;
}

IndexBuildOptions BuildOf(const std::vector<std::string>& relativePaths, int threads)
{
  IndexBuildOptions options;
  for (const std::string& path : relativePaths)
  {
    options.Paths.push_back(test::DataPath(path));
  }
  options.Threads = threads;
  return options;
}

// Files in a folder other than index lock files.
std::vector<std::string> FilesIn(const std::string& folder)
{
  std::vector<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(folder))
  {
    if (entry.path().extension() != ".lock")
    {
      names.push_back(entry.path().filename().string());
    }
  }
  std::sort(names.begin(), names.end());
  return names;
}

// Document d's segmentation per group, as MotionDatabase::Segment gave it.
std::vector<std::vector<Segment>> SegmentsOf(const MotionDatabase& database, std::size_t d)
{
  std::vector<std::vector<Segment>> perGroup;
  for (const FeatureGroupIndex& group : database.Groups)
  {
    perGroup.emplace_back();
    for (std::uint32_t s = group.Starts[d]; s < group.Starts[d + 1]; ++s)
    {
      const int end = s + 1 < group.Starts[d + 1] ? static_cast<int>(group.Index.StartFrame(s + 1))
                                                  : database.Documents[d].FrameCount;
      const int start = static_cast<int>(group.Index.StartFrame(s));
      perGroup.back().push_back({ start, end - start, group.Index.Code(s) });
    }
  }
  return perGroup;
}
}

TEST(IndexWriterTest, StreamedFileIsTheSerialisedDatabase)
{
  const std::vector<std::string> folders = { "hdm05/squat1Reps", "hdm05/kickLFront1Reps",
    "cmu-bvh" };
  const std::string expected = SerializeDatabase(test::IndexOf(folders, 2));
  const std::string folder = test::MakeTemporaryFolder("index-writer");
  const MotionDatabase configuration = Configured();
  // Buffers of one entry and of seven stream the large lists and assemble short runs of codes.
  const std::pair<std::size_t, int> runs[] = { { IndexWriter::DefaultListBufferEntries, 2 },
    { 7, 1 }, { 1, 2 } };
  for (const auto& [buffer, threads] : runs)
  {
    {
      const std::string path = folder + "/streamed.mocapidx";
      IndexWriter writer(configuration, buffer);
      Diagnostics diagnostics;
      IndexBuildReport report;
      ASSERT_TRUE(writer.Open(path, diagnostics)) << diagnostics.Report();
      ASSERT_TRUE(
        BuildIndexFile(writer, configuration, BuildOf(folders, threads), report, diagnostics))
        << diagnostics.Report();
      ASSERT_TRUE(writer.Finish(diagnostics)) << diagnostics.Report();
      EXPECT_EQ(test::FileBytes(path), expected) << "buffer " << buffer << ", threads " << threads;
      EXPECT_EQ(writer.DocumentCount(), report.Added);
      EXPECT_EQ(FilesIn(folder), std::vector<std::string>{ "streamed.mocapidx" });
    }
  }
}

// A document without its trace leaves the index without traces, as in memory.
TEST(IndexWriterTest, ADocumentWithoutItsTraceLeavesNoTraces)
{
  const MotionDatabase built = test::IndexOf({ "hdm05/squat1Reps" }, 2);
  MotionDatabase inMemory = Configured();
  const MotionDatabase configuration = Configured();
  const std::string path = test::MakeTemporaryFolder("index-writer-traces") + "/db.mocapidx";
  IndexWriter writer(configuration, 5);
  Diagnostics diagnostics;
  ASSERT_TRUE(writer.Open(path, diagnostics)) << diagnostics.Report();
  for (std::size_t d = 0; d < built.Documents.size(); ++d)
  {
    const FeatureTrace trace = d == 1 ? FeatureTrace() : built.Traces[d];
    inMemory.Append(built.Documents[d], SegmentsOf(built, d), trace);
    ASSERT_TRUE(writer.Append(built.Documents[d], SegmentsOf(built, d), trace, diagnostics));
  }
  ASSERT_TRUE(writer.Finish(diagnostics)) << diagnostics.Report();
  ASSERT_FALSE(inMemory.HasTraces());
  EXPECT_EQ(test::FileBytes(path), SerializeDatabase(inMemory));
  MotionDatabase loaded;
  ASSERT_TRUE(LoadDatabase(path, loaded, diagnostics)) << diagnostics.Report();
  EXPECT_TRUE(loaded.Traces.empty());
  EXPECT_EQ(loaded.Documents.size(), built.Documents.size());
}

// A strict build that meets a file it cannot index writes nothing: the index there before stays,
// and no temporary file remains.
TEST(IndexWriterTest, AFailedBuildWritesNothing)
{
  const std::string folder = test::MakeTemporaryFolder("index-writer-strict");
  const std::string path = folder + "/db.mocapidx";
  std::ofstream(path, std::ios::binary) << "the index before";
  const std::string bad = folder + "/broken.bvh";
  std::ofstream(bad) << "HIERARCHY\nROOT Hips\n{\n";
  const MotionDatabase configuration = Configured();
  IndexBuildOptions options = BuildOf({ "hdm05/squat1Reps" }, 2);
  options.Paths.push_back(bad);
  options.Strict = true;
  IndexWriter writer(configuration);
  Diagnostics diagnostics;
  IndexBuildReport report;
  ASSERT_TRUE(writer.Open(path, diagnostics));
  EXPECT_FALSE(BuildIndexFile(writer, configuration, options, report, diagnostics));
  EXPECT_NE(diagnostics.FirstError().find("broken.bvh"), std::string::npos)
    << diagnostics.FirstError();
  EXPECT_EQ(test::FileBytes(path), "the index before");
  EXPECT_EQ(FilesIn(folder), (std::vector<std::string>{ "broken.bvh", "db.mocapidx" }));

  // Not strict: the file is skipped and named, the rest indexed.
  options.Strict = false;
  IndexWriter skipping(configuration);
  Diagnostics skipped;
  IndexBuildReport skippedReport;
  ASSERT_TRUE(skipping.Open(path, skipped));
  ASSERT_TRUE(BuildIndexFile(skipping, configuration, options, skippedReport, skipped))
    << skipped.Report();
  ASSERT_TRUE(skipping.Finish(skipped)) << skipped.Report();
  ASSERT_EQ(skippedReport.Skipped.size(), 1u);
  EXPECT_EQ(skippedReport.Skipped[0].Path, bad);
  EXPECT_EQ(test::FileBytes(path), SerializeDatabase(test::IndexOf({ "hdm05/squat1Reps" }, 1)));
}

} // namespace mocap
