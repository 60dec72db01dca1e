/* -*- c++ -*- ----------------------------------------------------------
   WOODBEAM: the per-atom restart values of a fix in atom->extra (pure, no LAMMPS).
   LAMMPS stores the blocks of all fixes with per-atom restart data one after the
   other, each starting with its size (pack_restart's buf[0]); unpack_restart(i, nth)
   gets the index nth of its own block.
------------------------------------------------------------------------- */

#ifndef WOODBEAM_RESTART_EXTRA_H
#define WOODBEAM_RESTART_EXTRA_H

namespace WoodBeam {

// the values (after the size word) of the nth block of one atom's extra row
inline const double *restart_values(const double *extra_row, int nth)
{
  int m = 0;
  for (int k = 0; k < nth; k++) m += static_cast<int>(extra_row[m]);
  return extra_row + m + 1;
}

}    // namespace WoodBeam

#endif
