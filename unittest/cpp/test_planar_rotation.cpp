// Unit tests of the node rotation theta <-> quaternion (src/WOODBEAM/planar_rotation.h).
// No LAMMPS needed: g++ -std=c++17 -I src/WOODBEAM test_planar_rotation.cpp -lgtest -lgtest_main -pthread

#include "planar_rotation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

using namespace WoodBeam;

namespace {

constexpr double PI = 3.14159265358979323846;

// angles over (-pi, pi]: a uniform grid, both ends, and the neighbours of 0 and +-pi/2
std::vector<double> angles()
{
  std::vector<double> t;
  const int n = 2000;
  for (int k = 1; k <= n; k++) t.push_back(-PI + 2.0 * PI * k / n);
  for (double a : {PI, std::nextafter(-PI, 0.0), 0.0, 1e-300, -1e-300, 1e-9, PI / 2, -PI / 2,
                   std::nextafter(PI / 2, PI), std::nextafter(-PI / 2, -PI)})
    t.push_back(a);
  return t;
}

}    // namespace

// theta -> q -> theta returns theta to round-off over (-pi, pi]
TEST(PlanarRotation, RoundTrip)
{
  for (double t : angles()) {
    double q[4];
    quat_from_theta(t, q);
    const double back = theta_from_quat(q);
    EXPECT_NEAR(back, t, 4e-16 * std::fmax(1.0, std::fabs(t))) << "theta = " << t;
  }
}

// q is the unit quaternion of the rotation by theta about +z: it turns e_x into
// (cos theta, sin theta, 0) (rotation matrix of a unit quaternion, independent formula)
TEST(PlanarRotation, QuaternionTurnsXAxisByTheta)
{
  for (double t : angles()) {
    double q[4];
    quat_from_theta(t, q);
    EXPECT_NEAR(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3], 1.0, 4e-16);
    EXPECT_EQ(q[1], 0.0);
    EXPECT_EQ(q[2], 0.0);
    const double r00 = 1.0 - 2.0 * (q[2] * q[2] + q[3] * q[3]);
    const double r10 = 2.0 * (q[1] * q[2] + q[0] * q[3]);
    const double r20 = 2.0 * (q[1] * q[3] - q[0] * q[2]);
    EXPECT_NEAR(r00, std::cos(t), 1e-15) << "theta = " << t;
    EXPECT_NEAR(r10, std::sin(t), 1e-15) << "theta = " << t;
    EXPECT_EQ(r20, 0.0);
  }
}

// the helpers give bit for bit the values of the expressions fix gear used inline before
// (trajectories stay bit-identical), also for angles far outside (-pi, pi]
TEST(PlanarRotation, SameBitsAsTheInlineFormulas)
{
  std::vector<double> t = angles();
  for (double a : {7.3, -12.9, 1e3 + 0.1, -4.0 * PI}) t.push_back(a);
  for (double th : t) {
    double q[4];
    quat_from_theta(th, q);
    const double h = 0.5 * th;
    EXPECT_EQ(q[0], cos(h));
    EXPECT_EQ(q[3], sin(h));
    EXPECT_EQ(theta_from_quat(q), 2.0 * atan2(q[3], q[0]));
    // follow_quat with the quaternion of another angle: theta + remainder(tq - theta, 2 pi)
    double p[4];
    quat_from_theta(th + 0.3, p);
    const double tq = 2.0 * atan2(p[3], p[0]);
    EXPECT_EQ(follow_quat(th, p), th + remainder(tq - th, 2.0 * PI));
  }
}

// theta stays continuous: its own quaternion, or its negative (the same rotation),
// leaves it unchanged however large it is; another rotation moves it to the
// equivalent angle nearest to it
TEST(PlanarRotation, FollowQuatKeepsThetaContinuous)
{
  for (double th : {0.0, 0.4, -3.0, 7.3, -12.9, 20.0 * PI + 0.25}) {
    double q[4];
    quat_from_theta(th, q);
    EXPECT_EQ(follow_quat(th, q), th);
    const double mq[4] = {-q[0], -q[1], -q[2], -q[3]};
    EXPECT_EQ(follow_quat(th, mq), th);
    for (double target : {-2.5, -0.7, 0.0, 1.1, 3.0}) {
      double p[4];
      quat_from_theta(target, p);
      const double f = follow_quat(th, p);
      EXPECT_LE(std::fabs(f - th), PI + 1e-12) << th << " -> " << target;
      // f and target are the same rotation: they differ by a multiple of 2 pi
      const double turns = (f - target) / (2.0 * PI);
      EXPECT_NEAR(turns, std::round(turns), 1e-12 * std::fmax(1.0, std::fabs(th)));
    }
  }
}

/* ---- the quaternion from the series of cos and sin (no libm call) ---- */

namespace {

// distance in units in the last place (of the reference b)
double ulps(double a, double b)
{
  if (a == b) return 0.0;
  const double u = std::nextafter(std::fabs(b), INFINITY) - std::fabs(b);
  return std::fabs(a - b) / u;
}

// the angles of the series tests: a fine grid over several turns, the quadrant
// boundaries (multiples of pi/2 in h = theta/2) and their neighbours, tiny angles, and
// large ones up to the bound of the reduction
std::vector<double> series_angles()
{
  std::vector<double> t;
  const int n = 400000;
  for (int k = -n; k <= n; k++) t.push_back(8.0 * PI * k / n);
  for (int m = -16; m <= 16; m++)
    for (double a : {m * PI, std::nextafter(m * PI, INFINITY), std::nextafter(m * PI, -INFINITY),
                     (m + 0.5) * PI})
      t.push_back(a);
  for (double a : {1e-300, 1e-20, 1e-12, 1e-8, 2e-8, 1e-5, 1e-3, 12345.678, 1e5, 1.04e6}) {
    t.push_back(a);
    t.push_back(-a);
  }
  return t;
}

}    // namespace

// the series quaternion is libm's to round-off: within 2 ulps of cos and sin of theta/2
// where they are above 1e-3 (near their zeros, within 2 ulps of 1 in absolute terms:
// the reduction of h is exact to ~1e-31), and exactly (1, 0, 0, h) for tiny theta
TEST(PlanarRotation, SeriesQuaternionIsLibmsToRoundOff)
{
  double worst_rel = 0.0, worst_abs = 0.0;
  for (double th : series_angles()) {
    double q[4], e[4];
    quat_from_theta_series(th, q);
    quat_from_theta(th, e);
    EXPECT_EQ(q[1], 0.0);
    EXPECT_EQ(q[2], 0.0);
    for (int c : {0, 3}) {
      if (std::fabs(e[c]) > 1e-3) worst_rel = std::fmax(worst_rel, ulps(q[c], e[c]));
      worst_abs = std::fmax(worst_abs, std::fabs(q[c] - e[c]));
    }
  }
  std::printf("series quaternion vs libm: max %.2f ulps (|component| > 1e-3), max abs %.3g\n",
              worst_rel, worst_abs);
  EXPECT_LE(worst_rel, 2.0);
  EXPECT_LE(worst_abs, 2.3e-16);
  for (double th : {1e-300, 1e-20, 1e-12, 1e-9, 1e-8}) {
    double q[4];
    quat_from_theta_series(th, q);
    EXPECT_EQ(q[0], 1.0) << th;    // as cos(h) rounds: the beam loop then multiplies exactly
    EXPECT_EQ(q[3], 0.5 * th) << th;
  }
}

// the quadrant logic: q(theta + 2 pi) = -q(theta) and q(theta + 4 pi) = q(theta) to round-off,
// the norm is 1 to 2 ulps, and theta_from_quat returns theta over (-pi, pi]
TEST(PlanarRotation, SeriesQuaternionPeriodsAndNorm)
{
  for (double th : angles()) {
    double q[4], p[4], r[4];
    quat_from_theta_series(th, q);
    quat_from_theta_series(th + 2.0 * PI, p);
    quat_from_theta_series(th + 4.0 * PI, r);
    EXPECT_NEAR(p[0], -q[0], 2e-15) << th;
    EXPECT_NEAR(p[3], -q[3], 2e-15) << th;
    EXPECT_NEAR(r[0], q[0], 3e-15) << th;
    EXPECT_NEAR(r[3], q[3], 3e-15) << th;
    EXPECT_NEAR(q[0] * q[0] + q[3] * q[3], 1.0, 4.5e-16) << th;
    EXPECT_NEAR(theta_from_quat(q), th, 1e-15 + 4e-16 * std::fabs(th)) << th;
    EXPECT_TRUE(quat_matches(th, q)) << th;
  }
}

// beyond the bound of the reduction, and for a non-finite theta, libm's path: the same bits
TEST(PlanarRotation, SeriesFallsBackToLibmOutsideItsRange)
{
  for (double th : {2.0 * std::nextafter(SERIES_MAX_HALF_ANGLE, INFINITY), -3e6, 1e12, 1e300,
                    (double) NAN, (double) INFINITY, -(double) INFINITY}) {
    double q[4], e[4];
    quat_from_theta_series(th, q);
    quat_from_theta(th, e);
    for (int c = 0; c < 4; c++) {
      if (std::isnan(e[c])) EXPECT_TRUE(std::isnan(q[c])) << th;
      else
        EXPECT_EQ(q[c], e[c]) << th;
    }
  }
  // and just inside the bound, the series: within 2 ulps of 1 of libm's
  double q[4], e[4];
  const double th = 2.0 * SERIES_MAX_HALF_ANGLE;
  quat_from_theta_series(th, q);
  quat_from_theta(th, e);
  EXPECT_NEAR(q[0], e[0], 2.3e-16);
  EXPECT_NEAR(q[3], e[3], 2.3e-16);
}
