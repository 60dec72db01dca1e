/* -*- c++ -*- ----------------------------------------------------------
   WOODBEAM: which vector is a beam's reference in a periodic box (pure, no LAMMPS).

   The intended beam vector is the one of the data file's unwrapped coordinates,
   x + image flags x box length. The reference is taken by the minimum image; the
   two agree unless, in a periodic dimension, the unwrapped vector is longer than
   half the box: then the minimum image would silently make a different (shorter)
   beam, e.g. a 70 um wall in a 100 um box a 30 um one. A beam of exactly half the
   box is ambiguous: the rule tolerates round-off there (IMAGE_TOL) and leaves it
   to the minimum image.
------------------------------------------------------------------------- */

#ifndef WOODBEAM_BEAM_REFERENCE_IMAGE_H
#define WOODBEAM_BEAM_REFERENCE_IMAGE_H

#include <cmath>

namespace WoodBeam {

// relative round-off of unwrapped coordinates (x + n L) against half the box
constexpr double IMAGE_TOL = 1e-9;

// The first dimension (0 = x, 1 = y) in which the unwrapped beam vector du cannot be
// taken by the minimum image (|du| > half the box length prd of a periodic dimension),
// or -1 if it can. For a triclinic box du and prd are in box fractions (prd = 1).
inline int reference_image_conflict(const double du[2], const double prd[2], const int periodic[2])
{
  for (int d = 0; d < 2; d++)
    if (periodic[d] && std::fabs(du[d]) > 0.5 * prd[d] * (1.0 + IMAGE_TOL)) return d;
  return -1;
}

}    // namespace WoodBeam

#endif
