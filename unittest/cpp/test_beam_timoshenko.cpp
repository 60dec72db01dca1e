// Unit tests of the pure 2D corotational Timoshenko beam (src/WOODBEAM/beam_timoshenko.h).
//
//  * forces and torques are -dU/d(x, y, theta) (central differences on a deformed patch
//    of honeycomb, relative error < 1e-6);
//  * rigid translations and rotations (up to 180 degrees) give zero load, to round-off
//    relative to the load of 1% strain;
//  * the linearisation at the stress-free state is the standard Timoshenko element
//    (matrix written out independently here) for any beam direction;
//  * one beam clamped at i: tip flexibility = Timoshenko cantilever (P L^3/3EI + P L/GA ...);
//  * relabelling i <-> j, quaternion helpers, energy >= 0, Gershgorin bound.

#include "beam_timoshenko.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <vector>

using namespace WoodBeam;

namespace {

constexpr double PI = 3.14159265358979323846;

struct Node {
  double x, y, th;
};
struct Beam {
  int i, j;    // i < j
  BeamReference ref;
  BeamStiffness k;
};

struct Frame {
  std::vector<Node> ref;    // stress-free state
  std::vector<Beam> beams;
  double E = 1000.0, G = 400.0, w = 2.0, depth = 1.5;

  void finalize()
  {
    for (auto &b : beams) {
      const Node &a = ref[b.i], &c = ref[b.j];
      b.ref = beam_reference(c.x - a.x, c.y - a.y, std::cos(a.th), std::sin(a.th), std::cos(c.th),
                             std::sin(c.th));
      b.k = beam_stiffness(E, G, w, depth, b.ref.L);
    }
  }

  double energy(const std::vector<Node> &s) const
  {
    double e = 0.0;
    for (const auto &b : beams) {
      const Node &a = s[b.i], &c = s[b.j];
      e += beam_state(b.k, b.ref, c.x - a.x, c.y - a.y, std::cos(a.th), std::sin(a.th),
                      std::cos(c.th), std::sin(c.th))
               .energy;
    }
    return e;
  }

  // loads (fx, fy, tz) per node
  std::vector<std::array<double, 3>> loads(const std::vector<Node> &s) const
  {
    std::vector<std::array<double, 3>> f(s.size(), {0.0, 0.0, 0.0});
    for (const auto &b : beams) {
      const Node &a = s[b.i], &c = s[b.j];
      const BeamState st = beam_state(b.k, b.ref, c.x - a.x, c.y - a.y, std::cos(a.th),
                                      std::sin(a.th), std::cos(c.th), std::sin(c.th));
      f[b.i][0] += st.fx;
      f[b.i][1] += st.fy;
      f[b.i][2] += st.ti;
      f[b.j][0] -= st.fx;
      f[b.j][1] -= st.fy;
      f[b.j][2] += st.tj;
    }
    return f;
  }
};

// nx x ny rectangular periods of a honeycomb (h, l, theta), non-periodic patch;
// nodes get random reference rotations so that theta_0 != 0 is exercised.
Frame honeycomb(int nx, int ny, double l, double h, double theta_deg, std::mt19937_64 &rng)
{
  const double th = theta_deg * PI / 180.0, lc = l * std::cos(th), ls = l * std::sin(th);
  const double ax = 2 * lc, ay = 2 * (h + ls);
  const double bx[4] = {0, 0, lc, lc}, by[4] = {0, h, h + ls, 2 * h + ls};
  const int walls[6][4] = {{0, 1, 0, 0}, {2, 3, 0, 0}, {1, 2, 0, 0}, {1, 2, -1, 0},
                           {3, 0, 1, 1}, {3, 0, 0, 1}};
  std::uniform_real_distribution<double> u(-PI, PI);
  Frame f;
  auto idx = [&](int i, int j, int k) { return (j * nx + i) * 4 + k; };
  f.ref.resize(4 * nx * ny);
  for (int j = 0; j < ny; j++)
    for (int i = 0; i < nx; i++)
      for (int k = 0; k < 4; k++) f.ref[idx(i, j, k)] = {bx[k] + i * ax, by[k] + j * ay, u(rng)};
  for (int j = 0; j < ny; j++)
    for (int i = 0; i < nx; i++)
      for (const auto &w : walls) {
        const int i2 = i + w[2], j2 = j + w[3];
        if (i2 < 0 || i2 >= nx || j2 < 0 || j2 >= ny) continue;
        const int a = idx(i, j, w[0]), b = idx(i2, j2, w[1]);
        f.beams.push_back({std::min(a, b), std::max(a, b), {}, {}});
      }
  f.finalize();
  return f;
}

std::vector<Node> perturb(const std::vector<Node> &r, double dx, double dth, std::mt19937_64 &rng)
{
  std::normal_distribution<double> n(0.0, 1.0);
  std::vector<Node> s = r;
  for (auto &p : s) {
    p.x += dx * n(rng);
    p.y += dx * n(rng);
    p.th += dth * n(rng);
  }
  return s;
}

std::vector<Node> rigid(const std::vector<Node> &r, double alpha, double tx, double ty, double cx,
                        double cy)
{
  const double c = std::cos(alpha), s = std::sin(alpha);
  std::vector<Node> out = r;
  for (auto &p : out) {
    const double x = p.x - cx, y = p.y - cy;
    p.x = cx + c * x - s * y + tx;
    p.y = cy + s * x + c * y + ty;
    p.th += alpha;
  }
  return out;
}

// force of 1% strain and moment of 1% (0.01 rad) end rotation: the load scales
double force_scale(const Frame &f)
{
  return f.E * f.w * f.depth * 0.01;
}
double moment_scale(const Frame &f)
{
  double m = 0.0;
  for (const auto &b : f.beams) m = std::max(m, b.k.kb * 0.01);
  return m;
}

// Standard linear Timoshenko element in local coordinates (u_i, v_i, phi_i, u_j, v_j, phi_j),
// written independently of beam_timoshenko.h.
std::array<std::array<double, 6>, 6> linear_element(double E, double G, double w, double D,
                                                    double L)
{
  const double A = w * D, I = D * w * w * w / 12.0, P = 12.0 * E * I / (G * A * L * L);
  const double c = E * I / (L * L * L * (1.0 + P)), a = E * A / L;
  std::array<std::array<double, 6>, 6> K{};
  K[0][0] = K[3][3] = a;
  K[0][3] = K[3][0] = -a;
  const double kb[4][4] = {{12, 6 * L, -12, 6 * L},
                           {6 * L, (4 + P) * L * L, -6 * L, (2 - P) * L * L},
                           {-12, -6 * L, 12, -6 * L},
                           {6 * L, (2 - P) * L * L, -6 * L, (4 + P) * L * L}};
  const int id[4] = {1, 2, 4, 5};
  for (int r = 0; r < 4; r++)
    for (int s = 0; s < 4; s++) K[id[r]][id[s]] = c * kb[r][s];
  return K;
}

}    // namespace

// ---------------------------------------------------------------------------

TEST(BeamTimoshenko, ForcesAreMinusEnergyGradient)
{
  std::mt19937_64 rng(12345);
  for (int trial = 0; trial < 5; trial++) {
    const double l = 10.0;
    Frame f = honeycomb(2, 2, l, 1.5 * l, 12.0, rng);
    f.w = (trial % 2) ? 4.0 : 1.0;    // thick walls: shear matters
    f.finalize();
    const std::vector<Node> s = perturb(f.ref, 0.05 * l, 0.2, rng);
    const auto F = f.loads(s);
    double fmax = 0.0, tmax = 0.0, ferr = 0.0, terr = 0.0;
    for (size_t n = 0; n < s.size(); n++) {
      fmax = std::max({fmax, std::fabs(F[n][0]), std::fabs(F[n][1])});
      tmax = std::max(tmax, std::fabs(F[n][2]));
    }
    for (size_t n = 0; n < s.size(); n++)
      for (int d = 0; d < 3; d++) {
        const double h = (d < 2) ? 1e-5 * l : 1e-5;
        std::vector<Node> sp = s, sm = s;
        double *pp = (d == 0) ? &sp[n].x : (d == 1) ? &sp[n].y : &sp[n].th;
        double *pm = (d == 0) ? &sm[n].x : (d == 1) ? &sm[n].y : &sm[n].th;
        *pp += h;
        *pm -= h;
        const double fd = -(f.energy(sp) - f.energy(sm)) / (2 * h);
        if (d < 2)
          ferr = std::max(ferr, std::fabs(fd - F[n][d]));
        else
          terr = std::max(terr, std::fabs(fd - F[n][d]));
      }
    EXPECT_LT(ferr / fmax, 1e-6) << "trial " << trial;
    EXPECT_LT(terr / tmax, 1e-6) << "trial " << trial;
    // and the loads are not trivially small: a 5% / 0.2 rad deformation is loaded
    EXPECT_GT(fmax, force_scale(f));
  }
}

TEST(BeamTimoshenko, FiniteDifferenceCheckIsSensitive)
{
  // guard that the finite-difference check is sensitive: a perturbed stiffness fails it
  std::mt19937_64 rng(7);
  Frame f = honeycomb(1, 1, 10.0, 15.0, 12.0, rng);
  const std::vector<Node> s = perturb(f.ref, 0.5, 0.2, rng);
  Frame g = f;
  for (auto &b : g.beams) b.k.kc *= 1.0 + 1e-4;    // loads from g, energy from f
  const auto F = g.loads(s);
  double terr = 0.0, tmax = 0.0;
  for (size_t n = 0; n < s.size(); n++) {
    std::vector<Node> sp = s, sm = s;
    sp[n].th += 1e-5;
    sm[n].th -= 1e-5;
    terr = std::max(terr, std::fabs(-(f.energy(sp) - f.energy(sm)) / 2e-5 - F[n][2]));
    tmax = std::max(tmax, std::fabs(F[n][2]));
  }
  EXPECT_GT(terr / tmax, 1e-6);
}

TEST(BeamTimoshenko, RigidMotionsAreLoadFree)
{
  std::mt19937_64 rng(99);
  const double l = 10.0;
  Frame lat = honeycomb(3, 2, l, l, 30.0, rng);
  Frame one;
  one.ref = {{1.0, 2.0, 0.3}, {1.0 + 7.0, 2.0 - 4.0, -1.1}};
  one.beams = {{0, 1, {}, {}}};
  one.finalize();
  const double angles[] = {0.0, 1e-3, 0.5, PI / 2, 2 * PI / 3, -2 * PI / 3, PI * 179.9 / 180.0,
                           PI, -PI, -PI * 179.9 / 180.0, 3.0};
  for (const Frame *f : {&one, &lat}) {
    const double fs = force_scale(*f), ms = moment_scale(*f);
    for (double a : angles) {
      const std::vector<Node> s = rigid(f->ref, a, 3.7, -12.1, 5.0, 4.0);
      const auto F = f->loads(s);
      double fmax = 0.0, tmax = 0.0;
      for (const auto &x : F) {
        fmax = std::max({fmax, std::fabs(x[0]), std::fabs(x[1])});
        tmax = std::max(tmax, std::fabs(x[2]));
      }
      EXPECT_LT(fmax / fs, 1e-11) << "angle " << a;
      EXPECT_LT(tmax / ms, 1e-11) << "angle " << a;
      EXPECT_LT(f->energy(s), 1e-20 * fs * l) << "angle " << a;
    }
    // rotations by 2 pi + a (node rotation in an other sheet) are also load free
    std::vector<Node> s = rigid(f->ref, 0.7, 0, 0, 0, 0);
    for (auto &p : s) p.th += 2 * PI;
    for (const auto &x : f->loads(s)) EXPECT_LT(std::fabs(x[2]) / ms, 1e-11);
  }
  // a non-rigid perturbation of the same size is loaded (the check can fail)
  std::vector<Node> s = rigid(lat.ref, PI, 0, 0, 0, 0);
  s[0].th += 1e-6;
  double tmax = 0.0;
  for (const auto &x : lat.loads(s)) tmax = std::max(tmax, std::fabs(x[2]));
  EXPECT_GT(tmax / moment_scale(lat), 1e-5);
}

TEST(BeamTimoshenko, LinearisationIsStandardElement)
{
  // stiffness = -d(loads)/d(dofs) at the reference, by central differences, in global
  // coordinates; compared with T^T K_local T for several directions and thick walls
  for (double dir : {0.0, 0.4, 2.0, -2.5, PI}) {
    for (double w : {0.5, 3.0, 5.0}) {
      Frame f;
      f.w = w;
      f.G = 300.0;
      const double L = 10.0;
      f.ref = {{2.0, 1.0, 0.2}, {2.0 + L * std::cos(dir), 1.0 + L * std::sin(dir), -0.4}};
      f.beams = {{0, 1, {}, {}}};
      f.finalize();
      double K[6][6];
      const double h = 1e-6;
      for (int c = 0; c < 6; c++) {
        std::vector<Node> sp = f.ref, sm = f.ref;
        double *pp = (c % 3 == 0) ? &sp[c / 3].x : (c % 3 == 1) ? &sp[c / 3].y : &sp[c / 3].th;
        double *pm = (c % 3 == 0) ? &sm[c / 3].x : (c % 3 == 1) ? &sm[c / 3].y : &sm[c / 3].th;
        const double hc = (c % 3 == 2) ? h : h * L;
        *pp += hc;
        *pm -= hc;
        const auto Fp = f.loads(sp), Fm = f.loads(sm);
        for (int r = 0; r < 6; r++) K[r][c] = -(Fp[r / 3][r % 3] - Fm[r / 3][r % 3]) / (2 * hc);
      }
      const auto Kl = linear_element(f.E, f.G, w, f.depth, L);
      const double cs = std::cos(dir), sn = std::sin(dir);
      const double R[3][3] = {{cs, sn, 0}, {-sn, cs, 0}, {0, 0, 1}};
      double T[6][6] = {};
      for (int a = 0; a < 3; a++)
        for (int b = 0; b < 3; b++) T[a][b] = T[a + 3][b + 3] = R[a][b];
      double kmax = 0.0, err = 0.0;
      for (int r = 0; r < 6; r++)
        for (int c = 0; c < 6; c++) {
          double kg = 0.0;
          for (int a = 0; a < 6; a++)
            for (int b = 0; b < 6; b++) kg += T[a][r] * Kl[a][b] * T[b][c];
          // make the units comparable: scale rows/cols of rotations by L
          const double sc = ((r % 3 == 2) ? 1.0 / L : 1.0) * ((c % 3 == 2) ? 1.0 / L : 1.0);
          kmax = std::max(kmax, std::fabs(kg) * sc);
          err = std::max(err, std::fabs(kg - K[r][c]) * sc);
        }
      EXPECT_LT(err / kmax, 1e-6) << "dir " << dir << " w " << w;
    }
  }
}

TEST(BeamTimoshenko, CantileverTipFlexibility)
{
  // node i clamped; impose the closed-form tip displacement of a Timoshenko cantilever
  // for a tip load P (and separately a tip moment M) and check the tip load; small
  // loads (linear regime); symmetric difference +-P removes the quadratic terms.
  for (double w : {1.0, 4.0}) {
    for (double G : {500.0, 50.0}) {
      Frame f;
      f.w = w;
      f.G = G;
      const double L = 10.0;
      f.ref = {{0, 0, 0}, {L, 0, 0}};
      f.beams = {{0, 1, {}, {}}};
      f.finalize();
      const double A = w * f.depth, I = f.depth * w * w * w / 12.0, EI = f.E * I;
      const double P = 1e-4 * EI / (L * L), M = 1e-4 * EI / L;
      struct Case {
        double v, th, fy, tz;
      } cases[] = {{P * L * L * L / (3 * EI) + P * L / (G * A), P * L * L / (2 * EI), P, 0.0},
                   {M * L * L / (2 * EI), M * L / EI, 0.0, M}};
      for (const auto &cs : cases) {
        double fy = 0, tz = 0, fx = 0;
        for (double sgn : {1.0, -1.0}) {
          std::vector<Node> s = f.ref;
          s[1].y += sgn * cs.v;
          s[1].th += sgn * cs.th;
          const auto F = f.loads(s);
          // external load = -(beam load on the tip)
          fx -= 0.5 * sgn * F[1][0];
          fy -= 0.5 * sgn * F[1][1];
          tz -= 0.5 * sgn * F[1][2];
        }
        const double scale = std::max(std::fabs(cs.fy) * L, std::fabs(cs.tz));
        EXPECT_LT(std::fabs(fy - cs.fy) * L / scale, 1e-6) << "w " << w << " G " << G;
        EXPECT_LT(std::fabs(tz - cs.tz) / scale, 1e-6) << "w " << w << " G " << G;
        EXPECT_LT(std::fabs(fx) * L / scale, 1e-6);
      }
      // Euler-Bernoulli deflection (no shear term) is measurably wrong for thick walls
      std::vector<Node> s = f.ref;
      s[1].y += P * L * L * L / (3 * EI);
      s[1].th += P * L * L / (2 * EI);
      const double fy_eb = -f.loads(s)[1][1];
      if (w >= 4.0) EXPECT_GT(std::fabs(fy_eb - P) / P, 1e-2);
    }
  }
}

TEST(BeamTimoshenko, RelabellingEndsIsSymmetric)
{
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int t = 0; t < 20; t++) {
    const double xi = u(rng), yi = u(rng), xj = 8 + u(rng), yj = 3 * u(rng);
    const double ti = u(rng), tj = u(rng);
    const BeamReference r1 = beam_reference(xj - xi, yj - yi, std::cos(ti), std::sin(ti),
                                            std::cos(tj), std::sin(tj));
    const BeamReference r2 = beam_reference(xi - xj, yi - yj, std::cos(tj), std::sin(tj),
                                            std::cos(ti), std::sin(ti));
    const BeamStiffness k = beam_stiffness(1000.0, 500.0, 1.5, 1.0, r1.L);
    const double dxi = 0.3 * u(rng), dyi = 0.3 * u(rng), dxj = 0.3 * u(rng), dyj = 0.3 * u(rng);
    const double ai = ti + 0.2 * u(rng), aj = tj + 0.2 * u(rng);
    const double dx = (xj + dxj) - (xi + dxi), dy = (yj + dyj) - (yi + dyi);
    const BeamState s1 = beam_state(k, r1, dx, dy, std::cos(ai), std::sin(ai), std::cos(aj),
                                    std::sin(aj));
    const BeamState s2 = beam_state(k, r2, -dx, -dy, std::cos(aj), std::sin(aj), std::cos(ai),
                                    std::sin(ai));
    const double sc = std::fabs(s1.N) + std::fabs(s1.V) + 1e-300;
    EXPECT_NEAR(s1.energy, s2.energy, 1e-12 * std::fabs(s1.energy));
    EXPECT_NEAR(s1.fx, -s2.fx, 1e-12 * sc);
    EXPECT_NEAR(s1.fy, -s2.fy, 1e-12 * sc);
    EXPECT_NEAR(s1.ti, s2.tj, 1e-12 * (std::fabs(s1.Mi) + std::fabs(s1.Mj)));
    EXPECT_NEAR(s1.tj, s2.ti, 1e-12 * (std::fabs(s1.Mi) + std::fabs(s1.Mj)));
    EXPECT_GE(s1.energy, 0.0);
  }
}

TEST(BeamTimoshenko, StateIsConsistent)
{
  // N, M, V, strain, energy of one deformed beam against the documented formulas
  const BeamStiffness k = beam_stiffness(11.0e6, 5.5e6, 3.0, 2.0, 10.0);
  const double A = 6.0, I = 2.0 * 27.0 / 12.0, Phi = 12.0 * 11.0e6 * I / (5.5e6 * A * 100.0);
  EXPECT_NEAR(k.Phi, Phi, 1e-14 * Phi);
  EXPECT_NEAR(k.ka, 11.0e6 * A / 10.0, 1e-8);
  EXPECT_NEAR(k.kb, 11.0e6 * I * (4 + Phi) / (10.0 * (1 + Phi)), 1e-8);
  EXPECT_NEAR(k.kc, 11.0e6 * I * (2 - Phi) / (10.0 * (1 + Phi)), 1e-8);
  const BeamReference r = beam_reference(10.0, 0.0, 1.0, 0.0, 1.0, 0.0);
  const double e = 1e-3, pi_ = 0.01, pj = -0.02;
  const BeamState s = beam_state(k, r, 10.0 * (1 + e), 0.0, std::cos(pi_), std::sin(pi_),
                                 std::cos(pj), std::sin(pj));
  EXPECT_NEAR(s.strain, e, 1e-15);
  EXPECT_NEAR(s.phi_i, pi_, 1e-15);
  EXPECT_NEAR(s.phi_j, pj, 1e-15);
  EXPECT_NEAR(s.N, k.ka * 10.0 * e, 1e-9 * std::fabs(s.N));
  EXPECT_NEAR(s.Mi, k.kb * pi_ + k.kc * pj, 1e-12 * std::fabs(s.Mi));
  EXPECT_NEAR(s.Mj, k.kb * pj + k.kc * pi_, 1e-12 * std::fabs(s.Mj));
  EXPECT_NEAR(s.V, (s.Mi + s.Mj) / (10.0 * (1 + e)), 1e-12 * std::fabs(s.V));
  const double U = 0.5 * k.ka * 1e-4 + 0.5 * k.kb * (pi_ * pi_ + pj * pj) + k.kc * pi_ * pj;
  EXPECT_NEAR(s.energy, U, 1e-12 * U);
  EXPECT_NEAR(s.l, 10.0 * (1 + e), 1e-14);
  EXPECT_NEAR(s.l * s.linv, 1.0, 1e-15);
  // F_i = N e - V n with e = +x, n = +y; torques -M
  EXPECT_NEAR(s.fx, s.N, 1e-12 * std::fabs(s.N));
  EXPECT_NEAR(s.fy, -s.V, 1e-12 * std::fabs(s.V));
  EXPECT_EQ(s.ti, -s.Mi);
  EXPECT_EQ(s.tj, -s.Mj);
  EXPECT_GT(s.fx, 0.0);    // tension pulls node i towards j (+x)
}

// beam_state_quat() reads the nodes' quaternions as the force loop does (no
// normalisation): the same state as beam_state() with unit rotations, for any norm.
TEST(BeamTimoshenko, QuaternionStateIgnoresTheNorm)
{
  const BeamStiffness k = beam_stiffness(1000.0, 400.0, 2.0, 1.5, 10.0);
  const BeamReference r = beam_reference(8.0, 6.0, std::cos(0.4), std::sin(0.4), std::cos(-1.0),
                                         std::sin(-1.0));
  for (double rot : {0.05, 1.5}) {    // series and exact path
    const double ti = 0.4 + 0.3 + rot, tj = -1.0 + 0.3 - 0.5 * rot, dx = 8.3, dy = 6.4;
    const BeamState ref = beam_state(k, r, dx, dy, std::cos(ti), std::sin(ti), std::cos(tj), std::sin(tj));
    for (double scale : {1.0, 1.0 + 1e-3, 0.7}) {
      const double qi[4] = {scale * std::cos(ti / 2), 0, 0, scale * std::sin(ti / 2)};
      const double qj[4] = {scale * std::cos(tj / 2), 0, 0, scale * std::sin(tj / 2)};
      const BeamState s = beam_state_quat(k, r, dx, dy, qi, qj);
      EXPECT_NEAR(s.phi_i, ref.phi_i, 1e-14);
      EXPECT_NEAR(s.phi_j, ref.phi_j, 1e-14);
      EXPECT_NEAR(s.strain, ref.strain, 1e-15);
      EXPECT_NEAR(s.fx, ref.fx, 1e-12 * std::fabs(ref.N));
      EXPECT_NEAR(s.energy, ref.energy, 1e-12 * ref.energy);
    }
  }
}

TEST(BeamTimoshenko, QuaternionHelper)
{
  for (double t : {0.0, 0.3, -2.0, 3.1, PI}) {
    const double q[4] = {std::cos(t / 2), 0, 0, std::sin(t / 2)};
    double c, s;
    quat_to_cs(q, c, s);
    EXPECT_NEAR(c, std::cos(t), 1e-15);
    EXPECT_NEAR(s, std::sin(t), 1e-15);
    const double q2[4] = {3 * q[0], 0, 0, 3 * q[3]};    // not normalised
    quat_to_cs(q2, c, s);
    EXPECT_NEAR(c, std::cos(t), 1e-15);
    EXPECT_NEAR(s, std::sin(t), 1e-15);
  }
}

TEST(BeamTimoshenko, GershgorinBoundsLargestEigenvalue)
{
  // lambda_max of M^-1/2 K M^-1/2 (one beam, linearised by differences) <= max row bound
  for (double w : {0.5, 4.0}) {
    const double L = 10.0, E = 1000.0, G = 500.0, D = 1.0;
    const auto Kl = linear_element(E, G, w, D, L);
    const double m[6] = {2.0, 2.0, 0.3, 1.0, 1.0, 0.1};    // mi, mi, Ii, mj, mj, Ij
    double A[6][6];
    for (int r = 0; r < 6; r++)
      for (int c = 0; c < 6; c++) A[r][c] = Kl[r][c] / std::sqrt(m[r] * m[c]);
    // power iteration
    double v[6] = {1, -1, 1, -1, 1, -1}, lam = 0.0;
    for (int it = 0; it < 5000; it++) {
      double y[6] = {};
      for (int r = 0; r < 6; r++)
        for (int c = 0; c < 6; c++) y[r] += A[r][c] * v[c];
      double n = 0.0;
      for (double yy : y) n += yy * yy;
      n = std::sqrt(n);
      lam = n;
      for (int r = 0; r < 6; r++) v[r] = y[r] / n;
    }
    double rows[6];
    beam_gershgorin_rows(beam_stiffness(E, G, w, D, L), L, m[0], m[2], m[3], m[5], rows);
    const double bound = *std::max_element(rows, rows + 6);
    EXPECT_LE(lam, bound * (1 + 1e-12)) << "w " << w;
  }
}
