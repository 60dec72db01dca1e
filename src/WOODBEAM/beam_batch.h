/* -*- c++ -*- ----------------------------------------------------------
   WOODBEAM: all beams of a rank at once (structure of arrays), pure functions.

   bond_style timoshenko copies its beams into a BeamBatch whenever LAMMPS
   rebuilds the bond list; each step beam_batch_forces() evaluates every beam
   in one SIMD loop (no LAMMPS data structures, no branches, one sqrt and one
   division per beam) and the style scatters the results to the atoms.

   The mechanics are those of beam_timoshenko.h, rearranged for speed:
   * the end rotation exp(i phi_i) = z_i conj(z_i0) e0 conj(e) of the chord frame
     is computed as A_i = z_i r_i conj(d) with the per-beam constant
     r_i = conj(z_i0) e0 and the unnormalised chord d (|A_i| = |z_i| l), so
     tan(phi_i/2) = Im A_i / (|z_i| l + Re A_i): no normalisation of d or z;
   * 1/l, tan(phi_i/2) and tan(phi_j/2) share one division:
     q = 1 / (l D_i D_j),  D = |z| l + Re A;
   * phi = 2 atan(t) by the series of small_angle() (|t| < 0.1); a beam with a
     larger end rotation (or Re A <= 0) is flagged and recomputed exactly with
     atan2 by the same formulas (beam_batch_exact).
   The result equals beam_state()/beam_forces() to round-off (unit test).
------------------------------------------------------------------------- */

#ifndef WOODBEAM_BEAM_BATCH_H
#define WOODBEAM_BEAM_BATCH_H

#include "beam_timoshenko.h"

#include <cmath>
#include <vector>

namespace WoodBeam {

// Beams in structure-of-arrays form. i = the end with the lower atom ID.
struct BeamBatch {
  std::vector<int> i, j;                  // local atom indices
  std::vector<double> L;                  // reference length
  std::vector<double> ka, kb, kc;         // stiffness (beam_stiffness)
  std::vector<double> ric, ris, rjc, rjs; // r = conj(z_0) e0 for both ends
  int size() const { return (int) i.size(); }
  void clear();
  void reserve(int n);    // capacity for n beams (+3 %) if it has less: no doubling
  void add(int ia, int ja, const BeamReference &ref, const BeamStiffness &k);
  void zero_stiffness(int n) { ka[n] = kb[n] = kc[n] = 0.0; }    // a broken beam
};

// Breaking criteria of beam_break.h, evaluated inside the force loop, from one number
// per beam, inv_eps = 1/eps_d (0: the beam cannot break), indexed like the batch:
// rupture measure with inv_rot = inv_eps inv_p2, peeling when the peel force reaches
// peel_coef eps_d (tested as force * inv_eps >= peel_coef).
struct BeamBatchCheck {
  const double *inv_eps = nullptr;
  double inv_p2 = 1.0;        // 1/p2
  int peel = 0;               // evaluate peeling
  double peel_coef = 0.0;     // p1 A / eps0 (> 0)
  double tx = 1.0, ty = 0.0;  // ring tangent
  int crush = 0;              // bending also ruptures walls under axial compression
};

// Per-beam results of beams first..last-1 of the batch, at index n - first.
// Force on node i = (fx, fy), on node j = -(fx, fy); torques ti, tj.
struct BeamBatchOut {
  std::vector<double> fx, fy, ti, tj;
  std::vector<double> energy;    // filled when asked for
  std::vector<double> flag;      // 1: needs the exact path, + 2: breaking criterion met
  std::vector<int> slow, hits;   // batch indices of the beams done by the exact path /
                                 // that meet a breaking criterion
  void resize(int n);
};

// Evaluate beams first..last-1 of the batch (callers go through the batch in chunks of
// a few hundred beams, so that the results stay in L1 cache until they are added to
// the atoms). x: positions (x, y, z) per atom, stride 3; q: orientation quaternions
// (q0, q1, q2, q3) per atom, stride 4, 2D rotations (q1 = q2 = 0), need not be
// normalised. energy: also fill out.energy; check: evaluate the breaking criteria
// (thresholds indexed like the batch; nullptr: no check).
void beam_batch_forces(const BeamBatch &b, int first, int last, const double *x, const double *q,
                       bool energy, const BeamBatchCheck *check, BeamBatchOut &out);

// z = (q0 + i q3)^2 = |q|^2 exp(i theta) of a 2D rotation stored as the quaternion
// (cos t/2, 0, 0, sin t/2), and z[2] = |q|^2 = |z|: no division (the batch does not
// need a unit rotation).
inline void node_rotation(const double *q, double *z)
{
  z[0] = q[0] * q[0] - q[3] * q[3];
  z[1] = 2.0 * q[0] * q[3];
  z[2] = q[0] * q[0] + q[3] * q[3];
}

}    // namespace WoodBeam

#endif
