/* -*- c++ -*- ----------------------------------------------------------
   WOODBEAM package: fix beam/break
   Quenched Weibull cell-wall rupture (tension + bending) and tangential
   peeling of bond_style timoshenko beams. Criteria in beam_break.h; the
   exchange with the bond style (request, candidates) in beam_break_check.h.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(beam/break,FixBeamBreak);
// clang-format on
#else

#ifndef LMP_FIX_BEAM_BREAK_H
#define LMP_FIX_BEAM_BREAK_H

#include "beam_break_check.h"
#include "fix.h"

#include <vector>

namespace LAMMPS_NS {

class FixBeamBreak : public Fix {
 public:
  enum { NCOLS = 14 };    // columns of the per-event local array

  FixBeamBreak(class LAMMPS *, int, char **);
  ~FixBeamBreak() override;
  int setmask() override;
  void init() override;
  void setup(int) override;
  void setup_pre_force(int) override;
  void pre_force(int) override;
  void post_force(int) override;
  int modify_param(int, char **) override;
  double compute_vector(int) override;
  void write_restart(FILE *) override;
  void restart(char *) override;
  void grow_arrays(int) override;
  void copy_arrays(int, int, int) override;
  int pack_exchange(int, double *) override;
  int unpack_exchange(int, double *) override;
  int pack_restart(int, double *) override;
  void unpack_restart(int, int) override;
  int size_restart(int) override;
  int maxsize_restart() override;
  int pack_reverse_comm(int, int, double *) override;
  void unpack_reverse_comm(int, int *, double *) override;
  double memory_usage() override;

  // the criteria and the thresholds of the current bondlist (rebuilt if stale), as the
  // force loop gets them: fix beam/load evaluates the criticality of its static states
  WoodBeam::BreakCheckRequest criteria();
  // break these beams of this rank's bondlist now (recorded, counted, out of the bond
  // lists), as the force loop's candidates are broken: fix beam/load's static breaks,
  // decided by break_mechanism() on the criteria() (collective: every rank calls it)
  void break_beams(const std::vector<WoodBeam::BreakCandidate> &);

 protected:
  double m_weibull, eps0;
  int seed;
  WoodBeam::BreakParams params;    // p2, peeling, crush (break_params())
  class BondTimoshenko *bond;

  // cumulative counts (global, identical on all ranks) and released energy
  double nrupture, npeel, energy_released;
  // largest break_criticality() of the last step it was evaluated (want_max): this rank's,
  // all ranks' (reduced when asked for, crit_stale = 1 until then); crit_every: on every
  // due step (keyword criticality every), else at setup and on the run's last due step
  double crit_local, crit_all;
  int crit_stale, crit_every, want_max;
  // fix_modify break no: criteria and criticality evaluated, nothing broken (a probe of a
  // state, e.g. the elastic start's iteration); not in restart files (input sets it).
  // probes: the records of the beams that met a criterion at the last checked step with
  // break no (the local array while break no)
  int break_on;
  std::vector<double> probes;
  // thresholds of the current bond list, rebuilt after each reneighboring:
  // 1/eps_d per bondlist entry (0: beam outside the group, never breaks), as the
  // bond style's force loop reads them (BreakCheckRequest)
  std::vector<double> inv_eps;
  // the quenched threshold eps_d of the beam between atoms with IDs a and b
  double threshold(tagint a, tagint b) const
  {
    return WoodBeam::weibull_inverse(WoodBeam::beam_uniform(a, b, seed), m_weibull, eps0);
  }
  bigint thresh_stamp;
  int due;
  // per-event records detected on this rank (cumulative), NCOLS values each
  std::vector<double> events;
  double *damage;       // per-atom fraction of broken beams
  // per atom: beams of the node this fix broke. A broken beam leaves the atoms' bond
  // lists (BondTimoshenko::break_bond), so the fix keeps the count (migrates with the
  // atom, per-atom restart data)
  double *nbroken;
  // scratch per atom for the reverse comm: [broken in this step, intact, turned off]
  double **count;
  int maxcount;

  void build_thresholds();
  void update_damage(const std::vector<WoodBeam::BreakCandidate> *fresh);
  void refresh_local();
  void record(const WoodBeam::BreakCandidate &, std::vector<double> &) const;
};

}    // namespace LAMMPS_NS

#endif
#endif
