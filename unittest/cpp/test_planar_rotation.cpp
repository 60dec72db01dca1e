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

/* ---- the quaternion turned by the small increments of theta (no libm call) ---- */

namespace {

// distance in units in the last place (of the reference b)
double ulps(double a, double b)
{
  if (a == b) return 0.0;
  const double u = std::nextafter(std::fabs(b), INFINITY) - std::fabs(b);
  return std::fabs(a - b) / u;
}

// the half angles of the series tests: a grid over the whole range, both bounds, tiny ones
std::vector<double> half_angles()
{
  std::vector<double> h;
  const int n = 200000;
  for (int k = -n; k <= n; k++) h.push_back(SMALL_HALF_ANGLE * k / n);
  for (double a : {1e-300, 1e-20, 1e-12, 1e-8, 1e-5, 1e-3, std::nextafter(SMALL_HALF_ANGLE, 0.0)}) {
    h.push_back(a);
    h.push_back(-a);
  }
  return h;
}

// a reproducible random walk of theta with increments of mixed sizes (1e-8 .. 6e-3 rad, below the bound of the series)
struct Walk {
  unsigned long long s = 88172645463325252ULL;
  double uniform()    // (0, 1)
  {
    s ^= s << 13;
    s ^= s >> 7;
    s ^= s << 17;
    return ((s >> 11) + 0.5) / 9007199254740992.0;
  }
  double step() { return (uniform() - 0.5) * std::pow(10.0, -8.0 + 5.8 * uniform()); }
};

double quat_error(const double q[4], double theta)
{
  double e[4];
  quat_from_theta(theta, e);
  return std::fmax(std::fabs(q[0] - e[0]), std::fabs(q[3] - e[3]));
}

}    // namespace

// the series give cos h and sin h to round-off over |h| <= SMALL_HALF_ANGLE: sin h and
// 1 + (cos h - 1) within 1 ulp of std::sin, std::cos; cos h - 1 within 4 ulps of the
// independent -2 sin^2(h/2)
TEST(PlanarRotation, SmallAngleSeriesExactToRoundOff)
{
  double worst_s = 0.0, worst_c = 0.0, worst_cm1 = 0.0;
  for (double h : half_angles()) {
    double cm1, sn;
    small_angle_cm1_sin(h, cm1, sn);
    worst_s = std::fmax(worst_s, ulps(sn, std::sin(h)));
    worst_c = std::fmax(worst_c, ulps(1.0 + cm1, std::cos(h)));
    const double s2 = std::sin(0.5 * h);
    if (s2 != 0.0) worst_cm1 = std::fmax(worst_cm1, ulps(cm1, -2.0 * s2 * s2));
  }
  std::printf("max error in ulps: sin %.2f, cos %.2f, cos-1 %.2f\n", worst_s, worst_c, worst_cm1);
  EXPECT_LE(worst_s, 1.0);
  EXPECT_LE(worst_c, 1.0);
  EXPECT_LE(worst_cm1, 4.0);
}

// one turn composes rotations: q(theta) turned by d is q(theta + d) to 2 ulps of 1,
// and keeps q[1] = q[2] = 0
TEST(PlanarRotation, TurnComposesRotations)
{
  Walk w;
  for (int k = 0; k < 100000; k++) {
    const double theta = 40.0 * (w.uniform() - 0.5);
    const double d = 2.0 * SMALL_HALF_ANGLE * (2.0 * w.uniform() - 1.0);
    double q[4];
    quat_from_theta(theta, q);
    ASSERT_TRUE(quat_turn_small(q, d));
    // reference: the angle addition formulas with libm's cos, sin of d/2
    double r[4];
    quat_from_theta(theta, r);
    const double c = std::cos(0.5 * d), s = std::sin(0.5 * d);
    const double e0 = r[0] * c - r[3] * s, e3 = r[0] * s + r[3] * c;
    EXPECT_NEAR(q[0], e0, 4.5e-16);
    EXPECT_NEAR(q[3], e3, 4.5e-16);
    EXPECT_EQ(q[1], 0.0);
    EXPECT_EQ(q[2], 0.0);
  }
}

// the resync trigger: above the bound of the series (or not finite) quat_turn_small
// leaves q alone and quat_advance derives q exactly from theta; below it quat_advance
// is the series
TEST(PlanarRotation, LargeIncrementResyncsExactly)
{
  const double theta = 2.3;
  for (double d : {2.0 * std::nextafter(SMALL_HALF_ANGLE, 1.0), 0.5, -3.0, 40.0, (double) NAN, (double) INFINITY}) {
    double q[4] = {0.6, 0.0, 0.0, 0.8};
    EXPECT_FALSE(quat_turn_small(q, d)) << d;
    EXPECT_EQ(q[0], 0.6);
    EXPECT_EQ(q[3], 0.8);
    quat_advance(q, d, theta);
    double e[4];
    quat_from_theta(theta, e);
    EXPECT_EQ(q[0], e[0]) << d;
    EXPECT_EQ(q[3], e[3]) << d;
  }
  for (double d : {2.0 * SMALL_HALF_ANGLE, -2.0 * SMALL_HALF_ANGLE, 1e-3, 0.0}) {
    double q[4] = {0.6, 0.0, 0.0, 0.8}, p[4] = {0.6, 0.0, 0.0, 0.8};
    EXPECT_TRUE(quat_turn_small(p, d)) << d;
    quat_advance(q, d, theta);
    EXPECT_EQ(q[0], p[0]) << d;
    EXPECT_EQ(q[3], p[3]) << d;
  }
}

// long random walks of theta (the increment fed in is the one theta got, as in fix gear):
// the turned q stays the quaternion of theta to a random walk of round-off, far below
// the 1e-12 of quat_matches (a user's change between runs) after the QUAT_RESYNC_EVERY
// steps (2 turns each) between exact resyncs, and still after 1e6 steps without any
TEST(PlanarRotation, TurnedQuatFollowsThetaOverLongWalks)
{
  Walk w;
  double theta = 0.3, q[4];
  quat_from_theta(theta, q);
  double worst_resync = 0.0, worst_norm = 0.0;
  const int nturn = 2000000;
  for (int k = 1; k <= nturn; k++) {
    const double th0 = theta;
    theta += w.step();
    quat_advance(q, theta - th0, theta);
    if (k % (2 * QUAT_RESYNC_EVERY) == 0) {
      worst_resync = std::fmax(worst_resync, quat_error(q, theta));
      worst_norm = std::fmax(worst_norm, std::fabs(q[0] * q[0] + q[3] * q[3] - 1.0));
    }
  }
  const double end = quat_error(q, theta);
  std::printf("theta %.3f after %d turns: |q - q(theta)| = %.3g at the end, max %.3g at the "
              "resync steps; max ||q|^2 - 1| %.3g\n",
              theta, nturn, end, worst_resync, worst_norm);
  EXPECT_LT(end, 1e-12);
  EXPECT_LT(worst_norm, 1e-12);
  EXPECT_TRUE(quat_matches(theta, q));
  // between resyncs (fresh start every QUAT_RESYNC_EVERY steps)
  double worst_interval = 0.0;
  for (int r = 0; r < 200; r++) {
    quat_from_theta(theta, q);
    for (int k = 0; k < 2 * QUAT_RESYNC_EVERY; k++) {
      const double th0 = theta;
      theta += w.step();
      quat_advance(q, theta - th0, theta);
    }
    worst_interval = std::fmax(worst_interval, quat_error(q, theta));
  }
  std::printf("max |q - q(theta)| after %d turns from an exact q: %.3g\n", 2 * QUAT_RESYNC_EVERY,
              worst_interval);
  EXPECT_LT(worst_interval, 2e-14);
}
