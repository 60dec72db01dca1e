// Pure breaking criteria and quenched disorder (beam_break.h).
#include "beam_break.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <vector>

using namespace WoodBeam;

// Kolmogorov-Smirnov: 1e5 thresholds of consecutive beams against the Weibull CDF.
TEST(BeamBreak, WeibullThresholdsPassKolmogorovSmirnovAt1Percent)
{
  const double m = 6.0, e0 = 0.0055;
  const int n = 100000;
  for (int seed : {1, 12345, 987654321}) {
    std::vector<double> e(n);
    for (int k = 0; k < n; k++) e[k] = weibull_inverse(beam_uniform(k + 1, k + 2, seed), m, e0);
    std::sort(e.begin(), e.end());
    double d = 0.0;
    for (int k = 0; k < n; k++) {
      const double F = weibull_cdf(e[k], m, e0);
      d = std::max(d, std::max(F - double(k) / n, double(k + 1) / n - F));
    }
    // critical value of the one-sample KS statistic at the 1% level
    EXPECT_LT(d, 1.628 / std::sqrt(double(n))) << "seed " << seed;
  }
}

// The KS test above must be able to fail: thresholds of a wrong modulus do.
TEST(BeamBreak, KolmogorovSmirnovDetectsWrongModulus)
{
  const int n = 100000;
  std::vector<double> e(n);
  for (int k = 0; k < n; k++) e[k] = weibull_inverse(beam_uniform(k + 1, k + 2, 7), 5.5, 0.0055);
  std::sort(e.begin(), e.end());
  double d = 0.0;
  for (int k = 0; k < n; k++) {
    const double F = weibull_cdf(e[k], 6.0, 0.0055);
    d = std::max(d, std::max(F - double(k) / n, double(k + 1) / n - F));
  }
  EXPECT_GT(d, 1.628 / std::sqrt(double(n)));
}

TEST(BeamBreak, ThresholdIsOrderFreeAndSeeded)
{
  EXPECT_EQ(beam_uniform(17, 4, 3), beam_uniform(4, 17, 3));
  EXPECT_NE(beam_uniform(17, 4, 3), beam_uniform(17, 4, 4));
  EXPECT_NE(beam_uniform(1, 2, 3), beam_uniform(1, 3, 3));
  // neighbouring pairs give distinct numbers (no collisions in a small lattice)
  std::set<double> seen;
  for (int a = 1; a < 300; a++)
    for (int b = a + 1; b < a + 4; b++) seen.insert(beam_uniform(a, b, 99));
  EXPECT_EQ(seen.size(), 299u * 3u);
  for (int k = 0; k < 1000; k++) {
    const double u = beam_uniform(k, k + 1, 5);
    EXPECT_GT(u, 0.0);
    EXPECT_LT(u, 1.0);
  }
}

TEST(BeamBreak, WeibullInverseInvertsCdf)
{
  for (double u : {1e-12, 0.01, 0.3, 0.5, 0.9, 0.999999})
    EXPECT_NEAR(weibull_cdf(weibull_inverse(u, 6.0, 0.0055), 6.0, 0.0055), u, 1e-12);
  // the scale parameter is the 63.2% quantile
  EXPECT_NEAR(weibull_inverse(1.0 - std::exp(-1.0), 6.0, 0.0055), 0.0055, 1e-15);
}

TEST(BeamBreak, RuptureInteractionCurve)
{
  const double ed = 0.004, p2 = 2.0;
  // pure tension, pure bending and points of the curve (e/ed)^2 + phi/(p2 ed) = 1
  EXPECT_DOUBLE_EQ(rupture_measure(ed, 0.0, 0.0, ed, p2, false), 1.0);
  EXPECT_DOUBLE_EQ(rupture_measure(0.0, 0.0, -p2 * ed, ed, p2, false), 1.0);
  for (double f : {0.1, 0.5, 0.9}) {
    const double e = std::sqrt(f) * ed, phi = (1.0 - f) * p2 * ed;
    EXPECT_NEAR(rupture_measure(e, phi, 0.3 * phi, ed, p2, false), 1.0, 1e-14);
    EXPECT_NEAR(rupture_measure(e, -0.2 * phi, -phi, ed, p2, false), 1.0, 1e-14);
  }
  // compression does not count
  EXPECT_DOUBLE_EQ(rupture_measure(-0.5, 0.0, 0.0, ed, p2, false), 0.0);
  EXPECT_DOUBLE_EQ(rupture_measure(-0.5, 0.0, 0.0, ed, p2, true), 0.0);
}

TEST(BeamBreak, BendingUnderCompressionBreaksOnlyWithCrush)
{
  const double ed = 0.004, p2 = 2.0, phi = 3.0 * p2 * ed;
  // a wall bent three times past its threshold: breaks in tension or at zero strain ...
  EXPECT_DOUBLE_EQ(rupture_measure(0.0, phi, 0.0, ed, p2, false), 3.0);
  EXPECT_DOUBLE_EQ(rupture_measure(1e-9, 0.0, -phi, ed, p2, false), 3.0 + 1e-18 / (ed * ed));
  // ... not under axial compression (cell-wall collapse is not a rupture) unless crush
  EXPECT_DOUBLE_EQ(rupture_measure(-1e-9, phi, 0.0, ed, p2, false), 0.0);
  EXPECT_DOUBLE_EQ(rupture_measure(-1e-9, phi, 0.0, ed, p2, true), 3.0);
  EXPECT_DOUBLE_EQ(rupture_measure(-0.1, 0.0, phi, ed, p2, true), 3.0);
}

TEST(BeamBreak, PeelMeasureIsTheAxialPullAlongT)
{
  // wall along t in tension N = 3
  EXPECT_DOUBLE_EQ(peel_measure(3.0, 1.0, 0.0, 1.0, 0.0), 3.0);
  // the same wall seen from the other end (chord reversed): the same pull
  EXPECT_DOUBLE_EQ(peel_measure(3.0, -1.0, 0.0, 1.0, 0.0), 3.0);
  // compression along t: negative, never peels
  EXPECT_DOUBLE_EQ(peel_measure(-3.0, 1.0, 0.0, 1.0, 0.0), -3.0);
  // wall perpendicular to t: no pull, whatever its tension
  EXPECT_DOUBLE_EQ(peel_measure(5.0, 0.0, 1.0, 1.0, 0.0), 0.0);
  // inclined wall at 30 deg to t in tension N: pull = N cos 30, for both chord senses
  const double c = std::cos(M_PI / 6), s = std::sin(M_PI / 6);
  EXPECT_NEAR(peel_measure(2.0, c, s, 1.0, 0.0), 2.0 * c, 1e-15);
  EXPECT_NEAR(peel_measure(2.0, -c, -s, 1.0, 0.0), 2.0 * c, 1e-15);
  // t at an angle: only the projection of the chord on t counts
  EXPECT_NEAR(peel_measure(2.0, 1.0, 0.0, c, s), 2.0 * c, 1e-15);
}
