// Unit tests of a grip's tie (src/WOODBEAM/beam_grip.h): the beam element of
// beam_kernel.h between a node (end i) and a loading point (end j).
//
//  * the tie is the beam read the other way round (loading point as end i, the order a
//    bond listed with the loading point first would use): loads equal to round-off;
//  * forces and torques are -dU/d(x, y, theta) of both ends (central differences, < 1e-6);
//  * the loads balance: zero net force and zero net moment about the node;
//  * a rigid motion of node and loading point together leaves the tie unloaded;
//  * grip_add sums the reaction on the loading point (force -F, torque tj) and the energy.

#include "beam_grip.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace WoodBeam;

namespace {

struct End {
  double x, y, th;
};

void quat(double th, double q[4])
{
  q[0] = std::cos(0.5 * th);
  q[1] = q[2] = 0.0;
  q[3] = std::sin(0.5 * th);
}

// a long tie as in the specimens: ~1 mm, a wall section of the thickest wall type
const BeamSection SEC = beam_section(1.1e7, 5.5e6, 5.5, 1.0);
const End NODE0{10.0, 400.0, 0.3}, LP0{-120.0, 600.0, -0.2};

BeamReference reference()
{
  double qn[4], ql[4];
  quat(NODE0.th, qn);
  quat(LP0.th, ql);
  return grip_reference(LP0.x - NODE0.x, LP0.y - NODE0.y, qn, ql);
}

BeamState tie(const End &n, const End &l)
{
  double qn[4], ql[4];
  quat(n.th, qn);
  quat(l.th, ql);
  return grip_tie(SEC, reference(), l.x - n.x, l.y - n.y, qn, ql);
}

const End NODE1{10.7, 399.2, 0.31}, LP1{-117.0, 601.5, -0.23};

}    // namespace

TEST(BeamGrip, SameLoadsAsTheBeamListedLoadingPointFirst)
{
  double qn0[4], ql0[4], qn[4], ql[4];
  quat(NODE0.th, qn0);
  quat(LP0.th, ql0);
  quat(NODE1.th, qn);
  quat(LP1.th, ql);
  const BeamReference rs = grip_reference(NODE0.x - LP0.x, NODE0.y - LP0.y, ql0, qn0);
  const BeamState s = grip_tie(SEC, rs, NODE1.x - LP1.x, NODE1.y - LP1.y, ql, qn);
  const BeamState b = tie(NODE1, LP1);
  const double F = std::hypot(b.fx, b.fy), T = std::fabs(b.ti) + std::fabs(b.tj);
  ASSERT_GT(F, 0.0);
  EXPECT_NEAR(b.fx, -s.fx, 1e-12 * F);
  EXPECT_NEAR(b.fy, -s.fy, 1e-12 * F);
  EXPECT_NEAR(b.ti, s.tj, 1e-12 * T);
  EXPECT_NEAR(b.tj, s.ti, 1e-12 * T);
  EXPECT_NEAR(b.energy, s.energy, 1e-12 * b.energy);
}

TEST(BeamGrip, LoadsAreMinusTheEnergyGradient)
{
  const BeamState b = tie(NODE1, LP1);
  const double hx = 1e-4, ht = 1e-6;
  auto dU = [&](int which, int k) {
    End np = NODE1, nm = NODE1, lp = LP1, lm = LP1;
    End &p = which == 0 ? np : lp, &m = which == 0 ? nm : lm;
    const double h = k == 2 ? ht : hx;
    double *pv = k == 0 ? &p.x : (k == 1 ? &p.y : &p.th), *mv = k == 0 ? &m.x : (k == 1 ? &m.y : &m.th);
    *pv += h;
    *mv -= h;
    return (tie(np, lp).energy - tie(nm, lm).energy) / (2.0 * h);
  };
  const double F = std::hypot(b.fx, b.fy), T = std::fabs(b.ti) + std::fabs(b.tj);
  EXPECT_NEAR(b.fx, -dU(0, 0), 1e-6 * F);
  EXPECT_NEAR(b.fy, -dU(0, 1), 1e-6 * F);
  EXPECT_NEAR(b.ti, -dU(0, 2), 1e-6 * T);
  EXPECT_NEAR(-b.fx, -dU(1, 0), 1e-6 * F);
  EXPECT_NEAR(-b.fy, -dU(1, 1), 1e-6 * F);
  EXPECT_NEAR(b.tj, -dU(1, 2), 1e-6 * T);
}

TEST(BeamGrip, LoadsBalance)
{
  const BeamState b = tie(NODE1, LP1);
  // moment about the node: the torques and the reaction -F at the loading point
  const double dx = LP1.x - NODE1.x, dy = LP1.y - NODE1.y;
  const double m = b.ti + b.tj + (dx * -b.fy - dy * -b.fx);
  const double scale = std::fabs(b.ti) + std::fabs(b.tj) + std::hypot(dx, dy) * std::hypot(b.fx, b.fy);
  EXPECT_LT(std::fabs(m), 1e-12 * scale);
}

TEST(BeamGrip, RigidMotionLeavesTheTieUnloaded)
{
  const double a = 0.7, c = std::cos(a), s = std::sin(a), tx = 35.0, ty = -80.0;
  auto move = [&](const End &e) { return End{c * e.x - s * e.y + tx, s * e.x + c * e.y + ty, e.th + a}; };
  const BeamState ref_load = tie(NODE1, LP1);
  const BeamState b = tie(move(NODE0), move(LP0));
  const double F = std::hypot(ref_load.fx, ref_load.fy);
  EXPECT_LT(std::hypot(b.fx, b.fy), 1e-9 * F);
  EXPECT_LT(std::fabs(b.ti) + std::fabs(b.tj), 1e-9 * (std::fabs(ref_load.ti) + std::fabs(ref_load.tj)));
  EXPECT_LT(b.energy, 1e-15 * ref_load.energy);
}

TEST(BeamGrip, SumIsTheReactionOnTheLoadingPoint)
{
  const BeamState b1 = tie(NODE1, LP1), b2 = tie(End{NODE1.x + 1.0, NODE1.y - 30.0, 0.25}, LP1);
  GripSum s{0.0, 0.0, 0.0, 0.0};
  grip_add(s, b1);
  grip_add(s, b2);
  EXPECT_DOUBLE_EQ(s.fx, -b1.fx - b2.fx);
  EXPECT_DOUBLE_EQ(s.fy, -b1.fy - b2.fy);
  EXPECT_DOUBLE_EQ(s.tz, b1.tj + b2.tj);
  EXPECT_DOUBLE_EQ(s.energy, b1.energy + b2.energy);
}
