// Unit tests of the SIMD beam loop (src/WOODBEAM/beam_batch.{h,cpp}) against the
// scalar beam of beam_timoshenko.h (beam_state(), unit rotations) and the decision of
// beam_break.h:
//  * forces, torques and energies equal beam_state() to 1e-12 relative, for small and
//    large end rotations (series path and exact atan2 path), non-unit quaternions and
//    any chord direction;
//  * the exact path is taken exactly for the beams with |tan(phi/2)| >= 0.1;
//  * the breaking decision (one threshold 1/eps_d per beam) is break_mechanism() of the
//    scalar beam; for beams within a few ulps of a threshold, the recorded candidates
//    carry the loop's own decision and values that reproduce it;
//  * zero-stiffness (broken) beams give zero loads; an empty batch is fine;
//  * the same at every instruction-set level of the build that the CPU runs.

#include "beam_batch.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

using namespace WoodBeam;

namespace {

constexpr double PI = 3.14159265358979323846;

struct Scene {
  int natoms = 0;
  std::vector<double> x, q;                     // stride 3 and 4
  BeamBatch batch;
  std::vector<BeamReference> ref;
  std::vector<BeamStiffness> k;
  std::vector<double> phi_max;                  // largest |end rotation| of each beam
};

// nb independent beams (atoms 2n, 2n+1): random reference geometry, then a random
// stretch, chord rotation and node rotations of amplitude rot (radians).
double below(double x)
{
  return std::nextafter(x, 0.0);
}

Scene make_scene(int nb, double rot, unsigned seed)
{
  std::mt19937 g(seed);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  Scene s;
  s.natoms = 2 * nb;
  s.x.assign(3 * s.natoms, 0.0);
  s.q.assign(4 * s.natoms, 0.0);
  const BeamSection sec = beam_section(1.0e4, 4.0e3, 2.0, 80.0);
  for (int n = 0; n < nb; n++) {
    const int i = 2 * n, j = 2 * n + 1;
    // reference state
    const double L = 15.0 + 10.0 * (U(g) + 1.0), a0 = PI * U(g);
    const double ti0 = PI * U(g), tj0 = PI * U(g);
    const double xi = 100.0 * U(g), yi = 100.0 * U(g);
    BeamReference r = beam_reference(L * std::cos(a0), L * std::sin(a0), std::cos(ti0),
                                     std::sin(ti0), std::cos(tj0), std::sin(tj0));
    s.ref.push_back(r);
    s.k.push_back(beam_stiffness(sec, r.L));
    s.batch.add(i, j, r, s.k.back());
    // deformed state: chord turned by psi, stretched; nodes turned by psi + phi
    const double psi = PI * U(g), strain = 0.02 * U(g);
    const double phi_i = rot * U(g), phi_j = rot * U(g);
    const double l = L * (1.0 + strain);
    s.x[3 * i] = xi;
    s.x[3 * i + 1] = yi;
    s.x[3 * j] = xi + l * std::cos(a0 + psi);
    s.x[3 * j + 1] = yi + l * std::sin(a0 + psi);
    const double th[2] = {ti0 + psi + phi_i, tj0 + psi + phi_j};
    for (int e = 0; e < 2; e++) {
      const double scale = 1.0 + 1.0e-3 * U(g);    // not normalised
      s.q[4 * (i + e)] = scale * std::cos(0.5 * th[e]);
      s.q[4 * (i + e) + 3] = scale * std::sin(0.5 * th[e]);
    }
    s.phi_max.push_back(std::max(std::fabs(phi_i), std::fabs(phi_j)));
  }
  return s;
}

BeamState reference_state(const Scene &s, int n)
{
  const int i = s.batch.i[n], j = s.batch.j[n];
  double ci, si, cj, sj;
  quat_to_cs(&s.q[4 * i], ci, si);
  quat_to_cs(&s.q[4 * j], cj, sj);
  return beam_state(s.k[n], s.ref[n], s.x[3 * j] - s.x[3 * i], s.x[3 * j + 1] - s.x[3 * i + 1],
                    ci, si, cj, sj);
}

void expect_same_loads(const Scene &s, const BeamBatchOut &out, double tol)
{
  for (int n = 0; n < s.batch.size(); n++) {
    const BeamState b = reference_state(s, n);
    const double fs = std::hypot(b.fx, b.fy) + std::fabs(b.N) + 1e-300;
    const double ms = std::fabs(b.Mi) + std::fabs(b.Mj) + 1e-300;
    EXPECT_NEAR(out.fx[n], b.fx, tol * fs) << "beam " << n;
    EXPECT_NEAR(out.fy[n], b.fy, tol * fs) << "beam " << n;
    EXPECT_NEAR(out.ti[n], b.ti, tol * ms) << "beam " << n;
    EXPECT_NEAR(out.tj[n], b.tj, tol * ms) << "beam " << n;
    EXPECT_NEAR(out.energy[n], b.energy, tol * std::fabs(b.energy) + 1e-300) << "beam " << n;
  }
}

// the peel load of the scalar beam n: N |e.t|
double pull_of(const Scene &s, const BeamState &b, int n, double tx, double ty)
{
  const int i = s.batch.i[n], j = s.batch.j[n];
  return peel_measure(b.N, (s.x[3 * j] - s.x[3 * i]) * b.linv, (s.x[3 * j + 1] - s.x[3 * i + 1]) * b.linv, tx, ty);
}

BreakParams params(double inv_p2, bool peel, double coef, double tx, double ty, bool crush)
{
  BreakParams p;
  p.inv_p2 = inv_p2;
  p.peel = peel ? 1 : 0;
  p.peel_coef = coef;
  p.tx = tx;
  p.ty = ty;
  p.crush = crush ? 1 : 0;
  return p;
}

}    // namespace

TEST(BeamBatch, SmallRotationsMatchScalarMechanics)
{
  const Scene s = make_scene(1003, 0.15, 1);    // odd count: the SIMD remainder too
  BeamBatchOut out;
  beam_batch_forces(s.batch, 0, s.batch.size(), s.x.data(), s.q.data(), true, nullptr, out);
  expect_same_loads(s, out, 1e-12);
  EXPECT_TRUE(out.slow.empty());
  EXPECT_TRUE(out.hits.empty());
}

TEST(BeamBatch, LargeRotationsTakeTheExactPath)
{
  const Scene s = make_scene(777, 3.0, 2);    // end rotations up to 3 rad
  BeamBatchOut out;
  beam_batch_forces(s.batch, 0, s.batch.size(), s.x.data(), s.q.data(), true, nullptr, out);
  expect_same_loads(s, out, 1e-12);
  // exact path <=> |tan(phi/2)| >= 0.1 at one end, i.e. |phi| >= 2 atan(0.1) = 0.19934
  const double lim = 2.0 * std::atan(0.1);
  std::vector<char> slow(s.batch.size(), 0);
  for (int n : out.slow) slow[n] = 1;
  int nslow = 0;
  for (int n = 0; n < s.batch.size(); n++) {
    if (std::fabs(s.phi_max[n] - lim) < 1e-9) continue;    // ties at round-off
    EXPECT_EQ(slow[n] != 0, s.phi_max[n] >= lim) << "beam " << n << " phi " << s.phi_max[n];
    nslow += slow[n];
  }
  EXPECT_GT(nslow, 600);    // ~93 % of the beams have an end beyond 0.2 rad
}

TEST(BeamBatch, ZeroStiffnessAndEmpty)
{
  Scene s = make_scene(20, 0.1, 3);
  for (int n = 0; n < 20; n += 3) s.batch.zero_stiffness(n);
  BeamBatchOut out;
  beam_batch_forces(s.batch, 0, s.batch.size(), s.x.data(), s.q.data(), true, nullptr, out);
  for (int n = 0; n < 20; n += 3) {
    EXPECT_EQ(out.fx[n], 0.0);
    EXPECT_EQ(out.fy[n], 0.0);
    EXPECT_EQ(out.ti[n], 0.0);
    EXPECT_EQ(out.tj[n], 0.0);
    EXPECT_EQ(out.energy[n], 0.0);
  }
  EXPECT_NE(out.fx[1], 0.0);
  BeamBatch empty;
  beam_batch_forces(empty, 0, 0, nullptr, nullptr, true, nullptr, out);
  EXPECT_TRUE(out.slow.empty());
  EXPECT_TRUE(out.hits.empty());
}

TEST(BeamBatch, BreakingDecisionIsBreakMechanismOfTheBeam)
{
  for (const double rot : {0.05, 1.0}) {
    const Scene s = make_scene(2001, rot, 4);
    const int nb = s.batch.size();
    std::mt19937 g(9);
    std::uniform_real_distribution<double> U(0.0, 1.0);
    std::vector<double> inv_eps(nb);
    const double inv_p2 = 0.5, coef = 10.0;    // peel force threshold = coef eps_d
    const double tx = std::cos(0.3), ty = std::sin(0.3);
    for (int n = 0; n < nb; n++) {
      const double eps_d = 0.005 + 0.02 * U(g);
      // some beams cannot break (0), some are too strong to rupture but can peel (eps_d = 1)
      inv_eps[n] = (n % 11 == 0) ? 0.0 : (n % 7 == 0) ? 1.0 : 1.0 / eps_d;
    }
    for (const int mode : {0, 1, 2}) {    // no peel, peel, peel + crush
      const BreakParams bp = params(inv_p2, mode > 0, coef, tx, ty, mode == 2);
      BreakParams crush = bp;
      crush.crush = 1;
      const BreakCheckRequest chk{bp, inv_eps.data()};
      BeamBatchOut out;
      beam_batch_forces(s.batch, 0, s.batch.size(), s.x.data(), s.q.data(), false, &chk, out);
      std::vector<int> hit(nb, BREAK_NONE);
      for (const BreakCandidate &h : out.hits) hit[h.bond] = h.mechanism;
      int nmech[3] = {0, 0, 0}, ncrush = 0;
      for (int n = 0; n < nb; n++) {
        const BeamState b = reference_state(s, n);
        const double pull = pull_of(s, b, n, tx, ty);
        const BreakMeasures m = break_measures(b.strain, b.phi_i, b.phi_j, pull, inv_eps[n], bp);
        // beams that only the crush option breaks: compressed and bent past the threshold
        ncrush += b.strain < 0.0 && break_mechanism(b.strain, b.phi_i, b.phi_j, 0.0, inv_eps[n], crush) == BREAK_RUPTURE;
        if (std::fabs(m.rupture - 1.0) < 1e-9 || std::fabs(m.peel / coef - 1.0) < 1e-9) continue;    // ties
        const BreakMechanism expect = break_mechanism(b.strain, b.phi_i, b.phi_j, pull, inv_eps[n], bp);
        EXPECT_EQ(hit[n], expect) << "beam " << n << " rupture " << m.rupture << " peel " << m.peel;
        EXPECT_EQ((int) out.flag[n] >> 1, hit[n]) << "beam " << n;
        nmech[expect]++;
      }
      // the test means something: both criteria fire for some beams, not for all
      EXPECT_GT(nmech[BREAK_RUPTURE], 20);
      EXPECT_GT(nmech[BREAK_NONE], 20);
      if (mode > 0) EXPECT_GT(nmech[BREAK_PEEL], 20);
      EXPECT_GT(ncrush, 20);    // crush on and off differ for many beams of the scene
    }
  }
}

namespace {

// the smallest 1/eps_d at which a beam's values meet pred (monotone in 1/eps_d), from a guess
template <class Pred> double smallest_meeting(Pred pred, double ie)
{
  while (pred(ie)) ie = below(ie);
  while (!pred(ie)) ie = std::nextafter(ie, 1e300);
  return ie;
}

// The beams (the loop's values, h) each at 1/eps_d = ie0 (1 + k ulp), k = -K..K, in one
// batch: the decision of the loop on both sides of ie0 (lo below, hi at and above) is
// break_mechanism() of those values, and the candidates record it.
void check_threshold_scan(const Scene &s0, const std::vector<BreakCandidate> &beams,
                          const std::vector<double> &ie0, const BreakParams &bp, int lo, int hi)
{
  constexpr int K = 6;
  Scene s = s0;
  s.batch.clear();
  std::vector<double> inv_eps;
  std::vector<int> expect;
  for (size_t k = 0; k < beams.size(); k++) {
    const BreakCandidate &h = beams[k];
    double ie = ie0[k];
    for (int u = 0; u < K; u++) ie = below(ie);
    for (int u = -K; u <= K; u++, ie = std::nextafter(ie, 1e300)) {
      s.batch.add(s0.batch.i[h.bond], s0.batch.j[h.bond], s0.ref[h.bond], s0.k[h.bond]);
      inv_eps.push_back(ie);
      expect.push_back(break_mechanism(h.strain, h.phi_i, h.phi_j, h.pull, ie, bp));
    }
  }
  const BreakCheckRequest chk{bp, inv_eps.data()};
  BeamBatchOut out;
  beam_batch_forces(s.batch, 0, s.batch.size(), s.x.data(), s.q.data(), true, &chk, out);
  std::vector<int> rec(s.batch.size(), BREAK_NONE);
  for (const BreakCandidate &h : out.hits) {
    rec[h.bond] = h.mechanism;
    // the recorded values reproduce the recorded decision, and are the loop's
    EXPECT_EQ(break_mechanism(h.strain, h.phi_i, h.phi_j, h.pull, inv_eps[h.bond], bp), h.mechanism)
        << "entry " << h.bond;
    EXPECT_EQ(h.measure, break_measure((BreakMechanism) h.mechanism, h.strain, h.phi_i, h.phi_j, h.pull,
                                       inv_eps[h.bond], bp));
    EXPECT_EQ(h.i1, s.batch.i[h.bond]);
    EXPECT_EQ(h.i2, s.batch.j[h.bond]);
    EXPECT_EQ(h.energy, out.energy[h.bond]);
  }
  EXPECT_FALSE(out.slow.empty());    // both paths are among the beams
  int nlo = 0, nhi = 0;
  for (size_t n = 0; n < rec.size(); n++) {
    // the loop's decision (its flag), the recorded mechanism and break_mechanism() agree
    EXPECT_EQ(rec[n], expect[n]) << "entry " << n;
    EXPECT_EQ((int) out.flag[n] >> 1, rec[n]) << "entry " << n;
    nlo += rec[n] == lo;
    nhi += rec[n] == hi;
  }
  // both sides of the threshold: K entries below it and K + 1 at or above, per beam
  EXPECT_EQ(nlo, (int) (K * beams.size()));
  EXPECT_EQ(nhi, (int) ((K + 1) * beams.size()));
}

}    // namespace

// Beams within a few ulps of the rupture threshold (peel off; peel met as well) and of
// the peel threshold (rupture far): the loop's decision on either side is exactly
// break_mechanism() of the values it records, and the candidates carry that decision.
static void recorded_mechanism_scan()
{
  const Scene s0 = make_scene(60, 0.35, 6);    // series and exact-path beams
  const int nb0 = s0.batch.size();
  const double inv_p2 = 0.5, tx = std::cos(0.3), ty = std::sin(0.3);
  const BreakParams peel_off = params(inv_p2, false, 0.0, tx, ty, false);
  // the loop's own values of every tensile beam: they all break at a huge 1/eps_d
  const std::vector<double> huge(nb0, 1e9);
  const BreakCheckRequest all{params(inv_p2, true, 1.0, tx, ty, false), huge.data()};
  BeamBatchOut first;
  beam_batch_forces(s0.batch, 0, nb0, s0.x.data(), s0.q.data(), true, &all, first);
  // tensile beams: 1/eps_d at which the rupture measure of those values reaches 1
  std::vector<BreakCandidate> beams;
  std::vector<double> ie_rupture, ie_peel;
  for (const BreakCandidate &h : first.hits) {
    if (h.strain <= 0.0 || h.pull <= 0.0) continue;
    const double a = h.strain * h.strain, c = std::max(std::fabs(h.phi_i), std::fabs(h.phi_j)) * inv_p2;
    const double guess = 2.0 / (c + std::sqrt(c * c + 4.0 * a));    // root of a ie^2 + c ie = 1
    beams.push_back(h);
    ie_rupture.push_back(smallest_meeting(
        [&](double x) { return break_mechanism(h.strain, h.phi_i, h.phi_j, 0.0, x, peel_off) != BREAK_NONE; },
        guess));
  }
  ASSERT_GT(beams.size(), 20u);
  // peel coefficient: every beam peels at half its rupture threshold or earlier
  double coef = 1e300;
  for (size_t k = 0; k < beams.size(); k++) coef = std::min(coef, 0.5 * beams[k].pull * ie_rupture[k]);
  const BreakParams peel_on = params(inv_p2, true, coef, tx, ty, false);
  for (const BreakCandidate &h : beams)
    ie_peel.push_back(smallest_meeting(
        [&](double x) { return break_mechanism(h.strain, h.phi_i, h.phi_j, h.pull, x, peel_on) == BREAK_PEEL; },
        coef / h.pull));
  check_threshold_scan(s0, beams, ie_rupture, peel_off, BREAK_NONE, BREAK_RUPTURE);
  check_threshold_scan(s0, beams, ie_rupture, peel_on, BREAK_PEEL, BREAK_RUPTURE);
  check_threshold_scan(s0, beams, ie_peel, peel_on, BREAK_NONE, BREAK_PEEL);
}

TEST(BeamBatch, RecordedMechanismIsTheLoopDecision)
{
  recorded_mechanism_scan();
}

// Every instruction-set level of the build that this CPU runs (beam_batch_select_isa):
// loads to 1e-12 of the scalar beam, for the series and the exact path, and the recorded
// decisions; a level the CPU cannot run is refused (-1) and said, an unknown name (-2).
TEST(BeamBatch, EveryLevelThisCpuRuns)
{
  std::vector<std::string> levels;
  std::string names = beam_batch_isa_names();
  for (size_t a = 0, b; a < names.size(); a = b + 2) {
    b = std::min(names.find(", ", a), names.size());
    levels.push_back(names.substr(a, b - a));
  }
  ASSERT_FALSE(levels.empty());
  EXPECT_EQ(levels.back(), "default");
  const std::string best = beam_batch_isa();
  EXPECT_EQ(beam_batch_select_isa("no-such-level"), -2);
  EXPECT_EQ(best, beam_batch_isa());
  int ran = 0;
  for (const std::string &name : levels) {
    const int err = beam_batch_select_isa(name.c_str());
    if (err == -1) {
      std::printf("[ level    ] %s: this CPU cannot run it, not tested\n", name.c_str());
      EXPECT_NE(name, best);
      continue;
    }
    ASSERT_EQ(err, 0) << name;
    EXPECT_EQ(name, beam_batch_isa());
    if (ran++ == 0) EXPECT_EQ(name, best);    // the automatic choice: the best level that runs
    std::printf("[ level    ] %s\n", name.c_str());
    for (const double rot : {0.15, 3.0}) {
      const Scene s = make_scene(1003, rot, 11);
      BeamBatchOut out;
      beam_batch_forces(s.batch, 0, s.batch.size(), s.x.data(), s.q.data(), true, nullptr, out);
      expect_same_loads(s, out, 1e-12);
    }
    recorded_mechanism_scan();
  }
  EXPECT_GE(ran, 1);
  EXPECT_EQ(beam_batch_select_isa(nullptr), 0);
  EXPECT_EQ(best, beam_batch_isa());
}

TEST(BeamBatch, ChunksGiveTheSameResultsAsOnePass)
{
  const Scene s = make_scene(1000, 0.4, 5);    // a mix of series and exact beams
  const int nb = s.batch.size();
  std::vector<double> inv_eps(nb, 1.0 / 0.01);
  const BreakCheckRequest chk{params(0.01 / 0.6, true, 1.0e11, 1.0, 0.0, false), inv_eps.data()};
  BeamBatchOut all, part;
  beam_batch_forces(s.batch, 0, nb, s.x.data(), s.q.data(), true, &chk, all);
  std::vector<int> slow, hits, mech;
  for (int first = 0; first < nb; first += 37) {
    const int last = std::min(nb, first + 37);
    beam_batch_forces(s.batch, first, last, s.x.data(), s.q.data(), true, &chk, part);
    for (int n = first; n < last; n++) {
      EXPECT_EQ(part.fx[n - first], all.fx[n]);
      EXPECT_EQ(part.fy[n - first], all.fy[n]);
      EXPECT_EQ(part.ti[n - first], all.ti[n]);
      EXPECT_EQ(part.tj[n - first], all.tj[n]);
      EXPECT_EQ(part.energy[n - first], all.energy[n]);
    }
    slow.insert(slow.end(), part.slow.begin(), part.slow.end());
    for (const BreakCandidate &h : part.hits) {
      hits.push_back(h.bond);
      mech.push_back(h.mechanism);
    }
  }
  EXPECT_EQ(slow, all.slow);
  std::vector<int> all_hits, all_mech;
  for (const BreakCandidate &h : all.hits) {
    all_hits.push_back(h.bond);
    all_mech.push_back(h.mechanism);
  }
  EXPECT_EQ(hits, all_hits);
  EXPECT_EQ(mech, all_mech);
  EXPECT_GT(all.slow.size(), 100u);
  EXPECT_GT(all.hits.size(), 10u);
}
