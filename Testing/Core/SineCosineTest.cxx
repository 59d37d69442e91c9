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
}
