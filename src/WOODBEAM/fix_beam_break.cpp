/* ----------------------------------------------------------------------
   WOODBEAM package: fix beam/break (see doc/fix_beam_break.rst)
------------------------------------------------------------------------- */

#include "fix_beam_break.h"

#include "atom.h"
#include "bond_timoshenko.h"
#include "comm.h"
#include "error.h"
#include "force.h"
#include "group.h"
#include "memory.h"
#include "neighbor.h"
#include "update.h"

#include "restart_extra.h"

#include <cstring>

using namespace LAMMPS_NS;
using namespace FixConst;
using namespace WoodBeam;

/* ---------------------------------------------------------------------- */

FixBeamBreak::FixBeamBreak(LAMMPS *_lmp, int narg, char **arg) :
    Fix(_lmp, narg, arg), m_weibull(0.0), eps0(0.0), seed(0), bond(nullptr), nrupture(0.0),
    npeel(0.0), energy_released(0.0), crit_local(0.0), crit_all(0.0), crit_stale(0), crit_every(0), want_max(0), break_on(1), thresh_stamp(-1), due(0), damage(nullptr), nbroken(nullptr), count(nullptr),
    maxcount(0)
{
  int have_weibull = 0, peel = 0, crush = 0;
  double p2 = 1.0, p1 = 0.0, peel_area = 0.0, ring_angle = 0.0;
  int iarg = 3;
  while (iarg < narg) {
    if (strcmp(arg[iarg], "weibull") == 0) {
      if (iarg + 4 > narg) utils::missing_cmd_args(FLERR, "fix beam/break weibull (m eps0 seed)", error);
      m_weibull = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      eps0 = utils::numeric(FLERR, arg[iarg + 2], false, lmp);
      seed = utils::inumeric(FLERR, arg[iarg + 3], false, lmp);
      if (!(m_weibull > 0.0))
        error->all(FLERR, "Fix beam/break: Weibull modulus m must be > 0, got {}", m_weibull);
      if (!(eps0 > 0.0))
        error->all(FLERR, "Fix beam/break: Weibull scale eps0 must be > 0, got {}", eps0);
      if (seed <= 0) error->all(FLERR, "Fix beam/break: seed must be a positive integer, got {}", seed);
      have_weibull = 1;
      iarg += 4;
    } else if (strcmp(arg[iarg], "p2") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix beam/break p2", error);
      p2 = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(p2 > 0.0)) error->all(FLERR, "Fix beam/break: p2 must be > 0, got {}", p2);
      iarg += 2;
    } else if (strcmp(arg[iarg], "peel") == 0) {
      if (iarg + 4 > narg) utils::missing_cmd_args(FLERR, "fix beam/break peel (p1 area angle)", error);
      p1 = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      peel_area = utils::numeric(FLERR, arg[iarg + 2], false, lmp);
      ring_angle = utils::numeric(FLERR, arg[iarg + 3], false, lmp);
      if (!(p1 > 0.0)) error->all(FLERR, "Fix beam/break: peel stress p1 must be > 0, got {}", p1);
      if (!(peel_area > 0.0))
        error->all(FLERR, "Fix beam/break: peel area must be > 0, got {}", peel_area);
      peel = 1;
      iarg += 4;
    } else if (strcmp(arg[iarg], "crush") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix beam/break crush", error);
      crush = utils::logical(FLERR, arg[iarg + 1], false, lmp);
      iarg += 2;
    } else if (strcmp(arg[iarg], "criticality") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix beam/break criticality", error);
      if (strcmp(arg[iarg + 1], "every") == 0) crit_every = 1;
      else if (strcmp(arg[iarg + 1], "end") == 0) crit_every = 0;
      else error->all(FLERR, "Fix beam/break criticality must be 'every' or 'end', got {}", arg[iarg + 1]);
      iarg += 2;
    } else if (strcmp(arg[iarg], "nevery") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix beam/break nevery", error);
      nevery = utils::inumeric(FLERR, arg[iarg + 1], false, lmp);
      if (nevery <= 0) error->all(FLERR, "Fix beam/break: nevery must be > 0, got {}", nevery);
      iarg += 2;
    } else {
      error->all(FLERR, "Unknown fix beam/break keyword: {}", arg[iarg]);
    }
  }
  if (!have_weibull)
    error->all(FLERR, "Fix beam/break requires the keyword 'weibull m eps0 seed'");
  params = break_params(p2, eps0, peel != 0, p1, peel_area, ring_angle, crush != 0);

  vector_flag = 1;
  size_vector = 5;
  global_freq = 1;
  extvector = 0;
  local_flag = 1;
  size_local_cols = NCOLS;
  size_local_rows = 0;
  local_freq = 1;
  peratom_flag = 1;
  size_peratom_cols = 0;
  peratom_freq = 1;
  restart_global = 1;
  restart_peratom = 1;
  comm_reverse = 3;
  maxexchange = 2;

  FixBeamBreak::grow_arrays(atom->nmax);
  atom->add_callback(Atom::GROW);
  atom->add_callback(Atom::RESTART);
  for (int i = 0; i < atom->nlocal; i++) damage[i] = nbroken[i] = 0.0;
  array_local = nullptr;
}

FixBeamBreak::~FixBeamBreak()
{
  atom->delete_callback(id, Atom::GROW);
  atom->delete_callback(id, Atom::RESTART);
  memory->destroy(damage);
  memory->destroy(nbroken);
  memory->destroy(count);
  memory->destroy(array_local);
}

int FixBeamBreak::setmask()
{
  return PRE_FORCE | POST_FORCE;
}

/* ---------------------------------------------------------------------- */

void FixBeamBreak::init()
{
  bond = dynamic_cast<BondTimoshenko *>(force->bond);
  if (!bond) error->all(FLERR, "Fix beam/break requires bond_style timoshenko");
  thresh_stamp = -1;
}

void FixBeamBreak::setup(int /*vflag*/)
{
  update_damage(nullptr);
  // a group without breakable beams is an input error, not a silent no-op
  double nb = 0.0, nball = 0.0;
  for (int i = 0; i < atom->nlocal; i++) nb += count[i][1] + count[i][2] + nbroken[i];
  MPI_Allreduce(&nb, &nball, 1, MPI_DOUBLE, MPI_SUM, world);
  if (nball == 0.0) error->all(FLERR, "Fix beam/break: group {} contains no beams", group->names[igroup]);
  refresh_local();
  post_force(0);
}

/* ---------------------------------------------------------------------- */

void FixBeamBreak::setup_pre_force(int vflag)
{
  pre_force(vflag);
}

void FixBeamBreak::pre_force(int /*vflag*/)
{
  // the bond style evaluates the criteria in its force loop, on due steps only
  due = (update->ntimestep % nevery == 0) ? 1 : 0;
  if (!due) return;
  if (thresh_stamp != neighbor->lastcall || (int) inv_eps.size() != neighbor->nbondlist)
    build_thresholds();
  // the criticality (a second pass over the beams): at setup and on the run's last due step,
  // or on every due step
  want_max = (crit_every || update->setupflag || update->ntimestep + nevery > update->laststep) ? 1 : 0;
  bond->request_break_check(BreakCheckRequest{params, inv_eps.data(), want_max != 0});
}

BreakCheckRequest FixBeamBreak::criteria()
{
  if (thresh_stamp != neighbor->lastcall || (int) inv_eps.size() != neighbor->nbondlist)
    build_thresholds();
  return BreakCheckRequest{params, inv_eps.data(), true};
}

void FixBeamBreak::build_thresholds()
{
  int **bondlist = neighbor->bondlist;
  const int nbondlist = neighbor->nbondlist;
  tagint *tag = atom->tag;
  int *mask = atom->mask;
  inv_eps.resize(nbondlist);
  // one number per beam: 1/eps_d (0: outside the group or turned off, never breaks);
  // break_mechanism() derives the bending and peel thresholds from it
  for (int n = 0; n < nbondlist; n++) {
    const int i = bondlist[n][0], j = bondlist[n][1];
    const bool in = bondlist[n][2] > 0 && (mask[i] & groupbit) && (mask[j] & groupbit);
    inv_eps[n] = in ? 1.0 / threshold(tag[i], tag[j]) : 0.0;
  }
  thresh_stamp = neighbor->lastcall;
}

void FixBeamBreak::post_force(int /*vflag*/)
{
  if (!due) return;
  const int nlocal = atom->nlocal;
  const int newton_bond = force->newton_bond;
  // the beams the force loop found breaking, with its decision of the mechanism
  const std::vector<BreakCandidate> &cand = bond->break_candidates();
  if (want_max) {
    crit_local = bond->break_check_max();
    crit_stale = 1;
  }
  if (!break_on) {
    // a probe: the beams that would break, listed (once per beam), none broken
    probes.clear();
    for (const BreakCandidate &c : cand)
      if (newton_bond || c.i1 < nlocal) record(c, probes);
    refresh_local();
    return;
  }
  break_beams(cand);
}

void FixBeamBreak::break_beams(const std::vector<BreakCandidate> &cand)
{
  const int nlocal = atom->nlocal;
  const int newton_bond = force->newton_bond;
  const int ncand = (int) cand.size();
  double local[3] = {0.0, 0.0, 0.0};    // ruptures, peels, energy (counted once per beam)
  for (const BreakCandidate &c : cand) {
    // with newton_bond off a beam between two ranks is broken by both: record it once
    if (newton_bond || c.i1 < nlocal) {
      local[c.mechanism == BREAK_RUPTURE ? 0 : 1] += 1.0;
      local[2] += c.energy;
      record(c, events);
    }
    bond->break_bond(c.bond);
    inv_eps[c.bond] = 0.0;    // broken: out of the criteria (and of the criticality)
  }

  double all[3];
  int anyall;
  MPI_Allreduce(&ncand, &anyall, 1, MPI_INT, MPI_SUM, world);
  if (anyall == 0) return;
  MPI_Allreduce(local, all, 3, MPI_DOUBLE, MPI_SUM, world);
  nrupture += all[0];
  npeel += all[1];
  energy_released += all[2];
  // the broken beams left the bond lists: LAMMPS' global count follows (thermo, files)
  atom->nbonds -= (bigint) (all[0] + all[1]);
  update_damage(&cand);
  refresh_local();
}

void FixBeamBreak::record(const BreakCandidate &c, std::vector<double> &rows) const
{
  tagint *tag = atom->tag;
  double **x = atom->x;
  const int i1 = c.i1, i2 = c.i2;
  const double rec[NCOLS] = {(double) update->ntimestep,
                             update->atime + (update->ntimestep - update->atimestep) * update->dt,
                             (double) tag[i1], (double) tag[i2], (double) c.mechanism,
                             0.5 * (x[i1][0] + x[i2][0]), 0.5 * (x[i1][1] + x[i2][1]),
                             c.strain, c.phi_i, c.phi_j, threshold(tag[i1], tag[i2]), c.measure, c.N, c.energy};
  rows.insert(rows.end(), rec, rec + NCOLS);
}

/* ----------------------------------------------------------------------
   per-atom damage = broken / all beams of the node (beams inside the group):
   broken = the beams this fix broke (nbroken, with those of this step, fresh)
   + beams turned off by other commands (negative type); all = broken + intact
------------------------------------------------------------------------- */

void FixBeamBreak::update_damage(const std::vector<BreakCandidate> *fresh)
{
  const int nlocal = atom->nlocal, nall = nlocal + atom->nghost;
  if (nall > maxcount) {
    maxcount = atom->nmax;
    memory->destroy(count);
    memory->create(count, maxcount, 3, "beam/break:count");
  }
  for (int i = 0; i < nall; i++) count[i][0] = count[i][1] = count[i][2] = 0.0;
  int *mask = atom->mask;
  const int newton_bond = force->newton_bond;
  // with newton_bond on a beam is in one rank's bondlist, one end may be a ghost;
  // with it off every rank that owns an end broke it: count the local ends only
  if (fresh)
    for (const BreakCandidate &c : *fresh)
      for (const int i : {c.i1, c.i2})
        if (newton_bond || i < nlocal) count[i][0] += 1.0;
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    for (int m = 0; m < atom->num_bond[i]; m++) {
      const int t = atom->bond_type[i][m];
      if (t == 0) continue;
      const int j = atom->map(atom->bond_atom[i][m]);
      if (j < 0 || !(mask[j] & groupbit)) continue;
      const int col = (t > 0) ? 1 : 2;
      count[i][col] += 1.0;
      // with newton_bond on the beam is stored with one of its atoms only
      if (newton_bond) count[j][col] += 1.0;
    }
  }
  if (newton_bond) comm->reverse_comm(this);
  for (int i = 0; i < nlocal; i++) {
    nbroken[i] += count[i][0];
    const double off = nbroken[i] + count[i][2], all = off + count[i][1];
    damage[i] = all > 0.0 ? off / all : 0.0;
  }
}

int FixBeamBreak::pack_reverse_comm(int n, int first, double *buf)
{
  int m = 0;
  for (int i = first; i < first + n; i++)
    for (int k = 0; k < 3; k++) buf[m++] = count[i][k];
  return m;
}

void FixBeamBreak::unpack_reverse_comm(int n, int *list, double *buf)
{
  int m = 0;
  for (int i = 0; i < n; i++)
    for (int k = 0; k < 3; k++) count[list[i]][k] += buf[m++];
}

/* ----------------------------------------------------------------------
   local array of the events recorded on this rank (for dump local)
------------------------------------------------------------------------- */

void FixBeamBreak::refresh_local()
{
  // break no: the beams of the last probe; else the events
  const std::vector<double> &rows = break_on ? events : probes;
  const int nrows = (int) (rows.size() / NCOLS);
  memory->destroy(array_local);
  array_local = nullptr;
  if (nrows > 0) {
    memory->create(array_local, nrows, NCOLS, "beam/break:array_local");
    for (int r = 0; r < nrows; r++)
      for (int c = 0; c < NCOLS; c++) array_local[r][c] = rows[(size_t) r * NCOLS + c];
  }
  size_local_rows = nrows;
}

/* ----------------------------------------------------------------------
   fix_modify ID break yes|no
------------------------------------------------------------------------- */

int FixBeamBreak::modify_param(int narg, char **arg)
{
  if (strcmp(arg[0], "break") != 0) return 0;
  if (narg < 2) utils::missing_cmd_args(FLERR, "fix_modify break", error);
  if (strcmp(arg[1], "yes") == 0) break_on = 1;
  else if (strcmp(arg[1], "no") == 0) break_on = 0;
  else error->all(FLERR, "Fix beam/break: fix_modify break must be 'yes' or 'no', got {}", arg[1]);
  probes.clear();
  refresh_local();
  return 2;
}

double FixBeamBreak::compute_vector(int n)
{
  if (n == 0) return nrupture;
  if (n == 1) return npeel;
  if (n == 2) return nrupture + npeel;
  if (n == 3) return energy_released;
  if (crit_stale) {
    MPI_Allreduce(&crit_local, &crit_all, 1, MPI_DOUBLE, MPI_MAX, world);
    crit_stale = 0;
  }
  return crit_all;
}

/* ----------------------------------------------------------------------
   restart: counters and all event records (gathered on rank 0)
------------------------------------------------------------------------- */

void FixBeamBreak::write_restart(FILE *fp)
{
  int nme = (int) events.size();
  std::vector<int> counts(comm->nprocs), displs(comm->nprocs);
  MPI_Gather(&nme, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, world);
  int ntot = 0;
  if (comm->me == 0)
    for (int p = 0; p < comm->nprocs; p++) {
      displs[p] = ntot;
      ntot += counts[p];
    }
  std::vector<double> all(comm->me == 0 ? 4 + ntot : 1);
  MPI_Gatherv(events.data(), nme, MPI_DOUBLE, comm->me == 0 ? all.data() + 4 : nullptr,
              counts.data(), displs.data(), MPI_DOUBLE, 0, world);
  if (comm->me == 0) {
    all[0] = nrupture;
    all[1] = npeel;
    all[2] = energy_released;
    all[3] = ntot / NCOLS;
    int size = (int) (all.size() * sizeof(double));
    fwrite(&size, sizeof(int), 1, fp);
    fwrite(all.data(), sizeof(double), all.size(), fp);
  }
}

void FixBeamBreak::restart(char *buf)
{
  auto *list = (double *) buf;
  nrupture = list[0];
  npeel = list[1];
  energy_released = list[2];
  const auto nrows = (size_t) list[3];
  events.clear();
  if (comm->me == 0) events.assign(list + 4, list + 4 + nrows * NCOLS);
  refresh_local();
}

/* ---------------------------------------------------------------------- */

void FixBeamBreak::grow_arrays(int nmax)
{
  memory->grow(damage, nmax, "beam/break:damage");
  memory->grow(nbroken, nmax, "beam/break:nbroken");
  vector_atom = damage;
}

void FixBeamBreak::copy_arrays(int i, int j, int /*delflag*/)
{
  damage[j] = damage[i];
  nbroken[j] = nbroken[i];
}

int FixBeamBreak::pack_exchange(int i, double *buf)
{
  buf[0] = damage[i];
  buf[1] = nbroken[i];
  return 2;
}

int FixBeamBreak::unpack_exchange(int nlocal, double *buf)
{
  damage[nlocal] = buf[0];
  nbroken[nlocal] = buf[1];
  return 2;
}

/* ----------------------------------------------------------------------
   per-atom restart data: the node's broken beams (damage follows in setup)
------------------------------------------------------------------------- */

int FixBeamBreak::pack_restart(int i, double *buf)
{
  buf[0] = 2;    // this fix's size in the atom's restart data, itself included
  buf[1] = nbroken[i];
  return 2;
}

void FixBeamBreak::unpack_restart(int nlocal, int nth)
{
  nbroken[nlocal] = restart_values(atom->extra[nlocal], nth)[0];
}

int FixBeamBreak::size_restart(int /*nlocal*/)
{
  return 2;
}

int FixBeamBreak::maxsize_restart()
{
  return 2;
}

double FixBeamBreak::memory_usage()
{
  return (double) atom->nmax * 2 * sizeof(double) + (double) maxcount * 3 * sizeof(double) +
      (double) events.capacity() * sizeof(double) + (double) inv_eps.capacity() * sizeof(double);
}
