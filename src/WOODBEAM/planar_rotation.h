/* -*- c++ -*- ----------------------------------------------------------
   WOODBEAM: the rotation of a node of the 2D lattice, an angle theta about z,
   and the unit quaternion of atom style bpm/sphere that stores it,
       q = (cos(theta/2), 0, 0, sin(theta/2)).
   Pure functions (no LAMMPS), used by fix gear and the C++ unit tests. fix gear
   integrates theta (continuous, not wrapped) and writes q from it; q and -q are the
   same rotation, so theta is recovered from q only up to a multiple of 2 pi.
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

// the angle continuous with theta that has the rotation q: theta itself if q (or -q)
// is its quaternion to 1e-12, else the angle of q nearest to theta
inline double follow_quat(double theta, const double q[4])
{
  const double h = 0.5 * theta;
  const double c = std::cos(h), sn = std::sin(h);
  const double d1 = std::fabs(q[0] - c) + std::fabs(q[3] - sn);
  const double d2 = std::fabs(q[0] + c) + std::fabs(q[3] + sn);
  if (d1 <= 1e-12 || d2 <= 1e-12) return theta;
  constexpr double TWO_PI = 2.0 * 3.14159265358979323846;
  return theta + std::remainder(theta_from_quat(q) - theta, TWO_PI);
}

}    // namespace WoodBeam

#endif
