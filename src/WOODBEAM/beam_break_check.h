/* -*- c++ -*- ----------------------------------------------------------
   WOODBEAM: what fix beam/break and bond_style timoshenko exchange (pure structs).

   On a step when breaking is due, fix beam/break (pre_force) hands the bond style a
   BreakCheckRequest: BondTimoshenko::request_break_check(). The next compute() of the
   bond style evaluates break_mechanism() (beam_break.h) for every beam inside its
   SIMD force loop (no second pass over the beams) and keeps the few beams that meet a
   criterion as BreakCandidates, with the mechanism the loop decided and the beam's
   state: BondTimoshenko::break_candidates(). The fix (post_force) records and breaks
   exactly those, with that mechanism. Asked for (want_max), the bond style also returns
   the largest break_criticality() of its beams, from a second pass over them that
   step: BondTimoshenko::break_check_max(). A request holds for one compute() only.
------------------------------------------------------------------------- */

#ifndef WOODBEAM_BEAM_BREAK_CHECK_H
#define WOODBEAM_BEAM_BREAK_CHECK_H

#include "beam_break.h"

namespace WoodBeam {

// Parameters of the criteria and one threshold per beam.
struct BreakCheckRequest {
  BreakParams params;
  const double *inv_eps = nullptr;    // 1/eps_d per bondlist entry (0: never breaks)
  bool want_max = false;              // also the largest break_criticality() (a second pass)
};

// One beam that meets a criterion in the force loop.
struct BreakCandidate {
  int bond;                // index in the bondlist (= in the beam batch)
  int i1, i2;              // local atoms, i1 = the lower atom ID
  int mechanism;           // BREAK_RUPTURE or BREAK_PEEL: the loop's decision
  double strain;           // (l - L) / L
  double phi_i, phi_j;     // end rotations
  double N;                // axial force, tension > 0
  double pull;             // peel load N |e.t| (peel_measure)
  double measure;          // break_measure() of the mechanism
  double energy;           // elastic energy released by breaking it
};

}    // namespace WoodBeam

#endif
