/* ----------------------------------------------------------------------
   WETGRAN - wet granular materials for LAMMPS
   fix wetgran/timestep (doc/fix_wetgran_timestep.rst)

   dt = fraction x min over contacts of the critical step of Velocity Verlet for that contact
   (Wetgran::pair_critical_step, wetgran_timestep.h: normal, sliding-with-rolling and
   rotation modes, Hertz K_N at the contact's overlap, at least min_overlap d_ij); with no
   contact, the critical
   step of the lightest grains of each type pair at min_overlap. Reset on the steps that are
   multiples of N, and at the setup of the first run, of a run starting on such a step, or
   of a run whose dt is not the one the fix set last (a timestep command since, e.g. after
   read_restart), so that a run split into several runs, or continued from a restart file,
   takes the same steps as one run.
------------------------------------------------------------------------- */

#include "fix_wetgran_timestep.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "force.h"
#include "integrate.h"
#include "modify.h"
#include "output.h"
#include "pair.h"
#include "pair_wetgran.h"
#include "update.h"
#include "utils.h"
#include "wetgran_input.h"

#include <algorithm>
#include <cstring>
#include <limits>

using namespace LAMMPS_NS;
using namespace FixConst;
using namespace LAMMPS_NS::Wetgran;

static constexpr double DEFAULT_FRACTION = 0.25;       // dt / critical step
static constexpr double DEFAULT_MIN_OVERLAP = 1e-4;    // overlap/d_ij floor of K_N (Hertz)
static constexpr int NVALUES = 3;                      // dt, critical step, deepest overlap/d
// first word of the restart record since it holds dt_set (the records before began with
// last_reset >= -1)
static constexpr double RESTART_TAG = -2.0;
static constexpr int RESTART_VALUES = 5;    // tag, last_reset, critical, deepest, dt_set

/* ---------------------------------------------------------------------- */

FixWetgranTimestep::FixWetgranTimestep(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), fraction(DEFAULT_FRACTION), min_overlap(DEFAULT_MIN_OVERLAP), dt_max(0.0),
    critical(0.0), deepest(0.0), dt_set(0.0), last_reset(-1), pair(nullptr)
{
  if (narg < 4) utils::missing_cmd_args(FLERR, "fix wetgran/timestep", error);
  nevery = parse_integer("Fix wetgran/timestep", "N", arg[3], error);
  if (nevery <= 0) error->all(FLERR, "Fix wetgran/timestep: N must be > 0, got {}", nevery);
  int iarg = 4;
  while (iarg < narg) {
    const std::string key = arg[iarg];
    if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix wetgran/timestep " + key, error);
    if (key == "fraction") {
      fraction = parse_number("Fix wetgran/timestep", key, arg[iarg + 1], error);
      if (fraction <= 0.0 || fraction > 1.0)
        error->all(FLERR, "Fix wetgran/timestep: 'fraction' must be in (0, 1], got {}", fraction);
    } else if (key == "dtoverlap") {
      min_overlap = parse_number("Fix wetgran/timestep", key, arg[iarg + 1], error);
      if (min_overlap <= 0.0 || min_overlap >= 1.0)
        error->all(FLERR, "Fix wetgran/timestep: 'dtoverlap' must be in (0, 1), got {}",
                   min_overlap);
    } else if (key == "max") {
      dt_max = parse_number("Fix wetgran/timestep", key, arg[iarg + 1], error);
      if (dt_max <= 0.0)
        error->all(FLERR, "Fix wetgran/timestep: 'max' must be > 0, got {}", dt_max);
    } else {
      error->all(FLERR,
                 "Fix wetgran/timestep: unknown keyword '{}' (expected fraction, dtoverlap, max)",
                 key);
    }
    iarg += 2;
  }
  if (igroup != 0) error->all(FLERR, "Fix wetgran/timestep must be applied to group all");
  scalar_flag = 1;
  vector_flag = 1;
  size_vector = NVALUES;
  global_freq = 1;
  extscalar = 0;
  extvector = 0;
  restart_global = 1;
  time_depend = 1;
}

/* ---------------------------------------------------------------------- */

int FixWetgranTimestep::setmask()
{
  return END_OF_STEP;
}

/* ---------------------------------------------------------------------- */

void FixWetgranTimestep::init()
{
  pair = PairWetgran::find(force);
  if (!pair)
    error->all(FLERR,
               "Fix wetgran/timestep requires pair_style wetgran, alone or as the only wetgran "
               "sub-style of pair_style hybrid or hybrid/overlay");
  if (utils::strmatch(update->integrate_style, "^respa"))
    error->all(FLERR, "Fix wetgran/timestep does not support run_style respa");
  if (update->whichflag == 2)
    error->all(FLERR, "Fix wetgran/timestep cannot be used with minimize");
}

/* ---------------------------------------------------------------------- */

void FixWetgranTimestep::setup(int /*vflag*/)
{
  if (last_reset < 0 || update->ntimestep % nevery == 0 || update->dt != dt_set)
    reset_time_step();
}

/* ---------------------------------------------------------------------- */

void FixWetgranTimestep::end_of_step()
{
  reset_time_step();
}

/* ---------------------------------------------------------------------- */

void FixWetgranTimestep::reset_time_step()
{
  critical = pair->contact_critical_step(min_overlap, deepest);
  if (critical == std::numeric_limits<double>::max()) {
    int ci = 0, cj = 0;
    critical = pair->critical_time_step(ci, cj, min_overlap);
  }
  last_reset = update->ntimestep;
  if (critical == std::numeric_limits<double>::max()) return;    // no grains (yet)
  double dt = fraction * critical;
  if (dt_max > 0.0) dt = std::min(dt, dt_max);
  dt_set = dt;
  if (dt == update->dt) return;

  // what Input::timestep() and fix dt/reset do when dt changes
  update->update_time();
  update->dt = dt;
  update->dt_default = 0;
  force->pair->reset_dt();
  for (auto &ifix : modify->get_fix_list()) ifix->reset_dt();
  output->reset_dt();
}

/* ---------------------------------------------------------------------- */

double FixWetgranTimestep::compute_scalar()
{
  return update->dt;
}

/* ---------------------------------------------------------------------- */

double FixWetgranTimestep::compute_vector(int n)
{
  if (n == 0) return update->dt;
  if (n == 1) return critical;
  return deepest;
}

/* ---------------------------------------------------------------------- */

void FixWetgranTimestep::write_restart(FILE *fp)
{
  if (comm->me == 0) {
    double list[RESTART_VALUES] = {RESTART_TAG, static_cast<double>(last_reset), critical, deepest,
                                   dt_set};
    int size = RESTART_VALUES * sizeof(double);
    fwrite(&size, sizeof(int), 1, fp);
    fwrite(list, sizeof(double), RESTART_VALUES, fp);
  }
}

/* ---------------------------------------------------------------------- */

void FixWetgranTimestep::restart(char *buf)
{
  auto *list = (double *) buf;
  if (list[0] == RESTART_TAG) {
    last_reset = static_cast<bigint>(list[1]);
    critical = list[2];
    deepest = list[3];
    dt_set = list[4];
  } else {
    // the record of earlier versions (last_reset, critical, deepest), written when dt was the
    // one the fix set last
    last_reset = static_cast<bigint>(list[0]);
    critical = list[1];
    deepest = list[2];
    dt_set = update->dt;
  }
}
