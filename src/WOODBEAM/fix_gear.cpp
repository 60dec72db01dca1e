/* ----------------------------------------------------------------------
   WOODBEAM package: fix gear

   5-value Gear predictor-corrector for second-order equations (Allen &
   Tildesley 1987), integrating x, y and the rotation theta about z of each
   node of a 2D lattice (atom style bpm/sphere). The paper's "4th order Gear
   predictor corrector" (Wittel, Dill-Langer, Kroeplin).

   Per-atom state: v = atom->v, omega_z = atom->omega[i][2], and in gstate
   the acceleration, jerk and snap of x, y and theta, plus theta itself
   (continuous, not wrapped). The quaternion follows theta after the predictor
   (for the force computation) and after the corrector (for output): derived
   from theta by the series of cos/sin (rotation series, the default, no libm call,
   planar_rotation.h) or by libm's cos/sin (rotation exact, the reference).
   Only owned atoms are touched: no ghost communication is needed beyond the
   atom style's own (comm_modify vel yes sends omega and quat to ghosts).
------------------------------------------------------------------------- */

#include "fix_gear.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "group.h"
#include "memory.h"
#include "modify.h"
#include "output.h"
#include "timer.h"
#include "update.h"

#include "bond_timoshenko.h"
#include "isa_select.h"
#include "planar_rotation.h"
#include "restart_extra.h"

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using namespace FixConst;
namespace Gear = WoodBeam::Gear;

// the drag of fix viscous and viscous/sphere (-gamma v, -gamma omega) and the
// constraint of fix enforce2d, in that order, on one atom
static inline void drag_and_2d(double *v, double *f, double *omega, double *torque, bool damp,
                               double gt, double gr, bool twod)
{
  if (damp) {
    f[0] -= gt * v[0];
    f[1] -= gt * v[1];
    f[2] -= gt * v[2];
    torque[0] -= gr * omega[0];
    torque[1] -= gr * omega[1];
    torque[2] -= gr * omega[2];
  }
  if (twod) {
    v[2] = 0.0;
    f[2] = 0.0;
    omega[0] = 0.0;
    omega[1] = 0.0;
    torque[0] = 0.0;
    torque[1] = 0.0;
  }
}

static constexpr double RUNAWAY = 1.0;    // max |v| dt / radius and |omega| dt per step

// the optional keywords, in the order of the doc; the parser switches on the index
enum Keyword { KW_DISC, KW_SPHERE, KW_CHECK, KW_START, KW_OMEGA_MAX, KW_DAMP, KW_ENFORCE2D,
               KW_ROTATION, NKEYWORD };
static constexpr const char *KEYWORDS[NKEYWORD] = {"disc",      "sphere", "check",
                                                   "start",     "omega_max", "damp",
                                                   "enforce2d", "rotation"};

static int keyword_index(const char *word)
{
  for (int k = 0; k < NKEYWORD; k++)
    if (strcmp(word, KEYWORDS[k]) == 0) return k;
  return -1;
}

// "a, b, ... or z"
static std::string keyword_list()
{
  std::string list;
  for (int k = 0; k < NKEYWORD; k++)
    list += std::string(k == 0 ? "" : (k == NKEYWORD - 1 ? " or " : ", ")) + KEYWORDS[k];
  return list;
}

/* ---------------------------------------------------------------------- */

FixGear::FixGear(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), gflag(nullptr), inertia(0.5), check_every(100),
    start_mode(START_ZERO), omega_max_user(0.0), omega_max(0.0), dtcrit(0.0),
    omega_source("none"), ftm2v(1.0), damp_flag(0), gamma_t(0.0), gamma_r(0.0),
    damp_group(nullptr), damp_groupbit(0), flag2d(0), rotation_exact(0), isa_logged(0),
    maybe_new(1), maybe_start(1), predicted(0), nfused(0)
{
  for (auto &g : gstate) g = nullptr;
  if (domain->dimension != 2)
    error->all(FLERR, "Fix gear requires a 2d simulation (dimension 2), this one is {}d",
               domain->dimension);
  if (!atom->rmass_flag || !atom->radius_flag || !atom->omega_flag || !atom->torque_flag ||
      !atom->quat_flag)
    error->all(FLERR,
               "Fix gear requires atom style bpm/sphere (per-atom rmass, radius, omega, torque "
               "and quat); atom style {} does not have them",
               atom->get_style());

  for (int iarg = 3; iarg < narg;) iarg = parse_keyword(iarg, narg, arg);

  time_integrate = 1;
  create_attribute = 1;
  restart_peratom = 1;
  scalar_flag = 1;
  vector_flag = 1;
  size_vector = 5;
  global_freq = 1;
  extscalar = 0;
  extvector = 0;

  FixGear::grow_arrays(atom->nmax);
  atom->add_callback(Atom::GROW);
  atom->add_callback(Atom::RESTART);
  for (int i = 0; i < atom->nlocal; i++) FixGear::set_arrays(i);
}

/* ----------------------------------------------------------------------
   one optional keyword at arg[iarg] with its values; returns the index after them
------------------------------------------------------------------------- */

int FixGear::parse_keyword(int iarg, int narg, char **arg)
{
  const int key = keyword_index(arg[iarg]);
  // number of values after the keyword (damp: the two required ones)
  const int nval =
      (key == KW_CHECK || key == KW_START || key == KW_OMEGA_MAX || key == KW_ROTATION)
      ? 1
      : (key == KW_DAMP ? 2 : 0);
  if (iarg + 1 + nval > narg)
    utils::missing_cmd_args(FLERR, std::string("fix gear ") + arg[iarg], error);
  const char *val = (nval > 0) ? arg[iarg + 1] : nullptr;
  switch (key) {
    case KW_DISC:
      inertia = 0.5;
      break;
    case KW_SPHERE:
      inertia = 0.4;
      break;
    case KW_CHECK:
      check_every = utils::inumeric(FLERR, val, false, lmp);
      if (check_every < 0) error->all(FLERR, "Fix gear check interval must be >= 0 (0 = off)");
      break;
    case KW_START:
      if (strcmp(val, "zero") == 0) start_mode = START_ZERO;
      else if (strcmp(val, "jerk") == 0) start_mode = START_JERK;
      else
        error->all(FLERR, "Fix gear start must be 'zero' or 'jerk', not '{}'", val);
      break;
    case KW_OMEGA_MAX:
      omega_max_user = utils::numeric(FLERR, val, false, lmp);
      if (omega_max_user <= 0.0) error->all(FLERR, "Fix gear omega_max must be > 0");
      break;
    case KW_DAMP:
      return parse_damp(iarg + 1, narg, arg);
    case KW_ENFORCE2D:
      flag2d = 1;
      break;
    case KW_ROTATION:
      if (strcmp(val, "series") == 0) rotation_exact = 0;
      else if (strcmp(val, "exact") == 0) rotation_exact = 1;
      else
        error->all(FLERR, "Fix gear rotation must be 'series' or 'exact', not '{}'", val);
      break;
    default:
      error->all(FLERR, "Unknown fix gear keyword '{}' (expected {})", arg[iarg], keyword_list());
  }
  return iarg + 1 + nval;
}

// damp gamma_t gamma_r [group-ID], from gamma_t at arg[iarg]; returns the index after them
int FixGear::parse_damp(int iarg, int narg, char **arg)
{
  gamma_t = utils::numeric(FLERR, arg[iarg], false, lmp);
  gamma_r = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
  if (!(gamma_t >= 0.0) || !(gamma_r >= 0.0) || !std::isfinite(gamma_t) || !std::isfinite(gamma_r))
    error->all(FLERR, "Fix gear damp gamma_t and gamma_r must be finite and >= 0, not {} and {}",
               arg[iarg], arg[iarg + 1]);
  damp_flag = 1;
  iarg += 2;
  if (iarg < narg && keyword_index(arg[iarg]) < 0) {
    if (group->find(arg[iarg]) < 0)
      error->all(FLERR, "Fix gear damp group '{}' does not exist (damp gamma_t gamma_r [group-ID])",
                 arg[iarg]);
    delete[] damp_group;
    damp_group = utils::strdup(arg[iarg]);
    iarg++;
  }
  return iarg;
}

/* ---------------------------------------------------------------------- */

FixGear::~FixGear()
{
  if (copymode) return;
  atom->delete_callback(id, Atom::GROW);
  atom->delete_callback(id, Atom::RESTART);
  for (auto &g : gstate) memory->destroy(g);
  memory->destroy(gflag);
  delete[] damp_group;
}

/* ---------------------------------------------------------------------- */

int FixGear::setmask()
{
  int mask = 0;
  mask |= INITIAL_INTEGRATE;
  mask |= FINAL_INTEGRATE;
  return mask;
}

/* ---------------------------------------------------------------------- */

void FixGear::init()
{
  if (utils::strmatch(update->integrate_style, "^respa"))
    error->all(FLERR, "Fix gear does not support run_style respa");

  reset_dt();
  woodbeam_select_isa(lmp, "Fix gear", "predictor and corrector passes", &isa_logged);

  double *radius = atom->radius;
  double *rmass = atom->rmass;
  int *mask = atom->mask;
  int bad = 0;
  for (int i = 0; i < atom->nlocal; i++)
    if ((mask[i] & groupbit) && (!(radius[i] > 0.0) || !(rmass[i] > 0.0))) bad++;
  int allbad;
  MPI_Allreduce(&bad, &allbad, 1, MPI_INT, MPI_SUM, world);
  if (allbad)
    error->all(FLERR,
               "Fix gear requires finite-size particles with radius > 0 and mass > 0 ({} atoms "
               "of group {} are not)",
               allbad, group->names[igroup]);

  damp_groupbit = groupbit;
  if (damp_flag && damp_group) {
    const int ig = group->find(damp_group);
    if (ig < 0) error->all(FLERR, "Fix gear damp group '{}' does not exist any more", damp_group);
    damp_groupbit = group->bitmask[ig];
    // the drag is applied inside fix gear's loop: atoms it does not integrate get none
    int outside = 0;
    for (int i = 0; i < atom->nlocal; i++)
      if ((mask[i] & damp_groupbit) && !(mask[i] & groupbit)) outside++;
    int alloutside;
    MPI_Allreduce(&outside, &alloutside, 1, MPI_INT, MPI_SUM, world);
    if (alloutside)
      error->all(FLERR,
                 "Fix gear damp group '{}' has {} atoms outside the fix group '{}': fix gear "
                 "damps only the atoms it integrates (use fix viscous for the others)",
                 damp_group, alloutside, group->names[igroup]);
  }
}

/* ---------------------------------------------------------------------- */

void FixGear::reset_dt()
{
  // the state holds physical derivatives: a change of dt is the exact rescaling
  // of the scaled derivatives r_k by (dt_new/dt_old)^k
  gk = Gear::coeffs(update->dt);
  ftm2v = force->ftm2v;
}

/* ----------------------------------------------------------------------
   initialisation of the derivatives is deferred to the first predictor step,
   so that the forces include the setup() contributions of all fixes,
   whatever their order in the input
------------------------------------------------------------------------- */

void FixGear::setup(int /*vflag*/)
{
  // between runs atoms may have joined the group or been read from a restart
  maybe_new = maybe_start = 1;
  predicted = 0;    // a run ends with a corrected state (next_step_predictable())
  nfused = 0;
  sync_theta_with_quat();
  stability_estimate();
  // as fix viscous, viscous/sphere and enforce2d do in their setup(): the forces of the
  // setup (used by the start of the Gear state and by output) include the drag
  if (damp_flag || flag2d) damp_and_2d();
}

/* ----------------------------------------------------------------------
   drag and 2d constraint of the setup forces; in a step the same operations
   are done inside the corrector loop (final_integrate)
------------------------------------------------------------------------- */

void FixGear::damp_and_2d()
{
  double **v = atom->v;
  double **f = atom->f;
  double **omega = atom->omega;
  double **torque = atom->torque;
  int *mask = atom->mask;
  int nlocal = atom->nlocal;
  if (igroup == atom->firstgroup) nlocal = atom->nfirst;
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    drag_and_2d(v[i], f[i], omega[i], torque[i], damp_flag && (mask[i] & damp_groupbit), gamma_t,
                gamma_r, flag2d);
  }
}

/* ---------------------------------------------------------------------- */

void FixGear::init_atom(int i)
{
  using namespace WoodBeam::Gear;
  double **s = gstate;
  const double m = atom->rmass[i];
  const double r = atom->radius[i];
  const double *f = atom->f[i];
  s[AX][i] = f[0] * ftm2v / m;
  s[AY][i] = f[1] * ftm2v / m;
  s[BX][i] = s[BY][i] = s[CX][i] = s[CY][i] = 0.0;
  s[TH][i] = WoodBeam::theta_from_quat(atom->quat[i]);
  WoodBeam::quat_from_theta(s[TH][i], atom->quat[i]);    // unit
  s[TA][i] = atom->torque[i][2] * ftm2v / (inertia * m * r * r);
  s[TB][i] = s[TC][i] = 0.0;
  gflag[i] = (start_mode == START_JERK) ? FLAG_START : FLAG_RUNNING;
}

/* ----------------------------------------------------------------------
   the atoms 0..nlocal-1 and the parameters of the passes of gear_batch.h
------------------------------------------------------------------------- */

WoodBeam::Gear::Atoms FixGear::atoms_of(int nlocal) const
{
  WoodBeam::Gear::Atoms a;
  a.n = nlocal;
  a.x = atom->x[0];
  a.v = atom->v[0];
  a.omega = atom->omega[0];
  a.quat = atom->quat[0];
  a.f = atom->f[0];
  a.torque = atom->torque[0];
  a.rmass = atom->rmass;
  a.radius = atom->radius;
  a.mask = atom->mask;
  a.flag = gflag;
  for (int k = 0; k < NVAL; k++) a.s[k] = gstate[k];
  return a;
}

WoodBeam::Gear::PassParams FixGear::pass_params() const
{
  WoodBeam::Gear::PassParams p;
  p.k = gk;
  p.groupbit = groupbit;
  p.group_all = (igroup == 0);    // group all: every atom has its bit
  p.exact = rotation_exact != 0;
  p.ftm2v = ftm2v;
  p.inertia = inertia;
  p.damp = damp_flag != 0;
  p.twod = flag2d != 0;
  p.damp_bit = damp_groupbit;
  p.gamma_t = gamma_t;
  p.gamma_r = gamma_r;
  return p;
}

/* ---------------------------------------------------------------------- */

void FixGear::initial_integrate(int /*vflag*/)
{
  if (predicted) {    // by the corrector pass of the last step
    predicted = 0;
    return;
  }
  int *mask = atom->mask;
  int nlocal = atom->nlocal;
  if (igroup == atom->firstgroup) nlocal = atom->nfirst;
  // atoms new to the fix start from their forces (the first step of a run, created atoms;
  // the group is static: LAMMPS refuses a dynamic group for this fix)
  if (maybe_new) {
    for (int i = 0; i < nlocal; i++)
      if ((mask[i] & groupbit) && gflag[i] == Gear::FLAG_NEW) {
        init_atom(i);
        if (gflag[i] == Gear::FLAG_START) maybe_start = 1;
      }
    maybe_new = 0;
  }
  if (nlocal == 0) return;
  Gear::predict_atoms(atoms_of(nlocal), pass_params());
}

/* ---------------------------------------------------------------------- */

void FixGear::final_integrate()
{
  // check every step at the start of a run and whenever dt is above the estimate:
  // a fast blow-up would otherwise be reported by LAMMPS as missing bond atoms
  const bool check = check_every &&
      (update->ntimestep % check_every == 0 || update->ntimestep - update->beginstep <= check_every ||
       (dtcrit > 0.0 && update->dt > dtcrit));
  const bool fuse = next_step_predictable();
  if (!check) {
    correct_all<false>(nullptr, fuse);
    return;
  }
  double local[2] = {0.0, 0.0};    // non-finite count, max squared runaway ratio
  correct_all<true>(local, fuse);
  check_blowup(local);
}

/* ----------------------------------------------------------------------
   whether the next step's predictor may run in this step's corrector pass: nothing
   between the two reads or changes the corrected state. Not on the run's last step
   (commands between runs see the state), on output steps, on steps of an end_of_step
   fix, with a timeout (the run may stop before the next step), with another fix that
   integrates (final or initial integrate), or with atoms new to the fix or with the
   start jerk pending (the separate passes handle them).
------------------------------------------------------------------------- */

bool FixGear::next_step_predictable() const
{
  const bigint step = update->ntimestep;
  if (maybe_new || maybe_start || step >= update->laststep || step == output->next ||
      timer->has_timeout())
    return false;
  const auto &fixes = modify->get_fix_list();
  for (int i = 0; i < (int) fixes.size(); i++) {
    const int m = modify->fmask[i];
    if (fixes[i] != this && (m & (INITIAL_INTEGRATE | FINAL_INTEGRATE))) return false;
    if ((m & END_OF_STEP) && step % fixes[i]->nevery == 0) return false;
  }
  return true;
}

/* ----------------------------------------------------------------------
   the corrector of every atom of the group, after the drag and the 2d constraint
   (the same operations fix viscous, viscous/sphere and enforce2d do in post_force, here
   after every post_force fix, in this one pass over the atoms); FUSE: with the next
   step's predictor (gear_batch.h correct_predict_atoms);
   CHECK: also the blow-up measures of check_blowup() (in the same pass)
------------------------------------------------------------------------- */

template <bool CHECK> void FixGear::correct_all(double *local, bool fuse)
{
  int nlocal = atom->nlocal;
  if (igroup == atom->firstgroup) nlocal = atom->nfirst;
  if (nlocal == 0) return;
  Gear::PassParams p = pass_params();
  p.maybe_start = maybe_start;
  const Gear::Atoms a = atoms_of(nlocal);
  const double dt2 = update->dt * update->dt;
  const Gear::BlowupMeasures m =
      fuse ? Gear::correct_predict_atoms(a, p, CHECK, dt2) : Gear::correct_atoms(a, p, CHECK, dt2);
  predicted = fuse ? 1 : 0;
  nfused += predicted;
  maybe_start = 0;    // the corrector ran the start jerk of every FLAG_START atom
  if (CHECK) {
    local[0] = m.nonfinite;
    local[1] = m.runaway2;
  }
}

/* ----------------------------------------------------------------------
   non-finite state or runaway: a node moves more than its radius, or turns by
   more than 1 rad, in one step. From the measures of this rank's atoms (count of
   non-finite ones, max squared ratio): one reduction (max of both) per checked step,
   a second one (the count over all ranks) only for the error message.
------------------------------------------------------------------------- */

void FixGear::check_blowup(const double local[2])
{
  double all[2];
  MPI_Allreduce(local, all, 2, MPI_DOUBLE, MPI_MAX, world);
  all[1] = sqrt(all[1]);
  if (all[0] == 0.0 && all[1] <= RUNAWAY) return;
  if (all[0] > 0.0) MPI_Allreduce(&local[0], &all[0], 1, MPI_DOUBLE, MPI_SUM, world);

  std::string what = (all[0] > 0.0)
      ? fmt::format("{} atoms have non-finite positions or velocities", (bigint) all[0])
      : fmt::format("runaway: a node moved {:.3g} radii (or turned {:.3g} rad) in one step",
                    all[1], all[1]);
  std::string crit = (dtcrit > 0.0)
      ? fmt::format("critical estimate dt_c = {:.6g} = {}/omega_max, omega_max <= {:.6g} ({})",
                    dtcrit, Gear::STABILITY_LIMIT, omega_max, omega_source)
      : std::string("no critical estimate (bond style is not timoshenko and no omega_max "
                    "keyword)");
  error->all(FLERR,
             "Fix gear: integration blew up at step {} ({}); timestep = {:.6g}, {}. Reduce "
             "the timestep",
             update->ntimestep, what, update->dt, crit);
}

/* ----------------------------------------------------------------------
   the slowest amplitude decay rate (1/time) the drag gives a mode of the damped
   atoms: min(gamma_t / m, gamma_r / I) ftm2v / 2 over them (0: no drag)
------------------------------------------------------------------------- */

double FixGear::slowest_damping()
{
  if (!damp_flag || !atom->rmass || !atom->radius) return 0.0;
  double mmax[2] = {0.0, 0.0};
  const int *mask = atom->mask;
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(mask[i] & groupbit) || !(mask[i] & damp_groupbit)) continue;
    const double m = atom->rmass[i], r = atom->radius[i];
    mmax[0] = MAX(mmax[0], m);
    mmax[1] = MAX(mmax[1], inertia * m * r * r);
  }
  double all[2];
  MPI_Allreduce(mmax, all, 2, MPI_DOUBLE, MPI_MAX, world);
  if (!(all[0] > 0.0)) return 0.0;
  const double rt = gamma_t / all[0];
  const double rr = all[1] > 0.0 ? gamma_r / all[1] : rt;
  return 0.5 * force->ftm2v * MIN(rt, rr);
}

/* ----------------------------------------------------------------------
   critical time step from the Gershgorin bound of bond style timoshenko
   (or the user's omega_max), printed at each run setup
------------------------------------------------------------------------- */

void FixGear::stability_estimate()
{
  omega_max = 0.0;
  omega_source = "none";
  if (omega_max_user > 0.0) {
    omega_max = omega_max_user;
    omega_source = "omega_max keyword";
  } else {
    auto *bt = dynamic_cast<BondTimoshenko *>(force->bond);
    if (bt) {
      const double w2 = bt->omega_max_sq(inertia);
      if (w2 > 0.0) {
        omega_max = sqrt(w2);
        omega_source = "Gershgorin bound of bond timoshenko";
      }
    }
  }

  const double dt = update->dt;
  if (omega_max <= 0.0) {
    dtcrit = 0.0;
    if (comm->me == 0)
      utils::logmesg(lmp,
                     "Fix gear: no critical time step estimate (bond style is not timoshenko, "
                     "no omega_max keyword); timestep = {:.6g}\n",
                     dt);
    return;
  }
  dtcrit = Gear::STABILITY_LIMIT / omega_max;
  const double h = omega_max * dt;
  if (comm->me == 0) {
    std::string grow = (h < Gear::STABILITY_LIMIT)
        ? fmt::format(", amplitude growth per step of an undamped mode <= {:.3g}",
                      Gear::growth_per_step(h))
        : std::string();
    utils::logmesg(lmp,
                   "Fix gear: omega_max <= {:.6g} ({}), critical timestep dt_c = {}/omega_max "
                   "= {:.6g}, recommended for undamped runs {}/omega_max = {:.6g}; timestep = "
                   "{:.6g} (omega_max*dt = {:.4g}{})\n",
                   omega_max, omega_source, Gear::STABILITY_LIMIT, dtcrit, Gear::RECOMMENDED_WDT,
                   Gear::RECOMMENDED_WDT / omega_max, dt, h, grow);
  }
  if (dt > dtcrit) {
    error->warning(FLERR,
                   "Fix gear: timestep {:.6g} is above the critical estimate dt_c = {:.6g} "
                   "(= {}/omega_max, omega_max <= {:.6g}): the integration is unstable",
                   dt, dtcrit, Gear::STABILITY_LIMIT, omega_max);
    return;
  }
  // below dt_c the physical roots still grow by 1 + g(h) per step (weak instability);
  // the drag (keyword damp) takes at least gamma ftm2v / (2 m) dt per step off the
  // amplitude of a mode of the damped atoms (m: their largest mass, or I for gamma_r)
  const double g = Gear::growth_per_step(h) - slowest_damping() * dt;
  const double nsteps = (double) update->nsteps;
  if (g > 0.0 && g * nsteps > log(1.1))
    error->warning(FLERR,
                   "Fix gear: timestep {:.6g} (omega_max*dt = {:.4g}): a mode at "
                   "omega_max can grow by a factor {:.3g} in amplitude over this run of {} steps "
                   "(weak instability of the Gear scheme, net of the drag {:.3g} per step); without damping use "
                   "timestep <= {:.6g} = {}/omega_max",
                   dt, h, exp(MIN(g * nsteps, 700.0)), update->nsteps, g,
                   Gear::RECOMMENDED_WDT / omega_max, Gear::RECOMMENDED_WDT);
}

/* ----------------------------------------------------------------------
   keep theta continuous; if another command changed the quaternion between
   runs (set quat, ...), follow it by the nearest equivalent angle
------------------------------------------------------------------------- */

void FixGear::sync_theta_with_quat()
{
  double **quat = atom->quat;
  int *mask = atom->mask;
  double *th = gstate[WoodBeam::Gear::TH];
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    if (gflag[i] == WoodBeam::Gear::FLAG_NEW) continue;
    if (WoodBeam::quat_matches(th[i], quat[i])) continue;
    th[i] = WoodBeam::follow_quat(th[i], quat[i]);
    WoodBeam::quat_from_theta(th[i], quat[i]);
  }
}

/* ----------------------------------------------------------------------
   f_ID = critical timestep estimate (0 if unknown);
   f_ID[1..4] = dt_c, omega_max, omega_max*dt, amplitude growth per step;
   f_ID[5] = steps since the last run setup whose predictor ran in the corrector pass
------------------------------------------------------------------------- */

double FixGear::compute_scalar()
{
  return dtcrit;
}

double FixGear::compute_vector(int n)
{
  if (n == 0) return dtcrit;
  if (n == 1) return omega_max;
  if (n == 2) return omega_max * update->dt;
  if (n == 3) {
    const double h = omega_max * update->dt;
    return (h > 0.0) ? Gear::growth_per_step(h) : 0.0;
  }
  if (n == 4) return (double) nfused;
  return 0.0;
}

/* ---------------------------------------------------------------------- */

double FixGear::memory_usage()
{
  return (double) atom->nmax * (NVAL * sizeof(double) + sizeof(signed char));
}

void FixGear::grow_arrays(int nmax)
{
  for (auto &g : gstate) memory->grow(g, nmax, "fix_gear:gstate");
  memory->grow(gflag, nmax, "fix_gear:gflag");
}

void FixGear::copy_arrays(int i, int j, int /*delflag*/)
{
  for (auto &g : gstate) g[j] = g[i];
  gflag[j] = gflag[i];
}

void FixGear::set_arrays(int i)
{
  for (auto &g : gstate) g[i] = 0.0;
  gflag[i] = WoodBeam::Gear::FLAG_NEW;
  maybe_new = 1;
}

// an atom that is not running yet (arrived, read from a restart): scan in the next step
void FixGear::note_flag(signed char flag)
{
  if (flag == WoodBeam::Gear::FLAG_NEW) maybe_new = 1;
  if (flag == WoodBeam::Gear::FLAG_START) maybe_start = 1;
}

int FixGear::pack_exchange(int i, double *buf)
{
  for (int k = 0; k < NVAL; k++) buf[k] = gstate[k][i];
  buf[FLAG] = (double) gflag[i];
  return NSTATE;
}

int FixGear::unpack_exchange(int nlocal, double *buf)
{
  for (int k = 0; k < NVAL; k++) gstate[k][nlocal] = buf[k];
  gflag[nlocal] = (signed char) buf[FLAG];
  note_flag(gflag[nlocal]);
  return NSTATE;
}

int FixGear::pack_restart(int i, double *buf)
{
  // buf[0] = size, the convention all fixes use for atom->extra
  buf[0] = NSTATE + 1;
  for (int k = 0; k < NVAL; k++) buf[k + 1] = gstate[k][i];
  buf[FLAG + 1] = (double) gflag[i];
  return NSTATE + 1;
}

void FixGear::unpack_restart(int nlocal, int nth)
{
  const double *v = WoodBeam::restart_values(atom->extra[nlocal], nth);
  for (int k = 0; k < NVAL; k++) gstate[k][nlocal] = v[k];
  gflag[nlocal] = (signed char) v[NVAL];
  note_flag(gflag[nlocal]);
}

int FixGear::size_restart(int /*nlocal*/)
{
  return NSTATE + 1;
}

int FixGear::maxsize_restart()
{
  return NSTATE + 1;
}
