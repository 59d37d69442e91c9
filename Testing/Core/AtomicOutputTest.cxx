// SPDX-License-Identifier: BSD-3-Clause
// The one writer (Core/AtomicOutput.h) and the isolated scene read (Readers/IsolatedRead.h):
// issue 31's findings 2, 4 and 9 at the level of the core, where Python and the VTK filters meet
// them as the command line does.
#include "TestData.h"

#include "Core/AtomicOutput.h"
#include "Core/Diagnostics.h"
#include "Index/IndexFile.h"
#include "Readers/IsolatedRead.h"

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <new>
#include <stdexcept>
#include <thread>

#include <unistd.h>

namespace mocap
{
namespace
{
namespace fs = std::filesystem;

std::vector<std::string> NamesIn(const std::string& folder)
{
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(folder))
  {
    names.push_back(entry.path().filename().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

// Temporaries are created exclusively under a name with a random part, of one documented form
// that stale-temporary removal recognises (and nothing else).
TEST(AtomicOutputTest, TemporariesAreExclusiveUnguessableAndRecognised)
{
  const std::string folder = test::MakeTemporaryFolder("atomic");
  const std::string target = folder + "/out.csv";
  AtomicFile first, second;
  Diagnostics diagnostics;
  ASSERT_TRUE(first.Open(target, diagnostics)) << diagnostics.Report();
  ASSERT_TRUE(second.Open(target, diagnostics)) << diagnostics.Report();
  EXPECT_NE(first.Temporary(), second.Temporary());
  const std::string prefix = "out.csv.tmp-";
  const std::string name = fs::path(first.Temporary()).filename().string();
  EXPECT_TRUE(IsTemporaryName(name, prefix)) << name;
  EXPECT_EQ(name.size(), prefix.size() + std::to_string(::getpid()).size() + 1 + 16) << name;
  EXPECT_TRUE(IsTemporaryName("out.csv.tmp-999999-0", prefix)) << "earlier versions' form";
  for (const char* other : { "out.csv.tmp-notes.txt", "out.csv.tmp-12-", "out.csv.tmp--12",
         "out.csv.tmp-12-XYZ", "out.csv.tmp-12-0123456789abcdef0", "out.csv.tmp-1" })
  {
    EXPECT_FALSE(IsTemporaryName(other, prefix)) << other;
  }
  std::fputs("a", first.File());
  ASSERT_TRUE(first.Commit(diagnostics)) << diagnostics.Report();
  EXPECT_EQ(test::FileBytes(target), "a");

  // Stale ones (and links planted under their names) are removed, never what a link leads to
  // and never a file that merely starts alike.
  const std::string victim = folder + "/victim.bvh";
  std::ofstream(victim) << "HIERARCHY";
  std::ofstream(target + ".tmp-999999-0") << "stale";
  fs::create_symlink(victim, target + ".tmp-999999-1");
  std::ofstream(target + ".tmp-notes.txt") << "mine";
  EXPECT_EQ(RemoveStaleTemporaries(target), 3); // the two above and `second`'s, unused
  EXPECT_EQ(test::FileBytes(victim), "HIERARCHY");
  EXPECT_TRUE(fs::exists(target + ".tmp-notes.txt"));
}

// Everything written goes through one check: no recording or skeleton is replaced, nor any of
// the files a caller protects, whatever the spelling or link (Python's vtkMocapIndex.Save).
TEST(AtomicOutputTest, NoWriteReplacesARecordingOrAnInput)
{
  const std::string folder = test::MakeTemporaryFolder("atomic-inputs");
  const std::string recording = folder + "/walk.bvh";
  fs::copy_file(test::DataPath("cmu-bvh/07/07_01.bvh"), recording);
  const std::string before = test::FileBytes(recording);
  Diagnostics diagnostics;
  EXPECT_FALSE(WriteFileAtomically(recording, "x", diagnostics));
  EXPECT_EQ(diagnostics.FirstError(),
    recording + ": expected a new file or one mocap wrote, " + "found the recording or skeleton " +
      recording + " (mocap never overwrites one)");
  const MotionDatabase database = test::IndexOf({ "cmu-bvh/07/07_01.bvh" });
  diagnostics.Clear();
  EXPECT_FALSE(SaveDatabase(database, recording, diagnostics));
  EXPECT_FALSE(fs::exists(recording + ".lock")) << "refused before the lock is made";
  // A recording under another name: protected as an input.
  const std::string renamed = folder + "/walk.txt";
  fs::copy_file(recording, renamed);
  ProtectedFiles inputs;
  inputs.Add(renamed);
  const std::string link = folder + "/link.out";
  fs::create_symlink(renamed, link);
  diagnostics.Clear();
  EXPECT_FALSE(WriteFileAtomically(link, "x", diagnostics, "the file", inputs));
  EXPECT_NE(
    diagnostics.FirstError().find("expected a file other than the inputs"), std::string::npos)
    << diagnostics.FirstError();
  EXPECT_EQ(test::FileBytes(recording), before);
  EXPECT_EQ(test::FileBytes(renamed), before);
  diagnostics.Clear();
  EXPECT_FALSE(WriteFileAtomically(std::string("a\0b", 3), "x", diagnostics));
  EXPECT_NE(
    diagnostics.FirstError().find("expected a file name, found a NUL byte"), std::string::npos);
  EXPECT_EQ(NamesIn(folder), (std::vector<std::string>{ "link.out", "walk.bvh", "walk.txt" }));
}

// A folder of frames replaces an earlier run's whole; a folder of the user's is refused.
TEST(AtomicOutputTest, FoldersReplaceEarlierOnesWhole)
{
  const std::string folder = test::MakeTemporaryFolder("atomic-folder");
  const std::string frames = folder + "/anim";
  const auto isFrame = [](const std::string& name) { return name.size() == 8; };
  for (int run : { 5, 2 })
  {
    AtomicFolder out;
    Diagnostics diagnostics;
    ASSERT_TRUE(out.Open(frames, isFrame, diagnostics)) << diagnostics.Report();
    for (int k = 0; k < run; ++k)
    {
      ASSERT_TRUE(out.Write("000" + std::to_string(k) + ".png", "png", diagnostics));
    }
    ASSERT_TRUE(out.Commit(diagnostics)) << diagnostics.Report();
    EXPECT_EQ(NamesIn(frames).size(), static_cast<std::size_t>(run));
  }
  EXPECT_EQ(NamesIn(folder), std::vector<std::string>{ "anim" });
  {
    AtomicFolder abandoned;
    Diagnostics diagnostics;
    ASSERT_TRUE(abandoned.Open(frames, isFrame, diagnostics));
    ASSERT_TRUE(abandoned.Write("0000.png", "new", diagnostics));
  }
  EXPECT_EQ(NamesIn(folder), std::vector<std::string>{ "anim" }) << "nothing left uncommitted";
  EXPECT_EQ(test::FileBytes(frames + "/0000.png"), "png");
  std::ofstream(frames + "/notes.txt") << "mine";
  AtomicFolder refused;
  Diagnostics diagnostics;
  EXPECT_FALSE(refused.Open(frames, isFrame, diagnostics));
  EXPECT_EQ(diagnostics.FirstError(),
    frames +
      ": expected a new folder or one of frames mocap wrote, found a folder holding 'notes.txt'");
}

// The scene reader's child leaves by _exit whatever happens in it (finding 9: a bad_alloc
// unwound into the parent's main, which printed its output twice), and is killed when it does
// not answer in time (finding 4: a FIFO as a buffer blocked it for ever).
TEST(IsolatedReadTest, TheChildAnswersFailsOrIsKilledButNeverReturnsIntoTheCaller)
{
  const pid_t parent = ::getpid();
  const auto read = [&](const std::function<bool(Motion&, Diagnostics&)>& body, double seconds,
                      Diagnostics& diagnostics)
  {
    Motion motion;
    const bool ok = ReadInChildProcess(body, "x.glb", "a scene", motion, diagnostics, seconds);
    EXPECT_EQ(::getpid(), parent) << "the child returned into the caller";
    return ok;
  };
  // An address-space bound: 4 GiB asked of a reader given 256 MiB fails in the child (under
  // AddressSanitizer, whose allocator aborts instead of throwing, the child ends by SIGABRT).
  {
    Diagnostics bounded;
    Motion motion;
    const auto greedy = [](Motion& result, Diagnostics&)
    {
      result.Positions.assign(std::size_t(1) << 29, 1.0);
      return true;
    };
    EXPECT_FALSE(ReadInChildProcess(greedy, "x.glb", "a scene", motion, bounded, 60, 256 << 20));
    const std::string error = bounded.FirstError();
    EXPECT_TRUE(error == "x.glb: expected a scene, found more memory than the reader could have" ||
      error.find("(signal 6, SIGABRT)") != std::string::npos)
      << error;
  }
  Diagnostics diagnostics;
  EXPECT_FALSE(
    read([](Motion&, Diagnostics&) -> bool { throw std::bad_alloc(); }, 60, diagnostics));
  EXPECT_EQ(diagnostics.FirstError(),
    "x.glb: expected a scene, found more memory than the reader could have");
  diagnostics.Clear();
  EXPECT_FALSE(
    read([](Motion&, Diagnostics&) -> bool { throw std::runtime_error("no"); }, 60, diagnostics));
  EXPECT_EQ(diagnostics.FirstError(),
    "x.glb: expected a scene, found a reader process that did "
    "not answer");
  diagnostics.Clear();
  const auto start = std::chrono::steady_clock::now();
  EXPECT_FALSE(read(
    [](Motion&, Diagnostics&)
    {
      std::this_thread::sleep_for(std::chrono::seconds(30));
      return true;
    },
    0.5, diagnostics));
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(20));
  EXPECT_EQ(diagnostics.FirstError(),
    "x.glb: expected a scene, found a reader that did not "
    "finish in 0.5 s (raise the limit with max-scene-seconds)");
}

} // namespace
} // namespace mocap
