// SPDX-License-Identifier: BSD-3-Clause
// The inline sine and cosine of forward kinematics against the C library's: within 1 ulp over
// angles from a fraction of a turn to the 8192 radians where it hands over to the library.
#include "Core/SineCosine.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>

namespace mocap
{
namespace
{
// Units in the last place between two doubles of one sign convention.
std::int64_t UlpsApart(double a, double b)
{
  std::int64_t x = 0, y = 0;
  std::memcpy(&x, &a, sizeof(x));
  std::memcpy(&y, &b, sizeof(y));
  x = x < 0 ? std::numeric_limits<std::int64_t>::min() - x : x;
  y = y < 0 ? std::numeric_limits<std::int64_t>::min() - y : y;
  return x > y ? x - y : y - x;
}
}

TEST(SineCosineTest, WithinOneUlpOfTheLibrary)
{
  std::mt19937_64 random(2026);
  for (const double range : { 0.8, 7.0, 100.0, 8191.0 })
  {
    std::uniform_real_distribution<double> angles(-range, range);
    std::int64_t worst = 0;
    for (int i = 0; i < 200000; ++i)
    {
      const double x = angles(random);
      double s = 0, c = 0;
      SineCosine(x, s, c);
      worst = std::max({ worst, UlpsApart(s, std::sin(x)), UlpsApart(c, std::cos(x)) });
    }
    EXPECT_LE(worst, 1) << "angles within " << range << " radians";
  }
  // Exact where it must be, and the library's beyond the reduced range.
  double s = 1, c = 0;
  SineCosine(0.0, s, c);
  EXPECT_EQ(s, 0.0);
  EXPECT_EQ(c, 1.0);
  SineCosine(1e6, s, c);
  EXPECT_EQ(s, std::sin(1e6));
  EXPECT_EQ(c, std::cos(1e6));
  SineCosine(std::nan(""), s, c);
  EXPECT_TRUE(std::isnan(s) && std::isnan(c));
}

// Forward kinematics takes the branch-free sweep over a block of angles: the same values as one
// call per angle in every quadrant, and the library's where an angle is out of range.
TEST(SineCosineTest, BlocksOfAnglesGiveTheValuesOfSingleCalls)
{
  std::mt19937_64 random(20261218);
  std::uniform_real_distribution<double> angles(-30.0, 30.0);
  for (int trial = 0; trial < 20000; ++trial)
  {
    double x[8], s[8], c[8];
    for (double& angle : x)
    {
      angle = angles(random);
    }
    if (trial % 100 == 0)
    {
      x[trial / 100 % 8] = trial % 200 ? 1e6 : std::nan("");
    }
    SineCosine(x, 8, s, c);
    for (int i = 0; i < 8; ++i)
    {
      double expectedSine = 0, expectedCosine = 0;
      SineCosine(x[i], expectedSine, expectedCosine);
      if (std::isnan(x[i]))
      {
        EXPECT_TRUE(std::isnan(s[i]) && std::isnan(c[i]));
        continue;
      }
      ASSERT_EQ(UlpsApart(s[i], expectedSine), 0) << x[i];
      ASSERT_EQ(UlpsApart(c[i], expectedCosine), 0) << x[i];
    }
  }
  // Quadrant boundaries: pi/2 multiples, where sine and cosine trade places and signs.
  for (int k = -8; k <= 8; ++k)
  {
    double x[8], s[8], c[8];
    for (int i = 0; i < 8; ++i)
    {
      x[i] = k * M_PI_2 + (i - 4) * 1e-3;
    }
    x[4] = k * M_PI_2;
    SineCosine(x, 8, s, c);
    for (int i = 0; i < 8; ++i)
    {
      if (i == 4)
      {
        // At the multiple itself one of the two is nearly zero: the two-part reduction keeps its
        // absolute error tiny, not its relative one.
        EXPECT_LE(std::abs(s[i] - std::sin(x[i])), 1e-24) << x[i];
        EXPECT_LE(std::abs(c[i] - std::cos(x[i])), 1e-24) << x[i];
        continue;
      }
      EXPECT_LE(UlpsApart(s[i], std::sin(x[i])), 1) << x[i];
      EXPECT_LE(UlpsApart(c[i], std::cos(x[i])), 1) << x[i];
    }
  }
}
}
