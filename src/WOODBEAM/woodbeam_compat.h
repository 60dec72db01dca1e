/* -*- c++ -*- ----------------------------------------------------------
   WOODBEAM: the LAMMPS API differences between the LAMMPS versions WOODBEAM
   supports (4Feb2025 and 4Jul2026), one guard each, named by the version that
   needs it. WOODBEAM_LAMMPS_VERSION_NUMBER (yyyymmdd of LAMMPS' src/version.h)
   is set by the build: cmake/Modules/Packages/WOODBEAM.cmake in a LAMMPS tree,
   the plugin's CMakeLists.txt, or Makefile.package by src/WOODBEAM/Install.sh (make).
------------------------------------------------------------------------- */

#ifndef LMP_WOODBEAM_COMPAT_H
#define LMP_WOODBEAM_COMPAT_H

#include "domain.h"

#ifndef WOODBEAM_LAMMPS_VERSION_NUMBER
#error "WOODBEAM: WOODBEAM_LAMMPS_VERSION_NUMBER is not defined: build with -DPKG_WOODBEAM=on and cmake/Modules/Packages/WOODBEAM.cmake, or install the package with 'make yes-woodbeam'"
#endif

namespace LAMMPS_NS::WoodbeamCompat {

// LAMMPS 4Jul2026: Domain::minimum_image takes the caller's FLERR (for its error message)
inline void minimum_image(const Domain *domain, const char *file, int line, double &dx,
                          double &dy, double &dz)
{
#if WOODBEAM_LAMMPS_VERSION_NUMBER >= 20260704
  domain->minimum_image(file, line, dx, dy, dz);
#else
  (void) file;
  (void) line;
  domain->minimum_image(dx, dy, dz);
#endif
}

}    // namespace LAMMPS_NS::WoodbeamCompat

#endif
