/* -*- c++ -*- ----------------------------------------------------------
   WOODBEAM: all beams of a rank at once (structure of arrays), pure functions.

   bond_style timoshenko copies its beams into a BeamBatch whenever LAMMPS
   rebuilds the bond list; each step beam_batch_forces() evaluates every beam
   in one SIMD loop (no LAMMPS data structures, no branches, one sqrt and one
   division per beam) and the style scatters the results to the atoms.
   The loop inlines the element of beam_kernel.h (beam_kernel()) and, when asked,
   the breaking decision of beam_break.h (break_mechanism()); beams whose end
   rotation is beyond the series are done again with atan2 (beam_kernel<true>).
------------------------------------------------------------------------- */

#ifndef WOODBEAM_BEAM_BATCH_H
#define WOODBEAM_BEAM_BATCH_H

#include "beam_break_check.h"
#include "beam_timoshenko.h"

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

// Per-beam results of beams first..last-1 of the batch, at index n - first.
// Force on node i = (fx, fy), on node j = -(fx, fy); torques ti, tj.
struct BeamBatchOut {
  std::vector<double> fx, fy, ti, tj;
  std::vector<double> energy;    // filled when asked for
  // 1 if the beam needed the exact path, + 2 x its BreakMechanism (when checked)
  std::vector<double> flag;
  std::vector<int> slow;         // batch indices of the beams done by the exact path
  // when checked with want_max: the largest break_criticality() of beams first..last-1
  // (0 for none), the beams that break here included
  double crit_max = 0.0;
  // the beams that meet a breaking criterion (bond = batch index), in batch order, with
  // the mechanism the loop decided and their state computed by the same code
  std::vector<BreakCandidate> hits;
  void resize(int n);
};

// Evaluate beams first..last-1 of the batch (callers go through the batch in chunks of
// a few hundred beams, so that the results stay in L1 cache until they are added to
// the atoms). x: positions (x, y, z) per atom, stride 3; q: orientation quaternions
// (q0, q1, q2, q3) per atom, stride 4, 2D rotations (q1 = q2 = 0), need not be
// normalised. energy: also fill out.energy; check: evaluate the breaking criteria
// (thresholds indexed like the batch; nullptr: no check).
void beam_batch_forces(const BeamBatch &b, int first, int last, const double *x, const double *q,
                       bool energy, const BreakCheckRequest *check, BeamBatchOut &out);

// The instruction-set level the loop is compiled for and runs with (x86-64 with GCC:
// "x86-64-v4" (AVX-512), "x86-64-v3" (AVX2 + FMA), "default" (SSE2); elsewhere
// "default"). Without a call of beam_batch_select_isa() the first loop picks the best
// level the CPU runs. The levels round differently (FMA): results agree to round-off.
// The level is that of every SIMD loop of the package (isa_level.h: these are its
// functions under the beam loop's names).
const char *beam_batch_isa();
const char *beam_batch_isa_names();    // every level of this build, best first
// Use level name (nullptr: the best the CPU runs). Returns 0, -1 if this CPU cannot run
// it (the level in use is unchanged), -2 if the build has no level of that name.
int beam_batch_select_isa(const char *name);

}    // namespace WoodBeam

#endif
