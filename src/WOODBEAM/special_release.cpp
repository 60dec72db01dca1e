/* ----------------------------------------------------------------------
   WOODBEAM package: release / rebuild LAMMPS' special lists (see the header)
------------------------------------------------------------------------- */

#include "special_release.h"

#include "atom.h"
#include "atom_vec.h"
#include "comm.h"
#include "force.h"
#include "memory.h"
#include "special.h"

#include <mpi.h>

using namespace LAMMPS_NS;

void LAMMPS_NS::woodbeam_special_lists(LAMMPS *lmp, const char *style)
{
  Atom *atom = lmp->atom;
  if (atom->molecular != Atom::MOLECULAR || lmp->kokkos) return;
  int **nspecial = atom->nspecial;
  const int nlocal = atom->nlocal;

  if (lmp->force->pair == nullptr) {
    int mine = 0, any = 0;
    for (int i = 0; i < nlocal && !mine; i++) mine = nspecial[i][2] > 0;
    MPI_Allreduce(&mine, &any, 1, MPI_INT, MPI_MAX, lmp->world);
    if (!any && atom->maxspecial <= 1) return;
    const int old = atom->maxspecial;
    for (int i = 0; i < nlocal; i++) nspecial[i][0] = nspecial[i][1] = nspecial[i][2] = 0;
    atom->maxspecial = 1;
    lmp->memory->destroy(atom->special);
    lmp->memory->create(atom->special, atom->nmax, atom->maxspecial, "atom:special");
    atom->avec->grow_pointers();
    if (lmp->comm->me == 0)
      utils::logmesg(lmp, "{}: no pair style: LAMMPS' special lists released (up to {} neighbours per atom)\n",
                     style, old);
    return;
  }

  // a pair style: rebuild lists that were released (an atom with bonds but no list)
  int mine = 0, any = 0;
  for (int i = 0; i < nlocal && !mine; i++) mine = atom->num_bond[i] > 0 && nspecial[i][0] == 0;
  MPI_Allreduce(&mine, &any, 1, MPI_INT, MPI_MAX, lmp->world);
  if (!any) return;
  if (lmp->comm->me == 0) utils::logmesg(lmp, "{}: a pair style is defined: rebuilding the special lists\n", style);
  Special special(lmp);
  special.build();
}
