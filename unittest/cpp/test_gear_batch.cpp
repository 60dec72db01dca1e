// Unit tests of the SIMD passes of fix gear (src/WOODBEAM/gear_batch.h) and of the
// branch-free rotation series they use (planar_rotation.h): at every instruction-set
// level this CPU runs, the same bits as the per-atom functions of gear_scheme.h and
// planar_rotation.h applied one atom at a time (the loop fix gear had before the passes).

#include "gear_batch.h"
#include "isa_level.h"
#include "planar_rotation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <vector>

using namespace WoodBeam;
using namespace WoodBeam::Gear;

namespace {

constexpr double PI = 3.14159265358979323846;
constexpr double INF = std::numeric_limits<double>::infinity();
constexpr double NaN = std::numeric_limits<double>::quiet_NaN();

bool same_bits(double a, double b)
{
  return std::memcmp(&a, &b, sizeof a) == 0;
}

// angles that probe every branch of the series: both polynomials and their boundary
// |theta/2| = 2^-5, the reduction boundary |theta/2| = pi/4, quadrants, the range
// boundary |theta/2| = 2^19, and beyond (large, infinite, NaN)
std::vector<double> probe_angles()
{
  std::vector<double> t;
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (double scale : {1e-6, 0.0625, 1.0, PI / 2, 10.0, 1e3, 1e6, 4.0 * 524288.0})
    for (int k = 0; k < 400; k++) t.push_back(scale * u(rng));
  for (double b : {0.0625, PI / 2, PI, 1.5 * PI, 2.0 * PI, 1048576.0}) {
    double lo = b, hi = b;
    for (int k = 0; k < 4; k++) {
      lo = std::nextafter(lo, 0.0);
      hi = std::nextafter(hi, INF);
      for (double a : {lo, hi, b}) {
        t.push_back(a);
        t.push_back(-a);
      }
    }
  }
  for (double a : {0.0, -0.0, 1e-300, 3e10, 1e300, INF, -INF, NaN}) t.push_back(a);
  return t;
}

// the instruction-set levels of the build, best first
std::vector<std::string> levels()
{
  std::vector<std::string> l;
  const std::string names = isa_names();
  for (size_t a = 0, b; a < names.size(); a = b + 2) {
    b = std::min(names.find(", ", a), names.size());
    l.push_back(names.substr(a, b - a));
  }
  return l;
}

// the state of n atoms, with their LAMMPS-like arrays
struct Scene {
  int n;
  std::vector<double> x, v, omega, quat, f, torque, rmass, radius;
  std::vector<int> mask;
  std::vector<signed char> flag;
  std::vector<double> s[NVAL];
  Atoms atoms()
  {
    Atoms a;
    a.n = n;
    a.x = x.data();
    a.v = v.data();
    a.omega = omega.data();
    a.quat = quat.data();
    a.f = f.data();
    a.torque = torque.data();
    a.rmass = rmass.data();
    a.radius = radius.data();
    a.mask = mask.data();
    a.flag = flag.data();
    for (int k = 0; k < NVAL; k++) a.s[k] = s[k].data();
    return a;
  }
};

// random atoms (group bit 2, damp bit 4 on about half of them if subgroups, start flags
// if starts), theta from probe_angles() on a share of them
Scene make_scene(int n, bool subgroups, bool starts, unsigned seed)
{
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0), pos(0.5, 2.0);
  const std::vector<double> probes = probe_angles();
  Scene s;
  s.n = n;
  auto fill = [&](std::vector<double> &a, int m, double scale) {
    a.resize((size_t) m);
    for (double &e : a) e = scale * u(rng);
  };
  fill(s.x, 3 * n, 10.0);
  fill(s.v, 3 * n, 1.0);
  fill(s.omega, 3 * n, 1.0);
  fill(s.quat, 4 * n, 1.0);
  fill(s.f, 3 * n, 100.0);
  fill(s.torque, 3 * n, 10.0);
  for (int k = 0; k < NVAL; k++) fill(s.s[k], n, 5.0);
  s.rmass.resize(n);
  s.radius.resize(n);
  s.mask.resize(n);
  s.flag.resize(n);
  for (int i = 0; i < n; i++) {
    s.rmass[i] = pos(rng);
    s.radius[i] = 0.1 * pos(rng);
    s.mask[i] = 1 | ((!subgroups || u(rng) > -0.6) ? 2 : 0) | ((!subgroups || u(rng) > 0.0) ? 4 : 0);
    s.flag[i] = (starts && u(rng) > 0.5) ? FLAG_START : FLAG_RUNNING;
    if (u(rng) > 0.0) s.s[TH][i] = probes[(size_t) (rng() % probes.size())];
  }
  // non-finite states in the group (blow-up measures)
  for (int i : {7, 8, 9}) s.mask[i] |= 2;
  s.s[TH][7] = INF;
  s.s[TH][8] = NaN;
  s.v[3 * 9] = -INF;
  return s;
}

PassParams params(bool all, bool exact, bool damp, bool twod)
{
  PassParams p;
  p.k = coeffs(1e-3);
  p.groupbit = all ? 1 : 2;
  p.group_all = all;
  p.exact = exact;
  p.ftm2v = 1.5;
  p.inertia = 0.5;
  p.damp = damp;
  p.twod = twod;
  p.damp_bit = 4;
  p.gamma_t = 0.3;
  p.gamma_r = 0.7;
  return p;
}

void ref_quat(double *q, double th, bool exact)
{
  if (exact) quat_from_theta(th, q);
  else
    quat_from_theta_series(th, q);
}

// the reference: the per-atom functions one atom at a time (fix gear's former loops)
void ref_predict(Scene &s, const PassParams &p)
{
  for (int i = 0; i < s.n; i++) {
    if (!(s.mask[i] & p.groupbit)) continue;
    double *X = &s.x[3 * i], *V = &s.v[3 * i], *W = &s.omega[3 * i];
    predict(p.k, X[0], V[0], s.s[AX][i], s.s[BX][i], s.s[CX][i]);
    predict(p.k, X[1], V[1], s.s[AY][i], s.s[BY][i], s.s[CY][i]);
    predict(p.k, s.s[TH][i], W[2], s.s[TA][i], s.s[TB][i], s.s[TC][i]);
    ref_quat(&s.quat[4 * i], s.s[TH][i], p.exact);
  }
}

BlowupMeasures ref_correct(Scene &s, const PassParams &p, double dt2)
{
  BlowupMeasures m;
  for (int i = 0; i < s.n; i++) {
    if (!(s.mask[i] & p.groupbit)) continue;
    double *X = &s.x[3 * i], *V = &s.v[3 * i], *W = &s.omega[3 * i];
    double *F = &s.f[3 * i], *T = &s.torque[3 * i];
    if (p.damp && (s.mask[i] & p.damp_bit)) {
      for (int d = 0; d < 3; d++) F[d] -= p.gamma_t * V[d];
      for (int d = 0; d < 3; d++) T[d] -= p.gamma_r * W[d];
    }
    if (p.twod) V[2] = F[2] = W[0] = W[1] = T[0] = T[1] = 0.0;
    const double minv = p.ftm2v / s.rmass[i];
    const double ax = F[0] * minv, ay = F[1] * minv;
    const double at = T[2] * minv / (p.inertia * s.radius[i] * s.radius[i]);
    double *S[NVAL];
    for (int k = 0; k < NVAL; k++) S[k] = &s.s[k][i];
    if (s.flag[i] == FLAG_START) {
      start_jerk(p.k, ax, X[0], V[0], *S[AX], *S[BX]);
      start_jerk(p.k, ay, X[1], V[1], *S[AY], *S[BY]);
      start_jerk(p.k, at, *S[TH], W[2], *S[TA], *S[TB]);
      s.flag[i] = FLAG_RUNNING;
    }
    correct(p.k, ax, X[0], V[0], *S[AX], *S[BX], *S[CX]);
    correct(p.k, ay, X[1], V[1], *S[AY], *S[BY], *S[CY]);
    correct(p.k, at, *S[TH], W[2], *S[TA], *S[TB], *S[TC]);
    ref_quat(&s.quat[4 * i], *S[TH], p.exact);
    if (!std::isfinite(X[0] + X[1] + V[0] + V[1] + W[2] + *S[TH])) {
      m.nonfinite += 1.0;
      continue;
    }
    const double rv2 = (V[0] * V[0] + V[1] * V[1]) * dt2 / (s.radius[i] * s.radius[i]);
    m.runaway2 = std::fmax(m.runaway2, std::fmax(rv2, W[2] * W[2] * dt2));
  }
  return m;
}

void expect_same(const std::vector<double> &a, const std::vector<double> &b, const char *what,
                 int stride, const std::string &level)
{
  ASSERT_EQ(a.size(), b.size());
  int bad = 0;
  for (size_t k = 0; k < a.size(); k++)
    if (!same_bits(a[k], b[k]) && bad++ < 5)
      ADD_FAILURE() << level << ": " << what << " of atom " << k / stride << "[" << k % stride
                    << "]: " << a[k] << " != " << b[k];
}

void expect_same_scene(const Scene &a, const Scene &b, const std::string &level)
{
  expect_same(a.x, b.x, "x", 3, level);
  expect_same(a.v, b.v, "v", 3, level);
  expect_same(a.omega, b.omega, "omega", 3, level);
  expect_same(a.quat, b.quat, "quat", 4, level);
  expect_same(a.f, b.f, "f", 3, level);
  expect_same(a.torque, b.torque, "torque", 3, level);
  for (int k = 0; k < NVAL; k++) expect_same(a.s[k], b.s[k], "Gear state", 1, level);
  EXPECT_EQ(a.flag, b.flag) << level;
}

}    // namespace

// the branch-free series: the bits of quat_from_theta_series() in its range, false beyond
TEST(GearBatch, BranchFreeSeriesIsTheSeries)
{
  int in = 0, out = 0;
  for (double t : probe_angles()) {
    double q[4], c, s;
    quat_from_theta_series(t, q);
    const bool ok = cos_sin_half_branchless(t, c, s);
    EXPECT_EQ(ok, std::fabs(0.5 * t) <= SERIES_MAX_HALF_ANGLE) << "theta = " << t;
    if (!ok) {
      out++;
      continue;
    }
    in++;
    EXPECT_TRUE(same_bits(c, q[0]) && same_bits(s, q[3]))
        << "theta = " << t << ": " << c << " " << s << " against " << q[0] << " " << q[3];
  }
  EXPECT_GT(in, 3000);
  EXPECT_GE(out, 150);    // beyond 2^20, 3e10, 1e300, inf, NaN
}

// predictor and corrector (with and without check) of every case (group all or not,
// start jerks pending, series or exact, drag, 2d) at every level this CPU runs: the
// reference's bits
TEST(GearBatch, PassesAreThePerAtomFunctionsAtEveryLevel)
{
  const std::string best = isa_name();
  EXPECT_EQ(isa_select("no-such-level"), -2);
  int ran = 0;
  for (const std::string &name : levels()) {
    if (isa_select(name.c_str()) == -1) {
      std::printf("[ level    ] %s: this CPU cannot run it, not tested\n", name.c_str());
      continue;
    }
    ASSERT_STREQ(isa_name(), name.c_str());
    std::printf("[ level    ] %s\n", name.c_str());
    ran++;
    for (int c = 0; c < 32; c++) {
      const bool all = c & 1, starts = c & 2, exact = c & 4, damp = c & 8, twod = c & 16;
      const PassParams p = params(all, exact, damp, twod);
      const std::string what = name + (all ? " all" : " subgroups") + (starts ? " starts" : "") +
          (exact ? " exact" : " series") + (damp ? " damp" : "") + (twod ? " 2d" : "");
      Scene ref = make_scene(1003, !all, starts, 17 + c), simd = ref;
      ref_predict(ref, p);
      predict_atoms(simd.atoms(), p);
      expect_same_scene(ref, simd, what + " predictor");
      for (const bool check : {false, true}) {
        Scene r = ref, s = ref;
        const double dt2 = 1e-6;
        const BlowupMeasures mr = ref_correct(r, p, dt2);
        const BlowupMeasures ms = correct_atoms(s.atoms(), p, check, dt2);
        expect_same_scene(r, s, what + (check ? " corrector check" : " corrector"));
        if (check) {
          EXPECT_GT(mr.nonfinite, 0.0) << what;    // the probes include inf and NaN
          EXPECT_EQ(ms.nonfinite, mr.nonfinite) << what;
          EXPECT_TRUE(same_bits(ms.runaway2, mr.runaway2)) << what << ": " << ms.runaway2 << " " << mr.runaway2;
        }
      }
    }
  }
  EXPECT_GE(ran, 1);
  isa_select(best.c_str());
}

// the fused pass (corrector, then the next step's predictor in the same loop) of every
// case without start jerks at every level: the bits of the corrector pass followed by the
// predictor pass, the same blow-up measures; f and torque as the force computation left
// them (the drag is not stored)
TEST(GearBatch, FusedPassIsCorrectorThenPredictorAtEveryLevel)
{
  const std::string best = isa_name();
  int ran = 0;
  for (const std::string &name : levels()) {
    if (isa_select(name.c_str()) == -1) continue;
    ran++;
    for (int c = 0; c < 16; c++) {
      const bool all = c & 1, exact = c & 2, damp = c & 4, twod = c & 8;
      const PassParams p = params(all, exact, damp, twod);
      const std::string what = name + (all ? " all" : " subgroups") + (exact ? " exact" : " series") +
          (damp ? " damp" : "") + (twod ? " 2d" : "");
      const Scene start = make_scene(1003, !all, false, 41 + c);
      for (const bool check : {false, true}) {
        Scene two = start, one = start;
        const double dt2 = 1e-6;
        const BlowupMeasures m2 = correct_atoms(two.atoms(), p, check, dt2);
        predict_atoms(two.atoms(), p);
        const BlowupMeasures m1 = correct_predict_atoms(one.atoms(), p, check, dt2);
        two.f = start.f;
        two.torque = start.torque;
        expect_same_scene(two, one, what + (check ? " fused check" : " fused"));
        if (check) {
          EXPECT_GT(m2.nonfinite, 0.0) << what;
          EXPECT_EQ(m1.nonfinite, m2.nonfinite) << what;
          EXPECT_TRUE(same_bits(m1.runaway2, m2.runaway2)) << what;
        }
      }
    }
  }
  EXPECT_GE(ran, 1);
  isa_select(best.c_str());
}
