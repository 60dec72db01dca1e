/* -*- c++ -*- ----------------------------------------------------------
   WOODBEAM: 2D corotational Timoshenko beam, pure functions (no LAMMPS).

   Used by bond_style timoshenko, fix beam/break, fix gear (stiffness bound)
   and by the C++ unit tests. See doc/bond_timoshenko.rst (the element) and doc/derivations.md (its derivation).
   The element below is implemented once, in beam_kernel() (beam_kernel.h):
   beam_state() and the SIMD loop of beam_batch.cpp both call it.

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

#include "beam_kernel.h"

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

// exp(i theta) of a 2D rotation stored as the quaternion (cos t/2, 0, 0, sin t/2).
inline void quat_to_cs(const double *q, double &c, double &s)
{
  c = q[0] * q[0] - q[3] * q[3];
  s = 2.0 * q[0] * q[3];
  const double n = q[0] * q[0] + q[3] * q[3];    // tolerate a non-normalised quaternion
  if (n != 1.0) { c /= n; s /= n; }
}

// Kernel inputs of one beam from its stiffness and reference; node rotations
// z = (c, s, |z|) (see BeamInput).
inline BeamInput beam_input(const BeamStiffness &k, const BeamReference &ref, double dx, double dy,
                            const double zi[3], const double zj[3])
{
  return BeamInput{dx,      dy,      zi[0],   zi[1],   zi[2], zj[0], zj[1], zj[2],
                   ref.ric, ref.ris, ref.rjc, ref.rjs, ref.L, k.ka,  k.kb,  k.kc};
}

// Kinematics and loads of one beam, by beam_kernel_any() (the force loop's code).
// dx, dy: x_j - x_i; (ci, si), (cj, sj): exp(i theta) of the nodes.
inline BeamState beam_state(const BeamStiffness &k, const BeamReference &ref, double dx, double dy,
                            double ci, double si, double cj, double sj)
{
  const double zi[3] = {ci, si, 1.0}, zj[3] = {cj, sj, 1.0};
  return beam_kernel_any(beam_input(k, ref, dx, dy, zi, zj));
}

// The same from the nodes' quaternions (any norm), read as the force loop reads them.
inline BeamState beam_state_quat(const BeamStiffness &k, const BeamReference &ref, double dx,
                                 double dy, const double *qi, const double *qj)
{
  double zi[3], zj[3];
  node_rotation(qi, zi);
  node_rotation(qj, zj);
  return beam_kernel_any(beam_input(k, ref, dx, dy, zi, zj));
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
