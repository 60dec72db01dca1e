/* -*- c++ -*- ----------------------------------------------------------
   WOODBEAM: breaking criteria and quenched disorder, pure functions.
   Used by fix beam/break and the C++ unit tests; see doc/fix_beam_break.rst.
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

// Cell-wall rupture measure (Herrmann-type beam criterion), "tension plus bending":
//   (eps+/eps_d)^2 + max(|phi_i|, |phi_j|) / (p2 eps_d),   breaks at >= 1.
// Only tension counts (eps+ = max(eps, 0)); p2 weighs bending against tension. A wall
// under axial compression (eps < 0) does not break by bending unless crush is set:
// bending under compression is cell-wall collapse (crushing), which the model leaves
// out (the paper defers compressive failure to a follow-up; doc/paper_deviations.md).
// The hot loop uses the form with inv_eps = 1/eps_d, inv_rot = 1/(p2 eps_d).
inline double rupture_measure_inv(double strain, double phi_i, double phi_j, double inv_eps,
                                  double inv_rot, bool crush)
{
  const double et = strain > 0.0 ? strain * inv_eps : 0.0;
  const double ai = std::fabs(phi_i), aj = std::fabs(phi_j);
  const double bend = (ai > aj ? ai : aj) * inv_rot;
  return et * et + ((crush || strain >= 0.0) ? bend : 0.0);
}

inline double rupture_measure(double strain, double phi_i, double phi_j, double eps_d, double p2,
                              bool crush)
{
  return rupture_measure_inv(strain, phi_i, phi_j, 1.0 / eps_d, 1.0 / (p2 * eps_d), crush);
}

// Peeling (fibre debonding) measure: the axial pull with which the wall draws its
// nodes apart along the ring tangent t = (tx, ty):  N |e . t|, with N the axial
// force (tension > 0) and e the unit chord. The shear force, the transverse
// resultant of the wall's bending moments, is left out: bending is the rupture
// criterion's load (doc/paper_deviations.md). Negative in compression.
inline double peel_measure(double N, double ex, double ey, double tx, double ty)
{
  return N * std::fabs(ex * tx + ey * ty);
}

}    // namespace WoodBeam

#endif
