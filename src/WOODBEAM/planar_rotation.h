/* -*- c++ -*- ----------------------------------------------------------
   WOODBEAM: the rotation of a node of the 2D lattice, an angle theta about z,
   and the unit quaternion of atom style bpm/sphere that stores it,
       q = (cos(theta/2), 0, 0, sin(theta/2)).
   Pure functions (no LAMMPS), used by fix gear and the C++ unit tests. fix gear
   integrates theta (continuous, not wrapped) and derives q from it at every update
   (by libm's cos and sin, or by the series below); q and -q are the same rotation, so theta
   is recovered from q only up to a multiple of 2 pi.
------------------------------------------------------------------------- */

#ifndef WOODBEAM_PLANAR_ROTATION_H
#define WOODBEAM_PLANAR_ROTATION_H

#include <cmath>
#include <cstring>

namespace WoodBeam {

// the quaternion of the rotation by theta about z
inline void quat_from_theta(double theta, double q[4])
{
  const double h = 0.5 * theta;
  q[0] = std::cos(h);
  q[1] = 0.0;
  q[2] = 0.0;
  q[3] = std::sin(h);
}

// the angle of a rotation about z from its quaternion, in (-2 pi, 2 pi]
// (= theta for theta in (-pi, pi])
inline double theta_from_quat(const double q[4])
{
  return 2.0 * std::atan2(q[3], q[0]);
}

/* ---- the quaternion of theta without a libm call (fix gear rotation series) ----
   h = theta/2 is reduced to r = h - n pi/2, |r| <= pi/4, with pi/2 in three 33-bit
   pieces (Cody-Waite: n * piece is exact for |n| < 2^20), and cos r, sin r are their
   Taylor polynomials to r^16 and r^17 (first omitted terms r^18/18! and r^19/19!:
   < 3e-18 relative at pi/4; shorter ones for small r); the quadrant n mod 4 swaps and signs them. The result is
   libm's to 1-2 ulp, and a function of theta alone, as libm's is: nothing accumulates
   from step to step, so q depends on the trajectory only through theta (a q turned by
   each increment carries its own accumulated round-off, e.g. q0 = 1 - 2^-53 where
   cos(theta/2) rounds to 1, which nearly straight beams amplify: test_stress np4 = np1
   failed with it). |h| <= pi/4 needs no reduction;
   |h| > SERIES_MAX_HALF_ANGLE or a non-finite theta take libm's path. */

constexpr double SERIES_MAX_HALF_ANGLE = 524288.0;    // 2^19: |n| < 2^19

// cos r and sin r for |r| <= pi/4, x = r^2: cos r = 1 - x/2 + x^2 C(x) (with the rounding
// error of 1 - x/2 added back, as fdlibm's __kernel_cos) and sin r = r + r x S(x), C and S
// in Estrin form (short dependency chains: their latency is the cost); for |r| <= 2^-5
// (the rotations of almost every node) to r^8 and r^7 (first omitted terms r^10/10!,
// r^9/9!: < 3e-18 relative there), else to r^16 and r^17
constexpr double SHORT_SERIES_MAX = 0.03125;

inline void cos_sin_poly_short(double x, double x2, double &C, double &S)
{
  C = (1.0 / 24 - x * (1.0 / 720)) + x2 * (1.0 / 40320);
  S = (-1.0 / 6 + x * (1.0 / 120)) + x2 * (-1.0 / 5040);
}

inline void cos_sin_poly_long(double x, double x2, double &C, double &S)
{
  const double x4 = x2 * x2;
  C = ((1.0 / 24 - x * (1.0 / 720)) + x2 * (1.0 / 40320 - x * (1.0 / 3628800))) +
      x4 * ((1.0 / 479001600 - x * (1.0 / 87178291200.0)) + x2 * (1.0 / 20922789888000.0));
  S = ((-1.0 / 6 + x * (1.0 / 120)) + x2 * (-1.0 / 5040 + x * (1.0 / 362880))) +
      x4 * ((-1.0 / 39916800 + x * (1.0 / 6227020800.0)) +
            x2 * (-1.0 / 1307674368000.0 + x * (1.0 / 355687428096000.0)));
}

inline void cos_sin_from_poly(double r, double x, double x2, double C, double S, double &c,
                              double &s)
{
  const double hx = 0.5 * x, w = 1.0 - hx;
  c = w + (((1.0 - w) - hx) + x2 * C);
  s = r + r * x * S;
}

inline void cos_sin_reduced(double r, double &c, double &s)
{
  const double x = r * r, x2 = x * x;
  double C, S;
  if (std::fabs(r) <= SHORT_SERIES_MAX) cos_sin_poly_short(x, x2, C, S);
  else
    cos_sin_poly_long(x, x2, C, S);
  cos_sin_from_poly(r, x, x2, C, S, c, s);
}

// Cody-Waite reduction of h = theta/2 (see above)
constexpr double TWO_OVER_PI = 0.63661977236758134308;
constexpr double ROUND_TO_INT = 6755399441055744.0;    // 1.5 * 2^52: adding it rounds to an integer
constexpr double PIO2_1 = 0x1.921fb544p+0, PIO2_2 = 0x1.0b4611a6p-34, PIO2_3 = 0x1.3198a2ep-69;
constexpr double PI_OVER_4 = 0.78539816339744830962;

inline double cody_waite(double h, double n)
{
  return ((h - n * PIO2_1) - n * PIO2_2) - n * PIO2_3;
}

// the quaternion of the rotation by theta about z, as quat_from_theta() to 1-2 ulp
// (inlined: it is called per atom-step; libm's path out of line)
#if defined(__GNUC__)
__attribute__((always_inline))
#endif
inline void quat_from_theta_series(double theta, double q[4])
{
  const double h = 0.5 * theta;
  q[1] = 0.0;
  q[2] = 0.0;
  if (std::fabs(h) <= PI_OVER_4) {    // |h| <= pi/4 (most nodes): no reduction
    cos_sin_reduced(h, q[0], q[3]);
    return;
  }
  if (!(std::fabs(h) <= SERIES_MAX_HALF_ANGLE)) {
    quat_from_theta(theta, q);
    return;
  }
  const double n = (h * TWO_OVER_PI + ROUND_TO_INT) - ROUND_TO_INT;
  const double r = cody_waite(h, n);
  double c, s;
  cos_sin_reduced(r, c, s);
  const int k = static_cast<int>(n) & 3;    // n mod 4, also for n < 0
  const double sa = (k & 1) ? c : s, ca = (k & 1) ? s : c;
  q[0] = ((k + 1) & 2) ? -ca : ca;
  q[3] = (k & 2) ? -sa : sa;
}

// The same without branches, for SIMD loops (fix gear's passes): both polynomials and
// the reduction for every theta, the results selected; the same bits as
// quat_from_theta_series() (q0 = c, q3 = s) where it returns true, i.e. for
// |theta/2| <= SERIES_MAX_HALF_ANGLE; elsewhere (also non-finite theta) c and s are
// meaningless and the caller takes quat_from_theta(). For |h| <= pi/4 n is 0 and the
// reduction returns h itself; the quadrant n mod 4 is read from the low bits of
// h 2/pi + 1.5 2^52 (= n mod 4 for |n| < 2^51, as (int) n & 3), which is defined for
// every input.
#if defined(__GNUC__)
__attribute__((always_inline))
#endif
inline bool cos_sin_half_branchless(double theta, double &c, double &s)
{
  const double h = 0.5 * theta, ah = std::fabs(h);
  const bool reduce = !(ah <= PI_OVER_4);
  const double t = h * TWO_OVER_PI + ROUND_TO_INT;
  const double n = reduce ? t - ROUND_TO_INT : 0.0;
  const double r = cody_waite(h, n);
  const double x = r * r, x2 = x * x;
  double Cs, Ss, Cl, Sl;
  cos_sin_poly_short(x, x2, Cs, Ss);
  cos_sin_poly_long(x, x2, Cl, Sl);
  const bool shrt = std::fabs(r) <= SHORT_SERIES_MAX;
  double cr, sr;
  cos_sin_from_poly(r, x, x2, shrt ? Cs : Cl, shrt ? Ss : Sl, cr, sr);
  unsigned long long bits;
  std::memcpy(&bits, &t, sizeof bits);
  const unsigned long long k = reduce ? (bits & 3) : 0;
  const double sa = (k & 1) ? cr : sr, ca = (k & 1) ? sr : cr;
  c = ((k + 1) & 2) ? -ca : ca;
  s = (k & 2) ? -sa : sa;
  return ah <= SERIES_MAX_HALF_ANGLE;
}

// q (or -q) is the quaternion of theta to 1e-12 (in the sum of the component differences)
inline bool quat_matches(double theta, const double q[4])
{
  const double h = 0.5 * theta;
  const double c = std::cos(h), sn = std::sin(h);
  const double d1 = std::fabs(q[0] - c) + std::fabs(q[3] - sn);
  const double d2 = std::fabs(q[0] + c) + std::fabs(q[3] + sn);
  return d1 <= 1e-12 || d2 <= 1e-12;
}

// the angle continuous with theta that has the rotation q: theta itself if q (or -q)
// is its quaternion to 1e-12, else the angle of q nearest to theta
inline double follow_quat(double theta, const double q[4])
{
  if (quat_matches(theta, q)) return theta;
  constexpr double TWO_PI = 2.0 * 3.14159265358979323846;
  return theta + std::remainder(theta_from_quat(q) - theta, TWO_PI);
}

}    // namespace WoodBeam

#endif
