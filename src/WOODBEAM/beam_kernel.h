/* -*- c++ -*- ----------------------------------------------------------
   WOODBEAM: the beam element, once: kinematics and loads of one beam (pure, no LAMMPS).

   beam_kernel() is the only implementation of the element of beam_timoshenko.h.
   The SIMD loop of beam_batch.cpp inlines it for every beam of a rank; beam_state()
   (beam_timoshenko.h: bond single(), tests) and the breaking candidates call it for
   one beam. A change of the element is made here, in beam_kernel().

   The arithmetic is arranged for the SIMD loop (no normalisation, one sqrt and one
   division per beam):
   * the end rotation exp(i phi_i) = z_i conj(z_i0) e0 conj(e) of the chord frame
     is computed as A_i = z_i r_i conj(d) with the per-beam constant
     r_i = conj(z_i0) e0 and the unnormalised chord d (|A_i| = |z_i| l), so
     tan(phi_i/2) = Im A_i / (|z_i| l + Re A_i): the rotations z need not be unit;
   * 1/l, tan(phi_i/2) and tan(phi_j/2) share one division:
     q = 1 / (l D_i D_j),  D = |z| l + Re A;
   * phi = 2 atan(t) by the series two_atan_series() (|t| < 0.1); a beam with a
     larger end rotation (or Re A <= 0) is flagged (slow = 1) and done again with
     EXACT, phi = atan2(Im A, Re A), by the same formulas (beam_kernel_any()).
------------------------------------------------------------------------- */

#ifndef WOODBEAM_BEAM_KERNEL_H
#define WOODBEAM_BEAM_KERNEL_H

#include <cmath>

#if defined(__GNUC__)
#define WOODBEAM_INLINE inline __attribute__((always_inline))
#else
#define WOODBEAM_INLINE inline
#endif

namespace WoodBeam {

// Odd series of atan: 2 atan(t) for |t| < 0.1 (|phi| < 0.199 rad), to t^15, exact to
// round-off (truncation < 1e-17 relative), in Estrin form for a short dependency chain.
// The coefficients 1/(2k+1) are constants (multiplications: no divisions in the loop).
inline double two_atan_series(double t)
{
  constexpr double c3 = 1.0 / 3.0, c5 = 1.0 / 5.0, c7 = 1.0 / 7.0, c9 = 1.0 / 9.0;
  constexpr double c11 = 1.0 / 11.0, c13 = 1.0 / 13.0, c15 = 1.0 / 15.0;
  const double x = t * t, x2 = x * x, x4 = x2 * x2;
  const double p01 = 1.0 - x * c3, p23 = c5 - x * c7;
  const double p45 = c9 - x * c11, p67 = c13 - x * c15;
  return 2.0 * t * ((p01 + x2 * p23) + x4 * (p45 + x2 * p67));
}

// z = (q0 + i q3)^2 = |q|^2 exp(i theta) of a 2D rotation stored as the quaternion
// (cos t/2, 0, 0, sin t/2), and z[2] = |q|^2 = |z|: no division (the kernel does not
// need a unit rotation).
inline void node_rotation(const double *q, double *z)
{
  z[0] = q[0] * q[0] - q[3] * q[3];
  z[1] = 2.0 * q[0] * q[3];
  z[2] = q[0] * q[0] + q[3] * q[3];
}

// Inputs of one beam: the chord d = x_j - x_i, the node rotations z = |z| exp(i theta)
// as (c, s, |z|) (any modulus), the end constants r = conj(z_0) e0 of BeamReference,
// the reference length L and the stiffness ka, kb, kc of BeamStiffness.
struct BeamInput {
  double dx, dy, zic, zis, zin, zjc, zjs, zjn, ric, ris, rjc, rjs, L, ka, kb, kc;
};

// Deformation and loads of one beam (the quantities of beam_timoshenko.h).
// Force on node i = (fx, fy), on node j = -(fx, fy); torques ti, tj.
struct BeamState {
  double l, linv;         // current length, 1/l
  double u, strain;       // elongation l - L, strain u / L
  double phi_i, phi_j;    // end rotations relative to the chord
  double N, Nl;           // axial force ka u (tension > 0), N / l
  double Mi, Mj;          // end moments dU/dphi
  double V, Vl;           // shear force (Mi + Mj) / l, V / l
  double fx, fy, ti, tj;  // F_i = Nl d + Vl (dy, -dx), T = -M
  double energy;          // stored elastic energy U
  double slow;            // 1: the series does not hold for this beam, redo with EXACT
};

// One beam. EXACT: angles by atan2 (any rotation); else by the series, valid where the
// returned slow is 0. The SIMD loop needs every step branch-free (selects only).
template <bool EXACT> WOODBEAM_INLINE BeamState beam_kernel(const BeamInput &b)
{
  const double dx = b.dx, dy = b.dy;
  // A = z r conj(d): |A| = |z| l, arg A = end rotation relative to the chord
  const double wic = b.zic * b.ric - b.zis * b.ris, wis = b.zic * b.ris + b.zis * b.ric;
  const double wjc = b.zjc * b.rjc - b.zjs * b.rjs, wjs = b.zjc * b.rjs + b.zjs * b.rjc;
  const double Ci = wic * dx + wis * dy, Si = wis * dx - wic * dy;
  const double Cj = wjc * dx + wjs * dy, Sj = wjs * dx - wjc * dy;
  BeamState r;
  r.l = std::sqrt(dx * dx + dy * dy);
  const double l = r.l;
  if (EXACT) {
    r.linv = 1.0 / l;
    r.phi_i = std::atan2(Si, Ci);
    r.phi_j = std::atan2(Sj, Cj);
    r.slow = 0.0;
  } else {
    const double Di = b.zin * l + Ci, Dj = b.zjn * l + Cj;
    const double q = 1.0 / (l * Di * Dj);
    r.linv = Di * Dj * q;
    const double t_i = Si * l * Dj * q, t_j = Sj * l * Di * q;
    // |t| < 0.1 implies Re A > 0; NaN (l = 0) fails the comparison as well
    r.slow = (std::fabs(t_i) < 0.1) ? ((std::fabs(t_j) < 0.1) ? 0.0 : 1.0) : 1.0;
    r.phi_i = two_atan_series(t_i);
    r.phi_j = two_atan_series(t_j);
  }
  const double linv = r.linv, phi_i = r.phi_i, phi_j = r.phi_j;
  const double u = l - b.L;
  r.u = u;
  r.strain = u / b.L;
  r.Mi = b.kb * phi_i + b.kc * phi_j;
  r.Mj = b.kb * phi_j + b.kc * phi_i;
  r.N = b.ka * u;
  r.Nl = r.N * linv;
  r.V = (r.Mi + r.Mj) * linv;
  r.Vl = r.V * linv;
  r.fx = r.Nl * dx + r.Vl * dy;
  r.fy = r.Nl * dy - r.Vl * dx;
  r.ti = -r.Mi;
  r.tj = -r.Mj;
  r.energy = 0.5 * (b.ka * u * u + b.kb * (phi_i * phi_i + phi_j * phi_j)) + b.kc * phi_i * phi_j;
  return r;
}

// One beam as the SIMD loop does it: the series, and atan2 where the series does not hold.
inline BeamState beam_kernel_any(const BeamInput &b)
{
  const BeamState s = beam_kernel<false>(b);
  return s.slow != 0.0 ? beam_kernel<true>(b) : s;
}

}    // namespace WoodBeam

#endif
