/* ----------------------------------------------------------------------
   WOODBEAM: static corotational equilibrium of the lattice (beam_static_lattice.h)
------------------------------------------------------------------------- */

#include "beam_static_lattice.h"

#include "beam_break.h"
#include "beam_grip.h"
#include "beam_static_solver.h"
#include "beam_tangent.h"
#include "bond_timoshenko.h"
#include "fix_beam_break.h"
#include "fix_beam_grip.h"
#include "planar_rotation.h"
#include "woodbeam_compat.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "force.h"

#include <algorithm>
#include <cmath>

using namespace LAMMPS_NS;
using namespace WoodBeam;

// the kernel's inputs of beam n of the batch at the atoms' current state (as the force
// loop reads them); on = 0: the beam without stiffness (turned off for a probe)
static BeamInput batch_input(const BeamBatch &b, int n, double **x, double **quat, double on = 1.0)
{
  const int i = b.i[n], j = b.j[n];
  double zi[3], zj[3];
  node_rotation(quat[i], zi);
  node_rotation(quat[j], zj);
  return BeamInput{x[j][0] - x[i][0], x[j][1] - x[i][1], zi[0], zi[1], zi[2], zj[0], zj[1], zj[2],
                   b.ric[n], b.ris[n], b.rjc[n], b.rjs[n], b.L[n], on * b.ka[n], on * b.kb[n], on * b.kc[n]};
}

StaticLattice::StaticLattice(LAMMPS *lmp, int groupbit_, int held_bit_, int pulled_bit_,
                             BondTimoshenko *bond_, FixBeamBreak *brk_,
                             const std::vector<FixBeamGrip *> &grips_) :
    Pointers(lmp), groupbit(groupbit_), held_bit(held_bit_), pulled_bit(pulled_bit_), bond(bond_),
    brk(brk_), grips(grips_)
{
}

StaticLattice::~StaticLattice() = default;

/* ----------------------------------------------------------------------
   the elements computed on this rank: the batch's beams (each once: with
   newton_bond off a beam between two ranks is on both, and counted where its
   lower-ID end is local) and the ties of this rank's tied nodes
------------------------------------------------------------------------- */

void StaticLattice::collect_elements()
{
  elements.clear();
  const BeamBatch &b = bond->beams();
  const int nlocal = atom->nlocal;
  double lsum = 0.0, lcount = 0.0;
  for (int n = 0; n < b.size(); n++) {
    if (b.ka[n] == 0.0 && b.kb[n] == 0.0) continue;    // broken
    if (!force->newton_bond && b.i[n] >= nlocal) continue;
    elements.push_back(Element{n, b.i[n], -1});
    lsum += b.L[n];
    lcount += 1.0;
  }
  for (int g = 0; g < (int) grips.size(); g++) {
    const GripTies t = grips[g]->ties();
    for (int k = 0; k < t.ntied; k++) elements.push_back(Element{-1, t.tied[k], g});
  }
  double mine[2] = {lsum, lcount}, all[2];
  MPI_Allreduce(mine, all, 2, MPI_DOUBLE, MPI_SUM, world);
  mean_length = all[1] > 0.0 ? all[0] / all[1] : 1.0;
  lp_sum.assign(3 * grips.size(), 0.0);
}

// every free unknown belongs to an element: an atom with none (a lone atom, a node whose
// walls all broke) is named; a detached fragment of several atoms is found by the
// solver (the factorisation's null pivots)
void StaticLattice::check_connected()
{
  const int nlocal = atom->nlocal, nall = nlocal + atom->nghost;
  double **f = atom->f, **torque = atom->torque;
  for (int i = 0; i < nall; i++) f[i][0] = f[i][1] = f[i][2] = torque[i][0] = torque[i][1] = torque[i][2] = 0.0;
  std::vector<double> lp(grips.size(), 0.0), lpall(grips.size());
  for (const Element &e : elements) {
    f[e.i][0] += 1.0;
    if (e.g < 0) f[bond->beams().j[e.n]][0] += 1.0;
    else lp[e.g] += 1.0;
  }
  comm->reverse_comm();
  if (!grips.empty())
    MPI_Allreduce(lp.data(), lpall.data(), (int) lp.size(), MPI_DOUBLE, MPI_SUM, world);
  for (int g = 0; g < (int) grips.size(); g++)
    if (points[g].local >= 0) f[points[g].local][0] += lpall[g];
  tagint lone = MAXTAGINT;
  for (int i = 0; i < nlocal; i++)
    if ((atom->mask[i] & groupbit) && f[i][0] == 0.0) lone = std::min(lone, atom->tag[i]);
  tagint first;
  MPI_Allreduce(&lone, &first, 1, MPI_LMP_TAGINT, MPI_MIN, world);
  for (int i = 0; i < nall; i++) f[i][0] = 0.0;
  if (first != MAXTAGINT)
    throw SolverError("the stiffness matrix is singular: atom " + std::to_string((long long) first) +
                      " of the fix group has no beam and no tie (a part of the specimen not tied "
                      "to the held and pulled groups)");
}

// the loading points' state and roles, from their owners
void StaticLattice::update_points()
{
  points.resize(grips.size());
  for (int g = 0; g < (int) grips.size(); g++) {
    const GripTies t = grips[g]->ties();
    const int i = atom->map((tagint) t.lp_tag);
    double mine[9] = {0.0}, all[9];
    const bool own = i >= 0 && i < atom->nlocal;
    if (own) {
      const int m = atom->mask[i];
      mine[0] = atom->x[i][0];
      mine[1] = atom->x[i][1];
      for (int k = 0; k < 4; k++) mine[2 + k] = atom->quat[i][k];
      mine[6] = (!(m & groupbit) || (m & (held_bit | pulled_bit))) ? 1.0 : 0.0;
      mine[7] = (m & pulled_bit) && (m & groupbit) ? 1.0 : 0.0;
      mine[8] = 1.0;
    }
    MPI_Allreduce(mine, all, 9, MPI_DOUBLE, MPI_SUM, world);
    if (all[8] != 1.0) throw SolverError("a loading point of fix beam/grip does not exist");
    Point &p = points[g];
    p.x = all[0];
    p.y = all[1];
    for (int k = 0; k < 4; k++) p.q[k] = all[2 + k];
    p.tag = t.lp_tag;
    p.bound = all[6] != 0.0;
    p.pulled = all[7] != 0.0;
    p.local = own ? i : -1;
  }
}

/* ----------------------------------------------------------------------
   inputs of one element at the current state, its 6 unknowns (3 (ID - 1) + k),
   which of them are bound, which are the pulled x
------------------------------------------------------------------------- */

BeamInput StaticLattice::element_input(const Element &e, int64_t dof[6], int bound[6],
                                       int pulled[6]) const
{
  double **x = atom->x, **quat = atom->quat;
  const int *mask = atom->mask;
  const tagint *tag = atom->tag;
  auto roles = [&](int a, int o) {
    const int m = mask[a];
    const bool in = m & groupbit;
    const bool bxy = !in || (m & (held_bit | pulled_bit));
    for (int k = 0; k < 3; k++) dof[o + k] = 3 * (int64_t) (tag[a] - 1) + k;
    bound[o] = bound[o + 1] = bxy ? 1 : 0;
    bound[o + 2] = in ? 0 : 1;
    pulled[o] = (in && (m & pulled_bit)) ? 1 : 0;
    pulled[o + 1] = pulled[o + 2] = 0;
  };
  roles(e.i, 0);
  if (e.g < 0) {
    const BeamBatch &b = bond->beams();
    roles(b.j[e.n], 3);
    // a beam turned off for a probe contributes nothing (its entries stay in the pattern)
    return batch_input(b, e.n, x, quat, off[e.n] ? 0.0 : 1.0);
  }
  double zi[3], zj[3];
  node_rotation(quat[e.i], zi);
  const Point &p = points[e.g];
  for (int k = 0; k < 3; k++) dof[3 + k] = 3 * (p.tag - 1) + k;
  bound[3] = bound[4] = p.bound;
  bound[5] = 0;
  pulled[3] = p.pulled;
  pulled[4] = pulled[5] = 0;
  node_rotation(p.q, zj);
  const GripTies t = grips[e.g]->ties();
  const double *h = t.ref[e.i];
  const BeamReference r{h[FixBeamGrip::R_L], h[FixBeamGrip::R_RIC], h[FixBeamGrip::R_RIS],
                        h[FixBeamGrip::R_RJC], h[FixBeamGrip::R_RJS]};
  double dx = p.x - x[e.i][0], dy = p.y - x[e.i][1], dz = 0.0;
  WoodbeamCompat::minimum_image(domain, FLERR, dx, dy, dz);
  return beam_input(beam_stiffness(t.section, r.L), r, dx, dy, zi, zj);
}

/* ----------------------------------------------------------------------
   the tangent (COO values; the pattern the first time) and, in the atoms'
   f and torque (owners, after the reverse comm), the right-hand side of the
   free rows: the elements' forces (with_forces) minus K_rc dq_c of the bound
   columns, dq_c = ds on the pulled x, 0 elsewhere; the reactions on bound rows
------------------------------------------------------------------------- */

void StaticLattice::assemble(double ds, bool with_forces)
{
  const int nlocal = atom->nlocal, nall = nlocal + atom->nghost;
  double **f = atom->f, **torque = atom->torque;
  for (int i = 0; i < nall; i++) f[i][0] = f[i][1] = f[i][2] = torque[i][0] = torque[i][1] = torque[i][2] = 0.0;
  std::fill(lp_sum.begin(), lp_sum.end(), 0.0);
  std::vector<int64_t> rows, cols;
  if (!have_pattern) {
    rows.reserve(36 * elements.size() + 3 * nlocal);
    cols.reserve(36 * elements.size() + 3 * nlocal);
  }
  vals.clear();
  for (const Element &e : elements) {
    int64_t dof[6];
    int bound[6], pulled[6];
    const BeamInput in = element_input(e, dof, bound, pulled);
    const BeamState s = beam_kernel_any(in);
    double K[36], F[6], rhs[6];
    beam_tangent(in, s, K);
    beam_forces(s, F);
    for (int r = 0; r < 6; r++) {
      rhs[r] = with_forces ? F[r] : 0.0;
      if (bound[r]) continue;
      for (int c = 0; c < 6; c++) {
        if (bound[c]) {
          if (pulled[c]) rhs[r] -= K[6 * r + c] * ds;
          continue;
        }
        if (!have_pattern) {
          rows.push_back(dof[r]);
          cols.push_back(dof[c]);
        }
        vals.push_back(K[6 * r + c]);
      }
    }
    // the loads: on node i (local or ghost), on node j or the loading point
    f[e.i][0] += rhs[0];
    f[e.i][1] += rhs[1];
    torque[e.i][2] += rhs[2];
    if (e.g < 0) {
      const int j = bond->beams().j[e.n];
      f[j][0] += rhs[3];
      f[j][1] += rhs[4];
      torque[j][2] += rhs[5];
    } else {
      for (int k = 0; k < 3; k++) lp_sum[3 * e.g + k] += rhs[3 + k];
    }
  }
  // the bound rows of the owned atoms: dq = the bound value
  const int *mask = atom->mask;
  const tagint *tag = atom->tag;
  for (int i = 0; i < nlocal; i++) {
    const bool in = mask[i] & groupbit;
    const bool bxy = !in || (mask[i] & (held_bit | pulled_bit));
    for (int k = 0; k < 3; k++) {
      if (!(k < 2 ? bxy : !in)) continue;
      if (!have_pattern) {
        rows.push_back(3 * (int64_t) (tag[i] - 1) + k);
        cols.push_back(3 * (int64_t) (tag[i] - 1) + k);
      }
      vals.push_back(1.0);
    }
  }
  comm->reverse_comm();
  // external loads on the owned atoms (the drag of the velocity field), with the forces
  if (with_forces && !ext.empty())
    for (int i = 0; i < nlocal; i++) {
      f[i][0] += ext[3 * i];
      f[i][1] += ext[3 * i + 1];
      torque[i][2] += ext[3 * i + 2];
    }
  if (!grips.empty()) {
    std::vector<double> all(lp_sum.size());
    MPI_Allreduce(lp_sum.data(), all.data(), (int) lp_sum.size(), MPI_DOUBLE, MPI_SUM, world);
    for (int g = 0; g < (int) grips.size(); g++) {
      const int i = points[g].local;
      if (i < 0) continue;
      f[i][0] += all[3 * g];
      f[i][1] += all[3 * g + 1];
      torque[i][2] += all[3 * g + 2];
    }
  }
  if (!have_pattern) {
    std::vector<int64_t> owned(3 * (size_t) nlocal);
    std::vector<double> xy(2 * (size_t) nlocal);
    for (int i = 0; i < nlocal; i++) {
      for (int k = 0; k < 3; k++) owned[3 * i + k] = 3 * (int64_t) (tag[i] - 1) + k;
      xy[2 * i] = atom->x[i][0];
      xy[2 * i + 1] = atom->x[i][1];
    }
    solver->set_pattern(owned, rows, cols, xy);
    have_pattern = true;
  }
  solver->set_values(vals);
}

// the right-hand side of the owned rows from the assembled loads (free rows) and the
// bound values (ds on the pulled x, 0 elsewhere)
void StaticLattice::rhs(double ds, std::vector<double> &b) const
{
  const int nlocal = atom->nlocal, *mask = atom->mask;
  b.resize(3 * (size_t) nlocal);
  for (int i = 0; i < nlocal; i++) {
    const bool in = mask[i] & groupbit;
    const bool bxy = !in || (mask[i] & (held_bit | pulled_bit));
    const bool pul = in && (mask[i] & pulled_bit);
    b[3 * i] = bxy ? (pul ? ds : 0.0) : atom->f[i][0];
    b[3 * i + 1] = bxy ? 0.0 : atom->f[i][1];
    b[3 * i + 2] = in ? atom->torque[i][2] : 0.0;
  }
}

void StaticLattice::solve(const std::vector<double> &b, std::vector<double> &dq)
{
  dq.resize(b.size());
  // a direct solve's backward error is round-off (~1e-16); an iterative one's its rtol
  const SolveStats st = solver->solve(b.data(), dq.data(), 1e-6);
  nsolves++;
  nfactor += st.factorised ? 1 : 0;
  // the first solve has used every option given: the rest are misspelt or unknown
  if (nsolves == 1) {
    const std::vector<std::string> left = solver->unused_options();
    if (!left.empty()) {
      std::string names;
      for (const auto &s : left) names += " " + s;
      throw SolverError("unknown or unused PETSc option(s):" + names);
    }
  }
}

// q += scale dq for the owned atoms; the ghosts and loading points follow
void StaticLattice::apply(const std::vector<double> &dq, double scale)
{
  const int nlocal = atom->nlocal;
  double **x = atom->x, **quat = atom->quat;
  for (int i = 0; i < nlocal; i++) {
    x[i][0] += scale * dq[3 * i];
    x[i][1] += scale * dq[3 * i + 1];
    if (dq[3 * i + 2] != 0.0) quat_from_theta(theta_from_quat(quat[i]) + scale * dq[3 * i + 2], quat[i]);
  }
  comm->forward_comm();
  update_points();
}

void StaticLattice::get_state(std::vector<double> &q) const
{
  const int nlocal = atom->nlocal;
  q.resize(3 * (size_t) nlocal);
  for (int i = 0; i < nlocal; i++) {
    q[3 * i] = atom->x[i][0];
    q[3 * i + 1] = atom->x[i][1];
    q[3 * i + 2] = theta_from_quat(atom->quat[i]);
  }
}

void StaticLattice::set_state(const std::vector<double> &q)
{
  const int nlocal = atom->nlocal;
  for (int i = 0; i < nlocal; i++) {
    atom->x[i][0] = q[3 * i];
    atom->x[i][1] = q[3 * i + 1];
    quat_from_theta(q[3 * i + 2], atom->quat[i]);
  }
  comm->forward_comm();
  update_points();
}

// visit(n, state, pull, 1/eps_d, criteria) for every intact beam of this rank's batch that
// fix beam/break may break, in the current state (its criteria, its thresholds)
template <class F> void StaticLattice::each_breakable(F visit)
{
  const BreakCheckRequest req = brk->criteria();
  const BeamBatch &b = bond->beams();
  double **x = atom->x, **quat = atom->quat;
  for (int n = 0; n < b.size(); n++) {
    const double ie = req.inv_eps[n];
    if (ie == 0.0 || (b.ka[n] == 0.0 && b.kb[n] == 0.0) || off[n]) continue;
    const BeamInput in = batch_input(b, n, x, quat);
    const BeamState s = beam_kernel_any(in);
    const double pull = req.params.peel ? peel_measure(s.Nl, in.dx, in.dy, req.params.tx, req.params.ty) : 0.0;
    visit(n, s, pull, ie, req.params);
  }
}

// fix beam/break's criticality of the current state
double StaticLattice::criticality()
{
  double cmax = 0.0;
  each_breakable([&](int, const BeamState &s, double pull, double ie, const BreakParams &bp) {
    cmax = std::max(cmax, break_criticality(break_measures(s.strain, s.phi_i, s.phi_j, pull, ie, bp), bp));
  });
  double all;
  MPI_Allreduce(&cmax, &all, 1, MPI_DOUBLE, MPI_MAX, world);
  return all;
}

// after assemble(0, true): the largest free force (torque / mean wall length) relative
// to the largest reaction on a bound x or y; the x reactions of the groups
double StaticLattice::residual(double &load, double &load_held) const
{
  const int nlocal = atom->nlocal, *mask = atom->mask;
  double mine[3] = {0.0, 0.0, 0.0}, sums[2] = {0.0, 0.0}, all[3], sall[2];
  for (int i = 0; i < nlocal; i++) {
    const bool in = mask[i] & groupbit;
    const bool bxy = !in || (mask[i] & (held_bit | pulled_bit));
    const double *f = atom->f[i];
    if (bxy) mine[1] = std::max(mine[1], std::max(std::fabs(f[0]), std::fabs(f[1])));
    else mine[0] = std::max(mine[0], std::max(std::fabs(f[0]), std::fabs(f[1])));
    if (in) mine[2] = std::max(mine[2], std::fabs(atom->torque[i][2]) / mean_length);
    if (in && (mask[i] & pulled_bit)) sums[0] -= f[0];
    if (in && (mask[i] & held_bit)) sums[1] += f[0];
  }
  MPI_Allreduce(mine, all, 3, MPI_DOUBLE, MPI_MAX, world);
  MPI_Allreduce(sums, sall, 2, MPI_DOUBLE, MPI_SUM, world);
  load = sall[0];
  load_held = sall[1];
  const double ref = all[1] > 0.0 ? all[1] : 1.0;
  return std::max(all[0], all[2]) / ref;
}

/* ----------------------------------------------------------------------
   Newton's method to the equilibrium at the pull moved by ds; returns the
   iterations (res: the final residual)
------------------------------------------------------------------------- */

int StaticLattice::newton(double ds, const StaticPreload &p, double &res)
{
  std::vector<double> b, dq;
  double load, held;
  for (int it = 0; it <= p.newton_max; it++) {
    const double step = it == 0 ? ds : 0.0;
    assemble(step, true);
    if (it > 0 || ds == 0.0) {
      res = residual(load, held);
      if (res <= p.newton_tol) {
        newton_load = load;
        newton_held = held;
        return it;
      }
    }
    if (it == p.newton_max) break;
    rhs(step, b);
    solve(b, dq);
    apply(dq, 1.0);
  }
  throw SolverError("Newton's method did not converge: residual " + std::to_string(res) + " > " +
                    std::to_string(p.newton_tol) + " after " + std::to_string(p.newton_max) +
                    " iterations (keyword newton)");
}

/* ---------------------------------------------------------------------- */

// the tangent field dq/ds of the current state (a unit pull, no load)
void StaticLattice::tangent_field(std::vector<double> &u)
{
  std::vector<double> b;
  assemble(1.0, false);
  rhs(1.0, b);
  solve(b, u);
}

/* ----------------------------------------------------------------------
   from the current equilibrium at the pull s_now: the pull at which the
   criticality lies in [lo, hi] (aiming at goal), first on the tangent field
   (no solve per trial), then by secant (Illinois) steps on the Newton-solved
   equilibrium, each continued from the last; false if not found
------------------------------------------------------------------------- */

bool StaticLattice::search(double goal, double lo, double hi, const StaticPreload &p, double &s_now,
                           double &c, StaticPreloadResult &out)
{
  std::vector<double> q0, u, trial;
  get_state(q0);
  tangent_field(u);
  const double s0 = s_now, c0 = criticality();
  double slo = s0, clo = c0, shi = -1.0, chi = 0.0;
  int side = 0;
  // not bracketed yet: the secant through the previous trial (sp, cp) and this one (c grows
  // about linearly with the pull; the step at most 4x the last); then Illinois in the bracket
  double sp = s0, cp = clo;
  auto next = [&](double s, double cs) {
    if (cs < goal) {
      if (side < 0 && shi >= 0.0) chi = 0.5 * (chi + goal);
      slo = s, clo = cs, side = -1;
    } else {
      if (side > 0) clo = 0.5 * (clo + goal);
      shi = s, chi = cs, side = 1;
    }
    double s_new;
    if (shi >= 0.0 && side != 0 && slo < shi) {
      s_new = slo + (goal - clo) * (shi - slo) / (chi - clo);
    } else {
      const double ds = s - sp;
      const double step = cs > cp ? ds * (goal - cs) / (cs - cp) : 2.0 * ds;
      s_new = s + std::max(std::min(step, 4.0 * std::fabs(ds)), -4.0 * std::fabs(ds));
    }
    sp = s, cp = cs;
    return s_new;
  };
  // on the tangent field: from the current state along u, to a quarter of the band
  const double band = 0.25 * std::min(goal - lo, hi - goal);
  double s = s0 + (s0 > 0.0 ? 0.1 * s0 : 1.0);
  auto linear = [&](double st) {
    trial = q0;
    for (size_t k = 0; k < trial.size(); k++) trial[k] += (st - s0) * u[k];
    set_state(trial);
    return criticality();
  };
  for (int k = 0; k < 200; k++) {
    c = linear(s);
    if (std::fabs(c - goal) <= band) break;
    s = next(s, c);
  }
  // the equilibrium there (the tangent field's state is the predictor)
  double res = 0.0;
  out.newton += newton(0.0, p, res);
  s_now = s;
  // the bracket of the equilibrium: from the segment's start (its criticality c0)
  slo = s0, clo = c0, shi = -1.0, chi = 0.0, side = 0, sp = s0, cp = c0;
  auto record = [&]() {
    c = criticality();
    out.curve.push_back({s_now, newton_load, newton_held, c, out.walls_broken});
  };
  for (int k = 0; k < 30; k++) {
    record();
    if (c >= lo && c <= hi) return true;
    const double s_new = next(s_now, c);
    out.newton += newton(s_new - s_now, p, res);
    s_now = s_new;
  }
  record();
  return c >= lo && c <= hi;
}

// the beams that meet a criterion in the current state (this rank's bondlist), as the
// force loop would find them: break_mechanism() on fix beam/break's criteria
std::vector<BreakCandidate> StaticLattice::candidates()
{
  std::vector<BreakCandidate> out;
  const BeamBatch &b = bond->beams();
  each_breakable([&](int n, const BeamState &st, double pull, double ie, const BreakParams &bp) {
    const BreakMechanism mech = break_mechanism(st.strain, st.phi_i, st.phi_j, pull, ie, bp);
    if (mech == BREAK_NONE) return;
    const double measure = break_measure(mech, st.strain, st.phi_i, st.phi_j, pull, ie, bp);
    out.push_back(BreakCandidate{n, b.i[n], b.j[n], mech, st.strain, st.phi_i, st.phi_j, st.N, pull, measure, st.energy});
  });
  return out;
}

/* ---------------------------------------------------------------------- */

StaticPreloadResult StaticLattice::preload(const StaticPreload &p, const std::string &kind,
                                           const std::string &prefix, const std::string &options)
{
  StaticPreloadResult out;
  solver.reset(new StaticSolver(world, kind, prefix, options));
  solver->set_reuse(p.reuse);
  collect_elements();
  update_points();
  check_connected();
  off.assign(bond->beams().size(), 0);
  const double band = p.ctol * p.target;
  double s_now = 0.0, c = 0.0;
  // the start of the current lattice's segment: the unloaded state or the last static break
  std::vector<double> q_seg, q_probe, q_solved;
  double s_seg = 0.0;
  get_state(q_seg);
  // the curve of a lattice ends where it broke or where the pre-load stopped: the trial
  // equilibria a search solved beyond are not on the path
  auto trim = [&](int walls, double s_end) {
    auto &cv = out.curve;
    cv.erase(std::remove_if(cv.begin(), cv.end(),
                            [&](const StaticPoint &q) { return q.walls == walls && q.pull > s_end; }),
             cv.end());
  };
  bool to_target = p.breaks == 0;
  while (!to_target) {
    // the next break: the criticality in [1, 1 + btol]
    if (!search(1.0 + 0.5 * p.btol, 1.0, 1.0 + p.btol, p, s_now, c, out)) {
      to_target = true;    // none found: to the target from the segment's start
      break;
    }
    std::vector<BreakCandidate> cand = candidates();
    int mine = (int) cand.size(), nall = 0;
    MPI_Allreduce(&mine, &nall, 1, MPI_INT, MPI_SUM, world);
    // the lattice without them at the same pull
    get_state(q_probe);
    for (const auto &bc : cand) off[bc.bond] = 1;
    double res = 0.0, cn = 0.0;
    bool solved = true;
    try {
      out.newton += newton(0.0, p, res);
      cn = criticality();
    } catch (SolverError &) {
      solved = false;    // e.g. a fragment cut off: not isolated
    }
    for (const auto &bc : cand) off[bc.bond] = 0;
    out.breaks.push_back({s_now, nall, solved ? cn : -1.0, solved && cn < p.isolated});
    if (!solved || cn >= p.isolated) {
      out.avalanche = 1;
      to_target = true;
      break;
    }
    // isolated: broken for real, in the state that meets the criterion
    get_state(q_solved);
    set_state(q_probe);
    brk->break_beams(cand);
    set_state(q_solved);
    trim(out.walls_broken, s_now);
    out.static_breaks++;
    out.walls_broken += nall;
    out.curve.push_back({s_now, newton_load, newton_held, cn, out.walls_broken});    // the probe's equilibrium
    get_state(q_seg);
    s_seg = s_now;
    c = cn;
    if (out.static_breaks == p.breaks) break;    // pull on from this static state
  }
  if (to_target) {
    // the pre-load to the target in the lattice of the segment (no static break of it)
    set_state(q_seg);
    s_now = s_seg;
    if (!search(p.target, p.target - band, p.target + band, p, s_now, c, out))
      throw SolverError("the pre-load did not reach the criticality " + std::to_string(p.target) +
                        " within ctol (last " + std::to_string(c) + ")");
  }
  assemble(0.0, true);
  out.residual = residual(out.load, out.load_held);
  out.pull = s_now;
  out.criticality = c;
  trim(out.walls_broken, s_now);

  // the quasi-static velocity field dq/ds at this state, and the static offset of its drag
  std::vector<double> us;
  tangent_field(us);
  const int nlocal = atom->nlocal, *mask = atom->mask;
  if (p.drag_t > 0.0 || p.drag_r > 0.0) {
    // the equilibrium under the drag of that field (Newton, from the pre-load's state)
    ext.assign(3 * (size_t) nlocal, 0.0);
    for (int i = 0; i < nlocal; i++) {
      if (!(mask[i] & p.drag_bit) || !(mask[i] & groupbit)) continue;
      ext[3 * i] = -p.drag_t * p.rate * us[3 * i];
      ext[3 * i + 1] = -p.drag_t * p.rate * us[3 * i + 1];
      ext[3 * i + 2] = -p.drag_r * p.rate * us[3 * i + 2];
    }
    double rdrag = 0.0;
    out.newton += newton(0.0, p, rdrag);
    ext.clear();
  }
  double **v = atom->v, **omega = atom->omega;
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    v[i][0] = p.rate * us[3 * i];
    v[i][1] = p.rate * us[3 * i + 1];
    v[i][2] = 0.0;
    omega[i][0] = omega[i][1] = 0.0;
    omega[i][2] = p.rate * us[3 * i + 2];
  }
  comm->forward_comm();
  // the state is in equilibrium (with the drag of its velocity): no force to start from
  const int nall = nlocal + atom->nghost;
  for (int i = 0; i < nall; i++)
    atom->f[i][0] = atom->f[i][1] = atom->f[i][2] = atom->torque[i][0] = atom->torque[i][1] =
        atom->torque[i][2] = 0.0;
  out.solves = nsolves;
  out.factorisations = nfactor;
  solver.reset();
  return out;
}
