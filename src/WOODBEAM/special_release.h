/* -*- c++ -*- ----------------------------------------------------------
   WOODBEAM package: LAMMPS' special (1-2 neighbour) lists of a beam lattice
   without a pair style.

   LAMMPS builds 1-2 special lists for every molecular system; they serve only
   the exclusions of pair styles. Each atom gets room for the longest list in
   the system, and a loading point tied to n border nodes makes that n: at
   10^6 nodes with 10^3 tie beams, 4 GB. Without a pair style the lists are
   released; a pair style defined later gets them rebuilt before its first
   neighbour list.
------------------------------------------------------------------------- */

#ifndef LMP_WOODBEAM_SPECIAL_RELEASE_H
#define LMP_WOODBEAM_SPECIAL_RELEASE_H

namespace LAMMPS_NS {
class LAMMPS;

// Release the special lists if there is no pair style, rebuild them if there is one
// and they were released (by this or by a run before a restart). Call from init().
void woodbeam_special_lists(LAMMPS *lmp, const char *style);

}    // namespace LAMMPS_NS

#endif
