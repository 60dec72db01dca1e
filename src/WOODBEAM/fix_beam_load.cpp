/* ----------------------------------------------------------------------
   WOODBEAM package: fix beam/load (see fix_beam_load.h, doc/fix_beam_load.rst)

   fix ID group beam/load held HELD pulled PULLED rate V [keyword value ...]

   The static pre-load (keyword preload) is in beam_static_lattice.cpp.
------------------------------------------------------------------------- */

#include "fix_beam_load.h"

#include "beam_static_lattice.h"
#include "beam_static_solver.h"
#include "bond_timoshenko.h"
#include "fix_beam_break.h"
#include "fix_beam_grip.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "group.h"
#include "modify.h"
#include "output.h"
#include "timer.h"
#include "update.h"

#include <algorithm>
#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using namespace FixConst;

static constexpr int NRESTART = 10;

FixBeamLoad::FixBeamLoad(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), rate(0.0), t_ramp(0.0), preload_target(0.0), ctol(0.01), drag_t(0.0),
    drag_r(0.0), drag_bit(0), halt_frac(0.25), halt_count(4), halt_every(500),
    solver_kind("cholesky"), newton_tol(1e-9), newton_max(25), nbreaks(0), btol(0.002),
    isolated(0.8), checkpoint_every(0), reuse_its(-1), brk(nullptr), bond(nullptr),
    phase(PHASE_NEW), s_pre(0.0), step_start(0), xh0(0.0), xp0(0.0), peak(0.0), disp_peak(0.0), nlow(0),
    nsolves(0.0), nnewton(0.0), load(0.0), load_held(0.0), disp(0.0), have_static_load(0),
    crit_static(0.0)
{
  const char *usage = "fix ID group beam/load held HELD pulled PULLED rate V [keyword value ...]";
  if (narg < 9) error->all(FLERR, "Illegal fix beam/load command: expected '{}'", usage);
  if (strcmp(arg[3], "held") != 0 || strcmp(arg[5], "pulled") != 0 || strcmp(arg[7], "rate") != 0)
    error->all(FLERR, "Illegal fix beam/load command: expected '{}'", usage);
  auto group_bit = [&](const char *name) {
    const int g = group->find(name);
    if (g < 0) error->all(FLERR, "Fix beam/load: group {} does not exist", name);
    return group->bitmask[g];
  };
  held_bit = group_bit(arg[4]);
  pulled_bit = group_bit(arg[6]);
  held_name = arg[4];
  pulled_name = arg[6];
  rate = utils::numeric(FLERR, arg[8], false, lmp);
  if (!(rate > 0.0)) error->all(FLERR, "Fix beam/load: rate must be > 0, got {}", arg[8]);

  int iarg = 9;
  auto need = [&](int n) {
    if (iarg + n >= narg)
      error->all(FLERR, "Fix beam/load: keyword {} needs {} value(s)", arg[iarg], n);
  };
  while (iarg < narg) {
    const std::string kw = arg[iarg];
    if (kw == "ramp") {
      need(1);
      t_ramp = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (t_ramp < 0.0) error->all(FLERR, "Fix beam/load: ramp must be >= 0, got {}", t_ramp);
      iarg += 2;
    } else if (kw == "preload") {
      need(1);
      preload_target = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(preload_target > 0.0 && preload_target < 1.0))
        error->all(FLERR, "Fix beam/load: preload must be a criticality in (0, 1), got {}",
                   arg[iarg + 1]);
      iarg += 2;
    } else if (kw == "breaks") {
      need(1);
      nbreaks = utils::inumeric(FLERR, arg[iarg + 1], false, lmp);
      if (nbreaks < 0) error->all(FLERR, "Fix beam/load: breaks must be >= 0, got {}", nbreaks);
      iarg += 2;
    } else if (kw == "isolated") {
      need(1);
      isolated = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(isolated > 0.0 && isolated <= 1.0))
        error->all(FLERR, "Fix beam/load: isolated must be a criticality in (0, 1]");
      iarg += 2;
    } else if (kw == "btol") {
      need(1);
      btol = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(btol > 0.0 && btol < 0.1)) error->all(FLERR, "Fix beam/load: btol must be in (0, 0.1)");
      iarg += 2;
    } else if (kw == "checkpoint") {
      need(2);
      checkpoint_every = utils::inumeric(FLERR, arg[iarg + 1], false, lmp);
      checkpoint_file = arg[iarg + 2];
      if (checkpoint_every < 1)
        error->all(FLERR, "Fix beam/load: checkpoint needs an interval >= 1 step, got {}", arg[iarg + 1]);
      iarg += 3;
    } else if (kw == "ctol") {
      need(1);
      ctol = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(ctol > 0.0 && ctol < 0.5)) error->all(FLERR, "Fix beam/load: ctol must be in (0, 0.5)");
      iarg += 2;
    } else if (kw == "drag") {
      need(3);
      drag_t = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      drag_r = utils::numeric(FLERR, arg[iarg + 2], false, lmp);
      if (drag_t < 0.0 || drag_r < 0.0) error->all(FLERR, "Fix beam/load: drag must be >= 0");
      drag_bit = group_bit(arg[iarg + 3]);
      iarg += 4;
    } else if (kw == "halt") {
      need(3);
      halt_frac = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      halt_count = utils::inumeric(FLERR, arg[iarg + 2], false, lmp);
      halt_every = utils::inumeric(FLERR, arg[iarg + 3], false, lmp);
      if (!(halt_frac > 0.0 && halt_frac < 1.0) || halt_count < 0 || halt_every < 1)
        error->all(FLERR, "Fix beam/load: halt needs a fraction in (0, 1), a count >= 0 "
                          "(0: never) and an interval >= 1");
      iarg += 4;
    } else if (kw == "solver") {
      need(1);
      solver_kind = arg[iarg + 1];
      if (solver_kind != "cholesky" && solver_kind != "gamg" && solver_kind != "hypre")
        error->all(FLERR, "Fix beam/load: unknown solver {} (cholesky, gamg or hypre)", solver_kind);
      iarg += 2;
    } else if (kw == "petsc") {
      need(1);
      petsc_options = arg[iarg + 1];
      iarg += 2;
    } else if (kw == "reuse") {
      need(1);
      if (strcmp(arg[iarg + 1], "auto") == 0)
        reuse_its = -1;
      else {
        reuse_its = utils::inumeric(FLERR, arg[iarg + 1], false, lmp);
        if (reuse_its < 0)
          error->all(FLERR, "Fix beam/load: reuse must be auto or >= 0 (0: refactorise every solve)");
      }
      iarg += 2;
    } else if (kw == "curve") {
      need(1);
      curve_file = arg[iarg + 1];
      iarg += 2;
    } else if (kw == "newton") {
      need(2);
      newton_tol = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      newton_max = utils::inumeric(FLERR, arg[iarg + 2], false, lmp);
      if (!(newton_tol > 0.0) || newton_max < 1)
        error->all(FLERR, "Fix beam/load: newton needs a tolerance > 0 and at least 1 iteration");
      iarg += 3;
    } else {
      error->all(FLERR, "Fix beam/load: unknown keyword {}", kw);
    }
  }
  if (preload_target > 0.0 && !WoodBeam::have_petsc())
    error->all(FLERR, "WOODBEAM: fix beam/load preload needs PETSc, and this WOODBEAM was built "
                      "without it: install Debian's petsc-dev (apt-get install petsc-dev) and rebuild");

  // periodic checkpoints by LAMMPS' restart machinery, two files in turn (a job killed
  // while writing one leaves the other whole): as "restart N FILE.a FILE.b"
  if (checkpoint_every > 0) {
    const std::string n = std::to_string(checkpoint_every), a = checkpoint_file + ".a",
                      b = checkpoint_file + ".b";
    char *rarg[3] = {const_cast<char *>(n.c_str()), const_cast<char *>(a.c_str()),
                     const_cast<char *>(b.c_str())};
    output->create_restart(3, rarg);
  }

  scalar_flag = 1;
  vector_flag = 1;
  size_vector = 10;
  global_freq = 1;
  extscalar = 0;
  extvector = 0;
  restart_global = 1;
  dynamic_group_allow = 0;
}

FixBeamLoad::~FixBeamLoad() = default;

int FixBeamLoad::setmask()
{
  return POST_FORCE | END_OF_STEP;
}

void FixBeamLoad::init()
{
  if (domain->dimension != 2) error->all(FLERR, "Fix beam/load requires a 2d simulation (dimension 2)");
  if (!atom->quat_flag || !atom->omega_flag || !atom->torque_flag)
    error->all(FLERR, "Fix beam/load requires atom style bpm/sphere (quat, omega, torque)");
  // the groups: not empty, disjoint
  int nh = 0, np = 0, both = 0;
  for (int i = 0; i < atom->nlocal; i++) {
    const int m = atom->mask[i];
    nh += (m & held_bit) ? 1 : 0;
    np += (m & pulled_bit) ? 1 : 0;
    both += ((m & held_bit) && (m & pulled_bit)) ? 1 : 0;
  }
  int mine[3] = {nh, np, both}, all[3];
  MPI_Allreduce(mine, all, 3, MPI_INT, MPI_SUM, world);
  if (all[0] == 0) error->all(FLERR, "Fix beam/load: the held group {} has no atoms", held_name);
  if (all[1] == 0) error->all(FLERR, "Fix beam/load: the pulled group {} has no atoms", pulled_name);
  if (all[2] > 0)
    error->all(FLERR, "Fix beam/load: {} atoms are in both the held group {} and the pulled group {}",
               all[2], held_name, pulled_name);
  nheld = all[0];
  npulled = all[1];

  bond = dynamic_cast<BondTimoshenko *>(force->bond);
  auto breaks = modify->get_fix_by_style("^beam/break");
  brk = breaks.empty() ? nullptr : dynamic_cast<FixBeamBreak *>(breaks.front());
  // the grips add their ties' reaction in post_force: before this fix reads the loads
  grips.clear();
  bool after = false;
  for (const auto &fix : modify->get_fix_list()) {
    if (fix == this) after = true;
    if (!utils::strmatch(fix->style, "^beam/grip")) continue;
    if (after)
      error->all(FLERR, "Fix beam/grip {} must be defined before fix beam/load {} (this fix reads "
                        "the load the ties put on its groups)", fix->id, id);
    auto *grip = dynamic_cast<FixBeamGrip *>(fix);
    const WoodBeam::GripTies t = grip->ties();
    const int ilp = atom->map((tagint) t.lp_tag);
    int mine = (t.hold && ilp >= 0 && ilp < atom->nlocal &&
                (atom->mask[ilp] & (held_bit | pulled_bit))) ? 1 : 0, any;
    MPI_Allreduce(&mine, &any, 1, MPI_INT, MPI_MAX, world);
    if (any)
      error->all(FLERR, "Fix beam/grip {} has hold yes on a loading point of fix beam/load {}: use "
                        "hold no (this fix holds and pulls its groups and reads their load)", fix->id, id);
    grips.push_back(grip);
  }
  if (preload_target > 0.0 && phase == PHASE_NEW) {
    if (!bond) error->all(FLERR, "Fix beam/load preload requires bond style timoshenko");
    if (!brk) error->all(FLERR, "Fix beam/load preload requires fix beam/break (its criticality)");
    if (!comm->ghost_velocity)
      error->all(FLERR, "Fix beam/load preload requires comm_modify vel yes (the ghosts' rotations)");
  }
}

/* ---------------------------------------------------------------------- */

void FixBeamLoad::setup(int /*vflag*/)
{
  if (phase == PHASE_NEW) {
    double mine[2] = {0.0, 0.0}, all[2];
    for (int i = 0; i < atom->nlocal; i++) {
      if (atom->mask[i] & held_bit) mine[0] += atom->x[i][0];
      if (atom->mask[i] & pulled_bit) mine[1] += atom->x[i][0];
    }
    MPI_Allreduce(mine, all, 2, MPI_DOUBLE, MPI_SUM, world);
    xh0 = all[0] / nheld;
    xp0 = all[1] / npulled;
    step_start = update->ntimestep;
    if (preload_target > 0.0) {
      phase = PHASE_STATIC;
      static_preload();
    }
    phase = PHASE_PULL;
  }
  measure(true);
  have_static_load = 0;
}

void FixBeamLoad::post_force(int /*vflag*/)
{
  measure(true);
}

/* ----------------------------------------------------------------------
   the loads on the groups (the x forces before they are zeroed), the pull
   displacement; apply: the groups' kinematics (held at rest, pulled at the
   current velocity in x; both free to rotate)
------------------------------------------------------------------------- */

void FixBeamLoad::measure(bool apply)
{
  double **x = atom->x, **f = atom->f, **v = atom->v;
  const int *mask = atom->mask;
  const double vnow = ramp_velocity();
  double mine[4] = {0.0, 0.0, 0.0, 0.0}, all[4];
  for (int i = 0; i < atom->nlocal; i++) {
    const bool h = mask[i] & held_bit, p = mask[i] & pulled_bit;
    if (!h && !p) continue;
    mine[h ? 0 : 1] += f[i][0];
    mine[h ? 2 : 3] += x[i][0];
    if (!apply) continue;
    f[i][0] = f[i][1] = f[i][2] = 0.0;
    v[i][0] = p ? vnow : 0.0;
    v[i][1] = v[i][2] = 0.0;
  }
  MPI_Allreduce(mine, all, 4, MPI_DOUBLE, MPI_SUM, world);
  disp = (all[3] / npulled - xp0) - (all[2] / nheld - xh0);
  if (!have_static_load) {
    load = -all[1];
    load_held = all[0];
  }
  if (load > peak) {
    peak = load;
    disp_peak = disp;
  }
}

double FixBeamLoad::ramp_velocity() const
{
  if (phase != PHASE_PULL && phase != PHASE_SEPARATED) return 0.0;
  if (preload_target > 0.0 || t_ramp <= 0.0) return rate;
  const double t = (update->ntimestep - step_start) * update->dt;
  return t < t_ramp ? 0.5 * rate * (1.0 - std::cos(M_PI * t / t_ramp)) : rate;
}

/* ----------------------------------------------------------------------
   the stop at separation: the load below halt_frac of its peak for halt_count
   checks in a row (after the first break, if there is a fix beam/break)
------------------------------------------------------------------------- */

void FixBeamLoad::end_of_step()
{
  if (phase != PHASE_PULL || halt_count == 0) return;
  if ((update->ntimestep - step_start) % halt_every) return;
  const double broken = brk ? brk->compute_vector(2) : 1.0;
  const bool low = peak > 0.0 && load < halt_frac * peak && broken > 0.0;
  nlow = low ? nlow + 1 : 0;
  if (nlow < halt_count) return;
  phase = PHASE_SEPARATED;
  if (comm->me == 0)
    utils::logmesg(lmp, "WOODBEAM: fix beam/load {}: separated at step {} (load {:.6g} below {} x "
                        "peak {:.6g} for {} checks every {} steps), displacement {:.6g}\n",
                   id, update->ntimestep, load, halt_frac, peak, halt_count, halt_every, disp);
  timer->force_timeout();
}

// a separated run has stopped: later runs go on (as fix halt's continue)
void FixBeamLoad::post_run()
{
  if (phase == PHASE_SEPARATED) timer->reset_timeout();
}

/* ---------------------------------------------------------------------- */

double FixBeamLoad::compute_scalar()
{
  return load;
}

double FixBeamLoad::compute_vector(int n)
{
  switch (n) {
    case 0: return disp;
    case 1: return load;
    case 2: return load_held;
    case 3:
      if (preload_target > 0.0 && update->ntimestep == step_start) return crit_static;
      return brk ? brk->compute_vector(4) : 0.0;
    case 4: return peak;
    case 5: return (double) phase;
    case 6: return s_pre;
    case 7: return nsolves;
    case 8: return nnewton;
    case 9: return disp_peak;
    default: return 0.0;
  }
}

/* ---------------------------------------------------------------------- */

void FixBeamLoad::write_restart(FILE *fp)
{
  if (comm->me == 0) {
    const double list[NRESTART] = {(double) phase, s_pre, (double) step_start, xh0, xp0, peak,
                                   (double) nlow, nsolves, nnewton, disp_peak};
    const int size = sizeof(list);
    fwrite(&size, sizeof(int), 1, fp);
    fwrite(list, sizeof(double), NRESTART, fp);
  }
}

void FixBeamLoad::restart(char *buf)
{
  const double *list = (const double *) buf;
  phase = (int) list[0];
  s_pre = list[1];
  step_start = (bigint) list[2];
  xh0 = list[3];
  xp0 = list[4];
  peak = list[5];
  nlow = (int) list[6];
  nsolves = list[7];
  nnewton = list[8];
  disp_peak = list[9];
  // a run separated before its restart was written pulls on if asked to
  if (phase == PHASE_SEPARATED) phase = PHASE_PULL;
}

/* ----------------------------------------------------------------------
   keyword curve: the pre-load's static equilibria as CSV, from the unloaded state
   (pull 0, no load), each lattice (walls broken statically so far) by its pull
------------------------------------------------------------------------- */

static void write_curve(Error *error, const char *id, const std::string &file,
                        std::vector<WoodBeam::StaticPoint> pts)
{
  std::stable_sort(pts.begin(), pts.end(), [](const WoodBeam::StaticPoint &a, const WoodBeam::StaticPoint &b) {
    return a.walls != b.walls ? a.walls < b.walls : a.pull < b.pull;
  });
  FILE *fp = fopen(file.c_str(), "w");
  if (!fp)
    error->one(FLERR, "Fix beam/load {}: cannot write the curve file {}: {}", id, file, utils::getsyserror());
  fmt::print(fp, "pull,load,load_held,criticality,walls_broken\n0,0,0,0,0\n");
  for (const auto &q : pts)
    fmt::print(fp, "{:.17g},{:.17g},{:.17g},{:.17g},{}\n", q.pull, q.load, q.load_held, q.criticality, q.walls);
  fclose(fp);
}

/* ---------------------------------------------------------------------- */

void FixBeamLoad::static_preload()
{
  WoodBeam::StaticPreload p;
  p.target = preload_target;
  p.ctol = ctol;
  p.rate = rate;
  p.drag_t = drag_t;
  p.drag_r = drag_r;
  p.drag_bit = drag_bit;
  p.newton_tol = newton_tol;
  p.newton_max = newton_max;
  p.breaks = nbreaks;
  p.reuse = reuse_its;
  p.btol = btol;
  p.isolated = isolated;
  StaticLattice lattice(lmp, groupbit, held_bit, pulled_bit, bond, brk, grips);
  // PETSc options of this fix: -<fix-ID>_ksp_type ... (keyword petsc without the prefix)
  const std::string prefix = std::string(id) + "_";
  WoodBeam::StaticPreloadResult r;
  try {
    r = lattice.preload(p, solver_kind, prefix, petsc_options);
  } catch (WoodBeam::SolverError &e) {
    error->all(FLERR, "Fix beam/load {}: static pre-load: {}", id, e.what());
  }
  s_pre = r.pull;
  crit_static = r.criticality;
  load = r.load;
  load_held = r.load_held;
  nsolves += r.solves;
  nnewton += r.newton;
  have_static_load = 1;
  if (comm->me == 0 && nbreaks > 0)
    for (std::size_t k = 0; k < r.breaks.size(); k++) {
      const auto &b = r.breaks[k];
      utils::logmesg(lmp,
                     "WOODBEAM: fix beam/load {}: break {} at pull {:.15g}: {} walls, criticality "
                     "without them {:.6g}: {}\n",
                     id, k + 1, b.pull, b.walls, b.without,
                     b.isolated ? "isolated, broken statically" : "not isolated");
    }
  if (comm->me == 0 && nbreaks > 0)
    utils::logmesg(lmp, "WOODBEAM: fix beam/load {}: {} static breaks ({} walls){}\n", id,
                   r.static_breaks, r.walls_broken,
                   r.avalanche ? "; the next break was not isolated: pre-loaded before it" : "");
  if (comm->me == 0 && !curve_file.empty()) write_curve(error, id, curve_file, r.curve);
  if (comm->me == 0)
    utils::logmesg(lmp,
                   "WOODBEAM: fix beam/load {}: static pre-load to {:.15g} (criticality {:.15g}, "
                   "target {}), load {:.15g}; {} solves ({} factorisations), {} Newton iterations, residual {:.3g}; "
                   "pulling on at {}\n",
                   id, r.pull, r.criticality, preload_target, r.load, r.solves, r.factorisations, r.newton,
                   r.residual, rate);
}

double FixBeamLoad::memory_usage()
{
  return 0.0;
}
