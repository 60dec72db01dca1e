/* -*- c++ -*- ----------------------------------------------------------
   WOODBEAM package: fix beam/grip
   Tie beams between one loading point atom and every node of the fix group,
   computed on the owner of each node (the element of beam_kernel.h, the tie
   mechanics in beam_grip.h): no bonds, special lists or long ghost cutoff.
   See doc/fix_beam_grip.rst.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(beam/grip,FixBeamGrip);
// clang-format on
#else

#ifndef LMP_FIX_BEAM_GRIP_H
#define LMP_FIX_BEAM_GRIP_H

#include "beam_grip.h"
#include "fix.h"

#include <vector>

namespace LAMMPS_NS {

class FixBeamGrip : public Fix {
 public:
  // per-atom reference of a node's tie (BeamReference); L = 0: the atom is not tied
  enum { R_L, R_RIC, R_RIS, R_RJC, R_RJS, NREF };

  FixBeamGrip(class LAMMPS *, int, char **);
  ~FixBeamGrip() override;
  int setmask() override;
  void init() override;
  void setup(int) override;
  void min_setup(int) override;
  void post_neighbor() override;
  void post_force(int) override;
  void min_post_force(int) override;
  double compute_scalar() override;
  double compute_vector(int) override;

  void write_restart(FILE *) override;
  void restart(char *) override;
  double memory_usage() override;
  WoodBeam::GripTies ties() const
  {
    return WoodBeam::GripTies{(int64_t) lp_tag, section, ref, tied.data(), (int) tied.size(), hold};
  }
  void grow_arrays(int) override;
  void copy_arrays(int, int, int) override;
  void set_arrays(int) override;
  int pack_exchange(int, double *) override;
  int unpack_exchange(int, double *) override;
  int pack_restart(int, double *) override;
  void unpack_restart(int, int) override;
  int size_restart(int) override;
  int maxsize_restart() override;

 protected:
  tagint lp_tag;                // the loading point's atom ID
  int tie_type;                 // bond type whose coefficients give the tie section
  WoodBeam::BeamSection section;
  double **ref;                 // per atom: NREF values
  int stored;                   // 1: the references are taken
  std::vector<int> tied;        // local atoms with a tie, rebuilt after reneighboring
  WoodBeam::GripSum total;      // of the last post_force, summed over the ranks
  bigint ntied;                 // ties over all ranks
  int hold;                     // 1: the loading point's force is set to zero after the ties' load

  WoodBeam::GripPoint loading_point();
  void store_references(const WoodBeam::GripPoint &);
  void list_tied();
  void check_order();
};

}    // namespace LAMMPS_NS

#endif
#endif
