/* -*- c++ -*- ----------------------------------------------------------
   WOODBEAM: 2D corotational Timoshenko beam, pure functions (no LAMMPS).

   Used by bond_style timoshenko, fix beam/break, fix gear (stiffness bound)
   and by the C++ unit tests. See doc/bond_timoshenko.rst for the derivation.

   Kinematics (corotational): chord d = x_j - x_i, length l, reference length L,
   chord rotation psi relative to the reference chord e0, node rotations
   theta_i, theta_j relative to their reference values. End rotations relative
   to the rotated chord:  phi_i = theta_i - psi,  phi_j = theta_j - psi
   (all angles wrapped to (-pi, pi] through complex products, no branches).

   Energy (the standard linear Timoshenko element written in the chord frame,
   where the transverse end displacements vanish):
     U = 1/2 ka u^2 + 1/2 kb (phi_i^2 + phi_j^2) + kc phi_i phi_j,   u = l - L
     ka = E A / L,  kb = E I (4+Phi) / (L (1+Phi)),  kc = E I (2-Phi) / (L (1+Phi)),
     Phi = 12 E I / (G A L^2)            (shear correction factor 1, as in the paper)
   Forces are the exact negative gradient of U:
     N = ka u (tension > 0),  M_i = kb phi_i + kc phi_j,  M_j = kb phi_j + kc phi_i,
     F_j = -N e + (M_i + M_j)/l n,  F_i = -F_j,  T_i = -M_i,  T_j = -M_j
   with e = d/l and n = z x e. Any rigid motion gives u = phi_i = phi_j = 0.
------------------------------------------------------------------------- */

#ifndef WOODBEAM_BEAM_TIMOSHENKO_H
#define WOODBEAM_BEAM_TIMOSHENKO_H

#include <cmath>

namespace WoodBeam {

// Stiffness constants of one beam for its reference length L.
struct BeamStiffness {
  double ka;    // axial  E A / L
  double kb;    // bending, same end    E I (4+Phi) / (L (1+Phi))
  double kc;    // bending, other end   E I (2-Phi) / (L (1+Phi))
  double Phi;   // shear flexibility ratio 12 E I / (G A L^2)
};

// Section constants of a beam type: E A, E I and 12 E I / (G A), so that the
// stiffness of a beam of length L costs two divisions (hot loop).
struct BeamSection {
  double EA, EI, c12;
};

// Section of a wall of thickness w and out-of-plane depth D: A = w D, I = D w^3 / 12.
inline BeamSection beam_section(double E, double G, double w, double depth)
{
  const double A = w * depth;
  const double I = depth * w * w * w / 12.0;
  return BeamSection{E * A, E * I, 12.0 * E * I / (G * A)};
}

inline BeamStiffness beam_stiffness(const BeamSection &sec, double L)
{
  const double invL = 1.0 / L;
  BeamStiffness k;
  k.Phi = sec.c12 * invL * invL;
  const double q = sec.EI * invL / (1.0 + k.Phi);
  k.ka = sec.EA * invL;
  k.kb = (4.0 + k.Phi) * q;
  k.kc = (2.0 - k.Phi) * q;
  return k;
}

inline BeamStiffness beam_stiffness(double E, double G, double w, double depth, double L)
{
  return beam_stiffness(beam_section(E, G, w, depth), L);
}

// Reference state of one beam, stored per bond (i = lower atom ID): the length and, for
// each end, the unit complex number r = conj(z_0) e0 (conjugate reference rotation of the
// node times the reference chord direction), so that the end rotation relative to the
// chord is arg(z r conj(e)), z = exp(i theta) of the node now, e = the chord now.
struct BeamReference {
  double L;            // reference length
  double ric, ris;     // r of node i
  double rjc, rjs;     // r of node j
};

// Deformation measures and local internal forces of one beam.
struct BeamState {
  double l;            // current length
  double ex, ey;       // current unit chord e = d / l
  double strain;       // (l - L) / L
  double phi_i, phi_j; // end rotations relative to the chord
  double N;            // axial force, tension > 0
  double V;            // shear force (M_i + M_j) / l
  double Mi, Mj;       // end moments dU/dphi
  double energy;       // stored elastic energy U
};

// Global forces on the two nodes (F_i = -F_j) and torques.
struct BeamForces {
  double fix, fiy;     // force on node i
  double ti, tj;       // z torques on nodes i and j
};

// exp(i theta) of a 2D rotation stored as the quaternion (cos t/2, 0, 0, sin t/2).
inline void quat_to_cs(const double *q, double &c, double &s)
{
  c = q[0] * q[0] - q[3] * q[3];
  s = 2.0 * q[0] * q[3];
  const double n = q[0] * q[0] + q[3] * q[3];    // tolerate a non-normalised quaternion
  if (n != 1.0) { c /= n; s /= n; }
}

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

// Angle of the unit complex number c + i s. Intact beams have small end
// rotations: there phi = 2 atan(t), t = tan(phi/2) = s / (1 + c), by the series
// above: ~4x cheaper than atan2 (unit test: equal to atan2 to 4e-16).
inline double small_angle(double c, double s)
{
  if (c > 0.0) {
    const double t = s / (1.0 + c);
    if (std::fabs(t) < 0.1) return two_atan_series(t);
  }
  return std::atan2(s, c);
}

// Kinematics and local forces. dx, dy: x_j - x_i; (ci, si), (cj, sj): exp(i theta) of nodes.
inline BeamState beam_state(const BeamStiffness &k, const BeamReference &ref, double dx, double dy,
                            double ci, double si, double cj, double sj)
{
  BeamState b;
  b.l = std::sqrt(dx * dx + dy * dy);
  const double linv = 1.0 / b.l;
  b.ex = dx * linv;
  b.ey = dy * linv;
  // exp(i (theta_i - theta_i0 - psi)) = z_i conj(z_i0) e0 conj(e) = (z_i r_i) conj(e)
  const double wic = ci * ref.ric - si * ref.ris, wis = ci * ref.ris + si * ref.ric;
  const double wjc = cj * ref.rjc - sj * ref.rjs, wjs = cj * ref.rjs + sj * ref.rjc;
  b.phi_i = small_angle(wic * b.ex + wis * b.ey, wis * b.ex - wic * b.ey);
  b.phi_j = small_angle(wjc * b.ex + wjs * b.ey, wjs * b.ex - wjc * b.ey);
  const double u = b.l - ref.L;
  b.strain = u / ref.L;
  b.N = k.ka * u;
  b.Mi = k.kb * b.phi_i + k.kc * b.phi_j;
  b.Mj = k.kb * b.phi_j + k.kc * b.phi_i;
  b.V = (b.Mi + b.Mj) * linv;
  b.energy = 0.5 * (k.ka * u * u + k.kb * (b.phi_i * b.phi_i + b.phi_j * b.phi_j)) +
      k.kc * b.phi_i * b.phi_j;
  return b;
}

inline BeamForces beam_forces(const BeamState &b)
{
  // F_j = -N e + V n, n = (-ey, ex); F_i = -F_j
  BeamForces f;
  f.fix = b.N * b.ex + b.V * b.ey;
  f.fiy = b.N * b.ey - b.V * b.ex;
  f.ti = -b.Mi;
  f.tj = -b.Mj;
  return f;
}

// Reference state from the stress-free geometry.
inline BeamReference beam_reference(double dx, double dy, double ci, double si, double cj,
                                    double sj)
{
  BeamReference r;
  r.L = std::sqrt(dx * dx + dy * dy);
  const double c0 = dx / r.L, s0 = dy / r.L;
  r.ric = ci * c0 + si * s0;    // conj(ci + i si) (c0 + i s0)
  r.ris = ci * s0 - si * c0;
  r.rjc = cj * c0 + sj * s0;
  r.rjs = cj * s0 - sj * c0;
  return r;
}

// Gershgorin bound of the largest squared eigenfrequency of one beam's linearised
// 6x6 stiffness K against the diagonal mass matrix diag(m_i, m_i, I_i, m_j, m_j, I_j):
// row sums of |M^-1/2 K M^-1/2|. Returns the larger of the bounds at node i and node j
// for this beam alone; summing a node's beams' row sums bounds the lattice (see
// bond_timoshenko.cpp). rows[0..2] = node i (axial, transverse, rotation), rows[3..5] = j.
inline void beam_gershgorin_rows(const BeamStiffness &k, double L, double mi, double Ii,
                                 double mj, double Ij, double rows[6])
{
  const double kv = (k.kb + k.kc) * 2.0 / (L * L);    // 12 E I / (L^3 (1+Phi))
  const double kvt = (k.kb + k.kc) / L;               //  6 E I / (L^2 (1+Phi))
  const double kca = std::fabs(k.kc);
  const double smm = std::sqrt(mi * mj), smiIi = std::sqrt(mi * Ii), smiIj = std::sqrt(mi * Ij);
  const double smjIi = std::sqrt(mj * Ii), smjIj = std::sqrt(mj * Ij), sII = std::sqrt(Ii * Ij);
  rows[0] = k.ka / mi + k.ka / smm;
  rows[1] = kv / mi + kvt / smiIi + kv / smm + kvt / smiIj;
  rows[2] = kvt / smiIi + k.kb / Ii + kvt / smjIi + kca / sII;
  rows[3] = k.ka / mj + k.ka / smm;
  rows[4] = kv / smm + kvt / smjIi + kv / mj + kvt / smjIj;
  rows[5] = kvt / smiIj + kca / sII + kvt / smjIj + k.kb / Ij;
}

}    // namespace WoodBeam

#endif
