// Pure breaking criteria and quenched disorder (beam_break.h): the Weibull thresholds,
// the rupture and peel measures against their documented formulas, and the decision
// break_mechanism() at its thresholds (exact binary fractions, so that the side of
// each threshold is known without the code under test) and its precedence.
#include "beam_break.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <vector>

using namespace WoodBeam;

namespace {

// the rupture measure of break_measures() for threshold ed and bending weight p2
double rupture_measure(double strain, double phi_i, double phi_j, double ed, double p2, bool crush)
{
  const BreakParams p = break_params(p2, 1.0, false, 0.0, 0.0, 0.0, crush);
  return break_measures(strain, phi_i, phi_j, 0.0, 1.0 / ed, p).rupture;
}

double below(double x)
{
  return std::nextafter(x, 0.0);
}

}    // namespace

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

TEST(BeamBreak, BreakParamsFromKeywords)
{
  const BreakParams p = break_params(2.5, 0.004, true, 3.0e3, 2.0, 30.0, true);
  EXPECT_DOUBLE_EQ(p.inv_p2, 0.4);
  EXPECT_DOUBLE_EQ(p.peel_coef, 3.0e3 * 2.0 / 0.004);
  EXPECT_NEAR(p.tx, std::sqrt(3.0) / 2.0, 1e-15);
  EXPECT_NEAR(p.ty, 0.5, 1e-15);
  EXPECT_EQ(p.peel, 1);
  EXPECT_EQ(p.crush, 1);
  const BreakParams q = break_params(1.0, 0.004, false, 3.0e3, 2.0, 30.0, false);
  EXPECT_EQ(q.peel, 0);
  EXPECT_EQ(q.crush, 0);
  EXPECT_EQ(q.peel_coef, 0.0);
}

// Thresholds 1/eps_d = 4, p2 = 2, peel coefficient 3 (peels at pull >= 3/4): every value
// below is a binary fraction, so the measures are exact and each case is on a known side.
TEST(BeamBreak, MechanismAtTheThresholds)
{
  const double ie = 4.0;
  const BreakParams on = break_params(2.0, 1.0, true, 3.0, 1.0, 0.0, false);
  BreakParams off = on;
  off.peel = 0;
  auto mech = [&](double strain, double phi, double pull, const BreakParams &p) {
    const BreakMechanism m = break_mechanism(strain, phi, -0.5 * phi, pull, ie, p);
    EXPECT_EQ((double) m, break_mechanism<double>(strain, phi, -0.5 * phi, pull, ie, p));
    return m;
  };
  // tension alone: (strain ie)^2 >= 1 at strain = 1/4
  EXPECT_EQ(mech(0.25, 0.0, 0.0, on), BREAK_RUPTURE);
  EXPECT_EQ(mech(below(0.25), 0.0, 0.0, on), BREAK_NONE);
  // bending alone: phi ie / p2 >= 1 at phi = 1/2 (either sign, either end)
  EXPECT_EQ(mech(0.0, 0.5, 0.0, on), BREAK_RUPTURE);
  EXPECT_EQ(mech(0.0, -0.5, 0.0, on), BREAK_RUPTURE);
  EXPECT_EQ(mech(0.0, below(0.5), 0.0, on), BREAK_NONE);
  EXPECT_EQ(break_mechanism(0.0, 0.1, -0.5, 0.0, ie, on), BREAK_RUPTURE);
  // tension plus bending: 1/4 + 3/4
  EXPECT_EQ(mech(0.125, 0.375, 0.0, on), BREAK_RUPTURE);
  EXPECT_EQ(mech(0.125, below(0.375), 0.0, on), BREAK_NONE);
  // peeling: pull ie >= 3 at pull = 3/4; only where it is on
  EXPECT_EQ(mech(0.0, 0.0, 0.75, on), BREAK_PEEL);
  EXPECT_EQ(mech(0.0, 0.0, below(0.75), on), BREAK_NONE);
  EXPECT_EQ(mech(0.0, 0.0, 1e6, off), BREAK_NONE);
  // both met: rupture wins; just below the rupture threshold: peel
  EXPECT_EQ(mech(0.25, 0.0, 0.75, on), BREAK_RUPTURE);
  EXPECT_EQ(mech(below(0.25), 0.0, 0.75, on), BREAK_PEEL);
  EXPECT_EQ(mech(0.0, 0.5, 1e6, on), BREAK_RUPTURE);
  // a beam with inv_eps = 0 never breaks
  EXPECT_EQ(break_mechanism(1.0, 3.0, 3.0, 1e6, 0.0, on), BREAK_NONE);
  // bending under compression: only with crush
  BreakParams crush = on;
  crush.crush = 1;
  EXPECT_EQ(mech(-0.25, 1.0, 0.0, on), BREAK_NONE);
  EXPECT_EQ(mech(-0.25, 1.0, 0.0, crush), BREAK_RUPTURE);
  // the recorded measure: rupture measure of a rupture, the pull of a peel
  EXPECT_EQ(break_measure(BREAK_RUPTURE, 0.125, 0.375, 0.0, 0.75, ie, on), 1.0);
  EXPECT_EQ(break_measure(BREAK_RUPTURE, 0.5, 0.0, 0.0, 0.0, ie, on), 4.0);
  EXPECT_EQ(break_measure(BREAK_PEEL, 0.0, 0.0, 0.0, 0.75, ie, on), 0.75);
  EXPECT_EQ(break_measures(0.125, 0.375, 0.0, 0.75, ie, on).peel, 3.0);
}

// The criticality fix beam/break reports: 1 at each criterion's threshold (below it just
// below), the larger of the two measures, 0 for a beam that never breaks.
TEST(BeamBreak, CriticalityIsOneAtTheThresholds)
{
  const double ie = 4.0;
  const BreakParams on = break_params(2.0, 1.0, true, 3.0, 1.0, 0.0, false);
  BreakParams off = on;
  off.peel = 0;
  off.inv_peel_coef = 0.0;
  auto crit = [&](double strain, double phi, double pull, const BreakParams &p, double inv_eps = 4.0) {
    return break_criticality(break_measures(strain, phi, -0.5 * phi, pull, inv_eps, p), p);
  };
  EXPECT_EQ(crit(0.25, 0.0, 0.0, on), 1.0);        // tension: (strain ie)^2
  EXPECT_LT(crit(below(0.25), 0.0, 0.0, on), 1.0);
  EXPECT_EQ(crit(0.125, 0.375, 0.0, on), 1.0);     // tension plus bending
  EXPECT_EQ(crit(0.0, 0.0, 0.75, on), 1.0);        // peel: pull ie / 3
  EXPECT_LT(crit(0.0, 0.0, below(0.75), on), 1.0);
  EXPECT_EQ(crit(0.0, 0.0, 1e6, off), 0.0);        // no peeling: the pull does not count
  EXPECT_DOUBLE_EQ(crit(0.125, 0.0, 0.6, on), 0.8);    // the larger: peel 0.8 > rupture 0.25
  EXPECT_DOUBLE_EQ(crit(0.2, 0.0, 0.3, on), 0.64);     // rupture 0.64 > peel 0.4
  EXPECT_EQ(crit(1.0, 3.0, 1e6, on, 0.0), 0.0);    // inv_eps = 0: never breaks
  // >= 1 exactly where break_mechanism() breaks, on a sweep around both thresholds
  for (double s : {0.1, below(0.25), 0.25, 0.3})
    for (double q : {0.5, below(0.75), 0.75, 0.8})
      EXPECT_EQ(crit(s, 0.0, q, on) >= 1.0, break_mechanism(s, 0.0, 0.0, q, ie, on) != BREAK_NONE) << s << " " << q;
  const BreakParams none = break_params(2.0, 1.0, false, 3.0, 1.0, 0.0, false);
  EXPECT_EQ(none.inv_peel_coef, 0.0);
  EXPECT_EQ(on.inv_peel_coef, 1.0 / on.peel_coef);
}
