/* -*- c++ -*- ----------------------------------------------------------
   WOODBEAM: the rotation of a node of the 2D lattice, an angle theta about z,
   and the unit quaternion of atom style bpm/sphere that stores it,
       q = (cos(theta/2), 0, 0, sin(theta/2)).
   Pure functions (no LAMMPS), used by fix gear and the C++ unit tests. fix gear
   integrates theta (continuous, not wrapped) and keeps q following it (turned by the
   increments of theta, or derived from it); q and -q are the same rotation, so theta
   is recovered from q only up to a multiple of 2 pi.
------------------------------------------------------------------------- */

#ifndef WOODBEAM_PLANAR_ROTATION_H
#define WOODBEAM_PLANAR_ROTATION_H

#include <cmath>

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

/* ---- the quaternion advanced by the small rotation of one step, no libm call ----
   fix gear turns q by the increment d of theta of each predictor and corrector:
   q <- q (cos d/2, 0, 0, sin d/2). For |d/2| <= SMALL_HALF_ANGLE the cosine and sine
   are Taylor polynomials exact to round-off (first omitted terms h^8/8! and h^7/7!:
   relative 1.7e-19 and 7e-19 at the bound; short: the Horner chain is the cost
   of the update), and the product is written
   as q + q (cos h - 1, sin h) so that only the last addition rounds at the size of q.
   Each turn adds ~1 ulp of phase and norm error (a random walk, measured in
   test_planar_rotation); fix gear re-derives q from theta exactly every
   QUAT_RESYNC_EVERY steps and whenever an increment is above the bound. */

constexpr double SMALL_HALF_ANGLE = 1.0 / 256.0;
constexpr int QUAT_RESYNC_EVERY = 1000;

// cos h - 1 and sin h for |h| <= SMALL_HALF_ANGLE (Horner form of the Taylor series)
inline void small_angle_cm1_sin(double h, double &cm1, double &sn)
{
  const double h2 = h * h;
  cm1 = -h2 * (1.0 / 2.0 - h2 * (1.0 / 24.0 - h2 * (1.0 / 720.0)));
  sn = h * (1.0 - h2 * (1.0 / 6.0 - h2 * (1.0 / 120.0)));
}

// q turned further by dtheta about z; false (q untouched) if |dtheta/2| is above the
// bound of the series (or not finite)
inline bool quat_turn_small(double q[4], double dtheta)
{
  const double h = 0.5 * dtheta;
  if (!(std::fabs(h) <= SMALL_HALF_ANGLE)) return false;
  double cm1, sn;
  small_angle_cm1_sin(h, cm1, sn);
  const double q0 = q[0], q3 = q[3];
  q[0] = q0 + (q0 * cm1 - q3 * sn);
  q[3] = q3 + (q3 * cm1 + q0 * sn);
  return true;
}

// q of the node whose angle went from theta - dtheta to theta: turned by dtheta if that
// is small, else derived exactly from theta (rare: large steps of the rotation)
inline void quat_advance(double q[4], double dtheta, double theta)
{
  if (!quat_turn_small(q, dtheta)) quat_from_theta(theta, q);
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
