/* ----------------------------------------------------------------------
   WOODBEAM package: fix beam/grip (see doc/fix_beam_grip.rst)
------------------------------------------------------------------------- */

#include "fix_beam_grip.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "group.h"
#include "memory.h"
#include "modify.h"
#include "restart_extra.h"
#include "woodbeam_compat.h"

#include "bond.h"

#include <cstring>

using namespace LAMMPS_NS;
using namespace FixConst;
using namespace WoodBeam;

/* ----------------------------------------------------------------------
   fix ID group beam/grip lp-ID tie-bond-type [hold yes|no]
------------------------------------------------------------------------- */

FixBeamGrip::FixBeamGrip(LAMMPS *_lmp, int narg, char **arg) :
    Fix(_lmp, narg, arg), lp_tag(0), tie_type(0), section{0.0, 0.0, 0.0}, ref(nullptr), stored(0),
    total{0.0, 0.0, 0.0, 0.0}, ntied(0), hold(0)
{
  if (narg != 5 && narg != 7)
    error->all(FLERR, "Illegal fix beam/grip command: expected 'fix ID group beam/grip lp-ID "
                      "tie-bond-type [hold yes|no]', got {} arguments after the style",
               narg - 3);
  if (narg == 7) {
    if (strcmp(arg[5], "hold") != 0)
      error->all(FLERR, "Unknown fix beam/grip keyword '{}' (expected hold)", arg[5]);
    if (strcmp(arg[6], "yes") == 0) hold = 1;
    else if (strcmp(arg[6], "no") == 0) hold = 0;
    else error->all(FLERR, "Fix beam/grip: hold must be 'yes' or 'no', got '{}'", arg[6]);
  }
  if (domain->dimension != 2)
    error->all(FLERR, "Fix beam/grip requires a 2d simulation (dimension 2), this one is {}d",
               domain->dimension);
  if (!atom->quat_flag || !atom->torque_flag)
    error->all(FLERR,
               "Fix beam/grip requires atom style bpm/sphere (per-atom quat and torque); atom "
               "style {} does not have them",
               atom->get_style());
  if (atom->map_style == Atom::MAP_NONE)
    error->all(FLERR, "Fix beam/grip requires an atom map (atom_modify map array or hash)");
  lp_tag = utils::tnumeric(FLERR, arg[3], false, lmp);
  tie_type = utils::inumeric(FLERR, arg[4], false, lmp);
  if (lp_tag <= 0 || lp_tag > atom->map_tag_max)
    error->all(FLERR, "Fix beam/grip: loading point atom ID {} does not exist", arg[3]);
  if (tie_type < 1 || tie_type > atom->nbondtypes)
    error->all(FLERR, "Fix beam/grip: tie bond type {} is not a bond type (1 to {})", arg[4],
               atom->nbondtypes);

  scalar_flag = 1;
  vector_flag = 1;
  size_vector = 4;
  global_freq = 1;
  extscalar = 1;
  extvector = 1;
  // the ties are interactions: their energy and virial count like a bond's
  energy_global_flag = 1;
  virial_global_flag = 1;
  thermo_energy = 1;
  thermo_virial = 1;
  restart_global = 1;
  restart_peratom = 1;
  maxexchange = NREF;

  FixBeamGrip::grow_arrays(atom->nmax);
  atom->add_callback(Atom::GROW);
  atom->add_callback(Atom::RESTART);
  for (int i = 0; i < atom->nlocal; i++) FixBeamGrip::set_arrays(i);
}

FixBeamGrip::~FixBeamGrip()
{
  atom->delete_callback(id, Atom::GROW);
  atom->delete_callback(id, Atom::RESTART);
  memory->destroy(ref);
}

int FixBeamGrip::setmask()
{
  return POST_NEIGHBOR | POST_FORCE | MIN_POST_FORCE;
}

/* ----------------------------------------------------------------------
   the tie section from the coefficients of the tie bond type
------------------------------------------------------------------------- */

void FixBeamGrip::init()
{
  if (!force->bond || !force->bond_match("timoshenko"))
    error->all(FLERR, "Fix beam/grip takes the tie section from bond_style timoshenko");
  if (!force->bond->setflag || !force->bond->setflag[tie_type])
    error->all(FLERR, "Fix beam/grip: bond type {} has no coefficients", tie_type);
  int dim;
  double *E = (double *) force->bond->extract("E", dim);
  double *G = (double *) force->bond->extract("G", dim);
  double *w = (double *) force->bond->extract("w", dim);
  double *depth = (double *) force->bond->extract("depth", dim);
  section = beam_section(E[tie_type], G[tie_type], w[tie_type], depth[tie_type]);

  loading_point();    // ERROR if the atom is gone
  const int ilp = atom->map(lp_tag);
  int in_group = (ilp >= 0 && ilp < atom->nlocal && (atom->mask[ilp] & groupbit)) ? 1 : 0, any;
  MPI_Allreduce(&in_group, &any, 1, MPI_INT, MPI_MAX, world);
  if (any)
    error->all(FLERR, "Fix beam/grip: the loading point (atom {}) is in the fix group {}", lp_tag,
               group->names[igroup]);
  if (group->count(igroup) == 0)
    error->all(FLERR, "Fix beam/grip: group {} has no atoms to tie", group->names[igroup]);
  check_order();
}

// a setforce fix before this one on the loading point would read (and zero) its force
// before the ties' reaction is added
void FixBeamGrip::check_order()
{
  const int ilp = atom->map(lp_tag);
  const bool mine = ilp >= 0 && ilp < atom->nlocal;
  for (const auto &fix : modify->get_fix_list()) {
    if (fix == this) break;
    if (!utils::strmatch(fix->style, "^setforce") && !utils::strmatch(fix->style, "^aveforce")) continue;
    int hit = (mine && (atom->mask[ilp] & fix->groupbit)) ? 1 : 0, any;
    MPI_Allreduce(&hit, &any, 1, MPI_INT, MPI_MAX, world);
    if (any)
      error->all(FLERR,
                 "Fix beam/grip {} must be defined before fix {} {} (which acts on its loading "
                 "point {}): the ties' load is added in post_force",
                 id, fix->style, fix->id, lp_tag);
  }
}

/* ----------------------------------------------------------------------
   the loading point's position and rotation on every rank (one Allreduce)
------------------------------------------------------------------------- */

GripPoint FixBeamGrip::loading_point()
{
  double mine[GRIP_POINT_DOUBLES] = {0.0}, all[GRIP_POINT_DOUBLES];
  const int i = atom->map(lp_tag);
  if (i >= 0 && i < atom->nlocal) {
    mine[0] = atom->x[i][0];
    mine[1] = atom->x[i][1];
    for (int k = 0; k < 4; k++) mine[2 + k] = atom->quat[i][k];
    mine[6] = 1.0;
  }
  MPI_Allreduce(mine, all, GRIP_POINT_DOUBLES, MPI_DOUBLE, MPI_SUM, world);
  if (all[6] != 1.0)
    error->all(FLERR, "Fix beam/grip: loading point atom ID {} does not exist", lp_tag);
  return GripPoint{all[0], all[1], {all[2], all[3], all[4], all[5]}, all[6]};
}

/* ----------------------------------------------------------------------
   references of the ties from the current (stress-free) geometry
------------------------------------------------------------------------- */

void FixBeamGrip::store_references(const GripPoint &p)
{
  double **x = atom->x;
  int *mask = atom->mask;
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    double dx = p.x - x[i][0], dy = p.y - x[i][1], dz = 0.0;
    WoodbeamCompat::minimum_image(domain, FLERR, dx, dy, dz);
    if (dx * dx + dy * dy == 0.0)
      error->one(FLERR, "Fix beam/grip: atom {} sits on the loading point {}", atom->tag[i], lp_tag);
    const BeamReference r = grip_reference(dx, dy, atom->quat[i], p.q);
    const double h[NREF] = {r.L, r.ric, r.ris, r.rjc, r.rjs};
    for (int k = 0; k < NREF; k++) ref[i][k] = h[k];
  }
  stored = 1;
}

void FixBeamGrip::list_tied()
{
  tied.clear();
  for (int i = 0; i < atom->nlocal; i++)
    if (ref[i][R_L] > 0.0) tied.push_back(i);
  bigint n = (bigint) tied.size();
  MPI_Allreduce(&n, &ntied, 1, MPI_LMP_BIGINT, MPI_SUM, world);
}

/* ---------------------------------------------------------------------- */

void FixBeamGrip::setup(int vflag)
{
  if (!stored) store_references(loading_point());
  list_tied();
  post_force(vflag);
}

void FixBeamGrip::min_setup(int vflag)
{
  setup(vflag);
}

// atoms are exchanged and sorted only on reneighboring steps
void FixBeamGrip::post_neighbor()
{
  list_tied();
}

/* ----------------------------------------------------------------------
   the ties on their nodes; the reaction summed onto the loading point
------------------------------------------------------------------------- */

void FixBeamGrip::post_force(int vflag)
{
  v_init(vflag);
  const GripPoint p = loading_point();
  double **x = atom->x, **f = atom->f, **torque = atom->torque, **quat = atom->quat;
  GripSum s{0.0, 0.0, 0.0, 0.0};
  for (const int i : tied) {
    double dx = p.x - x[i][0], dy = p.y - x[i][1], dz = 0.0;
    WoodbeamCompat::minimum_image(domain, FLERR, dx, dy, dz);
    const double *h = ref[i];
    const BeamReference r{h[R_L], h[R_RIC], h[R_RIS], h[R_RJC], h[R_RJS]};
    const BeamState b = grip_tie(section, r, dx, dy, quat[i], p.q);
    f[i][0] += b.fx;
    f[i][1] += b.fy;
    torque[i][2] += b.ti;
    grip_add(s, b);
    if (vflag_global) {
      // (x_node - x_lp) F_node, as bond ev_tally_xyz of the tie listed node first
      double v[6] = {-dx * b.fx, -dy * b.fy, 0.0, -dx * b.fy, 0.0, 0.0};
      v_tally(i, v);
    }
  }
  double mine[GRIP_SUM_DOUBLES] = {s.fx, s.fy, s.tz, s.energy}, all[GRIP_SUM_DOUBLES];
  MPI_Allreduce(mine, all, GRIP_SUM_DOUBLES, MPI_DOUBLE, MPI_SUM, world);
  total = GripSum{all[0], all[1], all[2], all[3]};
  const int ilp = atom->map(lp_tag);
  if (ilp >= 0 && ilp < atom->nlocal) grip_apply(total, hold != 0, f[ilp], torque[ilp][2]);
}

void FixBeamGrip::min_post_force(int vflag)
{
  post_force(vflag);
}

/* ----------------------------------------------------------------------
   scalar: the ties' energy; vector: reaction on the loading point (fx, fy, tz), ties
------------------------------------------------------------------------- */

double FixBeamGrip::compute_scalar()
{
  return total.energy;
}

double FixBeamGrip::compute_vector(int n)
{
  const double v[4] = {total.fx, total.fy, total.tz, (double) ntied};
  return v[n];
}

/* ---------------------------------------------------------------------- */

void FixBeamGrip::write_restart(FILE *fp)
{
  if (comm->me == 0) {
    const double list[1] = {(double) stored};
    const int size = sizeof(list);
    fwrite(&size, sizeof(int), 1, fp);
    fwrite(list, sizeof(double), 1, fp);
  }
}

void FixBeamGrip::restart(char *buf)
{
  stored = static_cast<int>(((double *) buf)[0]);
}

double FixBeamGrip::memory_usage()
{
  return (double) atom->nmax * NREF * sizeof(double) + (double) tied.capacity() * sizeof(int);
}

void FixBeamGrip::grow_arrays(int nmax)
{
  memory->grow(ref, nmax, NREF, "fix_beam_grip:ref");
}

void FixBeamGrip::copy_arrays(int i, int j, int /*delflag*/)
{
  memcpy(ref[j], ref[i], NREF * sizeof(double));
}

void FixBeamGrip::set_arrays(int i)
{
  for (int k = 0; k < NREF; k++) ref[i][k] = 0.0;
}

int FixBeamGrip::pack_exchange(int i, double *buf)
{
  for (int k = 0; k < NREF; k++) buf[k] = ref[i][k];
  return NREF;
}

int FixBeamGrip::unpack_exchange(int nlocal, double *buf)
{
  for (int k = 0; k < NREF; k++) ref[nlocal][k] = buf[k];
  return NREF;
}

int FixBeamGrip::pack_restart(int i, double *buf)
{
  // buf[0] = size, the convention all fixes use for atom->extra
  buf[0] = NREF + 1;
  for (int k = 0; k < NREF; k++) buf[k + 1] = ref[i][k];
  return NREF + 1;
}

void FixBeamGrip::unpack_restart(int nlocal, int nth)
{
  const double *v = restart_values(atom->extra[nlocal], nth);
  for (int k = 0; k < NREF; k++) ref[nlocal][k] = v[k];
}

int FixBeamGrip::size_restart(int /*nlocal*/)
{
  return NREF + 1;
}

int FixBeamGrip::maxsize_restart()
{
  return NREF + 1;
}
