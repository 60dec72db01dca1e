/* -*- c++ -*- ----------------------------------------------------------
   WOODBEAM package: fix gear
   5-value Gear predictor-corrector (Allen & Tildesley) for the 2D translation
   and rotation of the nodes of a beam lattice (atom style bpm/sphere).
   The scheme itself is in gear_scheme.h; see doc/fix_gear.rst.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(gear,FixGear);
// clang-format on
#else

#ifndef LMP_FIX_GEAR_H
#define LMP_FIX_GEAR_H

#include "fix.h"
#include "gear_batch.h"

namespace LAMMPS_NS {

class FixGear : public Fix {
 public:
  // per-atom state: physical higher derivatives (v and omega live in atom->v, atom->omega),
  // the values Gear::AX..TC (gear_batch.h), one array each (gstate[k][i]), and the flag
  // (Gear::FLAG_NEW, FLAG_START, FLAG_RUNNING) in gflag (memory: 81 bytes per atom);
  // exchange and restart buffers carry all NSTATE values, FLAG last
  static constexpr int NVAL = WoodBeam::Gear::NVAL;
  static constexpr int FLAG = NVAL, NSTATE = NVAL + 1;
  enum { START_ZERO, START_JERK };

  FixGear(class LAMMPS *, int, char **);
  ~FixGear() override;
  int setmask() override;
  void init() override;
  void setup(int) override;
  void initial_integrate(int) override;
  void final_integrate() override;
  void reset_dt() override;
  double compute_scalar() override;
  double compute_vector(int) override;

  double memory_usage() override;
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
  double *gstate[NVAL];      // per-atom Gear state, one array per value
  signed char *gflag;        // per-atom FLAG
  double inertia;            // I = inertia * m * r^2
  int check_every;           // blow-up check interval (0 = off)
  int start_mode;
  double omega_max_user;     // user-given bound of omega_max (0 = none)
  double omega_max;          // bound used (0 = unknown)
  double dtcrit;             // STABILITY_LIMIT / omega_max (0 = unknown)
  const char *omega_source;
  WoodBeam::Gear::Coeffs gk;
  double ftm2v;
  int damp_flag;             // 1 = apply -gamma_t v and -gamma_r omega (fix viscous, viscous/sphere)
  double gamma_t, gamma_r;   // translational and rotational drag coefficients
  char *damp_group;          // group of the damped atoms (nullptr = fix group)
  int damp_groupbit;
  int flag2d;                // 1 = zero v_z, f_z, omega_x,y, torque_x,y (fix enforce2d)
  int rotation_exact;        // 1 = quaternion from libm cos/sin of theta (reference), 0 = series
  int isa_logged;            // 1: the passes' instruction-set level is in the log
  // 1: a local atom of the group may be FLAG_NEW (initial_integrate scans for it) or
  // FLAG_START (the corrector counts them): set where such atoms can appear (setup, new
  // and arriving atoms), so that a running step does not scan all atoms for them
  int maybe_new, maybe_start;
  // 1: the last corrector pass also ran this step's predictor (final_integrate fuses
  // the two passes when nothing reads the corrected state in between)
  int predicted;
  bigint nfused;    // steps since the last setup whose predictor ran in the corrector pass (f_ID[5])

  WoodBeam::Gear::Atoms atoms_of(int nlocal) const;
  WoodBeam::Gear::PassParams pass_params() const;
  int parse_keyword(int, int, char **);
  int parse_damp(int, int, char **);
  void init_atom(int);
  void note_flag(signed char);
  void damp_and_2d();
  double slowest_damping();
  void stability_estimate();
  void sync_theta_with_quat();
  void check_blowup(const double local[2]);
  bool next_step_predictable() const;
  template <bool CHECK> void correct_all(double *local, bool fuse);
};

}    // namespace LAMMPS_NS

#endif
#endif
