/* ----------------------------------------------------------------------
   WOODBEAM package: fix beam/frames (see fix_beam_frames.h, doc/fix_beam_frames.rst)

   fix ID group beam/frames N budget B load v_name span broken v_name span
------------------------------------------------------------------------- */

#include "fix_beam_frames.h"

#include "comm.h"
#include "error.h"
#include "input.h"
#include "modify.h"
#include "output.h"
#include "update.h"
#include "variable.h"

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using namespace FixConst;

// share of the budget the deck's expected loading and broken walls take (the rest is the
// margin of a run that breaks more than expected; the doubling is the guarantee)
static constexpr double LOAD_SHARE = 0.15, BROKEN_SHARE = 0.6;
static constexpr int NRESTART = 8;

FixBeamFrames::FixBeamFrames(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), load_var(-1), broken_var(-1), load_span(0.0), broken_span(0.0), dd(0.0),
    dn(0.0), started(0), frame_step(-1), first_step(-1)
{
  const char *usage = "fix ID group beam/frames N budget B load v_name span broken v_name span";
  if (narg != 12 || strcmp(arg[4], "budget") != 0 || strcmp(arg[6], "load") != 0 ||
      strcmp(arg[9], "broken") != 0)
    error->all(FLERR, "Illegal fix beam/frames command: expected '{}'", usage);
  nevery = utils::inumeric(FLERR, arg[3], false, lmp);
  if (nevery < 1) error->all(FLERR, "Fix beam/frames: N must be >= 1, got {}", arg[3]);
  state.budget = utils::inumeric(FLERR, arg[5], false, lmp);
  if (state.budget < 2)
    error->all(FLERR, "Fix beam/frames: the budget must be >= 2 (first and final frame), got {}",
               arg[5]);
  auto varname = [&](const char *a, const char *what) {
    if (strncmp(a, "v_", 2) != 0 || !a[2])
      error->all(FLERR, "Fix beam/frames: {} must be an equal-style variable v_name, got {}", what, a);
    return std::string(a + 2);
  };
  load_name = varname(arg[7], "load");
  broken_name = varname(arg[10], "broken");
  load_span = utils::numeric(FLERR, arg[8], false, lmp);
  broken_span = utils::numeric(FLERR, arg[11], false, lmp);
  if (!(load_span > 0.0) || !(broken_span > 0.0))
    error->all(FLERR, "Fix beam/frames: the spans must be > 0, got load {} broken {}", arg[8], arg[11]);
  dd = load_span / (LOAD_SHARE * state.budget);
  dn = broken_span / (BROKEN_SHARE * state.budget);

  scalar_flag = 1;
  vector_flag = 1;
  size_vector = 4;
  global_freq = nevery;
  extscalar = extvector = 0;
  restart_global = 1;
}

int FixBeamFrames::setmask()
{
  return END_OF_STEP;
}

void FixBeamFrames::init()
{
  auto find = [&](const std::string &name) {
    const int v = input->variable->find(name.c_str());
    if (v < 0) error->all(FLERR, "Fix beam/frames: variable {} does not exist", name);
    if (!input->variable->equalstyle(v))
      error->all(FLERR, "Fix beam/frames: variable {} is not equal-style", name);
    return v;
  };
  load_var = find(load_name);
  broken_var = find(broken_name);
}

double FixBeamFrames::progress()
{
  modify->clearstep_compute();
  const double q = input->variable->compute_equal(load_var) / dd +
      input->variable->compute_equal(broken_var) / dn;
  modify->addstep_compute((update->ntimestep / nevery) * nevery + nevery);
  return q;
}

// the first setup is the first frame; later runs go on with the rule's state
void FixBeamFrames::setup(int)
{
  if (started) return;
  if (update->ntimestep % nevery)
    error->all(FLERR, "Fix beam/frames: the first run starts at step {}, not a multiple of N = {}",
               update->ntimestep, nevery);
  WoodBeam::frames_start(state, progress());
  started = 1;
  first_step = frame_step = update->ntimestep;
  if (comm->me == 0)
    utils::logmesg(lmp,
                   "WOODBEAM: frames: at most {} per family (first and final state included), one "
                   "per {:.15g} of v_{} or {:.15g} of v_{}, decided every {} steps\n",
                   (int) state.budget, dd, load_name, dn, broken_name, nevery);
}

void FixBeamFrames::end_of_step()
{
  if (update->ntimestep == first_step) return;
  if (WoodBeam::frames_decide(state, progress())) frame_step = update->ntimestep;
}

double FixBeamFrames::compute_scalar()
{
  return frame_step == update->ntimestep ? 1.0 : 0.0;
}

// 1: frames written in the runs (first included), 2: spacing multiplier, 3: progress,
// 4: 1 if this LAMMPS has the package's dump styles (not when WOODBEAM is its plugin:
// neither LAMMPS version loads dump styles from one; is_available() cannot say so, it
// stops with an error for a style that is absent)
double FixBeamFrames::compute_vector(int i)
{
  if (i == 0) return state.used;
  if (i == 1) return state.m;
  if (i == 3) return output->dump_map->count("custom/fast") && output->dump_map->count("beam") ? 1.0 : 0.0;
  return state.p_last;
}

void FixBeamFrames::write_restart(FILE *fp)
{
  if (comm->me == 0) {
    const double list[NRESTART] = {state.p0, state.q0,   state.m,           state.p_last,
                                   state.used, (double) started, (double) frame_step,
                                   (double) first_step};
    const int size = sizeof(list);
    fwrite(&size, sizeof(int), 1, fp);
    fwrite(list, sizeof(double), NRESTART, fp);
  }
}

void FixBeamFrames::restart(char *buf)
{
  const double *list = (const double *) buf;
  state.p0 = list[0];
  state.q0 = list[1];
  state.m = list[2];
  state.p_last = list[3];
  state.used = list[4];
  started = (int) list[5];
  frame_step = (bigint) list[6];
  first_step = (bigint) list[7];
}
