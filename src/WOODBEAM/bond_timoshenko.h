/* -*- c++ -*- ----------------------------------------------------------
   WOODBEAM package: bond_style timoshenko
   2D corotational Timoshenko beam (cell wall) with rotational DOFs.
   Mechanics in beam_timoshenko.h; this class adapts it to LAMMPS.
------------------------------------------------------------------------- */

#ifdef BOND_CLASS
// clang-format off
BondStyle(timoshenko,BondTimoshenko);
// clang-format on
#else

#ifndef LMP_BOND_TIMOSHENKO_H
#define LMP_BOND_TIMOSHENKO_H

#include "beam_batch.h"
#include "bond.h"

#include <vector>

namespace LAMMPS_NS {

class BondTimoshenko : public Bond {
 public:
  // per-bond history layout in fix BOND_HISTORY (atom i = lower tag): reference length
  // and the end constants r of BeamReference. H_L = 0: not stored yet. A broken beam is
  // removed from the atoms' bond lists (break_bond), so it has no history.
  enum { H_L, H_RIC, H_RIS, H_RJC, H_RJS, NHISTORY };

  BondTimoshenko(class LAMMPS *);
  ~BondTimoshenko() override;
  void compute(int, int) override;
  void settings(int, char **) override;
  void coeff(int, char **) override;
  void init_style() override;
  double equilibrium_distance(int) override;
  void write_restart(FILE *) override;
  void read_restart(FILE *) override;
  void write_restart_settings(FILE *) override;
  void read_restart_settings(FILE *) override;
  void write_data(FILE *) override;
  double single(int, double, int, int, double &) override;
  void *extract(const char *, int &) override;
  double memory_usage() override;

  // --- interface for fix beam/break (the structs and the protocol: beam_break_check.h) ---
  // evaluate the breaking criteria in the next compute() (that one only)
  void request_break_check(const WoodBeam::BreakCheckRequest &req);
  // the intact beams that met a criterion in the last compute() asked to check
  const std::vector<WoodBeam::BreakCandidate> &break_candidates() const { return candidates; }
  // the largest break_criticality() of this rank's beams in that compute() (0 for none)
  double break_check_max() const { return check_max; }
  // break bond n of the neighbor bondlist for good: removed from the atoms' bond lists
  void break_bond(int n);
  // the beams of this rank's bondlist as the last compute() evaluated them (beam n = bondlist
  // entry n; a broken beam has zero stiffness): fix beam/load's static solves
  const WoodBeam::BeamBatch &beams() const { return batch; }
  // global Gershgorin bound of omega_max^2 (needs rmass, radius; I = factor m r^2)
  double omega_max_sq(double inertia_factor);
  int pack_reverse_comm(int, int, double *) override;
  void unpack_reverse_comm(int, int *, double *) override;
  int pack_forward_comm(int, int *, double *, int, int *) override;
  void unpack_forward_comm(int, int, double *) override;

 protected:
  double *E, *G, *w, *depth;
  class FixBondHistory *fix_bond_history;
  char *id_fix_history, *id_fix_dummy;
  double r0_max;
  std::vector<WoodBeam::BeamSection> section;    // per bond type, set with the coefficients
  WoodBeam::BeamBatch batch;       // the bondlist as arrays, rebuilt with it (build_batch)
  WoodBeam::BeamBatchOut bout;     // per-beam loads of the current step
  bigint batch_stamp;              // neighbor->ncalls of the batch's bondlist
  std::vector<double> gersh_rows;    // omega_max_sq(): 2 row sums per atom (incl. ghosts)
  // reference of a beam across a periodic boundary (keyword reference): IMAGE: the data
  // file's unwrapped vector, an ERROR where the minimum image differs; MINIMUM_IMAGE: the
  // minimum image (periodic networks whose walls wrap around the box)
  enum { REF_IMAGE, REF_MINIMUM_IMAGE };
  int ref_mode = REF_IMAGE;
  std::vector<double> xu;    // store_data(): unwrapped x, y per atom (incl. ghosts)
  int isa_logged = 0;                        // 1: the loop's level is in the log
  int check_pending;                         // 1: the next compute() checks breaking
  WoodBeam::BreakCheckRequest check_request;
  std::vector<WoodBeam::BreakCandidate> candidates;
  double check_max;

  void allocate();
  void select_isa();
  void set_section(int type);    // section[type] from E, G, w, depth
  void create_history();
  void store_data();
  void unwrapped_coords();
  int image_conflict(int a, int b, double &len) const;
  void report_image_conflict(tagint a, tagint b, double len, double min_len, int dim);
  void build_batch();
  void collect_candidates();
  static constexpr int CHUNK = 256;    // beams per call of the SIMD loop
  void check_atom_style();
  // reference geometry of a beam from its history values, of bondlist entry n
  static WoodBeam::BeamReference decode_reference(const double *h);
  WoodBeam::BeamReference reference(int n) const;
  // slot of atom a's bond list that holds the intact beam a-b (a local), or -1
  int intact_slot(int a, int b) const;
};

}    // namespace LAMMPS_NS

#endif
#endif
