// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file SineCosine.h
 * @brief Sine and cosine of one angle together, inline, for the frame loop of forward
 * kinematics: the angle reduced by pi/2 in two parts (Cody and Waite) and fdlibm's kernel
 * polynomials on [-pi/4, pi/4]; within 1 ulp of the C library for |x| < 8192 (SineCosineTest),
 * which it calls beyond (angles of motion capture files are within a few turns), except right at
 * multiples of pi/2, where the nearly vanishing one is within 1e-24 of the library's. A call to
 * the library's sincos was 12 % of reading the shared BVH files.
 */
#ifndef mocap_SineCosine_h
#define mocap_SineCosine_h

#include <cmath>
#include <cstddef>
#include <cstdint>

namespace mocap
{

/// Sine and cosine of |x| < 8192, without a branch, so a loop over angles vectorizes: the
/// quadrant comes from the rounding itself (adding 1.5 * 2^52 rounds to an integer, to even as
/// nearbyint does, and leaves it in the low bits) and picks and signs the results by bit masks.
inline void SineCosineInRange(double x, double& sine, double& cosine)
{
  // x = n pi/2 + r, |r| <= pi/4 (a little more where rounding puts n).
  constexpr double TwoOverPi = 6.36619772367581382433e-01;
  constexpr double PiOver2High = 1.57079632673412561417e+00; // 33 bits of pi/2
  constexpr double PiOver2Low = 6.07710050650619224932e-11;  // pi/2 - PiOver2High
  constexpr double RoundingShift = 6755399441055744.0;       // 1.5 * 2^52
  const double shifted = x * TwoOverPi + RoundingShift;
  const double n = shifted - RoundingShift;
  const double r = (x - n * PiOver2High) - n * PiOver2Low;
  const double z = r * r;
  // fdlibm __kernel_sin and __kernel_cos (Sun Microsystems, 1993), without the tail terms.
  const double s = r +
    r * z *
      (-1.66666666666666324348e-01 +
        z *
          (8.33333333332248946124e-03 +
            z *
              (-1.98412698298579493134e-04 +
                z *
                  (2.75573137070700676789e-06 +
                    z * (-2.50507602534068634195e-08 + z * 1.58969099521155010221e-10)))));
  const double half = 0.5 * z;
  const double w = 1.0 - half;
  const double c = w +
    (((1.0 - w) - half) +
      z * z *
        (4.16666666666666019037e-02 +
          z *
            (-1.38888888888741095749e-03 +
              z *
                (2.48015872894767294178e-05 +
                  z *
                    (-2.75573143513906633035e-07 +
                      z * (2.08757232129817482790e-09 + z * -1.13596475577881948265e-11))))));
  // Quadrant n mod 4: odd ones swap sine and cosine; 2 and 3 negate the sine, 1 and 2 the cosine.
  const std::uint64_t quadrant = __builtin_bit_cast(std::uint64_t, shifted);
  const std::uint64_t sineBits = __builtin_bit_cast(std::uint64_t, s);
  const std::uint64_t cosineBits = __builtin_bit_cast(std::uint64_t, c);
  const std::uint64_t swap = std::uint64_t(0) - (quadrant & 1);
  sine =
    __builtin_bit_cast(double, ((sineBits & ~swap) | (cosineBits & swap)) ^ ((quadrant & 2) << 62));
  cosine = __builtin_bit_cast(
    double, ((cosineBits & ~swap) | (sineBits & swap)) ^ (((quadrant + 1) & 2) << 62));
}

inline void SineCosine(double x, double& sine, double& cosine)
{
  if (!(std::abs(x) < 8192.0)) // where the two-part reduction keeps 1 ulp; NaN goes there too
  {
    sine = std::sin(x);
    cosine = std::cos(x);
    return;
  }
  SineCosineInRange(x, sine, cosine);
}

/// SineCosine of `count` angles, the in-range ones in one vectorized sweep.
inline void SineCosine(
  const double* __restrict x, std::size_t count, double* __restrict sine, double* __restrict cosine)
{
  for (std::size_t i = 0; i < count; ++i)
  {
    SineCosineInRange(x[i], sine[i], cosine[i]);
  }
  int outside = 0;
  for (std::size_t i = 0; i < count; ++i)
  {
    outside += std::abs(x[i]) < 8192.0 ? 0 : 1;
  }
  for (std::size_t i = 0; i < count && outside > 0; ++i)
  {
    SineCosine(x[i], sine[i], cosine[i]);
  }
}

} // namespace mocap

#endif
