// Unit tests of the node rotation theta <-> quaternion (src/WOODBEAM/planar_rotation.h).
// No LAMMPS needed: g++ -std=c++17 -I src/WOODBEAM test_planar_rotation.cpp -lgtest -lgtest_main -pthread

#include "planar_rotation.h"

#include <gtest/gtest.h>

#include <cmath>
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
