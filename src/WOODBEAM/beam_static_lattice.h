/* -*- c++ -*- ----------------------------------------------------------
   WOODBEAM: the static corotational equilibrium of a beam lattice in LAMMPS'
   decomposition (fix beam/load's pre-load).

   The unknowns are x, y, theta of every atom, numbered 3 (atom ID - 1) + k, each rank
   owning its local atoms' rows. Every beam of bond_style timoshenko (its batch: the
   same references and stiffness the force loop uses) and every tie of each fix
   beam/grip is one element (beam_tangent.h: forces and exact tangent from beam_kernel());
   an element's entries are assembled where it is computed, ghosts and loading points
   included (COO pairs: beam_static_solver.h). Bound: x and y of the held and pulled
   groups (the pulled group's x is moved by the pull), all of an atom outside the fix
   group; rotations are free (hinges).

   Newton's method solves the equilibrium to the residual: the largest force (and torque
   over the mean wall length) left on a free unknown, relative to the largest reaction on
   a bound one, below newton_tol. The pre-load is the pull at which fix beam/break's
   criticality (break_criticality(), beam_break.h: the rule the force loop breaks by)
   reaches the target: first on the linear field (cheap: no solve), then by secant and
   Illinois steps on the Newton-solved equilibrium, continued from the last state. At the
   end the lattice gets the quasi-static velocity field (rate x dq/ds, from the tangent at
   that state) and the static offset of the drag of that field (as tension.lmp's elastic
   start did: the drag is in balance from the first step).
------------------------------------------------------------------------- */

#ifndef WOODBEAM_BEAM_STATIC_LATTICE_H
#define WOODBEAM_BEAM_STATIC_LATTICE_H

#include "beam_break_check.h"
#include "beam_kernel.h"
#include "pointers.h"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace WoodBeam {

class StaticSolver;

struct StaticPreload {
  double target = 0.9;       // criticality of the pre-loaded state
  double ctol = 0.01;        // relative tolerance on it
  double rate = 0.0;         // pull velocity after the pre-load
  double drag_t = 0.0, drag_r = 0.0;    // drag of fix gear on the drag_bit atoms
  int drag_bit = 0;
  double newton_tol = 1e-9;
  int newton_max = 25;
  // sequentially linear isolated breaks: at most breaks static breaks, each found at a
  // criticality in [1, 1 + btol] and broken statically when the lattice solved without
  // its walls stays below isolated (else the pre-load goes to target before that break)
  int reuse = -1;             // cholesky: CG iterations with an earlier factor before refactorising (-1: by cost)
  int breaks = 0;
  double btol = 0.002, isolated = 0.8;
};

// one break the pre-load found (criticality in [1, 1 + btol]) and probed
struct StaticBreakRecord {
  double pull = 0.0;           // the pull displacement at which it breaks
  int walls = 0;               // walls that meet the criterion there
  double without = -1.0;       // criticality of the lattice solved without them (-1: no solution)
  int isolated = 0;            // 1: broken statically; 0: the pre-load stopped before it
};

// one static equilibrium the pre-load solved, on the way to its state (the curve of fix
// beam/load's keyword curve)
struct StaticPoint {
  double pull = 0.0;           // pull displacement
  double load = 0.0, load_held = 0.0;    // x reactions, as in StaticPreloadResult
  double criticality = 0.0;    // fix beam/break's there
  int walls = 0;               // walls broken statically before it
};

struct StaticPreloadResult {
  double pull = 0.0;           // the pre-load's pull displacement
  double criticality = 0.0;    // fix beam/break's criticality there
  double load = 0.0, load_held = 0.0;    // x reactions: on the pulled group (tension > 0), the held one
  double residual = 0.0;       // of the last Newton iteration (relative, see above)
  int solves = 0, newton = 0;  // linear solves, Newton iterations
  int factorisations = 0;      // of them, factorisations (cholesky; the others reuse a factor)
  int static_breaks = 0;       // breaks made statically (each may break several walls)
  int walls_broken = 0;        // walls they broke
  int avalanche = 0;           // 1: a break was not isolated (the pre-load stopped before it)
  std::vector<StaticBreakRecord> breaks;    // in the order found
  std::vector<StaticPoint> curve;           // every equilibrium on the way, in the order solved
};

}    // namespace WoodBeam

namespace LAMMPS_NS {

class StaticLattice : protected Pointers {
 public:
  StaticLattice(class LAMMPS *, int groupbit, int held_bit, int pulled_bit,
                class BondTimoshenko *, class FixBeamBreak *,
                const std::vector<class FixBeamGrip *> &);
  ~StaticLattice() override;
  // the pre-load (throws WoodBeam::SolverError); leaves the atoms pre-loaded and moving
  WoodBeam::StaticPreloadResult preload(const WoodBeam::StaticPreload &, const std::string &solver,
                                        const std::string &prefix, const std::string &options);

 private:
  int groupbit, held_bit, pulled_bit;
  class BondTimoshenko *bond;
  class FixBeamBreak *brk;
  std::vector<class FixBeamGrip *> grips;
  std::unique_ptr<WoodBeam::StaticSolver> solver;

  // one element: a beam (batch index n) or a tie (node i of grip g)
  struct Element {
    int n, i, g;
  };
  std::vector<Element> elements;
  // a loading point as every rank sees it: state, ID, whether its x, y are bound,
  // whether it is pulled, and its owner's local index (-1 elsewhere)
  struct Point {
    double x, y, q[4];
    int64_t tag;
    int bound, pulled, local;
  };
  std::vector<Point> points;
  std::vector<double> lp_sum;    // per grip: force and torque on its loading point
  std::vector<double> vals;      // COO values, in the pattern's order
  std::vector<double> ext;       // external loads per owned atom (x, y, z torque), or none
  std::vector<char> off;         // per batch beam: 1 = turned off for a probe
  bool have_pattern = false;
  double mean_length = 1.0;
  int nsolves = 0, nfactor = 0;
  double newton_load = 0.0, newton_held = 0.0;    // the reactions of newton()'s last equilibrium

  void collect_elements();
  void check_connected();
  void update_points();
  WoodBeam::BeamInput element_input(const Element &, int64_t dof[6], int bound[6], int pulled[6]) const;
  void assemble(double ds, bool with_forces);
  void rhs(double ds, std::vector<double> &b) const;
  void solve(const std::vector<double> &b, std::vector<double> &dq);
  void apply(const std::vector<double> &dq, double scale);
  void set_state(const std::vector<double> &q);
  void get_state(std::vector<double> &q) const;
  double criticality();
  double residual(double &load, double &load_held) const;
  int newton(double ds, const WoodBeam::StaticPreload &, double &res);
  void tangent_field(std::vector<double> &u);
  bool search(double goal, double lo, double hi, const WoodBeam::StaticPreload &, double &s_now,
              double &c, WoodBeam::StaticPreloadResult &);
  std::vector<WoodBeam::BreakCandidate> candidates();
  template <class F> void each_breakable(F visit);
};

}    // namespace LAMMPS_NS

#endif
