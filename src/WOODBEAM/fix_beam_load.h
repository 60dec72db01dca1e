/* -*- c++ -*- ----------------------------------------------------------
   WOODBEAM package: fix beam/load
   Loads a beam lattice between a held and a pulled group of atoms to final failure:
   a pull at constant rate (ramped from rest, or from a static corotational pre-load to a
   criticality of fix beam/break, solved by Newton with PETSc in LAMMPS' decomposition),
   the load and displacement as global outputs, and a stop at separation like fix halt.
   The static solves: beam_static_solver.h; the element tangent: beam_tangent.h.
   See doc/fix_beam_load.rst.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(beam/load,FixBeamLoad);
// clang-format on
#else

#ifndef LMP_FIX_BEAM_LOAD_H
#define LMP_FIX_BEAM_LOAD_H

#include "fix.h"

#include <string>
#include <vector>

namespace LAMMPS_NS {

class FixBeamLoad : public Fix {
 public:
  // phases (output 6)
  enum { PHASE_NEW = 0, PHASE_STATIC = 1, PHASE_PULL = 2, PHASE_SEPARATED = 3 };

  FixBeamLoad(class LAMMPS *, int, char **);
  ~FixBeamLoad() override;
  int setmask() override;
  void init() override;
  void setup(int) override;
  void post_force(int) override;
  void end_of_step() override;
  void post_run() override;
  double compute_scalar() override;
  double compute_vector(int) override;
  void write_restart(FILE *) override;
  void restart(char *) override;
  double memory_usage() override;

 protected:
  int held_bit, pulled_bit;
  bigint nheld, npulled;
  std::string held_name, pulled_name;
  double rate, t_ramp;
  double preload_target, ctol;      // preload_target 0: no static pre-load
  double drag_t, drag_r;            // the drag of fix gear on drag_bit atoms
  int drag_bit;
  double halt_frac;
  int halt_count, halt_every;
  std::string solver_kind, petsc_options;
  double newton_tol;
  int newton_max;
  int nbreaks;             // sequentially linear static breaks (keywords breaks, btol, isolated)
  double btol, isolated;
  int checkpoint_every;    // keyword checkpoint: restart files every this many steps
  int reuse_its;           // keyword reuse: CG iterations on an earlier factor
  std::string checkpoint_file;
  std::string curve_file;  // keyword curve: the pre-load's static equilibria as CSV

  class FixBeamBreak *brk;
  class BondTimoshenko *bond;
  std::vector<class FixBeamGrip *> grips;

  // state (restart): phase, the pull applied statically, the start step of the pull,
  // the groups' mean x at the start, the peak load and the displacement it had, the
  // low-load checks in a row
  int phase;
  double s_pre;
  bigint step_start;
  double xh0, xp0;
  double peak, disp_peak;
  int nlow;
  double nsolves, nnewton;
  // outputs of the last step: pulled and held load, displacement
  double load, load_held, disp;
  int have_static_load;    // 1: this setup reports the static solve's load
  double crit_static;      // the pre-load's criticality (output 4 at its step)

  double ramp_velocity() const;
  void measure(bool apply);
  void static_preload();
};

}    // namespace LAMMPS_NS

#endif
#endif
