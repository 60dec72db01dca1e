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
#include "gear_scheme.h"

namespace LAMMPS_NS {

class FixGear : public Fix {
 public:
  // per-atom state: physical higher derivatives (v and omega live in atom->v, atom->omega)
  enum { AX, AY, BX, BY, CX, CY, TH, TA, TB, TC, FLAG, NSTATE };
  // FLAG: 0 = not initialised, 1 = initialised, first step pending (start jerk), 2 = running
  // stored as NVAL doubles (AX..TC) in gstate and one byte in gflag (memory: 81 instead of
  // 96 bytes per atom); exchange and restart buffers carry all NSTATE values, FLAG last
  static constexpr int NVAL = FLAG;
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
  double *gstate;            // per-atom Gear state, NVAL values per atom (flat)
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

  double *state(int i) { return gstate + (bigint) i * NVAL; }
  int parse_keyword(int, int, char **);
  int parse_damp(int, int, char **);
  void init_atom(int);
  void damp_and_2d();
  void stability_estimate();
  void sync_theta_with_quat();
  void check_blowup(const double local[2]);
  template <bool CHECK> void correct_all(double *local);
};

}    // namespace LAMMPS_NS

#endif
#endif
