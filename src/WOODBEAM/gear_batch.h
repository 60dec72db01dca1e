/* -*- c++ -*- ----------------------------------------------------------
   WOODBEAM: the predictor and corrector passes of fix gear over all atoms of a
   rank, pure functions (no LAMMPS data structures).

   One SIMD loop per pass (gear_batch.cpp, compiled per instruction-set level,
   isa_level.h) applies the per-atom functions of gear_scheme.h and the branch-free
   rotation series of planar_rotation.h to every atom; the rare cases are separate
   passes after it: atoms outside the fix group or with the start jerk pending (a
   selecting loop, then the start atoms one by one), and rotations beyond the series'
   range (libm's cos and sin). The corrector and the next step's predictor can also run
   as one pass (correct_predict_atoms: the memory traffic of one pass instead of two). The file is compiled without FMA contraction: every
   level gives the same bits as the per-atom functions applied one atom at a time
   (unittest/cpp/test_gear_batch.cpp).
------------------------------------------------------------------------- */

#ifndef WOODBEAM_GEAR_BATCH_H
#define WOODBEAM_GEAR_BATCH_H

#include "gear_scheme.h"

namespace WoodBeam {
namespace Gear {

  // the Gear state of one atom beyond x, v (atom->v) and omega_z (atom->omega[2]):
  // acceleration, jerk and snap of x and y, theta (continuous) and its derivatives
  enum StateIndex { AX, AY, BX, BY, CX, CY, TH, TA, TB, TC, NVAL };
  // per-atom flag: 0 = not initialised, 1 = initialised, first step pending (start
  // jerk), 2 = running
  enum { FLAG_NEW = 0, FLAG_START = 1, FLAG_RUNNING = 2 };

  // atoms 0..n-1: LAMMPS' per-atom arrays (x, v, omega, f, torque 3 values per atom,
  // quat 4) and the Gear state as NVAL arrays (structure of arrays)
  struct Atoms {
    int n;
    double *x, *v, *omega, *quat, *f, *torque;
    const double *rmass, *radius;
    const int *mask;
    signed char *flag;
    double *s[NVAL];
  };

  struct PassParams {
    Coeffs k;
    int groupbit;       // the atoms of the fix
    bool group_all;     // every atom has groupbit (group all): no per-atom test
    bool exact;         // quaternion from libm's cos and sin (else the series)
    // corrector: acceleration F ftm2v / m, angular one T ftm2v / (inertia m r^2)
    double ftm2v, inertia;
    // drag -gamma_t v, -gamma_r omega on the atoms with damp_bit, then (twod) the 2d
    // constraint, as fix viscous, viscous/sphere and enforce2d
    bool damp, twod;
    int damp_bit;
    double gamma_t, gamma_r;
    // corrector: an atom of the group may have the start jerk pending (false: none has,
    // the atoms are not scanned for it)
    bool maybe_start = true;
  };

  // the blow-up measures of the corrected atoms: count of non-finite states, max of
  // the squared runaway ratios |v| dt / r and |omega| dt
  struct BlowupMeasures {
    double nonfinite = 0.0, runaway2 = 0.0;
  };

  // the predictor of every atom of the group (all initialised), quaternion from theta
  void predict_atoms(const Atoms &a, const PassParams &p);
  // drag and 2d constraint, start jerk (flag 1 -> 2), corrector and quaternion of every
  // atom of the group; check: also the blow-up measures (dt2 = dt^2)
  BlowupMeasures correct_atoms(const Atoms &a, const PassParams &p, bool check, double dt2);
  // the corrector of this step and the predictor of the next in one pass, for a step
  // after which nothing reads the corrected state (no atom may have the start jerk
  // pending): x, v, omega, the Gear state and the quaternion become the next step's
  // predicted ones, the bits of correct_atoms() then predict_atoms(); f and torque are
  // left as the force computation made them (without the drag); the blow-up measures
  // are those of the corrected state
  BlowupMeasures correct_predict_atoms(const Atoms &a, const PassParams &p, bool check, double dt2);

}    // namespace Gear
}    // namespace WoodBeam

#endif
