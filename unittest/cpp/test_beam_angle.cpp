// The end rotation of the beam kernel (beam_kernel.h): by the series where it holds,
// by atan2 elsewhere, it equals atan2 of the exact rotation to round-off everywhere.
#include "beam_timoshenko.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace WoodBeam;

namespace {

// unit beam along x, both nodes at zero reference rotation; node i turned by a
double end_rotation(double a, double modulus = 1.0)
{
  const BeamReference r = beam_reference(1.0, 0.0, 1.0, 0.0, 1.0, 0.0);
  const BeamStiffness k = beam_stiffness(1.0, 1.0, 0.1, 1.0, 1.0);
  const double m = std::sqrt(modulus);
  const double qi[4] = {m * std::cos(0.5 * a), 0.0, 0.0, m * std::sin(0.5 * a)};
  const double qj[4] = {m, 0.0, 0.0, 0.0};
  return beam_state_quat(k, r, 1.0, 0.0, qi, qj).phi_i;
}

}    // namespace

TEST(BeamAngle, EqualsAtan2OverTheWholeCircle)
{
  double worst = 0.0;
  for (int k = -200000; k <= 200000; k++) {
    const double a = M_PI * k / 200000.0;
    worst = std::fmax(worst, std::fabs(end_rotation(a) - std::atan2(std::sin(a), std::cos(a))));
  }
  EXPECT_LT(worst, 4e-16);
}

TEST(BeamAngle, SeriesBranchAroundItsLimitAndNonUnitModulus)
{
  // t = tan(phi/2) = 0.1 is the switch: phi = 2 atan(0.1) = 0.1993 rad
  const double lim = 2.0 * std::atan(0.1);
  for (double a : {1e-300, 1e-12, 1e-3, 0.1, lim - 1e-12, lim, lim + 1e-12, 0.5}) {
    for (double sgn : {1.0, -1.0}) {
      EXPECT_NEAR(end_rotation(sgn * a), sgn * a, 2e-16 + 2e-16 * a);
      // a non-unit quaternion, as the integrator leaves them
      EXPECT_NEAR(end_rotation(sgn * a, 1 + 1e-15), sgn * a, 2e-15 * a + 1e-300);
      EXPECT_NEAR(end_rotation(sgn * a, 1.3), sgn * a, 4e-16 + 2e-15 * a);
    }
  }
  EXPECT_EQ(end_rotation(0.0), 0.0);
}

// The series itself (what the SIMD loop evaluates): 2 atan(t) to round-off for |t| < 0.1.
TEST(BeamAngle, SeriesEqualsTwoAtan)
{
  double worst = 0.0;
  for (int k = -100000; k <= 100000; k++) {
    const double t = 0.1 * k / 100000.0;
    worst = std::fmax(worst, std::fabs(two_atan_series(t) - 2.0 * std::atan(t)) / (std::fabs(t) + 1e-300));
  }
  EXPECT_LT(worst, 8e-16);    // relative: a few ulps
}
