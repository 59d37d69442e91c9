// SPDX-License-Identifier: BSD-3-Clause
// The index file: a real database survives a round trip bit for bit; damaged, truncated,
// foreign and outdated files are refused with a message naming the byte; appending documents
// gives the same index as building at once, whatever the thread count.
#include "TestData.h"

#include "Core/FileText.h"
#include "Index/IndexBuilder.h"
#include "Index/IndexFile.h"

#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <thread>

namespace mocap
{
namespace
{
MotionDatabase Build(const std::vector<std::string>& folders, int threads)
{
  return test::IndexOf(folders, threads);
}

// HDM05's index serialized, and a file to open variants of its bytes as.
struct IndexFileVariants
{
  explicit IndexFileVariants(const std::string& name)
    : Path(test::MakeTemporaryFolder(name) + "/db.mocapidx")
  {
  }
  bool Open(const std::string& content, IndexOpening opening, MotionDatabase& loaded,
    Diagnostics& diagnostics) const
  {
    std::ofstream(this->Path, std::ios::binary) << content;
    return LoadDatabase(
      this->Path, loaded, diagnostics, IndexLocking::Take, InputLimits(), opening);
  }
  MotionDatabase Database = Build({ "hdm05" }, 2);
  std::string Bytes = SerializeDatabase(this->Database);
  std::string Path;
};

std::string ParseError(const std::string& bytes)
{
  MotionDatabase database;
  Diagnostics diagnostics;
  EXPECT_FALSE(ParseDatabase(bytes, "db.mocapidx", database, diagnostics));
  return diagnostics.FirstError();
}
}

TEST(IndexFileTest, RoundTripIsExact)
{
  const MotionDatabase database = Build({ "hdm05/squat1Reps", "hdm05/kickLFront1Reps" }, 2);
  ASSERT_EQ(database.Documents.size(), 36u + 18u);
  const std::string bytes = SerializeDatabase(database);
  MotionDatabase loaded;
  Diagnostics diagnostics;
  ASSERT_TRUE(ParseDatabase(bytes, "db.mocapidx", loaded, diagnostics)) << diagnostics.Report();
  EXPECT_EQ(SerializeDatabase(loaded), bytes);
  ASSERT_EQ(loaded.Groups.size(), 5u); // set A's three, set C's travel and posture
  for (std::size_t g = 0; g < 5; ++g)
  {
    EXPECT_EQ(
      loaded.Groups[g].Index.SegmentCodes().Copy(), database.Groups[g].Index.SegmentCodes().Copy());
    for (std::uint32_t code = 0; code < (1u << loaded.Groups[g].Index.FeatureCount()); ++code)
    {
      ASSERT_EQ(
        loaded.Groups[g].Index.List(code).Copy(), database.Groups[g].Index.List(code).Copy());
    }
  }
  EXPECT_EQ(loaded.Documents[3].Path, database.Documents[3].Path);
  EXPECT_EQ(loaded.Documents[3].SkeletonPath, database.Documents[3].SkeletonPath);
  // Linear in the segments and frames: a few bytes per segment on disk, a byte per feature and
  // trace column (0.1 s), at most 16 bytes per segment in memory.
  const std::size_t segments = database.SegmentCount();
  std::size_t traceBytes = 0, envelopeBytes = 0;
  ASSERT_TRUE(database.HasTraces());
  ASSERT_TRUE(loaded.HasTraces());
  for (std::size_t d = 0; d < database.Documents.size(); ++d)
  {
    EXPECT_EQ(loaded.Traces[d].Owned().Values, database.Traces[d].Owned().Values);
    // The envelopes read back are the trace's (TraceEnvelopes), every 16 columns a block.
    EXPECT_EQ(loaded.Envelopes[d].Owned().Values, TraceEnvelopes(database.Traces[d]).Values);
    traceBytes += std::size_t(database.Traces[d].Columns) * database.Traces[d].Features;
    envelopeBytes +=
      std::size_t(2 * EnvelopeBlocks(database.Traces[d].Columns)) * database.Traces[d].Stride;
  }
  EXPECT_GT(traceBytes, 0u);
  // On disk 20 bytes per segment (start, code, document, list entry, and a document start per
  // document), the lists' offsets, traces padded to 16 bytes a column and their envelopes.
  std::size_t listHeads = 0;
  for (const FeatureGroupIndex& group : loaded.Groups)
  {
    listHeads += 4 * ((std::size_t(1) << group.Index.FeatureCount()) + 1) + 64;
  }
  EXPECT_LT(bytes.size(),
    20 * segments + traceBytes * 80 / 70 + envelopeBytes + listHeads +
      220 * database.Documents.size() + 4096);
  std::size_t memory = 0;
  for (std::size_t g = 0; g < loaded.Groups.size(); ++g)
  {
    const InvertedIndex& index = database.Groups[g].Index;
    memory += index.MemoryBytes() - (std::size_t(1) << index.FeatureCount()) * 24;
    EXPECT_EQ(loaded.Groups[g].Index.MemoryBytes(), 0u); // read in place
  }
  EXPECT_LE(memory, 16 * segments);
}

TEST(IndexFileTest, DamagedFilesAreRefusedWithTheirByteOffset)
{
  const std::string bytes = SerializeDatabase(Build({ "hdm05/squat1Reps" }, 1));
  EXPECT_EQ(ParseError("not an index at all"),
    "db.mocapidx: byte 0: expected a mocap index (magic MOCAPIDX), found 'not an i'");
  std::string flipped = bytes;
  flipped[bytes.size() / 2] ^= 0x10;
  EXPECT_NE(ParseError(flipped).find("'s checksum, found other bytes (the file is damaged"),
    std::string::npos)
    << ParseError(flipped);
  EXPECT_NE(ParseError(bytes.substr(0, bytes.size() - 100)).find("(a truncated or padded file)"),
    std::string::npos);
  std::string version = bytes;
  version[8] = 99;
  EXPECT_EQ(ParseError(version),
    "db.mocapidx: byte 8: expected index format version 10 (rebuild "
    "the index with this mocap), found version 99");
  EXPECT_NE(ParseError("").find("found end of file"), std::string::npos);
}

TEST(IndexFileTest, IndexesOfOtherFeatureDefinitionsAreRefused)
{
  std::string bytes = SerializeDatabase(Build({ "hdm05/squat1Reps" }, 1));
  // Change one threshold in the stored definitions and re-seal the checksum, as a file written
  // by a build with other thresholds would be.
  const std::size_t at = bytes.find("on <= 110");
  ASSERT_NE(at, std::string::npos);
  bytes[at + 8] = '5';
  bytes = SealIndex(IndexHeaderAndPayload(bytes));
  EXPECT_NE(
    ParseError(bytes).find("expected the feature definitions of this build"), std::string::npos)
    << ParseError(bytes);
}

// The envelopes that bound a hit unread are checked like the traces: a damaged block fails the
// documents whose envelopes lie in it, and envelopes that are not the trace's, sealed with
// matching checksums, are refused by a whole opening (`mocap index --verify`).
TEST(IndexFileTest, EnvelopesAreCheckedAndMustBeTheTracesOwn)
{
  const IndexFileVariants variants("envelope-index");
  const std::string& bytes = variants.Bytes;
  MotionDatabase intact;
  Diagnostics diagnostics;
  ASSERT_TRUE(variants.Open(bytes, IndexOpening::Lazy, intact, diagnostics))
    << diagnostics.Report();
  const std::uint32_t last = static_cast<std::uint32_t>(intact.Documents.size() - 1);
  ASSERT_EQ(intact.Envelopes.size(), intact.Documents.size());
  const std::size_t lastEnvelope = intact.Storage->OffsetOf(intact.Envelopes[last].Viewed);
  EXPECT_GT(lastEnvelope, intact.Storage->OffsetOf(intact.Traces[last].Viewed));
  EXPECT_TRUE(intact.CheckEnvelopes({ 0, last }, diagnostics)) << diagnostics.Report();

  std::string damaged = bytes;
  damaged[lastEnvelope + 3] ^= 0x20;
  MotionDatabase lazy;
  ASSERT_TRUE(variants.Open(damaged, IndexOpening::Lazy, lazy, diagnostics))
    << diagnostics.Report();
  EXPECT_TRUE(lazy.CheckEnvelopes({ 0 }, diagnostics)) << diagnostics.Report();
  Diagnostics envelopeErrors;
  EXPECT_FALSE(lazy.CheckEnvelopes({ last }, envelopeErrors));
  EXPECT_NE(envelopeErrors.FirstError().find("checksum"), std::string::npos)
    << envelopeErrors.FirstError();

  // Sealed again, the damage passes the checksums; a whole opening compares the values.
  const std::string lie = SealIndex(IndexHeaderAndPayload(damaged));
  MotionDatabase whole;
  Diagnostics wholeErrors;
  EXPECT_FALSE(variants.Open(lie, IndexOpening::Whole, whole, wholeErrors));
  EXPECT_NE(wholeErrors.FirstError().find(
              "expected the envelopes of document " + std::to_string(last) + "'s trace"),
    std::string::npos)
    << wholeErrors.FirstError();
}

// Opened lazily, an index is checked where it is read: a damaged trace block fails the documents
// whose traces lie in it and nothing else, a group whose values lie fails when it is first used,
// and opened whole, either refuses the file.
TEST(IndexFileTest, LazyOpeningChecksWhatIsUsed)
{
  const IndexFileVariants variants("lazy-index");
  const MotionDatabase& database = variants.Database;
  const std::string& bytes = variants.Bytes;
  const std::string& path = variants.Path;
  MotionDatabase intact;
  Diagnostics diagnostics;
  ASSERT_TRUE(variants.Open(bytes, IndexOpening::Lazy, intact, diagnostics))
    << diagnostics.Report();
  ASSERT_GT(bytes.size(), IndexBlockBytes);
  const std::uint32_t last = static_cast<std::uint32_t>(intact.Documents.size() - 1);
  const std::size_t lastTrace = intact.Storage->OffsetOf(intact.Traces[last].Viewed);
  const InvertedIndex& lastGroup = intact.Groups.back().Index;
  const std::size_t groupsEnd =
    intact.Storage->OffsetOf(lastGroup.List((1u << lastGroup.FeatureCount()) - 1).end());
  ASSERT_GT(lastTrace / IndexBlockBytes, groupsEnd / IndexBlockBytes);

  std::string damaged = bytes;
  damaged[lastTrace + 5] ^= 0x40;
  MotionDatabase lazy;
  ASSERT_TRUE(variants.Open(damaged, IndexOpening::Lazy, lazy, diagnostics))
    << diagnostics.Report();
  for (std::size_t g = 0; g < lazy.Groups.size(); ++g)
  {
    EXPECT_TRUE(lazy.CheckGroup(g, diagnostics)) << diagnostics.Report();
  }
  EXPECT_TRUE(lazy.CheckTraces({ 0, 1 }, diagnostics)) << diagnostics.Report();
  Diagnostics traceErrors;
  EXPECT_FALSE(lazy.CheckTraces({ 0, last }, traceErrors));
  const std::string block = std::to_string(lastTrace / IndexBlockBytes);
  EXPECT_NE(traceErrors.FirstError().find(path + ": byte " +
              std::to_string(lastTrace / IndexBlockBytes * IndexBlockBytes) + ": expected bytes"),
    std::string::npos)
    << traceErrors.FirstError();
  EXPECT_NE(
    traceErrors.FirstError().find("to match block " + block + "'s checksum"), std::string::npos);
  MotionDatabase whole;
  Diagnostics wholeErrors;
  EXPECT_FALSE(variants.Open(damaged, IndexOpening::Whole, whole, wholeErrors));
  EXPECT_EQ(wholeErrors.FirstError(), traceErrors.FirstError());

  // A value a builder never writes, sealed: the lists of group 1 name a segment twice.
  const std::size_t entriesAt =
    intact.Storage->OffsetOf(intact.Groups[1].Index.SegmentDocuments().end()) +
    4 * ((std::size_t(1) << intact.Groups[1].Index.FeatureCount()) + 1);
  std::string lie = bytes;
  std::memcpy(&lie[entriesAt + 4], &lie[entriesAt], 4);
  lie = SealIndex(IndexHeaderAndPayload(lie));
  MotionDatabase lied;
  ASSERT_TRUE(variants.Open(lie, IndexOpening::Lazy, lied, diagnostics)) << diagnostics.Report();
  EXPECT_TRUE(lied.CheckGroup(0, diagnostics));
  Diagnostics groupErrors;
  EXPECT_FALSE(lied.CheckGroup(1, groupErrors));
  EXPECT_NE(groupErrors.FirstError().find(
              "byte " + std::to_string(entriesAt + 4) + ": expected the list of code "),
    std::string::npos)
    << groupErrors.FirstError();
  EXPECT_FALSE(lied.CheckGroup(1, groupErrors)); // and again
  EXPECT_FALSE(variants.Open(lie, IndexOpening::Whole, whole, wholeErrors));

  // A damaged path fails its document, found by its hash, and not the first document's.
  const std::string lastPath = database.Documents[last].Path;
  const std::size_t pathAt = bytes.rfind(lastPath);
  ASSERT_NE(pathAt, std::string::npos);
  ASSERT_EQ(bytes.find(lastPath), pathAt) << "the path lies only in the pool";
  const std::size_t firstPath = bytes.find(database.Documents[0].Path);
  ASSERT_GT((pathAt + lastPath.size() / 2) / IndexBlockBytes, firstPath / IndexBlockBytes);
  std::string badPath = bytes;
  badPath[pathAt + lastPath.size() / 2] ^= 0x04;
  MotionDatabase pathless;
  ASSERT_TRUE(variants.Open(badPath, IndexOpening::Lazy, pathless, diagnostics))
    << diagnostics.Report();
  EXPECT_TRUE(pathless.CheckDocuments({ 0 }, diagnostics)) << diagnostics.Report();
  EXPECT_EQ(pathless.Documents[0].Path, database.Documents[0].Path);
  EXPECT_EQ(pathless.FindDocument(lastPath), static_cast<int>(last));
  Diagnostics pathErrors;
  EXPECT_FALSE(pathless.CheckDocuments({ 0, last }, pathErrors));
  EXPECT_NE(pathErrors.FirstError().find("'s checksum, found other bytes"), std::string::npos)
    << pathErrors.FirstError();
  EXPECT_THROW(pathless.Documents[last], std::logic_error);
  Diagnostics wholePathErrors;
  EXPECT_FALSE(variants.Open(badPath, IndexOpening::Whole, whole, wholePathErrors));
  EXPECT_EQ(wholePathErrors.FirstError(), pathErrors.FirstError());

  // An entry whose values lie, sealed: document 1's roles are not among the index's.
  const std::uint64_t stampHash = database.Documents[1].Stamp.Hash;
  const std::size_t entryAt =
    bytes.find(std::string(reinterpret_cast<const char*>(&stampHash), 8)) - 40;
  std::string badRoles = bytes;
  const std::uint32_t roles = 99;
  std::memcpy(&badRoles[entryAt + 16], &roles, 4);
  badRoles = SealIndex(IndexHeaderAndPayload(badRoles));
  MotionDatabase roleless;
  ASSERT_TRUE(variants.Open(badRoles, IndexOpening::Lazy, roleless, diagnostics))
    << diagnostics.Report();
  EXPECT_TRUE(roleless.CheckDocuments({ 0, 2 }, diagnostics)) << diagnostics.Report();
  Diagnostics roleErrors;
  EXPECT_FALSE(roleless.CheckDocuments({ 1 }, roleErrors));
  EXPECT_NE(roleErrors.FirstError().find("byte " + std::to_string(entryAt + 16) +
              ": expected a role assignment number below "),
    std::string::npos)
    << roleErrors.FirstError();
  EXPECT_NE(roleErrors.FirstError().find("found document 1 with 99"), std::string::npos);
  Diagnostics wholeRoleErrors;
  EXPECT_FALSE(variants.Open(badRoles, IndexOpening::Whole, whole, wholeRoleErrors));
  EXPECT_EQ(wholeRoleErrors.FirstError(), roleErrors.FirstError());
}

// An opened index builds a document the first time it is read, once for every thread and copy:
// opening, counting frames and placing the traces build none, finding a path the one found.
TEST(IndexFileTest, DocumentsAreBuiltWhenFirstRead)
{
  const MotionDatabase database = Build({ "hdm05/squat1Reps", "hdm05/kickLFront1Reps" }, 2);
  MotionDatabase loaded;
  Diagnostics diagnostics;
  ASSERT_TRUE(ParseDatabase(SerializeDatabase(database), "db.mocapidx", loaded, diagnostics))
    << diagnostics.Report();
  const std::size_t count = database.Documents.size();
  ASSERT_EQ(loaded.Documents.size(), count);
  EXPECT_EQ(loaded.Documents.BuiltCount(), 0u);
  EXPECT_EQ(loaded.FrameCount(), database.FrameCount());
  EXPECT_EQ(loaded.Documents.FrameRate(5), database.Documents[5].FrameRate);
  EXPECT_EQ(loaded.Documents.BuiltCount(), 0u);
  EXPECT_EQ(loaded.FindDocument(database.Documents[7].Path), 7);
  EXPECT_EQ(loaded.FindDocument(database.Documents[7].Path + ".elsewhere"), -1);
  EXPECT_EQ(loaded.Documents.BuiltCount(), 1u);

  const IndexedDocument* seen[2] = {};
  std::thread other([&] { seen[0] = &loaded.Documents[3]; });
  seen[1] = &loaded.Documents[3];
  other.join();
  EXPECT_EQ(seen[0], seen[1]);
  EXPECT_EQ(loaded.Documents.BuiltCount(), 2u);
  const MotionDatabase copy = loaded;
  EXPECT_EQ(&copy.Documents[3], seen[0]); // copies share what is built

  for (std::size_t d = 0; d < count; ++d)
  {
    const IndexedDocument& original = database.Documents[d];
    const IndexedDocument& read = loaded.Documents[d];
    EXPECT_EQ(read.Path, original.Path);
    EXPECT_EQ(read.SkeletonPath, original.SkeletonPath);
    EXPECT_EQ(read.FrameCount, original.FrameCount);
    EXPECT_EQ(read.FrameRate, original.FrameRate);
    ASSERT_TRUE(read.Roles && original.Roles);
    EXPECT_TRUE(*read.Roles == *original.Roles);
    EXPECT_EQ(read.Stamp.Bytes, original.Stamp.Bytes);
    EXPECT_EQ(read.Stamp.Modified, original.Stamp.Modified);
    EXPECT_EQ(read.Stamp.Hash, original.Stamp.Hash);
  }
  EXPECT_EQ(loaded.Documents.BuiltCount(), count);

  // Editing a copy holds its documents in memory, leaving the opened table as it was.
  MotionDatabase edited = loaded;
  edited.Documents.Edit(0).Path += ".moved";
  EXPECT_EQ(edited.Documents.Path(0), database.Documents[0].Path + ".moved");
  EXPECT_EQ(loaded.Documents[0].Path, database.Documents[0].Path);
  EXPECT_EQ(edited.FindDocument(database.Documents[0].Path), -1);
}

// A lazy open proves of each list what a query's reads rely on, increasing segments of the index;
// a whole open (and `mocap index --verify`) proves too that each holds exactly its code's
// segments.
TEST(IndexFileTest, LazyOpensCheckListBoundsWholeOpensTheirContent)
{
  const std::string bytes = SerializeDatabase(Build({ "hdm05/squat1Reps" }, 1));
  const std::string folder = test::MakeTemporaryFolder("list-checks");
  const std::string path = folder + "/db.mocapidx";
  const auto open = [&](const std::string& content, IndexOpening opening, MotionDatabase& loaded,
                      Diagnostics& diagnostics)
  {
    std::ofstream(path, std::ios::binary) << content;
    return LoadDatabase(path, loaded, diagnostics, IndexLocking::Take, InputLimits(), opening) &&
      loaded.CheckGroup(0, diagnostics);
  };
  MotionDatabase intact;
  Diagnostics diagnostics;
  ASSERT_TRUE(open(bytes, IndexOpening::Lazy, intact, diagnostics)) << diagnostics.Report();
  // A list with a gap between two of its entries: a segment of another code lies there.
  const InvertedIndex& index = intact.Groups[0].Index;
  std::uint32_t code = 0, at = 0;
  for (; code < (1u << index.FeatureCount()); ++code)
  {
    const ArrayView<std::uint32_t> list = index.List(code);
    for (at = 1; at + 1 < list.size() && list[at + 1] - list[at - 1] < 2; ++at)
    {
    }
    if (at + 1 < list.size())
    {
      break;
    }
  }
  ASSERT_LT(code, 1u << index.FeatureCount());
  const ArrayView<std::uint32_t> list = index.List(code);
  const std::size_t entry = intact.Storage->OffsetOf(&list[at]);
  const auto lie = [&](std::uint32_t segment)
  {
    std::string changed = bytes;
    std::memcpy(&changed[entry], &segment, 4);
    return SealIndex(IndexHeaderAndPayload(changed));
  };
  const std::string expected = path + ": byte " + std::to_string(entry) +
    ": expected the list of code " + std::to_string(code) + " to ";

  // Another code's segment, in order: only a whole open tells.
  const std::string otherCode = lie(list[at - 1] + 1);
  MotionDatabase lazy, whole;
  EXPECT_TRUE(open(otherCode, IndexOpening::Lazy, lazy, diagnostics)) << diagnostics.Report();
  Diagnostics wholeErrors;
  EXPECT_FALSE(open(otherCode, IndexOpening::Whole, whole, wholeErrors));
  EXPECT_EQ(wholeErrors.FirstError().find(path + ": byte "), 0u) << wholeErrors.FirstError();
  EXPECT_NE(wholeErrors.FirstError().find("(each list the segments of its code, in order)"),
    std::string::npos)
    << wholeErrors.FirstError();

  // Out of order, or past the segments: both refuse it, by the entry's byte.
  for (const std::uint32_t segment : { list[at - 1], index.SegmentCount() })
  {
    Diagnostics lazyErrors;
    EXPECT_FALSE(open(lie(segment), IndexOpening::Lazy, lazy, lazyErrors));
    EXPECT_EQ(
      lazyErrors.FirstError().find(expected + "hold increasing segments below " +
        std::to_string(index.SegmentCount()) + ", found segment " + std::to_string(segment)),
      0u)
      << lazyErrors.FirstError();
    EXPECT_FALSE(open(lie(segment), IndexOpening::Whole, whole, wholeErrors));
  }
}

TEST(IndexFileTest, AppendingEqualsBuildingAtOnceAndSavingIsAtomic)
{
  const MotionDatabase atOnce = Build({ "hdm05/squat1Reps", "hdm05/grabHighR" }, 2);
  MotionDatabase appended = Build({ "hdm05/squat1Reps" }, 1);
  IndexBuildOptions options;
  options.Paths = { test::DataPath("hdm05/squat1Reps"), test::DataPath("hdm05/grabHighR") };
  IndexBuildReport report;
  Diagnostics diagnostics;
  ASSERT_TRUE(AddMotionFiles(appended, options, report, diagnostics));
  EXPECT_EQ(report.AlreadyIndexed, 36u);
  EXPECT_EQ(report.Added, 16u);
  EXPECT_EQ(SerializeDatabase(appended), SerializeDatabase(atOnce));

  const std::string folder = test::MakeTemporaryFolder("index");
  const std::string path = folder + "/db.mocapidx";
  ASSERT_TRUE(SaveDatabase(atOnce, path, diagnostics));
  MotionDatabase loaded;
  ASSERT_TRUE(LoadDatabase(path, loaded, diagnostics)) << diagnostics.Report();
  EXPECT_EQ(loaded.Documents.size(), atOnce.Documents.size());
  EXPECT_FALSE(SaveDatabase(atOnce, folder + "/no/such/dir/db.mocapidx", diagnostics));
  EXPECT_EQ(std::distance(
              std::filesystem::directory_iterator(folder), std::filesystem::directory_iterator()),
    2)
    << "the index and its lock file, no temporary file";
  std::filesystem::remove_all(folder);
}
}

namespace mocap
{

// Each document keeps the roles it was indexed with: a role map given at indexing time, a
// folder's mocap.roles, or the automatic mapping. Documents of one rig share one stored copy.
TEST(IndexFileTest, DocumentsKeepTheRolesTheyWereIndexedWith)
{
  const std::string folder = test::MakeTemporaryFolder("stored-roles");
  // The Poser file seen through a link, read in place, with a mocap.roles beside it.
  std::filesystem::create_symlink(
    test::DataPath("rigs/poser_sl_musclebeach.bvh"), folder + "/poser.bvh");
  std::ofstream(folder + "/mocap.roles") << "[poser*.bvh]\nheadtop head\n";
  std::ofstream(folder + "/belly.roles") << "[*.bvh]\nbelly chest\n";
  MotionDatabase database;
  Diagnostics diagnostics;
  ASSERT_TRUE(database.Configure(
    MotionDatabase::DefaultGroups('A'), 'A', QuirkVariant::BodyRelative, diagnostics));
  IndexBuildOptions options;
  options.Paths = { folder, test::DataPath("hdm05/squat1Reps") };
  options.Load.RoleMapPath = folder + "/belly.roles";
  IndexBuildReport report;
  ASSERT_TRUE(AddMotionFiles(database, options, report, diagnostics)) << diagnostics.Report();
  ASSERT_EQ(report.Added, 37u) << (report.Skipped.empty() ? "" : report.Skipped[0].Reason);

  MotionDatabase loaded;
  ASSERT_TRUE(ParseDatabase(SerializeDatabase(database), "db.mocapidx", loaded, diagnostics))
    << diagnostics.Report();
  const int poser = loaded.FindDocument(folder + "/poser.bvh");
  ASSERT_GE(poser, 0);
  const RoleAssignment& stored = *loaded.Documents[poser].Roles;
  EXPECT_EQ(stored.Convention, "role-map");
  EXPECT_EQ(stored.Joints[static_cast<int>(Role::HeadTop)], "head"); // mocap.roles
  EXPECT_EQ(stored.Joints[static_cast<int>(Role::Belly)], "chest");  // the index's role map
  EXPECT_EQ(stored.Joints[static_cast<int>(Role::LKnee)], "lShin");  // inferred
  // The HDM05 documents (outside the map's [*.bvh]) share their actor's assignment.
  EXPECT_EQ(loaded.Documents[1].Roles, loaded.Documents[2].Roles);
  EXPECT_EQ(loaded.Documents[1].Roles->Convention, "asf");

  // Read again as indexed: the stored roles, whatever the folder and role map say now.
  std::filesystem::remove(folder + "/mocap.roles");
  Motion motion;
  ASSERT_TRUE(LoadMotion(DocumentLoadOptions(loaded.Documents[poser]), motion, diagnostics))
    << diagnostics.Report();
  EXPECT_EQ(motion.Skel.Joints[motion.Skel.RoleJoint(Role::HeadTop)].Name, "head");
  EXPECT_EQ(motion.Skel.Joints[motion.Skel.RoleJoint(Role::Belly)].Name, "chest");
  EXPECT_EQ(
    motion.Skel.RoleRules[static_cast<int>(Role::HeadTop)], "stored in the index (role-map)");
  Motion fresh;
  LoadOptions plain;
  plain.Path = loaded.Documents[poser].Path;
  ASSERT_TRUE(LoadMotion(plain, fresh, diagnostics));
  EXPECT_EQ(fresh.Skel.Joints[fresh.Skel.RoleJoint(Role::HeadTop)].Name, "figureHair_Nub");

  // A stored joint the file no longer has: the file changed since it was indexed.
  RoleAssignment changed = stored;
  changed.Joints[static_cast<int>(Role::LKnee)] = "lKnee";
  LoadOptions stale = DocumentLoadOptions(loaded.Documents[poser]);
  stale.StoredRoles = changed;
  Diagnostics staleDiagnostics;
  EXPECT_FALSE(LoadMotion(stale, motion, staleDiagnostics));
  // Documents are kept by canonical path: the file itself, where no mocap.roles lies.
  EXPECT_EQ(staleDiagnostics.FirstError(),
    CanonicalPath(test::DataPath("rigs/poser_sl_musclebeach.bvh")) +
      ": expected the joint 'lKnee' the index maps lknee to (the file changed since it was "
      "indexed: index it again), found a skeleton without it");
  std::filesystem::remove_all(folder);
}

} // namespace mocap
