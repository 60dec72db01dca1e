/* ----------------------------------------------------------------------
   WOODBEAM package: the instruction-set level of the SIMD loops (see isa_select.h)
------------------------------------------------------------------------- */

#include "isa_select.h"

#include "comm.h"
#include "error.h"
#include "lammps.h"

#include "isa_level.h"

#include <cstdlib>

namespace LAMMPS_NS {

void woodbeam_select_isa(LAMMPS *lmp, const char *style, const char *what, int *log)
{
  const char *want = std::getenv("WOODBEAM_BEAM_ISA");
  if (want && *want) {
    const int err = WoodBeam::isa_select(want);
    if (err == -2)
      lmp->error->all(FLERR, "{}: WOODBEAM_BEAM_ISA={} is not a level of this build ({})", style,
                      want, WoodBeam::isa_names());
    if (err == -1)
      lmp->error->all(FLERR, "{}: WOODBEAM_BEAM_ISA={}: this CPU cannot run that level", style,
                      want);
  }
  if (!log || *log) return;
  *log = 1;
  if (lmp->comm->me == 0)
    utils::logmesg(lmp, "{}: {} compiled for {} (levels of this build: {})\n", style, what,
                   WoodBeam::isa_name(), WoodBeam::isa_names());
}

}    // namespace LAMMPS_NS
