// SPDX-License-Identifier: BSD-3-Clause
// The findings of the adversarial pass (issue 12), one test each: no command destroys an input,
// loses documents, aborts, hangs, or accepts a meaningless value.
#include "RunMocap.h"

#include "TestData.h"

#include <gtest/gtest.h>

#include <sys/stat.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

namespace mocap
{
namespace
{
namespace fs = std::filesystem;
using test::DataPath;
using test::RunMocap;

const char* const Walk = "cmu-bvh/07/07_01.bvh";
const char* const Squat = "hdm05/squat1Reps/HDM_bd_squat1Reps_001_120.amc";

using test::FileBytes;

void Write(const std::string& path, const std::string& bytes)
{
  std::ofstream(path, std::ios::binary) << bytes;
}

std::string Q(const std::string& path)
{
  return "'" + path + "'";
}

// A folder holding copies of a BVH, an AMC and its ASF, as a user's library would.
class MocapHostileInputTest : public testing::Test
{
protected:
  void SetUp() override
  {
    this->Folder = test::MakeTemporaryFolder("hostile");
    this->Library = this->Folder + "/d";
    fs::create_directories(this->Library);
    fs::copy_file(DataPath(Walk), this->Library + "/a.bvh");
    fs::copy_file(DataPath(Squat), this->Library + "/HDM_bd_squat1Reps_001_120.amc");
    fs::copy_file(DataPath("hdm05/HDM_bd.asf"), this->Library + "/HDM_bd.asf");
    this->Bvh = this->Library + "/a.bvh";
    this->Amc = this->Library + "/HDM_bd_squat1Reps_001_120.amc";
    this->Asf = this->Library + "/HDM_bd.asf";
  }
  void TearDown() override { fs::remove_all(this->Folder); }

  // Runs a command that must be refused with exit 2 naming `option`, before writing anything.
  void ExpectRefused(const std::string& arguments, const std::string& option)
  {
    const std::string bvh = FileBytes(this->Bvh), amc = FileBytes(this->Amc),
                      asf = FileBytes(this->Asf);
    const auto run = RunMocap(arguments);
    EXPECT_EQ(run.ExitCode, 2) << arguments << "\n" << run.Err;
    // "<option>: expected ...", "<option>: <path>: expected ..." or Boost's "the argument
    // ('x') for option '<option>' is invalid".
    const bool named = run.Err.find(option + ": ") != std::string::npos ||
      run.Err.find("option '" + option + "' is invalid") != std::string::npos;
    EXPECT_TRUE(named) << arguments << "\n" << run.Err;
    EXPECT_EQ(FileBytes(this->Bvh), bvh) << arguments;
    EXPECT_EQ(FileBytes(this->Amc), amc) << arguments;
    EXPECT_EQ(FileBytes(this->Asf), asf) << arguments;
  }

  std::string Folder, Library, Bvh, Amc, Asf;
};

// Finding 1, one case per command that writes: it refuses to write over any of its inputs,
// whatever the spelling, before any work (the inputs stay byte for byte). In the templates,
// {bvh}, {amc}, {asf}, {library}, {index}, {labels} and {folder} name the fixture's files.
struct OutputSafetyCase
{
  const char* Command;
  std::vector<std::pair<std::string, std::string>> Runs; // arguments, the option refused
};

void PrintTo(const OutputSafetyCase& row, std::ostream* out)
{
  *out << row.Command;
}

class OutputSafetyTest
  : public MocapHostileInputTest
  , public testing::WithParamInterface<OutputSafetyCase>
{
protected:
  void SetUp() override
  {
    MocapHostileInputTest::SetUp();
    this->Index = this->Folder + "/db.mocapidx";
    ASSERT_EQ(RunMocap("index -q -o " + Q(this->Index) + " " + Q(this->Bvh)).ExitCode, 0);
    this->Labels = this->Folder + "/labels.tsv";
    Write(this->Labels, "file\tlabel\na.bvh\twalk\n");
    fs::create_symlink(this->Bvh, this->Folder + "/alias.bvh");
    fs::create_symlink(this->Bvh, this->Folder + "/alias.csv");
    fs::create_symlink(this->Index, this->Folder + "/db-link");
    ASSERT_EQ(::mkfifo((this->Folder + "/pipe.out").c_str(), 0600), 0);
  }
  std::string Expand(std::string text) const
  {
    const std::pair<const char*, std::string> names[] = { { "{bvh}", Q(this->Bvh) },
      { "{amc}", Q(this->Amc) }, { "{asf}", Q(this->Asf) }, { "{library}", Q(this->Library) },
      { "{index}", Q(this->Index) }, { "{labels}", Q(this->Labels) },
      { "{folder}", this->Folder } };
    for (const auto& [name, value] : names)
    {
      for (std::size_t at = text.find(name); at != std::string::npos; at = text.find(name))
      {
        text.replace(at, std::strlen(name), value);
      }
    }
    return text;
  }
  std::string Index, Labels;
};

TEST_P(OutputSafetyTest, RefusesToWriteOverItsInputs)
{
  const std::string indexBytes = FileBytes(this->Index);
  for (const auto& [arguments, option] : GetParam().Runs)
  {
    ExpectRefused(GetParam().Command + std::string(" ") + this->Expand(arguments), option);
  }
  EXPECT_EQ(FileBytes(this->Index), indexBytes);
}

INSTANTIATE_TEST_SUITE_P(Commands, OutputSafetyTest,
  testing::Values(OutputSafetyCase{ "index",
                    { { "-q -o {bvh} {library}", "-o" }, { "-o {asf} {library}", "-o" },
                      { "-o {folder}/pipe.out {library}", "-o" } } },
    OutputSafetyCase{ "export",
      { { "{amc} -o {amc}", "-o" }, { "{amc} -o {asf}", "-o" }, { "{bvh} -o {library}", "-o" },
        { "{folder}/alias.bvh -o {folder}/alias.csv", "-o" } } },
    OutputSafetyCase{ "features",
      { { "{bvh} --csv {library}/../d/a.bvh", "--csv" },
        { "{folder}/alias.bvh --csv {folder}/alias.csv", "--csv" },
        { "{bvh} --csv {folder}/pipe.out", "--csv" } } },
    OutputSafetyCase{
      "segment", { { "{bvh} --csv {bvh}", "--csv" }, { "{amc} --csv {asf}", "--csv" } } },
    OutputSafetyCase{ "plot", { { "{bvh} -o {bvh}", "-o" }, { "{amc} -o {asf}", "-o" } } },
    OutputSafetyCase{ "render",
      { { "{amc} -o {asf}", "-o" }, { "{folder}/alias.bvh -o {folder}/alias.csv", "-o" } } },
    OutputSafetyCase{ "gallery",
      { { "{index} --example {bvh} -o {index}", "-o" },
        { "{folder}/db-link --example {bvh} -o {index}", "-o" },
        { "{index} --example {bvh} -o {bvh}", "-o" } } },
    OutputSafetyCase{ "eval",
      { { "{folder}/db-link --labels {labels} -o {labels}", "-o" },
        { "{folder}/db-link --labels {labels} --plot {index}", "--plot" },
        { "{index} --labels {labels} -o {folder}/r.csv --plot {folder}/./r.csv", "--plot" } } }),
  [](const testing::TestParamInfo<OutputSafetyCase>& info) { return info.param.Command; });

// Finding 1, last part: -o through a symbolic link writes the link's target and keeps the link.
TEST_F(MocapHostileInputTest, WritingThroughALinkUpdatesItsTarget)
{
  const std::string target = this->Folder + "/real.csv";
  const std::string link = this->Folder + "/link.csv";
  Write(target, "old\n");
  fs::create_symlink(target, link);
  const auto run = RunMocap("export " + Q(this->Bvh) + " --frames 0 -o " + Q(link));
  ASSERT_EQ(run.ExitCode, 0) << run.Err;
  EXPECT_TRUE(fs::is_symlink(link));
  EXPECT_EQ(FileBytes(target).rfind("file,frame,joint,x,y,z\n", 0), 0u) << FileBytes(target);
}

// Finding 2: two appends at once keep both runs' documents; spellings of one folder index it
// once; stored paths are absolute; temporaries of killed writers are removed.
TEST_F(MocapHostileInputTest, ConcurrentAppendsKeepEveryDocument)
{
  const std::string index = this->Folder + "/db.mocapidx";
  ASSERT_EQ(
    RunMocap("index -q -o " + Q(index) + " " + Q(DataPath("hdm05/squat1Reps"))).ExitCode, 0);
  Write(index + ".tmp-999999-0", "a dead writer's leftover");
  Write(index + ".tmp-notes.txt", "a user's file that only looks alike");
  test::RunResult first, second;
  std::thread one(
    [&] {
      first = RunMocap("index -q --append -o " + Q(index) + " " + Q(DataPath("hdm05/grabHighR")));
    });
  std::thread two(
    [&]
    {
      second =
        RunMocap("index -q --append -o " + Q(index) + " " + Q(DataPath("hdm05/kickLFront1Reps")));
    });
  one.join();
  two.join();
  ASSERT_EQ(first.ExitCode, 0) << first.Err;
  ASSERT_EQ(second.ExitCode, 0) << second.Err;
  const auto count = [](const std::string& folder)
  {
    int files = 0;
    for (const auto& entry : fs::directory_iterator(folder))
    {
      files += entry.path().extension() == ".amc";
    }
    return files;
  };
  const int expected = count(DataPath("hdm05/squat1Reps")) + count(DataPath("hdm05/grabHighR")) +
    count(DataPath("hdm05/kickLFront1Reps"));
  const auto query = "query " + Q(index) + " --example " + Q(DataPath(Squat)) +
    " --features A.kneeLeftAngle --format json --top 1";
  const auto documents = RunMocap(query);
  ASSERT_EQ(documents.ExitCode, 0) << documents.Err;
  EXPECT_NE(documents.Out.find("\"documents\": " + std::to_string(expected)), std::string::npos)
    << documents.Out;
  EXPECT_FALSE(fs::exists(index + ".tmp-999999-0")) << "stale temporary removed";
  EXPECT_TRUE(fs::exists(index + ".tmp-notes.txt")) << "a file of the user's is kept";

  // The same folder spelled three ways adds nothing; paths are stored absolute, so the index
  // answers from another working directory.
  const std::string relative =
    fs::relative(DataPath("hdm05/grabHighR"), fs::current_path()).string();
  const auto again = RunMocap("index --append -o " + Q(index) + " " + Q(relative) + " " +
    Q("./" + relative) + " " + Q(DataPath("hdm05/grabHighR")));
  ASSERT_EQ(again.ExitCode, 0) << again.Err;
  EXPECT_NE(again.Out.find(std::to_string(expected) + " documents (0 added"), std::string::npos)
    << again.Out;
  const auto elsewhere = RunMocap("query " + Q(index) + " --example " + Q(DataPath(Squat)) +
    " --features A.kneeLeftAngle --format csv --top 1");
  ASSERT_EQ(elsewhere.ExitCode, 0) << elsewhere.Err;
  EXPECT_NE(
    elsewhere.Out.find("," + fs::canonical(DataPath(Squat)).string() + ","), std::string::npos)
    << elsewhere.Out;
}

// Findings 3 and 4: absurd frame rates, huge images, deep hierarchies and FIFOs end in an
// error naming the file or option, never an abort, a crash or a hang.
TEST_F(MocapHostileInputTest, HostileSizesEndInErrorsNotAbortsOrHangs)
{
  std::string text = FileBytes(this->Bvh);
  const std::size_t at = text.find("Frame Time:");
  const std::string fast = this->Folder + "/fast.bvh";
  Write(fast, text.substr(0, at) + "Frame Time: 1e-300\n" + text.substr(text.find('\n', at) + 1));
  for (const char* command : { "index -q -o db.mocapidx", "features", "info" })
  {
    const auto run = RunMocap(std::string(command) + " " + Q(fast));
    EXPECT_EQ(run.ExitCode, 1) << command << run.Err;
    EXPECT_NE(run.Err.find("fast.bvh:187: expected a frame time giving 1 to 10000 frames per "
                           "second (raise the upper bound with --max-rate), found '1e-300' s"),
      std::string::npos)
      << run.Err;
  }
  // The 18 KB BVH at 10^7 Hz that ran for over ten minutes: refused as it is read.
  const std::string head = text.substr(0, 18000);
  const std::size_t time = head.find("Frame Time:");
  Write(this->Folder + "/dense.bvh",
    head.substr(0, time) + "Frame Time: 1e-7\n" + head.substr(head.find('\n', time) + 1));
  const auto dense = RunMocap("features " + Q(this->Folder + "/dense.bvh"));
  EXPECT_EQ(dense.ExitCode, 1);
  EXPECT_NE(dense.Err.find("found '1e-07' s ('1e+07' Hz)"), std::string::npos) << dense.Err;
  ExpectRefused("features " + Q(this->Bvh) + " -r 1e300", "--frame-rate");
  ExpectRefused("features " + Q(this->Bvh) + " -r -5", "--frame-rate");
  ExpectRefused("features " + Q(this->Bvh) + " -r nan", "--frame-rate");
  ExpectRefused("info " + Q(this->Bvh) + " --max-rate inf", "--max-rate");
  std::string groups = "A.lower";
  for (int g = 0; g < 64; ++g)
  {
    groups += ";A.upper";
  }
  ExpectRefused("index -q -o " + Q(this->Folder + "/many.mocapidx") + " --groups '" + groups +
      "' " + Q(this->Bvh),
    "--groups");
  // A frame range is checked against the recording before it is expanded.
  ExpectRefused("export " + Q(this->Bvh) + " --frames 0-2000000000", "--frames");
  ExpectRefused("info " + Q(this->Bvh) + " --max-frames -5", "--max-frames");
  ExpectRefused("info " + Q(this->Bvh) + " --max-file-mib -1", "--max-file-mib");
  const std::string index = this->Folder + "/db.mocapidx";
  ASSERT_EQ(RunMocap("index -q -o " + Q(index) + " " + Q(this->Bvh)).ExitCode, 0);
  const std::string gallery =
    "gallery " + Q(index) + " --example " + Q(this->Bvh) + " -o " + Q(this->Folder + "/g.png");
  ExpectRefused(gallery + " --tile-width 2147483647", "--tile-width");
  ExpectRefused(gallery + " --tile-width 4096 --tile-height 4096", "--tile-height and --top");
  ExpectRefused("eval " + Q(index) + " --label-pattern 'HDM_<subject>_<label>_<take>_<rate>' " +
      "--method dtw --dtw-threshold inf",
    "--dtw-threshold");

  // 20,000 nested joints with raised limits: parsed without recursion, no stack overflow.
  std::string deep = "HIERARCHY\nROOT j0\n{\nOFFSET 0 0 0\nCHANNELS 3 Xposition Yposition "
                     "Zposition\n";
  for (int j = 1; j < 20000; ++j)
  {
    deep += "JOINT j" + std::to_string(j) + "\n{\nOFFSET 0 1 0\n";
  }
  deep += "End Site\n{\nOFFSET 0 1 0\n}\n";
  for (int j = 0; j < 20000; ++j)
  {
    deep += "}\n";
  }
  deep += "MOTION\nFrames: 1\nFrame Time: 0.01\n0 0 0\n";
  Write(this->Folder + "/deep.bvh", deep);
  const auto nested =
    RunMocap("info " + Q(this->Folder + "/deep.bvh") + " --max-depth 30000 --max-joints 30000");
  EXPECT_EQ(nested.ExitCode, 0) << nested.Err;
  EXPECT_NE(nested.Out.find("BVH, 20001 joints (1 end sites)"), std::string::npos) << nested.Out;

  // A FIFO as a recording or an index is refused by name at once, not waited on.
  const std::string pipe = this->Folder + "/pipe.bvh";
  ASSERT_EQ(::mkfifo(pipe.c_str(), 0600), 0);
  const auto fifo = RunMocap("features " + Q(pipe));
  EXPECT_EQ(fifo.ExitCode, 1);
  EXPECT_NE(fifo.Err.find("pipe.bvh: expected a regular file, found a FIFO (named pipe)"),
    std::string::npos)
    << fifo.Err;
  const auto fifoIndex = RunMocap("query " + Q(pipe) + " --example " + Q(this->Bvh));
  EXPECT_NE(fifoIndex.Err.find("expected a regular file, found a FIFO"), std::string::npos)
    << fifoIndex.Err;
}

// Finding 5: CR-only files read; CSV fields are quoted; meaningless values are refused naming
// their option; a missing example is reported as missing.
TEST_F(MocapHostileInputTest, WrongOrSilentCasesAreRightOrRefused)
{
  std::string text = FileBytes(this->Bvh);
  for (char& c : text)
  {
    c = c == '\n' ? '\r' : c;
  }
  const std::string crOnly = this->Folder + "/cr,\"only\".bvh";
  Write(crOnly, text);
  const auto info = RunMocap("info " + Q(crOnly));
  ASSERT_EQ(info.ExitCode, 0) << info.Err;
  EXPECT_NE(info.Out.find("frames    317 at 120.00 Hz"), std::string::npos) << info.Out;
  const auto csv = RunMocap("export " + Q(crOnly) + " --frames 0");
  ASSERT_EQ(csv.ExitCode, 0) << csv.Err;
  const std::string quoted = "\"" + crOnly.substr(0, crOnly.find('"')) + "\"\"only\"\".bvh\",0,";
  EXPECT_NE(csv.Out.find("\n" + quoted), std::string::npos) << csv.Out.substr(0, 300);

  const std::string index = this->Folder + "/db.mocapidx";
  ASSERT_EQ(RunMocap("index -q -o " + Q(index) + " " + Q(this->Bvh)).ExitCode, 0);
  const std::string query = "query " + Q(index) + " --example ";
  ExpectRefused(query + Q(this->Bvh + ":0--1"), "--example");
  ExpectRefused(query + Q(this->Bvh + ":50-10"), "--example");
  ExpectRefused(query + Q(this->Bvh) + " --features ''", "--features");
  ExpectRefused(query + Q(this->Bvh) + " --mismatches -1", "--mismatches");
  ExpectRefused(query + Q(this->Bvh) + " --top -1", "--top");
  ExpectRefused(query + Q(this->Bvh) + " --top many", "--top");
  const auto mismatches =
    RunMocap(query + Q(this->Bvh + ":0-20") + " --features A.footRightLift --mismatches 100");
  EXPECT_EQ(mismatches.ExitCode, 1);
  EXPECT_NE(
    mismatches.Err.find("expected 0 to 0 mismatches for this example of"), std::string::npos)
    << mismatches.Err;
  const auto fixed =
    RunMocap(query + Q(this->Bvh + ":0-20") + " --features A.footRightLift --fixed-positions 5");
  EXPECT_EQ(fixed.ExitCode, 1);
  EXPECT_NE(fixed.Err.find("expected fixed positions from -1 to 0 for this example of 1 segment, "
                           "found 5"),
    std::string::npos)
    << fixed.Err;
  const auto galleryMismatches =
    RunMocap("gallery " + Q(index) + " --example " + Q(this->Bvh + ":0-20") +
      " --features A.footRightLift --mismatches 100 -o " + Q(this->Folder + "/g.png"));
  EXPECT_EQ(galleryMismatches.ExitCode, 1);
  EXPECT_NE(
    galleryMismatches.Err.find("expected 0 to 0 mismatches for this example of"), std::string::npos)
    << galleryMismatches.Err;
  EXPECT_FALSE(fs::exists(this->Folder + "/g.png"));
  const auto missing = RunMocap(query + Q(this->Library + "/HDM_bd_nothing_001_120.amc"));
  EXPECT_EQ(missing.ExitCode, 1);
  EXPECT_NE(
    missing.Err.find("HDM_bd_nothing_001_120.amc: cannot open: no such file"), std::string::npos)
    << missing.Err;
}
}
}
