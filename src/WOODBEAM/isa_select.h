/* -*- c++ -*- ----------------------------------------------------------
   WOODBEAM package: the instruction-set level of the SIMD loops (isa_level.h)
   as the styles set it: the best this CPU runs, or the one the environment
   variable WOODBEAM_BEAM_ISA names (for benchmarks), logged once per run.
------------------------------------------------------------------------- */

#ifndef LMP_WOODBEAM_ISA_SELECT_H
#define LMP_WOODBEAM_ISA_SELECT_H

namespace LAMMPS_NS {
class LAMMPS;

// Apply WOODBEAM_BEAM_ISA (an ERROR if this build has no such level or this CPU
// cannot run it) and, if log is not null and *log is 0, print the level in use for
// what ("the beam loop", ...) and set *log = 1. Call from init().
void woodbeam_select_isa(LAMMPS *lmp, const char *style, const char *what, int *log);

}    // namespace LAMMPS_NS

#endif
