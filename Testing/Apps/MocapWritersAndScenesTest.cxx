// SPDX-License-Identifier: BSD-3-Clause
// The findings of the second hostile pass (issue 31), on the writers, scenes and standard output
// that came after the first: planted links and FIFOs for every command that writes or reads,
// damaged glTF animations, full disks, frame folders.
#include "RunMocap.h"

#include "TestData.h"

#include <gtest/gtest.h>

#include <sys/stat.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

namespace mocap
{
namespace
{
namespace fs = std::filesystem;
using test::DataPath;
using test::FileBytes;
using test::RunMocap;

const char* const Walk = "cmu-bvh/07/07_01.bvh";
const char* const ShortWalk = "cmu-bvh/09/09_03.bvh";
const char* const Squat = "hdm05/squat1Reps/HDM_bd_squat1Reps_001_120.amc";

std::string Q(const std::string& path)
{
  return "'" + path + "'";
}

void Replace(std::string& text, const std::string& name, const std::string& value)
{
  for (std::size_t at = text.find(name); at != std::string::npos; at = text.find(name, at))
  {
    text.replace(at, name.size(), value);
    at += value.size();
  }
}

class MocapWritersAndScenesTest : public testing::Test
{
protected:
  void SetUp() override
  {
    this->Folder = test::MakeTemporaryFolder("writers");
    this->Bvh = this->Folder + "/walk.bvh";
    fs::copy_file(DataPath(Walk), this->Bvh);
    fs::permissions(this->Bvh, fs::perms::owner_read | fs::perms::owner_write);
    this->Victim = this->Folder + "/victim.bvh";
    fs::copy_file(DataPath(Walk), this->Victim);
    this->Index = this->Folder + "/db.mocapidx";
    ASSERT_EQ(RunMocap("index -q -o " + Q(this->Index) + " " + Q(this->Bvh)).ExitCode, 0);
    this->Labels = this->Folder + "/labels.tsv";
    std::ofstream(this->Labels) << "path\tlabel\nwalk.bvh\twalk\n";
  }
  void TearDown() override { fs::remove_all(this->Folder); }

  std::string Expand(std::string text) const
  {
    Replace(text, "{bvh}", Q(this->Bvh));
    Replace(text, "{index}", Q(this->Index));
    Replace(text, "{labels}", Q(this->Labels));
    Replace(text, "{folder}", Q(this->Folder));
    return text;
  }

  std::string Folder, Bvh, Victim, Index, Labels;
};

// Every command that writes a file, and how to make it write {out} (with the extension given).
struct WritingCase
{
  const char* Command;
  const char* Arguments;
  const char* Extension;
};

const WritingCase WritingCases[] = {
  { "export", "{bvh} --frames 0,1 -o {out}", ".csv" },
  { "features", "{bvh} --group A.lower --csv {out}", ".csv" },
  { "segment", "{bvh} --features A.footRightBack --csv {out}", ".csv" },
  { "index", "-q -o {out} {bvh}", ".mocapidx" },
  { "eval", "{index} --labels {labels} -o {out}", ".csv" },
  { "template", "learn {bvh}:10-90 -o {out}", ".mocaptpl" },
  { "plot", "{bvh} --features A.footRightBack --view strips -o {out}", ".svg" },
  { "render", "{bvh} --features A.footRightBack -o {out}", ".png" },
  { "render", "{bvh} --features A.footRightBack --animate -o {out}", ".png" },
  { "gallery", "{index} --example {bvh}:0-120 --features A.footRightBack --top 1 -o {out}",
    ".png" },
  { "gallery", "{index} --example {bvh}:0-60 --features A.footRightBack --top 1 --animate -o {out}",
    ".png" },
  { "view", "{bvh} --screenshot {out}", ".png" },
};

// Every command that reads a recording, index or table, with {fifo} where it reads.
struct ReadingCase
{
  const char* Command;
  const char* Arguments;
  const char* FifoName;
};

const ReadingCase ReadingCases[] = {
  { "info", "{fifo}", "x.bvh" },
  { "export", "{fifo} -o {folder}/out.csv", "x.bvh" },
  { "features", "{fifo}", "x.amc" },
  { "segment", "{fifo} --features A.footRightBack", "x.bvh" },
  { "plot", "{fifo} --features A.footRightBack -o {folder}/p.png", "x.bvh" },
  { "render", "{fifo} --features A.footRightBack -o {folder}/r.png", "x.gltf" },
  { "index", "-q -o {folder}/f.mocapidx {fifo}", "x.glb" },
  { "query", "{fifo} --example {bvh}", "x.mocapidx" },
  { "query", "{index} --example {fifo}", "x.bvh" },
  { "gallery", "{index} --example {fifo} -o {folder}/g.png", "x.bvh" },
  { "eval", "{index} --labels {fifo}", "x.tsv" },
  { "template", "learn {fifo} -o {folder}/t.mocaptpl", "x.bvh" },
  { "view", "{fifo} --screenshot {folder}/v.png", "x.bvh" },
  { "bench", "read {fifo}", "x.bvh" },
};

// Issue 31, findings 1 and 2, for every command that writes: links planted at every name a run
// could be expected to write (old temporary names, the scratch file of a vector or video writer,
// the frames of an animation) are never followed, and the command still writes its output.
TEST_F(MocapWritersAndScenesTest, PlantedLinksAreNeverFollowed)
{
  const std::string victim = FileBytes(this->Victim);
  int k = 0;
  for (const WritingCase& row : WritingCases)
  {
    const std::string stem = this->Folder + "/out" + std::to_string(k++);
    const std::string out = stem + row.Extension;
    std::string plant;
    for (const std::string name : { out + ".tmp-$$-0", out + ".tmp-$$-1",
           out + ".tmp-$$-scratch" + row.Extension, stem + ".tmp-$$-0-export" + row.Extension,
           stem + "-0000.png", stem + "-0001.png", stem + "-0005.png" })
    {
      plant += "ln -s " + Q(this->Victim) + " \"" + name + "\"; ";
    }
    std::string arguments = this->Expand(row.Arguments);
    Replace(arguments, "{out}", Q(out));
    const std::string script = plant + "exec \"$MOCAP\" " + row.Command + " " + arguments;
    const auto run = test::RunScript(script);
    EXPECT_EQ(run.ExitCode, 0) << script << "\n" << run.Err;
    EXPECT_EQ(FileBytes(this->Victim), victim) << script;
    EXPECT_FALSE(fs::is_symlink(out)) << script;
    const bool animation = std::strstr(row.Arguments, "--animate") != nullptr;
    EXPECT_TRUE(animation ? fs::is_directory(stem) : fs::is_regular_file(out)) << script;
    if (animation)
    {
      EXPECT_TRUE(fs::is_regular_file(stem + "/0000.png")) << script;
    }
  }
}

// Issue 31, finding 4, for every command that reads: a FIFO where a recording, index, example
// or table should be is refused at once, never waited on.
TEST_F(MocapWritersAndScenesTest, FifosWhereFilesShouldBeAreRefusedAtOnce)
{
  for (const ReadingCase& row : ReadingCases)
  {
    const std::string fifo = this->Folder + "/" + row.FifoName;
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0) << fifo;
    std::string arguments = this->Expand(row.Arguments);
    Replace(arguments, "{fifo}", Q(fifo));
    const std::string script =
      "exec timeout 60 \"$MOCAP\" " + std::string(row.Command) + " " + arguments;
    const auto run = test::RunScript(script);
    EXPECT_NE(run.ExitCode, 0) << script << "\n" << run.Err;
    EXPECT_NE(run.ExitCode, 124) << script << ": still blocked after 60 s";
    EXPECT_NE(run.Err.find("FIFO"), std::string::npos) << script << "\n" << run.Err;
    fs::remove(fifo);
  }
  // An index's lock file that is a FIFO blocked every reader and writer in open().
  fs::remove(this->Index + ".lock");
  ASSERT_EQ(::mkfifo((this->Index + ".lock").c_str(), 0600), 0);
  for (const std::string arguments :
    { "query {index} --example {bvh}", "index -q --append -o {index} {bvh}" })
  {
    const std::string script = "exec timeout 60 \"$MOCAP\" " + this->Expand(arguments);
    const auto run = test::RunScript(script);
    EXPECT_NE(run.ExitCode, 0) << script << "\n" << run.Err;
    EXPECT_NE(run.ExitCode, 124) << script << ": still blocked after 60 s";
    EXPECT_NE(run.Err.find("lock file, found a FIFO"), std::string::npos) << run.Err;
  }
}

// A new command inherits the checks: it must have its rows above.
TEST_F(MocapWritersAndScenesTest, EveryCommandIsInTheHarness)
{
  std::set<std::string> covered;
  for (const WritingCase& row : WritingCases)
  {
    covered.insert(row.Command);
  }
  for (const ReadingCase& row : ReadingCases)
  {
    covered.insert(row.Command);
  }
  std::stringstream names(RunMocap("--list-commands").Out);
  int commands = 0;
  for (std::string name; std::getline(names, name); ++commands)
  {
    EXPECT_TRUE(covered.count(name)) << name << " has no row in the writing or reading cases";
  }
  EXPECT_GE(commands, 13);
}

// Issue 31, finding 1: an animation's frames go into one folder named after -o, replaced whole
// (a shorter run leaves no frame of a longer one); a folder holding anything else is refused.
TEST_F(MocapWritersAndScenesTest, AnimationFramesReplaceAnEarlierRunWhole)
{
  const std::string shortWalk = this->Folder + "/short.bvh";
  fs::copy_file(DataPath(ShortWalk), shortWalk);
  const std::string out = this->Folder + "/anim.png", frames = this->Folder + "/anim";
  const auto count = [&]
  {
    int files = 0;
    for (const auto& entry : fs::directory_iterator(frames))
    {
      files += entry.is_regular_file() ? 1 : 0;
    }
    return files;
  };
  ASSERT_EQ(
    RunMocap("render " + Q(this->Bvh) + " --features A.footRightBack --animate -o " + Q(out))
      .ExitCode,
    0);
  const int longer = count();
  const auto again =
    RunMocap("render " + Q(shortWalk) + " --features A.footRightBack --animate -o " + Q(out));
  ASSERT_EQ(again.ExitCode, 0) << again.Err;
  const int shorter = count();
  EXPECT_GT(longer, shorter);
  EXPECT_NE(again.Err.find(std::to_string(shorter) + " frames at 30 fps"), std::string::npos)
    << again.Err;
  for (const auto& entry : fs::directory_iterator(this->Folder))
  {
    EXPECT_EQ(entry.path().filename().string().find("anim.tmp-"), std::string::npos)
      << entry.path() << " left behind";
  }
  // A folder of the user's is not an animation's to replace.
  std::ofstream(frames + "/notes.txt") << "mine";
  const auto refused =
    RunMocap("render " + Q(shortWalk) + " --features A.footRightBack --animate -o " + Q(out));
  EXPECT_EQ(refused.ExitCode, 2) << refused.Err;
  EXPECT_NE(refused.Err.find("expected a new folder or one of frames mocap wrote, found a folder "
                             "holding 'notes.txt'"),
    std::string::npos)
    << refused.Err;
  EXPECT_EQ(FileBytes(frames + "/notes.txt"), "mine");
}

// Issue 31, finding 9: -o through a dangling link creates the link's target and keeps the link.
TEST_F(MocapWritersAndScenesTest, ADanglingLinkIsWrittenThrough)
{
  const std::string link = this->Folder + "/link.csv", target = this->Folder + "/made.csv";
  fs::create_symlink("made.csv", link);
  const auto run = RunMocap("export " + Q(this->Bvh) + " --frames 0 -o " + Q(link));
  ASSERT_EQ(run.ExitCode, 0) << run.Err;
  EXPECT_TRUE(fs::is_symlink(link));
  EXPECT_EQ(FileBytes(target).rfind("file,frame,joint,x,y,z\n", 0), 0u);
}

// Issue 31, finding 7: what cannot reach standard output is an error (exit 1 and the reason),
// not a truncated output with exit 0.
TEST_F(MocapWritersAndScenesTest, StandardOutputErrorsAreErrors)
{
  for (const std::string arguments :
    { "export {bvh}", "features {bvh}", "segment {bvh} --features A.footRightBack", "info {bvh}",
      "query {index} --example {bvh}:0-120 --format json", "eval {index} --labels {labels}",
      "index --verify {index}" })
  {
    const auto run = RunMocap(this->Expand(arguments) + " > /dev/full");
    EXPECT_EQ(run.ExitCode, 1) << arguments << "\n" << run.Err;
    EXPECT_NE(
      run.Err.find("cannot write standard output: No space left on device"), std::string::npos)
      << arguments << "\n"
      << run.Err;
  }
}

// Issue 31, findings 3 and 6: damaged glTF animations (made from a shared walk with
// `assimp export`, then edited) are refused naming the channel, each alone and inside a folder
// build, which indexes the rest; a key at 20000 s meets the memory bound; a buffer that is a
// FIFO is refused before anything opens it.
TEST_F(MocapWritersAndScenesTest, DamagedSceneAnimationsAreRefusedNamingTheChannel)
{
  const std::string scenes = this->Folder + "/scenes";
  fs::create_directories(scenes);
  const std::string walk = this->Folder + "/walk.gltf";
  ASSERT_EQ(
    std::system(("assimp export " + Q(DataPath(Walk)) + " " + Q(walk) + " > /dev/null").c_str()),
    0);
  const std::pair<const char*, const char*> modes[] = {
    { "nan-value",
      "expected finite key values, found position key 4 (at '33.33320236206055') "
      "not finite in the channel of node 'Hips'" },
    { "inf-value", "expected finite key values, found position key 4" },
    { "nan-time",
      "expected finite key times, found position key 7 at 'nan' in the channel of "
      "node 'Hips'" },
    { "equal-time", "expected key times that increase, found position key 10 at" },
    { "late-key", "(raise with --max-expansion), found 2400011 frames" },
    { "fifo-buffer", "fifo-buffer.gltf: the file it names, " },
  };
  for (const auto& [mode, error] : modes)
  {
    const std::string damaged = scenes + "/" + mode + ".gltf";
    const std::string make = std::string("python3 ") + Q(MOCAP_SOURCE_DIR) +
      "/Testing/Apps/damage_gltf.py " + Q(walk) + " " + Q(damaged) + " " + mode;
    ASSERT_EQ(std::system(make.c_str()), 0) << make;
    if (std::string(mode) == "fifo-buffer")
    {
      ASSERT_EQ(::mkfifo((scenes + "/fifo-buffer.bin").c_str(), 0600), 0);
    }
    for (const std::string command : { "info", "features", "export" })
    {
      const auto run = test::RunScript("exec timeout 60 \"$MOCAP\" " + command + " " + Q(damaged));
      EXPECT_EQ(run.ExitCode, 1) << command << " " << mode << "\n" << run.Err;
      EXPECT_NE(run.Err.find(error), std::string::npos) << command << " " << mode << "\n"
                                                        << run.Err;
    }
    const auto query = test::RunScript(
      "exec timeout 60 \"$MOCAP\" query " + Q(this->Index) + " --example " + Q(damaged));
    EXPECT_NE(query.ExitCode, 0) << mode << "\n" << query.Err;
    EXPECT_NE(query.Err.find(error), std::string::npos) << mode << "\n" << query.Err;
  }
  fs::copy_file(this->Bvh, scenes + "/walk.bvh");
  const auto build = test::RunScript(
    "exec timeout 300 \"$MOCAP\" index -o " + Q(this->Folder + "/s.mocapidx") + " " + Q(scenes));
  EXPECT_EQ(build.ExitCode, 0) << build.Err;
  EXPECT_NE(build.Out.find("1 document (1 added, 6 skipped)"), std::string::npos)
    << build.Out << build.Err;
  EXPECT_NE(build.Err.find("fifo-buffer.bin: expected a regular file, found a FIFO (named pipe)"),
    std::string::npos)
    << build.Err;
}

// Issue 31, finding 5: an update never loses what it cannot see. A moved folder (or a mount gone)
// and more than half of the recordings gone at once are errors that change nothing unless
// --prune says so; a changed recording that cannot be read again is not counted as added (the
// report printed 18446744073709551615 added).
TEST_F(MocapWritersAndScenesTest, UpdatesNeverLoseWhatTheyCannotSee)
{
  const std::string library = this->Folder + "/library", moved = this->Folder + "/moved";
  fs::create_directories(library);
  for (const char* name : { "07_01", "07_02", "07_03" })
  {
    fs::copy_file(
      DataPath(std::string("cmu-bvh/07/") + name + ".bvh"), library + "/" + name + ".bvh");
  }
  const std::string index = this->Folder + "/lib.mocapidx";
  ASSERT_EQ(RunMocap("index -q -o " + Q(index) + " " + Q(library)).ExitCode, 0);
  const std::string built = FileBytes(index);

  fs::rename(library, moved);
  const auto gone = RunMocap("index -q --update " + Q(index));
  EXPECT_EQ(gone.ExitCode, 1) << gone.Err;
  EXPECT_NE(gone.Err.find("found their folder " + library +
              " missing (moved, or a mount "
              "gone?); nothing was changed: --prune drops them"),
    std::string::npos)
    << gone.Err;
  EXPECT_EQ(FileBytes(index), built);
  fs::rename(moved, library);

  fs::remove(library + "/07_01.bvh");
  fs::remove(library + "/07_02.bvh");
  const auto most = RunMocap("index -q --update " + Q(index));
  EXPECT_EQ(most.ExitCode, 1) << most.Err;
  EXPECT_NE(most.Err.find("found 2 of 3 gone"), std::string::npos) << most.Err;
  EXPECT_EQ(FileBytes(index), built);

  std::ofstream(library + "/07_03.bvh", std::ios::trunc) << "junk";
  const auto pruned = RunMocap("index -q --update " + Q(index) + " --prune");
  EXPECT_EQ(pruned.ExitCode, 0) << pruned.Err;
  EXPECT_NE(pruned.Out.find(": 0 documents (0 added, 1 changed and read again, 2 removed, 0 "
                            "unchanged, 1 skipped)"),
    std::string::npos)
    << pruned.Out;
}

// Issue 31, finding 5: a .gltf's animation lives in the .bin it names, so the stamp covers it. A
// changed .bin of the same size (a key edited) used to leave the index's old segments in place.
TEST_F(MocapWritersAndScenesTest, UpdatesSeeTheBuffersAGltfNames)
{
  const std::string library = this->Folder + "/scenes";
  fs::create_directories(library);
  const std::string walk = library + "/walk.gltf";
  ASSERT_EQ(
    std::system(("assimp export " + Q(DataPath(Walk)) + " " + Q(walk) + " > /dev/null").c_str()),
    0);
  ASSERT_TRUE(fs::exists(library + "/walk.bin"));
  const std::string index = this->Folder + "/scenes.mocapidx";
  ASSERT_EQ(RunMocap("index -q -o " + Q(index) + " " + Q(library)).ExitCode, 0);
  const auto unchanged = RunMocap("index --update " + Q(index));
  EXPECT_NE(unchanged.Out.find("(0 added, 0 changed and read again, 0 removed, 1 unchanged"),
    std::string::npos)
    << unchanged.Out << unchanged.Err;

  // The first key's bytes halved, the size and the .gltf kept.
  std::string bytes = FileBytes(library + "/walk.bin");
  for (std::size_t at = 0; at < 400; ++at)
  {
    bytes[at] = static_cast<char>(bytes[at] ^ 0x01);
  }
  const auto time = fs::last_write_time(walk);
  std::ofstream(library + "/walk.bin", std::ios::binary | std::ios::trunc) << bytes;
  fs::last_write_time(walk, time);
  const auto changed = RunMocap("index --update " + Q(index));
  EXPECT_EQ(changed.ExitCode, 0) << changed.Err;
  EXPECT_NE(changed.Out.find("(0 added, 1 changed and read again, 0 removed, 0 unchanged"),
    std::string::npos)
    << changed.Out << changed.Err;
}

// Issue 31, finding 9: a file name's control characters (an escape sequence, a carriage return
// that rewrites the line) are printed as \xNN in tables, CSV, JSON and messages, never raw.
TEST_F(MocapWritersAndScenesTest, ControlCharactersInNamesAreEscaped)
{
  const std::string named = this->Folder + "/a\x1b[2Jb\rc.bvh";
  fs::copy_file(this->Bvh, named);
  const std::string index = this->Folder + "/named.mocapidx";
  const std::string plain = "a\\x1b[2Jb\\x0dc.bvh", json = "a\\u001b[2Jb\\u000dc.bvh";
  const std::pair<std::string, std::string> runs[] = {
    { "info " + Q(named), plain },
    { "export " + Q(named) + " --frames 0", plain },
    { "index -o " + Q(index) + " " + Q(named), "" },
    { "query " + Q(index) + " --example " + Q(named) + ":0-100 --features A.footRightBack", plain },
    { "query " + Q(index) + " --example " + Q(named) +
        ":0-100 --features A.footRightBack --format json",
      json },
    { "info " + Q(named + "x"), plain + "x" },
  };
  for (const auto& [run, printed] : runs)
  {
    const auto result = RunMocap(run);
    const std::string both = result.Out + result.Err;
    EXPECT_EQ(both.find('\x1b'), std::string::npos) << run << "\n" << both;
    EXPECT_EQ(both.find('\r'), std::string::npos) << run << "\n" << both;
    EXPECT_NE(both.find(printed), std::string::npos) << run << "\n" << both;
  }
}

// Issue 31, finding 9: two characters in one scene were merged into one skeleton of both. The
// first is read and a warning names the others; --skeleton-index picks another; an index,
// whose documents do not record the character, refuses it.
TEST_F(MocapWritersAndScenesTest, ScenesOfSeveralCharactersReadOne)
{
  const std::string walk = this->Folder + "/walk.gltf", two = this->Folder + "/two.gltf";
  ASSERT_EQ(
    std::system(("assimp export " + Q(DataPath(Walk)) + " " + Q(walk) + " > /dev/null").c_str()),
    0);
  const std::string make = std::string("python3 ") + Q(MOCAP_SOURCE_DIR) +
    "/Testing/Apps/damage_gltf.py " + Q(walk) + " " + Q(two) + " two-characters";
  ASSERT_EQ(std::system(make.c_str()), 0) << make;
  const std::string holds = "the scene holds 2 skeletons (0 'Hips' (31 animated nodes), 1 'Hips2' "
                            "(31 animated nodes)); read ";
  const auto first = RunMocap("export " + Q(two) + " --frames 0");
  ASSERT_EQ(first.ExitCode, 0) << first.Err;
  EXPECT_NE(first.Err.find(two + ": " + holds + "0 'Hips' alone (a skeleton index picks another)"),
    std::string::npos)
    << first.Err;
  EXPECT_EQ(first.Out.find("Hips2"), std::string::npos) << "one character's joints only";
  EXPECT_NE(first.Out.find(",0,LeftUpLeg,"), std::string::npos);
  const auto second = RunMocap("export " + Q(two) + " --frames 0 --skeleton-index 1");
  ASSERT_EQ(second.ExitCode, 0) << second.Err;
  EXPECT_NE(second.Err.find(holds + "1 'Hips2' alone"), std::string::npos) << second.Err;
  EXPECT_NE(second.Out.find(",0,LeftUpLeg2,"), std::string::npos) << second.Out.substr(0, 300);
  EXPECT_EQ(second.Out.find(",0,LeftUpLeg,"), std::string::npos);
  const auto past = RunMocap("info " + Q(two) + " --skeleton-index 2");
  EXPECT_EQ(past.ExitCode, 1);
  EXPECT_NE(past.Err.find("expected a skeleton index from 0 to 1, found 2 for "
                          "a scene of 2 skeletons"),
    std::string::npos)
    << past.Err;
  const auto index = RunMocap(
    "index -o " + Q(this->Folder + "/two.mocapidx") + " " + Q(two) + " --skeleton-index 1");
  EXPECT_EQ(index.ExitCode, 2);
  EXPECT_NE(index.Err.find("--skeleton-index: expected 0 for an index"), std::string::npos)
    << index.Err;
}

} // namespace
} // namespace mocap
