/* ----------------------------------------------------------------------
   WOODBEAM package: bond_style timoshenko (see doc/bond_timoshenko.rst)
------------------------------------------------------------------------- */

#include "bond_timoshenko.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix_bond_history.h"
#include "force.h"
#include "memory.h"
#include "modify.h"
#include "neighbor.h"
#include "isa_select.h"
#include "special_release.h"
#include "woodbeam_compat.h"

#include "beam_output.h"
#include "beam_reference_image.h"

#include <cmath>
#include <cstdlib>
#include <cstring>

using namespace LAMMPS_NS;
using namespace WoodBeam;

static const char *const HISTORY_ID = "WOODBEAM_TIMOSHENKO_HISTORY";

/* ---------------------------------------------------------------------- */

BondTimoshenko::BondTimoshenko(LAMMPS *_lmp) :
    Bond(_lmp), E(nullptr), G(nullptr), w(nullptr), depth(nullptr),
    fix_bond_history(nullptr), id_fix_history(nullptr), id_fix_dummy(nullptr), r0_max(0.0),
    batch_stamp(-1), check_pending(0), check_max(0.0)
{
  partial_flag = 1;    // broken beams (type <= 0) are left out of the bond list
  writedata = 1;
  single_extra = NBEAM_OUTPUT;
  svector = new double[single_extra];
  comm_reverse = 2;    // Gershgorin rows of ghost atoms in omega_max_sq()
  comm_forward = 2;    // unwrapped coordinates of ghost atoms in store_data()
  // reserve the history fix's place at the front of the fix list, as BPM does,
  // so that it packs bond data before other fixes migrate atoms
  id_fix_dummy = utils::strdup("WOODBEAM_TIMOSHENKO_DUMMY");
  modify->add_fix(fmt::format("{} all DUMMY ", id_fix_dummy));
}

BondTimoshenko::~BondTimoshenko()
{
  delete[] svector;
  if (id_fix_dummy && modify->get_fix_by_id(id_fix_dummy)) modify->delete_fix(id_fix_dummy);
  if (id_fix_history && modify->get_fix_by_id(id_fix_history)) modify->delete_fix(id_fix_history);
  delete[] id_fix_dummy;
  delete[] id_fix_history;
  if (allocated) {
    memory->destroy(setflag);
    memory->destroy(E);
    memory->destroy(G);
    memory->destroy(w);
    memory->destroy(depth);
  }
}

/* ---------------------------------------------------------------------- */

void BondTimoshenko::allocate()
{
  allocated = 1;
  const int np1 = atom->nbondtypes + 1;
  memory->create(E, np1, "bond:E");
  memory->create(G, np1, "bond:G");
  memory->create(w, np1, "bond:w");
  memory->create(depth, np1, "bond:depth");
  memory->create(setflag, np1, "bond:setflag");
  for (int i = 1; i < np1; i++) setflag[i] = 0;
  section.assign(np1, BeamSection{0.0, 0.0, 0.0});
}

void BondTimoshenko::set_section(int type)
{
  section[type] = beam_section(E[type], G[type], w[type], depth[type]);
}

/* ---------------------------------------------------------------------- */

void BondTimoshenko::check_atom_style()
{
  if (domain->dimension != 2)
    error->all(FLERR, "Bond style timoshenko requires a 2d simulation (dimension 2)");
  if (!atom->quat_flag || !atom->torque_flag || !atom->rmass_flag || !atom->radius_flag)
    error->all(FLERR,
               "Bond style timoshenko requires atom style bpm/sphere (per-atom quat, torque, "
               "rmass and radius)");
}

/* ----------------------------------------------------------------------
   bond_style timoshenko [reference image|minimum_image]
------------------------------------------------------------------------- */

void BondTimoshenko::settings(int narg, char **arg)
{
  ref_mode = REF_IMAGE;
  for (int iarg = 0; iarg < narg; iarg += 2) {
    if (strcmp(arg[iarg], "reference") != 0)
      error->all(FLERR, "Illegal bond_style timoshenko command: unknown argument {}", arg[iarg]);
    if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "bond_style timoshenko reference", error);
    if (strcmp(arg[iarg + 1], "image") == 0)
      ref_mode = REF_IMAGE;
    else if (strcmp(arg[iarg + 1], "minimum_image") == 0)
      ref_mode = REF_MINIMUM_IMAGE;
    else
      error->all(FLERR, "Bond style timoshenko: reference must be image or minimum_image, got {}",
                 arg[iarg + 1]);
  }
  check_atom_style();
  create_history();
}

// the history fix needs bonds to exist; with bond_style before read_data it is
// created in init_style()
void BondTimoshenko::create_history()
{
  if (!fix_bond_history && atom->bond_per_atom > 0) {
    id_fix_history = utils::strdup(HISTORY_ID);
    auto fix = modify->replace_fix(id_fix_dummy,
                                   fmt::format("{} all BOND_HISTORY 0 {}", id_fix_history, (int) NHISTORY), 1);
    fix_bond_history = dynamic_cast<FixBondHistory *>(fix);
    delete[] id_fix_dummy;
    id_fix_dummy = nullptr;
  }
}

/* ----------------------------------------------------------------------
   bond_coeff N E w depth [G]
------------------------------------------------------------------------- */

void BondTimoshenko::coeff(int narg, char **arg)
{
  if (narg != 4 && narg != 5)
    error->all(FLERR,
               "Incorrect number of args for bond_coeff timoshenko: expected 'N E w depth [G]', "
               "got {} values",
               narg);
  if (!allocated) allocate();

  int ilo, ihi;
  utils::bounds(FLERR, arg[0], 1, atom->nbondtypes, ilo, ihi, error);
  const double E_one = utils::numeric(FLERR, arg[1], false, lmp);
  const double w_one = utils::numeric(FLERR, arg[2], false, lmp);
  const double d_one = utils::numeric(FLERR, arg[3], false, lmp);
  const double G_one = (narg == 5) ? utils::numeric(FLERR, arg[4], false, lmp) : 0.5 * E_one;
  if (!(E_one > 0.0))
    error->all(FLERR, "Bond style timoshenko: Young's modulus E must be > 0 (bond type {}, got {})",
               arg[0], E_one);
  if (!(w_one > 0.0))
    error->all(FLERR, "Bond style timoshenko: wall thickness w must be > 0 (bond type {}, got {})",
               arg[0], w_one);
  if (!(d_one > 0.0))
    error->all(FLERR, "Bond style timoshenko: depth must be > 0 (bond type {}, got {})", arg[0],
               d_one);
  if (!(G_one > 0.0))
    error->all(FLERR, "Bond style timoshenko: shear modulus G must be > 0 (bond type {}, got {})",
               arg[0], G_one);

  for (int i = ilo; i <= ihi; i++) {
    E[i] = E_one;
    G[i] = G_one;
    w[i] = w_one;
    depth[i] = d_one;
    set_section(i);
    setflag[i] = 1;
  }
}

/* ---------------------------------------------------------------------- */

void BondTimoshenko::init_style()
{
  check_atom_style();
  if (comm->ghost_velocity == 0)
    error->all(FLERR,
               "Bond style timoshenko needs the rotation of ghost atoms: use 'comm_modify vel yes'");
  if (!fix_bond_history) create_history();
  if (!fix_bond_history) error->all(FLERR, "Bond style timoshenko: the system has no bonds");
  fix_bond_history->setflag = setflag;
  batch_stamp = -1;    // coefficients may have changed; Neighbor::init() resets ncalls
  woodbeam_special_lists(lmp, "Bond style timoshenko");
  select_isa();
}

// the instruction-set level of the beam loop (isa_select.h), logged once
void BondTimoshenko::select_isa()
{
  woodbeam_select_isa(lmp, "Bond style timoshenko", "beam loop", &isa_logged);
}

/* ----------------------------------------------------------------------
   reference geometry of every bond from the current (stress-free) state
------------------------------------------------------------------------- */

namespace {
// the beam of lowest atom IDs whose unwrapped vector the minimum image cannot take
struct ImageConflict {
  tagint a = MAXTAGINT, b = MAXTAGINT;
  double len = 0.0, min_len = 0.0;
  int dim = -1;
};
}    // namespace

void BondTimoshenko::store_data()
{
  double **x = atom->x;
  double **quat = atom->quat;
  tagint *tag = atom->tag;
  const bool check = ref_mode == REF_IMAGE && (domain->xperiodic || domain->yperiodic);
  if (check) unwrapped_coords();
  ImageConflict first;
  for (int i = 0; i < atom->nlocal; i++) {
    for (int m = 0; m < atom->num_bond[i]; m++) {
      if (atom->bond_type[i][m] <= 0) continue;
      int j = atom->map(atom->bond_atom[i][m]);
      if (j < 0)
        error->one(FLERR, "Bond style timoshenko: atom {} of a beam is missing (increase comm_modify cutoff)",
                   atom->bond_atom[i][m]);
      const int a = (tag[i] < tag[j]) ? i : j;
      const int b = (a == i) ? j : i;
      double dx = x[b][0] - x[a][0], dy = x[b][1] - x[a][1], dz = 0.0;
      WoodbeamCompat::minimum_image(domain, FLERR, dx, dy, dz);
      if (check && (tag[a] < first.a || (tag[a] == first.a && tag[b] < first.b))) {
        double len;
        const int d = image_conflict(a, b, len);
        if (d >= 0) first = ImageConflict{tag[a], tag[b], len, std::hypot(dx, dy), d};
      }
      double ca, sa, cb, sb;
      quat_to_cs(quat[a], ca, sa);
      quat_to_cs(quat[b], cb, sb);
      if (dx * dx + dy * dy == 0.0)
        error->one(FLERR, "Bond style timoshenko: zero-length beam between atoms {} and {}", tag[a],
                   tag[b]);
      const BeamReference r = beam_reference(dx, dy, ca, sa, cb, sb);
      const double h[NHISTORY] = {r.L, r.ric, r.ris, r.rjc, r.rjs};
      for (int k = 0; k < NHISTORY; k++) fix_bond_history->update_atom_value(i, m, k, h[k]);
    }
  }
  if (check) {
    std::vector<double>().swap(xu);
    report_image_conflict(first.a, first.b, first.len, first.min_len, first.dim);
  }
  fix_bond_history->post_neighbor();
}

// the data file's unwrapped coordinates (x + image flags x box) of all atoms: ghosts
// get their owner's (forward_comm without the periodic shift), so every rank of a beam
// sees the same vector whatever the decomposition
void BondTimoshenko::unwrapped_coords()
{
  const int nlocal = atom->nlocal;
  xu.assign(2 * (size_t) (nlocal + atom->nghost), 0.0);
  double **x = atom->x;
  imageint *image = atom->image;
  for (int i = 0; i < nlocal; i++) {
    double y[3];
    domain->unmap(x[i], image[i], y);
    xu[2 * i] = y[0];
    xu[2 * i + 1] = y[1];
  }
  comm->forward_comm(this);
}

// the dimension in which the unwrapped vector of beam a-b (local or ghost atoms) cannot be
// taken by the minimum image, or -1 (beam_reference_image.h); len: its length
int BondTimoshenko::image_conflict(int a, int b, double &len) const
{
  const double du[2] = {xu[2 * b] - xu[2 * a], xu[2 * b + 1] - xu[2 * a + 1]};
  const int periodic[2] = {domain->xperiodic, domain->yperiodic};
  double s[2] = {du[0], du[1]}, prd[2] = {domain->xprd, domain->yprd};
  if (domain->triclinic) {    // box fractions
    const double *hi = domain->h_inv;
    s[0] = hi[0] * du[0] + hi[5] * du[1];
    s[1] = hi[1] * du[1];
    prd[0] = prd[1] = 1.0;
  }
  len = std::hypot(du[0], du[1]);
  return reference_image_conflict(s, prd, periodic);
}

// stop on all ranks if a rank found a beam whose reference the minimum image cannot
// take; the message names the beam of the lowest atom IDs
void BondTimoshenko::report_image_conflict(tagint a, tagint b, double len, double min_len, int dim)
{
  tagint amin, bmin;
  MPI_Allreduce(&a, &amin, 1, MPI_LMP_TAGINT, MPI_MIN, world);
  if (amin == MAXTAGINT) return;
  const tagint bmine = (a == amin) ? b : MAXTAGINT;
  MPI_Allreduce(&bmine, &bmin, 1, MPI_LMP_TAGINT, MPI_MIN, world);
  const bool mine = (a == amin && b == bmin);
  // with newton_bond off two ranks may hold the beam: the larger value of either
  const double v[3] = {mine ? len : -1.0, mine ? min_len : -1.0, mine ? (double) dim : -1.0};
  double all[3];
  MPI_Allreduce(v, all, 3, MPI_DOUBLE, MPI_MAX, world);
  const int d = static_cast<int>(all[2]);
  error->all(FLERR,
             "Bond style timoshenko: beam between atoms {} and {} is {:.8g} long in the data file "
             "(coordinates and image flags), more than half the periodic box length {:.8g} in {}: "
             "its reference cannot be taken by the minimum image (it would be {:.8g} long); give "
             "the atoms image flags that make the beam short, or use 'bond_style timoshenko "
             "reference minimum_image' for a periodic network whose walls wrap around the box",
             amin, bmin, all[0], d == 0 ? domain->xprd : domain->yprd, d == 0 ? "x" : "y", all[1]);
}

BeamReference BondTimoshenko::decode_reference(const double *h)
{
  return BeamReference{h[H_L], h[H_RIC], h[H_RIS], h[H_RJC], h[H_RJS]};
}

BeamReference BondTimoshenko::reference(int n) const
{
  return decode_reference(fix_bond_history->bondstore[n]);
}

/* ---------------------------------------------------------------------- */

void BondTimoshenko::compute(int eflag, int vflag)
{
  if (!fix_bond_history->stored_flag) {
    fix_bond_history->stored_flag = true;
    store_data();
    batch_stamp = -1;
  }
  ev_init(eflag, vflag);
  // the batch holds the bondlist in LAMMPS' order (beam n of the batch = bondlist
  // entry n); it is rebuilt when LAMMPS rebuilds the bondlist (ncalls is reset by
  // Neighbor::init(), hence also the reset of the stamp in init_style())
  if (batch_stamp != neighbor->ncalls || batch.size() != neighbor->nbondlist) build_batch();

  double **f = atom->f;
  double **torque = atom->torque;
  const int nlocal = atom->nlocal;
  const int newton_bond = force->newton_bond;
  const int nb = batch.size();

  // a request of fix beam/break holds for this compute() only
  const BreakCheckRequest *chk = check_pending ? &check_request : nullptr;
  check_pending = 0;
  if (chk) {
    candidates.clear();
    check_max = 0.0;
  }
  double **x = atom->x;
  const double *xf = nb ? x[0] : nullptr, *qf = nb ? atom->quat[0] : nullptr;
  double *fl = nb ? f[0] : nullptr, *tq = nb ? torque[0] : nullptr;
  // chunks of CHUNK beams: their loads stay in L1 cache until added to the atoms
  for (int first = 0; first < nb; first += CHUNK) {
    const int last = MIN(nb, first + CHUNK), m = last - first;
    beam_batch_forces(batch, first, last, xf, qf, eflag_either != 0, chk, bout);
    const int *I = batch.i.data() + first, *J = batch.j.data() + first;
    const double *fx = bout.fx.data(), *fy = bout.fy.data();
    const double *ti = bout.ti.data(), *tj = bout.tj.data();
    if (newton_bond) {
      for (int n = 0; n < m; n++) {
        const int i = I[n], j = J[n];
        fl[3 * i] += fx[n];
        fl[3 * i + 1] += fy[n];
        tq[3 * i + 2] += ti[n];
        fl[3 * j] -= fx[n];
        fl[3 * j + 1] -= fy[n];
        tq[3 * j + 2] += tj[n];
      }
    } else {
      for (int n = 0; n < m; n++) {
        const int i = I[n], j = J[n];
        if (i < nlocal) {
          fl[3 * i] += fx[n];
          fl[3 * i + 1] += fy[n];
          tq[3 * i + 2] += ti[n];
        }
        if (j < nlocal) {
          fl[3 * j] -= fx[n];
          fl[3 * j + 1] -= fy[n];
          tq[3 * j + 2] += tj[n];
        }
      }
    }
    if (evflag) {
      const double *e = eflag_either ? bout.energy.data() : nullptr;
      for (int n = 0; n < m; n++) {
        const int i = I[n], j = J[n];
        ev_tally_xyz(i, j, nlocal, newton_bond, e ? e[n] : 0.0, fx[n], fy[n], 0.0,
                     x[i][0] - x[j][0], x[i][1] - x[j][1], 0.0);
      }
    }
    if (!bout.hits.empty()) collect_candidates();
    if (chk) check_max = MAX(check_max, bout.crit_max);
  }
}

/* ----------------------------------------------------------------------
   fix beam/break: check the criteria in the next compute() (beam_break_check.h)
------------------------------------------------------------------------- */

void BondTimoshenko::request_break_check(const BreakCheckRequest &req)
{
  check_request = req;
  check_pending = 1;
}

// the intact beams among the last chunk's hits: the loop's decision and state
void BondTimoshenko::collect_candidates()
{
  int **bondlist = neighbor->bondlist;
  for (const BreakCandidate &h : bout.hits)
    if (bondlist[h.bond][2] > 0) candidates.push_back(h);
}

/* ----------------------------------------------------------------------
   copy the bondlist into the batch: atoms in lower-tag-first order (the history
   is stored in that order, and both procs of a beam that straddles a sub-domain
   border with newton_bond off do identical arithmetic), reference geometry and
   stiffness; turned-off and broken beams get zero stiffness
------------------------------------------------------------------------- */

void BondTimoshenko::build_batch()
{
  int **bondlist = neighbor->bondlist;
  const int nbondlist = neighbor->nbondlist;
  double **bondstore = fix_bond_history->bondstore;
  tagint *tag = atom->tag;
  batch.clear();
  batch.reserve(nbondlist);    // push_back's doubling would hold up to 2x the memory
  for (int n = 0; n < nbondlist; n++) {
    int i1 = bondlist[n][0], i2 = bondlist[n][1];
    if (tag[i2] < tag[i1]) std::swap(i1, i2);
    const int type = bondlist[n][2];
    const double *hist = bondstore[n];
    if (type > 0 && hist[H_L] < 0.0)
      error->one(FLERR,
                 "Bond style timoshenko: beam {}-{} is marked broken in its history (a restart file "
                 "of an older WOODBEAM version): not supported, start again from the data file",
                 tag[i1], tag[i2]);
    if (type <= 0) {
      batch.add(i1, i2, BeamReference{1.0, 1.0, 0.0, 1.0, 0.0}, BeamStiffness{0.0, 0.0, 0.0, 0.0});
      continue;
    }
    if (hist[H_L] == 0.0)
      error->one(FLERR, "Bond style timoshenko: beam {}-{} has no reference state", tag[i1], tag[i2]);
    batch.add(i1, i2, reference(n), beam_stiffness(section[type], hist[H_L]));
  }
  batch_stamp = neighbor->ncalls;
}

/* ----------------------------------------------------------------------
   break bond n of the bondlist: remove the beam from the bond list of every
   local atom that holds it (as BondBPM::process_broken: the last slot moves
   into its place, with its history), so that restart and data files list the
   intact beams only; the bondlist entry is off (type 0) until the next
   reneighboring rebuilds the list from the atoms, its batch entry has no stiffness
------------------------------------------------------------------------- */

void BondTimoshenko::break_bond(int n)
{
  int **bondlist = neighbor->bondlist;
  const int i1 = bondlist[n][0], i2 = bondlist[n][1];
  bondlist[n][2] = 0;
  if (n < batch.size()) batch.zero_stiffness(n);
  const int ends[2][2] = {{i1, i2}, {i2, i1}};
  for (const auto &e : ends) {
    const int i = e[0], m = intact_slot(i, e[1]);
    if (m < 0) continue;
    const int last = atom->num_bond[i] - 1;
    atom->bond_type[i][m] = atom->bond_type[i][last];
    atom->bond_atom[i][m] = atom->bond_atom[i][last];
    fix_bond_history->shift_history(i, m, last);
    fix_bond_history->delete_history(i, last);
    atom->num_bond[i]--;
  }
}

/* ---------------------------------------------------------------------- */

int BondTimoshenko::intact_slot(int a, int b) const
{
  if (a < 0 || a >= atom->nlocal) return -1;
  for (int m = 0; m < atom->num_bond[a]; m++)
    if (atom->bond_atom[a][m] == atom->tag[b] && atom->bond_type[a][m] > 0) return m;
  return -1;
}

double BondTimoshenko::single(int type, double /*rsq*/, int i, int j, double &fforce)
{
  fforce = 0.0;
  for (int k = 0; k < single_extra; k++) svector[k] = 0.0;
  if (type <= 0) return 0.0;
  // the history is kept by the atom that holds the beam in its bond list
  int owner = i, m = intact_slot(i, j);
  if (m < 0) {
    owner = j;
    m = intact_slot(j, i);
  }
  if (m < 0) return 0.0;
  if (atom->tag[j] < atom->tag[i]) std::swap(i, j);
  double h[NHISTORY];
  for (int k = 0; k < NHISTORY; k++) h[k] = fix_bond_history->get_atom_value(owner, m, k);
  if (h[H_L] <= 0.0) return 0.0;    // reference not stored yet (before the first run)
  const BeamReference ref = decode_reference(h);
  double **x = atom->x;
  double dx = x[j][0] - x[i][0], dy = x[j][1] - x[i][1], dz = 0.0;
  WoodbeamCompat::minimum_image(domain, FLERR, dx, dy, dz);
  const BeamState b =
      beam_state_quat(beam_stiffness(section[type], ref.L), ref, dx, dy, atom->quat[i], atom->quat[j]);
  // compute bond/local 'force' is fforce*r = -N: negative in tension, the LAMMPS
  // convention of bond_style harmonic; N is the axial force with tension > 0
  fforce = -b.N / b.l;
  svector[OUT_STRAIN] = b.strain;
  svector[OUT_PHI_I] = b.phi_i;
  svector[OUT_PHI_J] = b.phi_j;
  svector[OUT_N] = b.N;
  svector[OUT_V] = b.V;
  svector[OUT_MI] = b.Mi;
  svector[OUT_MJ] = b.Mj;
  return b.energy;
}

/* ----------------------------------------------------------------------
   longest reference beam, for LAMMPS' check of the ghost cutoff
------------------------------------------------------------------------- */

double BondTimoshenko::equilibrium_distance(int /*i*/)
{
  if (r0_max == 0.0) {
    double rmax = 0.0;
    double **x = atom->x;
    for (int i = 0; i < atom->nlocal; i++)
      for (int m = 0; m < atom->num_bond[i]; m++) {
        if (atom->bond_type[i][m] <= 0) continue;
        int j = atom->map(atom->bond_atom[i][m]);
        double r;
        if (fix_bond_history && fix_bond_history->stored_flag) {
          r = fix_bond_history->get_atom_value(i, m, H_L);
        } else {
          if (j < 0) continue;
          double dx = x[i][0] - x[j][0], dy = x[i][1] - x[j][1], dz = 0.0;
          WoodbeamCompat::minimum_image(domain, FLERR, dx, dy, dz);
          r = sqrt(dx * dx + dy * dy);
        }
        rmax = MAX(rmax, r);
      }
    MPI_Allreduce(&rmax, &r0_max, 1, MPI_DOUBLE, MPI_MAX, world);
  }
  // Comm multiplies by 1.5; beams break at a few percent of strain
  return r0_max * 1.1 / 1.5;
}

/* ----------------------------------------------------------------------
   Gershgorin bound of omega_max^2 over all beams (for fix gear's dt check)
------------------------------------------------------------------------- */

double BondTimoshenko::omega_max_sq(double inertia_factor)
{
  const int nall = atom->nlocal + atom->nghost;
  // per atom: translational and rotational Gershgorin row sums
  gersh_rows.assign(2 * (size_t) nall, 0.0);
  std::vector<double> &rows = gersh_rows;
  double *rmass = atom->rmass, *radius = atom->radius;
  int **bondlist = neighbor->bondlist;
  const int nbondlist = neighbor->nbondlist;
  double **bondstore = fix_bond_history->bondstore;
  double **x = atom->x;
  const bool stored = fix_bond_history->stored_flag;
  for (int n = 0; n < nbondlist; n++) {
    const int type = bondlist[n][2];
    if (type <= 0) continue;
    const int i = bondlist[n][0], j = bondlist[n][1];
    double L = stored ? bondstore[n][H_L] : 0.0;
    if (L <= 0.0) L = sqrt(pow(x[i][0] - x[j][0], 2) + pow(x[i][1] - x[j][1], 2));
    const BeamStiffness k = beam_stiffness(section[type], L);
    const double Ii = inertia_factor * rmass[i] * radius[i] * radius[i];
    const double Ij = inertia_factor * rmass[j] * radius[j] * radius[j];
    double r[6];
    beam_gershgorin_rows(k, L, rmass[i], Ii, rmass[j], Ij, r);
    // a node's x and y rows mix the beam's axial and transverse rows
    rows[2 * i] += r[0] + r[1];
    rows[2 * i + 1] += r[2];
    rows[2 * j] += r[3] + r[4];
    rows[2 * j + 1] += r[5];
  }
  // with newton_bond on a beam is listed once, and one of its ends may be a ghost
  // (owned by another rank, or a periodic image in serial): add the ghost rows to
  // their owners. With newton_bond off every beam of a local atom is in the local list.
  if (force->newton_bond) comm->reverse_comm(this);
  double wmax = 0.0;
  for (int i = 0; i < atom->nlocal; i++) wmax = MAX(wmax, MAX(rows[2 * i], rows[2 * i + 1]));
  double all;
  MPI_Allreduce(&wmax, &all, 1, MPI_DOUBLE, MPI_MAX, world);
  std::vector<double>().swap(gersh_rows);    // only needed at setup: 16 bytes per atom
  return all;
}

int BondTimoshenko::pack_reverse_comm(int n, int first, double *buf)
{
  int m = 0;
  for (int i = first; i < first + n; i++) {
    buf[m++] = gersh_rows[2 * i];
    buf[m++] = gersh_rows[2 * i + 1];
  }
  return m;
}

void BondTimoshenko::unpack_reverse_comm(int n, int *list, double *buf)
{
  int m = 0;
  for (int k = 0; k < n; k++) {
    const int j = list[k];
    gersh_rows[2 * j] += buf[m++];
    gersh_rows[2 * j + 1] += buf[m++];
  }
}

// unwrapped coordinates: the owner's values, not shifted by the periodic image (pbc)
int BondTimoshenko::pack_forward_comm(int n, int *list, double *buf, int /*pbc_flag*/, int * /*pbc*/)
{
  int m = 0;
  for (int k = 0; k < n; k++) {
    const int j = list[k];
    buf[m++] = xu[2 * j];
    buf[m++] = xu[2 * j + 1];
  }
  return m;
}

void BondTimoshenko::unpack_forward_comm(int n, int first, double *buf)
{
  int m = 0;
  for (int i = first; i < first + n; i++) {
    xu[2 * i] = buf[m++];
    xu[2 * i + 1] = buf[m++];
  }
}

/* ---------------------------------------------------------------------- */

void BondTimoshenko::write_restart(FILE *fp)
{
  fwrite(&E[1], sizeof(double), atom->nbondtypes, fp);
  fwrite(&G[1], sizeof(double), atom->nbondtypes, fp);
  fwrite(&w[1], sizeof(double), atom->nbondtypes, fp);
  fwrite(&depth[1], sizeof(double), atom->nbondtypes, fp);
  write_restart_settings(fp);
}

void BondTimoshenko::read_restart(FILE *fp)
{
  allocate();
  const int nt = atom->nbondtypes;
  if (comm->me == 0) {
    utils::sfread(FLERR, &E[1], sizeof(double), nt, fp, nullptr, error);
    utils::sfread(FLERR, &G[1], sizeof(double), nt, fp, nullptr, error);
    utils::sfread(FLERR, &w[1], sizeof(double), nt, fp, nullptr, error);
    utils::sfread(FLERR, &depth[1], sizeof(double), nt, fp, nullptr, error);
  }
  MPI_Bcast(&E[1], nt, MPI_DOUBLE, 0, world);
  MPI_Bcast(&G[1], nt, MPI_DOUBLE, 0, world);
  MPI_Bcast(&w[1], nt, MPI_DOUBLE, 0, world);
  MPI_Bcast(&depth[1], nt, MPI_DOUBLE, 0, world);
  for (int i = 1; i <= nt; i++) {
    set_section(i);
    setflag[i] = 1;
  }
  read_restart_settings(fp);
}

// the keyword reference, tagged so that a restart file without it (an older WOODBEAM
// version, which took every reference by the minimum image) is recognised
static constexpr int SETTINGS_TAG = 0x57420000;

void BondTimoshenko::write_restart_settings(FILE *fp)
{
  const int v = SETTINGS_TAG + ref_mode;
  fwrite(&v, sizeof(int), 1, fp);
}

void BondTimoshenko::read_restart_settings(FILE *fp)
{
  int v = 0;
  if (comm->me == 0) {
    utils::sfread(FLERR, &v, sizeof(int), 1, fp, nullptr, error);
    if (v != SETTINGS_TAG + REF_IMAGE && v != SETTINGS_TAG + REF_MINIMUM_IMAGE) {
      v = SETTINGS_TAG + REF_MINIMUM_IMAGE;    // the next section's: give it back
      if (fseek(fp, -(long) sizeof(int), SEEK_CUR) != 0)
        error->one(FLERR, "Bond style timoshenko: cannot read the restart file back");
      error->warning(FLERR,
                     "Bond style timoshenko: restart file of an older WOODBEAM version without the "
                     "'reference' setting: beams not stored yet take the minimum image, as then");
    }
  }
  MPI_Bcast(&v, 1, MPI_INT, 0, world);
  ref_mode = v - SETTINGS_TAG;
}

void BondTimoshenko::write_data(FILE *fp)
{
  for (int i = 1; i <= atom->nbondtypes; i++)
    fmt::print(fp, "{} {:.16g} {:.16g} {:.16g} {:.16g}\n", i, E[i], w[i], depth[i], G[i]);
}

/* ---------------------------------------------------------------------- */

void *BondTimoshenko::extract(const char *str, int &dim)
{
  dim = 1;
  if (strcmp(str, "E") == 0) return (void *) E;
  if (strcmp(str, "G") == 0) return (void *) G;
  if (strcmp(str, "w") == 0) return (void *) w;
  if (strcmp(str, "depth") == 0) return (void *) depth;
  return nullptr;
}

double BondTimoshenko::memory_usage()
{
  double bytes = Bond::memory_usage();
  bytes += (double) candidates.capacity() * sizeof(BreakCandidate);
  bytes += (double) batch.i.capacity() * (2 * sizeof(int) + 8 * sizeof(double));
  bytes += (double) bout.fx.capacity() * 5 * sizeof(double) + bout.energy.capacity() * sizeof(double);
  return bytes;
}
