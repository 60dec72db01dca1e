// Unit tests of the SIMD beam loop (src/WOODBEAM/beam_batch.{h,cpp}) against the
// scalar reference mechanics of beam_timoshenko.h / beam_break.h:
//  * forces, torques and energies equal beam_state()/beam_forces() to 1e-12 relative,
//    for small and large end rotations (series path and exact atan2 path), non-unit
//    quaternions and any chord direction;
//  * the exact path is taken exactly for the beams with |tan(phi/2)| >= 0.1;
//  * the breaking criteria (one threshold 1/eps_d per beam) flag the same beams as the
//    scalar criteria;
//  * zero-stiffness (broken) beams give zero loads; an empty batch is fine.

#include "beam_batch.h"
#include "beam_break.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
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
    const BeamForces f = beam_forces(b);
    const double fs = std::hypot(f.fix, f.fiy) + std::fabs(b.N) + 1e-300;
    const double ms = std::fabs(b.Mi) + std::fabs(b.Mj) + 1e-300;
    EXPECT_NEAR(out.fx[n], f.fix, tol * fs) << "beam " << n;
    EXPECT_NEAR(out.fy[n], f.fiy, tol * fs) << "beam " << n;
    EXPECT_NEAR(out.ti[n], f.ti, tol * ms) << "beam " << n;
    EXPECT_NEAR(out.tj[n], f.tj, tol * ms) << "beam " << n;
    EXPECT_NEAR(out.energy[n], b.energy, tol * std::fabs(b.energy) + 1e-300) << "beam " << n;
  }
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

TEST(BeamBatch, BreakingCriteriaFlagTheSameBeams)
{
  for (const double rot : {0.05, 1.0}) {
    const Scene s = make_scene(2001, rot, 4);
    const int nb = s.batch.size();
    std::mt19937 g(9);
    std::uniform_real_distribution<double> U(0.0, 1.0);
    std::vector<double> inv_eps(nb), inv_rot(nb);
    const double inv_p2 = 0.5, coef = 10.0;    // peel force threshold = coef eps_d
    const double tx = std::cos(0.3), ty = std::sin(0.3);
    for (int n = 0; n < nb; n++) {
      const double eps_d = 0.005 + 0.02 * U(g);
      // some beams cannot break (0), some are too strong to rupture but can peel (eps_d = 1)
      inv_eps[n] = (n % 11 == 0) ? 0.0 : (n % 7 == 0) ? 1.0 : 1.0 / eps_d;
      inv_rot[n] = inv_eps[n] * inv_p2;
    }
    for (const int mode : {0, 1, 2}) {    // no peel, peel, peel + crush
      const bool with_peel = mode > 0, crush = mode == 2;
      BeamBatchCheck chk{inv_eps.data(), inv_p2, with_peel ? 1 : 0, coef, tx, ty, crush ? 1 : 0};
      BeamBatchOut out;
      beam_batch_forces(s.batch, 0, s.batch.size(), s.x.data(), s.q.data(), false, &chk, out);
      std::vector<char> hit(nb, 0);
      for (int n : out.hits) hit[n] = 1;
      int nrupt = 0, npeel = 0, nhit = 0, ncrush = 0;
      for (int n = 0; n < nb; n++) {
        const BeamState b = reference_state(s, n);
        const BeamForces f = beam_forces(b);
        const double rm = rupture_measure_inv(b.strain, b.phi_i, b.phi_j, inv_eps[n], inv_rot[n], crush);
        // beams that only the crush option breaks: compressed and bent past the threshold
        ncrush += b.strain < 0.0 && rupture_measure_inv(b.strain, b.phi_i, b.phi_j, inv_eps[n], inv_rot[n], true) >= 1.0;
        const double pm = inv_eps[n] > 0.0 ? peel_measure(b.N, b.ex, b.ey, tx, ty) / (coef / inv_eps[n]) : 0.0;
        if (std::fabs(rm - 1.0) < 1e-9 || std::fabs(pm - 1.0) < 1e-9) continue;    // ties
        const bool expect = rm >= 1.0 || (with_peel && pm >= 1.0);
        EXPECT_EQ(hit[n] != 0, expect) << "beam " << n << " rm " << rm << " pm " << pm;
        nrupt += rm >= 1.0;
        npeel += with_peel && rm < 1.0 && pm >= 1.0;
        nhit += hit[n];
      }
      // the test means something: both criteria fire for some beams, not for all
      EXPECT_GT(nrupt, 20);
      EXPECT_LT(nhit, nb - 20);
      if (with_peel) EXPECT_GT(npeel, 20);
      EXPECT_GT(ncrush, 20);    // crush on and off differ for many beams of the scene
    }
  }
}

TEST(BeamBatch, ChunksGiveTheSameResultsAsOnePass)
{
  const Scene s = make_scene(1000, 0.4, 5);    // a mix of series and exact beams
  const int nb = s.batch.size();
  std::vector<double> inv_eps(nb, 1.0 / 0.01);
  const BeamBatchCheck chk{inv_eps.data(), 0.01 / 0.6, 1, 1.0e11, 1.0, 0.0};
  BeamBatchOut all, part;
  beam_batch_forces(s.batch, 0, nb, s.x.data(), s.q.data(), true, &chk, all);
  std::vector<int> slow, hits;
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
    hits.insert(hits.end(), part.hits.begin(), part.hits.end());
  }
  EXPECT_EQ(slow, all.slow);
  EXPECT_EQ(hits, all.hits);
  EXPECT_GT(all.slow.size(), 100u);
  EXPECT_GT(all.hits.size(), 10u);
}
