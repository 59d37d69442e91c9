// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file SineCosine.h
 * @brief Sine and cosine of one angle together, inline, for the frame loop of forward
 * kinematics: the angle reduced by pi/2 in two parts (Cody and Waite) and fdlibm's kernel
 * polynomials on [-pi/4, pi/4]; within 1 ulp of the C library for |x| < 8192 (SineCosineTest),
 * which it calls beyond (angles of motion capture files are within a few turns). A call to the
 * library's sincos was 12 % of reading the shared BVH files.
 */
#ifndef mocap_SineCosine_h
#define mocap_SineCosine_h

#include <cmath>

namespace mocap
{

inline void SineCosine(double x, double& sine, double& cosine)
{
  if (!(std::abs(x) < 8192.0)) // where the two-part reduction keeps 1 ulp; NaN goes there too
  {
    sine = std::sin(x);
    cosine = std::cos(x);
    return;
  }
  // x = n pi/2 + r, |r| <= pi/4 (a little more where rounding puts n).
  constexpr double TwoOverPi = 6.36619772367581382433e-01;
  constexpr double PiOver2High = 1.57079632673412561417e+00; // 33 bits of pi/2
  constexpr double PiOver2Low = 6.07710050650619224932e-11;  // pi/2 - PiOver2High
  const double n = std::nearbyint(x * TwoOverPi);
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
  switch (static_cast<long long>(n) & 3)
  {
    case 0:
      sine = s;
      cosine = c;
      break;
    case 1:
      sine = c;
      cosine = -s;
      break;
    case 2:
      sine = -s;
      cosine = -c;
      break;
    default:
      sine = -c;
      cosine = s;
      break;
  }
}

} // namespace mocap

#endif
