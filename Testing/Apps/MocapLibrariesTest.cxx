// SPDX-License-Identifier: BSD-3-Clause
// What `mocap` loads: the modes that only compute map no VTK, OpenGL, X11, FFmpeg or MPI library
// (they start in milliseconds), and the modes that draw still draw, handed to `mocap-draw`. The
// dynamic loader says what each process loads (LD_DEBUG=files), dlopen'd libraries included.
#include "TwoClassIndex.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <regex>
#include <string>
#include <unistd.h>
#include <vector>

namespace mocap::test
{
class MocapLibrariesTest : public TwoClassIndexTest
{
};

namespace
{
// The libraries a run of `mocap arguments` loaded, one per line, from the loader's own report.
std::string LoadedLibraries(const std::string& arguments, RunResult& run)
{
  run = RunScript("LD_DEBUG=files \"$MOCAP\" " + arguments);
  std::string loaded;
  const std::regex file(R"(file=(\S+) \[)");
  for (auto it = std::sregex_iterator(run.Err.begin(), run.Err.end(), file);
       it != std::sregex_iterator(); ++it)
  {
    loaded += (*it)[1].str() + "\n";
  }
  return loaded;
}

const std::regex Drawing(
  R"((^|/)lib(vtk|GL|EGL|X11|xcb|av(codec|format|util)|sw(scale|resample)|mpi|open-pal|ogg|theora)[^/\n]*)",
  std::regex::multiline);
}

TEST_F(MocapLibrariesTest, WhatOnlyComputesLoadsNoDrawingLibrary)
{
  const std::string scratch = "/tmp/mocap-libraries-" + std::to_string(::getpid());
  std::filesystem::create_directories(scratch);
  const std::string squat = "'" + DataPath(Squat) + "'";
  const std::vector<std::string> modes = {
    "--version",
    "info " + squat,
    "features " + squat + " --group A.lower --csv " + scratch + "/f.csv",
    "segment " + squat + " --group A.lower",
    "export " + squat + " -o " + scratch + "/e.csv",
    "index -q -o " + scratch + "/i.mocapidx " + squat,
    "query " + Index + " --example " + squat,
    "eval -q " + Index + " --label-pattern 'HDM_<subject>_<label>_<take>_<rate>'",
    "template learn " + squat + " -o " + scratch + "/t.mocaptpl",
    "template show " + scratch + "/t.mocaptpl",
    "query --help",
  };
  for (const std::string& mode : modes)
  {
    RunResult run;
    const std::string loaded = LoadedLibraries(mode, run);
    EXPECT_EQ(run.ExitCode, 0) << "mocap " << mode << "\n"
                               << run.Err.substr(
                                    run.Err.size() - std::min<std::size_t>(run.Err.size(), 2000));
    EXPECT_NE(loaded.find("libMocapCore"), std::string::npos) << "mocap " << mode << " loaded:\n"
                                                              << loaded;
    std::smatch found;
    EXPECT_FALSE(std::regex_search(loaded, found, Drawing))
      << "mocap " << mode << " loaded " << found.str() << " (of:\n"
      << loaded << ")";
  }
  std::filesystem::remove_all(scratch);
}

TEST_F(MocapLibrariesTest, WhatDrawsStillDrawsThroughMocapDraw)
{
  const std::string scratch = "/tmp/mocap-libraries-draw-" + std::to_string(::getpid());
  std::filesystem::create_directories(scratch);
  const std::string squat = "'" + DataPath(Squat) + "'";
  for (const std::string& mode :
    { "gallery " + Index + " --example " + squat + " --top 2 -q -o " + scratch + "/g.png",
      "plot " + squat + " --features A.kneeLeftAngle -o " + scratch + "/p.png",
      "eval -q " + Index + " --label-pattern 'HDM_<subject>_<label>_<take>_<rate>' --plo " +
        scratch + "/e.png" }) // --plo: as the parser takes --plot
  {
    RunResult run;
    const std::string loaded = LoadedLibraries(mode, run);
    EXPECT_EQ(run.ExitCode, 0) << "mocap " << mode << "\n"
                               << run.Err.substr(
                                    run.Err.size() - std::min<std::size_t>(run.Err.size(), 2000));
    EXPECT_TRUE(std::regex_search(loaded, Drawing)) << "mocap " << mode << " drew without VTK?";
    // mocap runs first, then the program it hands the command line to.
    std::size_t programs = 0;
    for (std::size_t at = run.Err.find("initialize program:"); at != std::string::npos;
         at = run.Err.find("initialize program:", at + 1))
    {
      ++programs;
    }
    EXPECT_EQ(programs, 2u) << "mocap " << mode << " was handed to mocap-draw";
  }
  for (const char* image : { "g.png", "p.png", "e.png" })
  {
    EXPECT_GT(PngSize(scratch + "/" + image).first, 100u) << image;
  }
  std::filesystem::remove_all(scratch);
}

} // namespace mocap::test
