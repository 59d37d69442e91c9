// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file TwoClassIndex.h
 * @brief The fixture of the command tests that query a small real index: the HDM05 squats and
 * left front kicks (HDM_bd, HDM_dg, ...), indexed once per suite by `mocap index` as a user runs
 * it, with two of its recordings and a PNG's size at hand.
 */
#ifndef mocap_test_TwoClassIndex_h
#define mocap_test_TwoClassIndex_h

#include "RunMocap.h"
#include "TestData.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <string>
#include <unistd.h>
#include <utility>

namespace mocap
{
namespace test
{
class TwoClassIndexTest : public ::testing::Test
{
protected:
  static void SetUpTestSuite()
  {
    Index = "/tmp/mocap-query-test-" + std::to_string(::getpid()) + ".mocapidx";
    const auto run = RunMocap("index -q -o " + Index + " '" + DataPath("hdm05/squat1Reps") + "' '" +
      DataPath("hdm05/kickLFront1Reps") + "'");
    ASSERT_EQ(run.ExitCode, 0) << run.Err;
    Output = run.Out;
  }
  static void TearDownTestSuite() { std::remove(Index.c_str()); }
  inline static std::string Index;
  inline static std::string Output; ///< what `mocap index` printed
};

inline const std::string Squat = "hdm05/squat1Reps/HDM_bd_squat1Reps_001_120.amc";
inline const std::string Kick = "hdm05/kickLFront1Reps/HDM_bd_kickLFront1Reps_001_120.amc";

/// Width and height from a PNG's IHDR chunk; 0, 0 for a file that is not there.
inline std::pair<unsigned, unsigned> PngSize(const std::string& path)
{
  unsigned char header[24] = {};
  std::ifstream(path, std::ios::binary).read(reinterpret_cast<char*>(header), sizeof(header));
  const auto big = [&](int at)
  { return (header[at] << 24) | (header[at + 1] << 16) | (header[at + 2] << 8) | header[at + 3]; };
  return { static_cast<unsigned>(big(16)), static_cast<unsigned>(big(20)) };
}
} // namespace test
} // namespace mocap

#endif
