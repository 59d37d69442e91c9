// SPDX-License-Identifier: BSD-3-Clause
// The temporal primitives on synthetic signals with known answers: the velocity estimator's
// window and alignment (Features.md, "How a feature is computed") and the hysteresis machine (the
// same page), at 30 and 120 fps.
#include "Features/Primitives.h"

#include <gtest/gtest.h>

#include <cmath>

namespace mocap
{
namespace
{
std::vector<Eigen::Vector3d> Sampled(int frames, double rate, double (*x)(double))
{
  std::vector<Eigen::Vector3d> trajectory;
  for (int t = 0; t < frames; ++t)
  {
    trajectory.emplace_back(x(t / rate), 0, 0);
  }
  return trajectory;
}
}

TEST(FeaturePrimitivesTest, WindowLengthsAreMillisecondsAtTheFrameRate)
{
  EXPECT_EQ(VelocityWindowFrames(100, 120), 12);
  EXPECT_EQ(VelocityWindowFrames(250, 120), 30);
  EXPECT_EQ(VelocityWindowFrames(100, 30), 3);
  EXPECT_EQ(VelocityWindowFrames(250, 30), 8);
  EXPECT_EQ(VelocityWindowFrames(0, 120), 1);
}

TEST(FeaturePrimitivesTest, VelocityIsANearCentralDifferenceAwayFromBorders)
{
  // At 120 Hz and 100 ms: (x(t+7) - x(t-5)) / 12 * fs, per the spec's worked alignment.
  const auto trajectory = Sampled(200, 120, [](double s) { return s * s * s; });
  const auto velocity = SmoothedVelocity(trajectory, 120, 100);
  for (int t = 5; t + 7 < 200; ++t)
  {
    const double expected = (trajectory[t + 7].x() - trajectory[t - 5].x()) / 12.0 * 120.0;
    ASSERT_NEAR(velocity[t].x(), expected, 1e-9) << t;
  }
}

TEST(FeaturePrimitivesTest, BordersReflectIncludingTheEdgeSample)
{
  // x = 0, 1, 3, 6, 10 (differences 1, 2, 3, 4, last duplicated: 4). Window 3 frames at 30 Hz
  // (100 ms): h = 2, frame t averages differences t-1 .. t+1, index -1 reflecting to 0.
  std::vector<Eigen::Vector3d> x;
  for (double v : { 0.0, 1.0, 3.0, 6.0, 10.0 })
  {
    x.emplace_back(v, 0, 0);
  }
  const auto velocity = SmoothedVelocity(x, 30, 100);
  const double expected[] = { (1 + 1 + 2) / 3.0, (1 + 2 + 3) / 3.0, (2 + 3 + 4) / 3.0,
    (3 + 4 + 4) / 3.0, (4 + 4 + 4) / 3.0 };
  for (int t = 0; t < 5; ++t)
  {
    EXPECT_NEAR(velocity[t].x(), expected[t] * 30, 1e-12) << t;
  }
}

// The feature loops smooth a point's three coordinates in one call, their sums interleaved:
// each coordinate's velocity is bit for bit what a call of its own gives, for recordings shorter
// than the window (reflected again and again), as long and longer, and a leftover fourth column.
TEST(FeaturePrimitivesTest, CoordinatesSmoothedTogetherAreSmoothedAsAlone)
{
  std::uint32_t state = 99;
  for (const long size : { 2L, 3L, 7L, 12L, 13L, 250L })
  {
    std::vector<std::vector<double>> columns(4, std::vector<double>(size));
    for (std::vector<double>& column : columns)
    {
      for (double& value : column)
      {
        state = state * 1664525u + 1013904223u;
        value = (state >> 8) / double(1 << 24) * 100.0 - 50.0;
      }
    }
    std::vector<std::vector<double>> together(4, std::vector<double>(size));
    const double* from[4] = { columns[0].data(), columns[1].data(), columns[2].data(),
      columns[3].data() };
    double* to[4] = { together[0].data(), together[1].data(), together[2].data(),
      together[3].data() };
    SmoothedVelocity(from, 4, size, 120.0, 100.0, to);
    for (int c = 0; c < 4; ++c)
    {
      std::vector<double> alone(size);
      double* out = alone.data();
      SmoothedVelocity(&from[c], 1, size, 120.0, 100.0, &out);
      EXPECT_EQ(together[c], alone) << "size " << size << ", coordinate " << c;
    }
  }
}

TEST(FeaturePrimitivesTest, SameSwitchTimesAt30And120Fps)
{
  // A sinusoid of speed: x(s) = sin(2 pi s) m, so |v| = 2 pi |cos(2 pi s)|. A "fast" feature on
  // above 4 and off at or below 3 per second switches at the same times at both rates, within
  // a frame of the coarser rate, because the window is in milliseconds.
  std::vector<double> onTimes[2];
  const double rates[] = { 30.0, 120.0 };
  for (int r = 0; r < 2; ++r)
  {
    const double rate = rates[r];
    const int frames = static_cast<int>(2 * rate);
    const auto x = Sampled(frames, rate, [](double s) { return std::sin(2 * M_PI * s); });
    const auto v = SmoothedVelocity(x, rate, 100);
    std::vector<std::uint8_t> strict(frames), lenient(frames), out;
    for (int t = 0; t < frames; ++t)
    {
      strict[t] = std::abs(v[t].x()) > 4.0;
      lenient[t] = !(std::abs(v[t].x()) <= 3.0);
    }
    ApplyHysteresis(strict, lenient, out);
    for (int t = 1; t < frames; ++t)
    {
      if (out[t] != out[t - 1])
      {
        onTimes[r].push_back(t / rate);
      }
    }
  }
  ASSERT_EQ(onTimes[0].size(), onTimes[1].size());
  ASSERT_GE(onTimes[0].size(), 6u);
  // Known switch times: on from frame 0 (|v| = 2 pi > 4), off where 2 pi |cos| falls to 3, on
  // again where it rises past 4 (the 100 ms window shrinks a 1 Hz amplitude by only 1.6 %).
  const double off = std::acos(3.0 / (2 * M_PI)) / (2 * M_PI);
  const double on = (M_PI - std::acos(4.0 / (2 * M_PI))) / (2 * M_PI);
  for (int r = 0; r < 2; ++r)
  {
    EXPECT_NEAR(onTimes[r][0], off, 1.0 / rates[r] + 0.005) << rates[r];
    EXPECT_NEAR(onTimes[r][1], on, 1.0 / rates[r] + 0.005) << rates[r];
  }
  for (std::size_t i = 0; i < onTimes[0].size(); ++i)
  {
    EXPECT_NEAR(onTimes[0][i], onTimes[1][i], 1.0 / 30.0 + 1e-9) << i;
  }
}

TEST(FeaturePrimitivesTest, HysteresisOnARampUpAndDown)
{
  // A ramp 0..10..0 over 21 frames; on when >= 7 (strict), stays on while >= 4 (lenient).
  std::vector<std::uint8_t> strict, lenient, out;
  for (int t = 0; t <= 20; ++t)
  {
    const int value = t <= 10 ? t : 20 - t;
    strict.push_back(value >= 7);
    lenient.push_back(value >= 4);
  }
  ApplyHysteresis(strict, lenient, out);
  for (int t = 0; t <= 20; ++t)
  {
    // Switches on at frame 7 on the way up, off at frame 17 (value 3) on the way down.
    EXPECT_EQ(out[t], t >= 7 && t <= 16) << t;
  }
  // A strict rise on the first frame counts; the initial state is off.
  ApplyHysteresis({ 1, 0, 0 }, { 1, 1, 0 }, out);
  EXPECT_EQ(out, (std::vector<std::uint8_t>{ 1, 1, 0 }));
  ApplyHysteresis({ 0, 0 }, { 1, 1 }, out);
  EXPECT_EQ(out, (std::vector<std::uint8_t>{ 0, 0 }));
}
}
