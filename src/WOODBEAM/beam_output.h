/* -*- c++ -*- ----------------------------------------------------------
   WOODBEAM: the per-beam values bond_style timoshenko's single() returns besides the
   energy (its svector, in this order), and their names. dump beam accepts the same
   names as its keywords; both read this one table.
------------------------------------------------------------------------- */

#ifndef WOODBEAM_BEAM_OUTPUT_H
#define WOODBEAM_BEAM_OUTPUT_H

namespace WoodBeam {

enum BeamOutput { OUT_STRAIN, OUT_PHI_I, OUT_PHI_J, OUT_N, OUT_V, OUT_MI, OUT_MJ, NBEAM_OUTPUT };

// keyword of each value, indexed by BeamOutput
constexpr const char *BEAM_OUTPUT_NAMES[NBEAM_OUTPUT] = {"strain", "phi_i", "phi_j", "N",
                                                         "V",      "Mi",    "Mj"};

}    // namespace WoodBeam

#endif
