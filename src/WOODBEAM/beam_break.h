/* -*- c++ -*- ----------------------------------------------------------
   WOODBEAM: breaking criteria and quenched disorder, pure functions.
   See doc/fix_beam_break.rst.

   The breaking decision is made in one place, break_mechanism(): the SIMD force loop
   (beam_batch.cpp) calls it for every beam on the steps fix beam/break checks, and the
   mechanism it returns is the one recorded (fix beam/break does not test again). The
   recorded "measure" is break_measure(), from the same break_measures().
   To change a criterion (e.g. to let the shear force peel), edit break_measures() /
   break_mechanism() here, and the parameters in BreakParams / break_params(); the tests
   that pin them are unittest/cpp/test_beam_break.cpp (BeamBreak.MechanismAtTheThresholds,
   BeamBreak.RuptureInteractionCurve, BeamBreak.PeelMeasureIsTheAxialPullAlongT) and
   unittest/cpp/test_beam_batch.cpp (BeamBatch.RecordedMechanismIsTheLoopDecision).
------------------------------------------------------------------------- */

#ifndef WOODBEAM_BEAM_BREAK_H
#define WOODBEAM_BEAM_BREAK_H

#include <cmath>
#include <cstdint>

namespace WoodBeam {

// splitmix64 finaliser: a cheap, well-mixed 64-bit hash
inline uint64_t mix64(uint64_t z)
{
  z += 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

// Uniform number in (0,1) owned by the beam {a, b} (order-free) and the seed:
// the same on every rank, for any atom order, after any restart.
inline double beam_uniform(int64_t a, int64_t b, int64_t seed)
{
  const uint64_t lo = (uint64_t) (a < b ? a : b), hi = (uint64_t) (a < b ? b : a);
  const uint64_t h = mix64(mix64(mix64((uint64_t) seed) ^ lo) ^ (hi * 0xd6e8feb86659fd93ULL));
  return ((double) (h >> 11) + 0.5) * (1.0 / 9007199254740992.0);    // 2^-53
}

// Inverse of the two-parameter Weibull CDF P(e) = 1 - exp(-(e/e0)^m).
// (The paper's eq. 8 prints exp((-e/e0)^m), a misplaced sign.)
inline double weibull_inverse(double u, double m, double e0)
{
  return e0 * std::pow(-std::log1p(-u), 1.0 / m);
}

inline double weibull_cdf(double e, double m, double e0)
{
  return e > 0.0 ? -std::expm1(-std::pow(e / e0, m)) : 0.0;
}

// What fix beam/break records as the mechanism of a broken beam (column "mechanism").
enum BreakMechanism { BREAK_NONE = 0, BREAK_RUPTURE = 1, BREAK_PEEL = 2 };

// Parameters of the criteria, the same for every beam (built once by fix beam/break);
// the beam's own threshold is inv_eps = 1/eps_d (0: the beam never breaks).
struct BreakParams {
  double inv_p2 = 1.0;          // 1/p2: bending threshold 1/(p2 eps_d) = inv_eps inv_p2
  double peel_coef = 0.0;       // p1 A / eps0: peeling at pull >= peel_coef eps_d
  double inv_peel_coef = 0.0;   // 1/peel_coef (0 without peeling)
  double tx = 1.0, ty = 0.0;    // ring tangent t (unit)
  int peel = 0;                 // 1: the peel criterion is on
  int crush = 0;                // 1: bending also ruptures walls under axial compression
};

// From fix beam/break's keywords: p2, the Weibull scale eps0, peel p1 A (area) and the
// ring angle in degrees (peel = false: no peeling), crush.
inline BreakParams break_params(double p2, double eps0, bool peel, double p1, double area,
                                double ring_angle_deg, bool crush)
{
  BreakParams p;
  p.inv_p2 = 1.0 / p2;
  p.peel = peel ? 1 : 0;
  p.crush = crush ? 1 : 0;
  if (peel) {
    p.peel_coef = p1 * area / eps0;
    p.inv_peel_coef = 1.0 / p.peel_coef;
    p.tx = std::cos(ring_angle_deg * 3.14159265358979323846 / 180.0);
    p.ty = std::sin(ring_angle_deg * 3.14159265358979323846 / 180.0);
  }
  return p;
}

// Cell-wall rupture measure (Herrmann-type beam criterion), "tension plus bending":
//   (eps+/eps_d)^2 + max(|phi_i|, |phi_j|) / (p2 eps_d),   breaks at >= 1.
// Only tension counts (eps+ = max(eps, 0)); p2 weighs bending against tension. A wall
// under axial compression (eps < 0) does not break by bending unless crush is set:
// bending under compression is cell-wall collapse (crushing), which the model leaves
// out (the paper defers compressive failure to a follow-up; doc/paper_deviations.md).
// With inv_eps = 1/eps_d, inv_rot = 1/(p2 eps_d).
inline double rupture_measure_inv(double strain, double phi_i, double phi_j, double inv_eps,
                                  double inv_rot, bool crush)
{
  const double et = strain > 0.0 ? strain * inv_eps : 0.0;
  const double ai = std::fabs(phi_i), aj = std::fabs(phi_j);
  const double bend = (ai > aj ? ai : aj) * inv_rot;
  return et * et + ((crush || strain >= 0.0) ? bend : 0.0);
}

// Peeling (fibre debonding) load: the axial pull with which the wall draws its
// nodes apart along the ring tangent t = (tx, ty):  N |e . t|, with N the axial
// force (tension > 0) and e the unit chord. The shear force, the transverse
// resultant of the wall's bending moments, is left out: bending is the rupture
// criterion's load (doc/paper_deviations.md). Negative in compression.
// The force loop passes N/l and the unnormalised chord d = l e: the same product.
inline double peel_measure(double N, double ex, double ey, double tx, double ty)
{
  return N * std::fabs(ex * tx + ey * ty);
}

// Both measures of one beam: rupture (breaks at >= 1) and the pull over eps_d
// (peels at >= peel_coef). pull = peel_measure(), inv_eps = 1/eps_d.
struct BreakMeasures {
  double rupture, peel;
};

inline BreakMeasures break_measures(double strain, double phi_i, double phi_j, double pull,
                                    double inv_eps, const BreakParams &p)
{
  return BreakMeasures{
      rupture_measure_inv(strain, phi_i, phi_j, inv_eps, inv_eps * p.inv_p2, p.crush != 0),
      pull * inv_eps};
}

// THE breaking decision of one beam: BREAK_RUPTURE where the rupture measure reaches 1
// (rupture wins where both criteria are met), else BREAK_PEEL where peeling is on and the
// pull reaches peel_coef eps_d, else BREAK_NONE. Branch-free (selects only): the SIMD
// loop calls it with T = double (0, 1, 2), everyone else with the enum.
template <class T = BreakMechanism>
inline T break_mechanism(double strain, double phi_i, double phi_j, double pull, double inv_eps,
                         const BreakParams &p)
{
  const BreakMeasures m = break_measures(strain, phi_i, phi_j, pull, inv_eps, p);
  const T peel = (p.peel && m.peel >= p.peel_coef) ? T(BREAK_PEEL) : T(BREAK_NONE);
  return m.rupture >= 1.0 ? T(BREAK_RUPTURE) : peel;
}

// How close a beam is to breaking: the larger of its rupture measure and its pull over
// the peel threshold (peel_coef eps_d), each 1 at its criterion; >= 1 (up to the
// rounding of the division) exactly where break_mechanism() breaks the beam, 0 for a
// beam that never breaks (inv_eps = 0). Fix beam/break reports its maximum.
inline double break_criticality(const BreakMeasures &m, const BreakParams &p)
{
  const double peel = m.peel * p.inv_peel_coef;
  return m.rupture > peel ? m.rupture : peel;
}

// The event's "measure" for a beam broken by mech: the rupture measure of a rupture
// (>= 1), the pull N |e.t| of a peel (>= p1 A eps_d / eps0).
inline double break_measure(BreakMechanism mech, double strain, double phi_i, double phi_j,
                            double pull, double inv_eps, const BreakParams &p)
{
  return mech == BREAK_RUPTURE ? break_measures(strain, phi_i, phi_j, pull, inv_eps, p).rupture
                               : pull;
}

}    // namespace WoodBeam

#endif
