// Unit tests of the corotational beam's tangent stiffness (src/WOODBEAM/beam_tangent.h),
// the matrix fix beam/load's Newton solves assemble.
//
//  * K is minus the derivative of the kernel's forces (beam_kernel(), the force loop's
//    element): central differences of beam_forces() in each of the 6 DOFs, step h, agree
//    to the truncation + round-off bound (h^2 |F'''| + eps |F| / h: < 2e-7 relative to
//    the largest entry for the states below, a wall with bending and stretch, and one
//    rotated by 1 rad);
//  * K is symmetric (the Hessian of the energy) to round-off;
//  * the three rigid modes of the plane (x, y and a rotation about node i) are in
//    the null space of K at the reference state (no load, no geometric part);
//  * in the unloaded reference state K is the linear Timoshenko element: axial ka,
//    transverse 12 E I / (L^3 (1 + Phi)) = 2 (kb + kc) / L^2.

#include "beam_tangent.h"
#include "beam_timoshenko.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using namespace WoodBeam;

namespace {

struct Dofs {
  double q[6];    // x_i, y_i, theta_i, x_j, y_j, theta_j
};

const BeamStiffness K0 = beam_stiffness(1.1e7, 5.5e6, 3.0, 1.0, 20.0);
const Dofs REF{{1.0, 2.0, 0.1, 1.0 + 20.0 * std::cos(0.4), 2.0 + 20.0 * std::sin(0.4), -0.2}};

BeamReference reference_of(const Dofs &d)
{
  return beam_reference(d.q[3] - d.q[0], d.q[4] - d.q[1], std::cos(d.q[2]), std::sin(d.q[2]),
                        std::cos(d.q[5]), std::sin(d.q[5]));
}

BeamInput input(const Dofs &d, const BeamReference &ref)
{
  const double zi[3] = {std::cos(d.q[2]), std::sin(d.q[2]), 1.0};
  const double zj[3] = {std::cos(d.q[5]), std::sin(d.q[5]), 1.0};
  return beam_input(K0, ref, d.q[3] - d.q[0], d.q[4] - d.q[1], zi, zj);
}

void forces(const Dofs &d, const BeamReference &ref, double F[6])
{
  beam_forces(beam_kernel<true>(input(d, ref)), F);
}

void tangent(const Dofs &d, const BeamReference &ref, double K[36])
{
  const BeamInput b = input(d, ref);
  beam_tangent(b, beam_kernel<true>(b), K);
}

// a deformed state: stretched by 0.4 %, bent, sheared, and turned as a whole by rot
Dofs deformed(double rot)
{
  Dofs d = REF;
  d.q[3] += 0.06;
  d.q[4] += 0.05;
  d.q[2] += 0.01;
  d.q[5] -= 0.015;
  const double c = std::cos(rot), s = std::sin(rot);
  for (int e = 0; e < 2; e++) {
    const double x = d.q[3 * e] - REF.q[0], y = d.q[3 * e + 1] - REF.q[1];
    d.q[3 * e] = REF.q[0] + c * x - s * y;
    d.q[3 * e + 1] = REF.q[1] + s * x + c * y;
    d.q[3 * e + 2] += rot;
  }
  return d;
}

double max_abs(const double *a, int n)
{
  double m = 0.0;
  for (int k = 0; k < n; k++) m = std::max(m, std::fabs(a[k]));
  return m;
}

void expect_tangent_is_force_derivative(const Dofs &d)
{
  const BeamReference ref = reference_of(REF);
  double K[36];
  tangent(d, ref, K);
  const double kmax = max_abs(K, 36);
  for (int c = 0; c < 6; c++) {
    const double h = (c % 3 == 2) ? 1e-5 : 1e-4;    // rad, um
    Dofs p = d, m = d;
    p.q[c] += h;
    m.q[c] -= h;
    double Fp[6], Fm[6];
    forces(p, ref, Fp);
    forces(m, ref, Fm);
    for (int r = 0; r < 6; r++) {
      const double fd = -(Fp[r] - Fm[r]) / (2.0 * h);
      EXPECT_NEAR(K[6 * r + c], fd, 2e-7 * kmax) << "row " << r << " column " << c;
    }
  }
}

}    // namespace

TEST(BeamTangent, IsMinusTheDerivativeOfTheKernelForces)
{
  expect_tangent_is_force_derivative(deformed(0.0));
}

TEST(BeamTangent, HoldsForALargeRigidRotation)
{
  expect_tangent_is_force_derivative(deformed(1.0));
}

TEST(BeamTangent, IsSymmetric)
{
  double K[36];
  tangent(deformed(0.3), reference_of(REF), K);
  const double kmax = max_abs(K, 36);
  for (int r = 0; r < 6; r++)
    for (int c = 0; c < r; c++) EXPECT_NEAR(K[6 * r + c], K[6 * c + r], 1e-14 * kmax);
}

TEST(BeamTangent, RigidModesAreItsNullSpaceUnloaded)
{
  double K[36];
  tangent(REF, reference_of(REF), K);
  const double kmax = max_abs(K, 36);
  const double xi = REF.q[0], yi = REF.q[1];
  const double modes[3][6] = {{1, 0, 0, 1, 0, 0},
                              {0, 1, 0, 0, 1, 0},
                              {0, 0, 1, -(REF.q[4] - yi), REF.q[3] - xi, 1}};
  for (const auto &m : modes)
    for (int r = 0; r < 6; r++) {
      double s = 0.0;
      for (int c = 0; c < 6; c++) s += K[6 * r + c] * m[c];
      EXPECT_NEAR(s, 0.0, 1e-12 * kmax * 20.0);
    }
}

TEST(BeamTangent, UnloadedIsTheLinearTimoshenkoElement)
{
  double K[36];
  tangent(REF, reference_of(REF), K);
  const double c = std::cos(0.4), s = std::sin(0.4), L = 20.0;
  // axial and transverse stiffness of node j along and across the beam
  const double axial = c * (K[6 * 3 + 3] * c + K[6 * 3 + 4] * s) + s * (K[6 * 4 + 3] * c + K[6 * 4 + 4] * s);
  const double trans = -s * (-K[6 * 3 + 3] * s + K[6 * 3 + 4] * c) + c * (-K[6 * 4 + 3] * s + K[6 * 4 + 4] * c);
  EXPECT_NEAR(axial, K0.ka, 1e-12 * K0.ka);
  EXPECT_NEAR(trans, 2.0 * (K0.kb + K0.kc) / (L * L), 1e-12 * K0.ka);
  EXPECT_NEAR(K[6 * 2 + 2], K0.kb, 1e-12 * K0.kb);
  EXPECT_NEAR(K[6 * 2 + 5], K0.kc, 1e-12 * K0.kb);
}
