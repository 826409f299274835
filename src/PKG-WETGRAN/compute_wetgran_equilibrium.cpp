/* ----------------------------------------------------------------------
   WETGRAN - wet granular materials for LAMMPS
   compute wetgran/equilibrium (MODEL.md 4): with F_1 = max(F_0, P d^2),
     1. max net force on a grain        < tol_force F_1
     2. max net moment on a grain       < tol_moment F_1 d
     3. |sigma_aa - Sigma_a| per axis   < tol_stress F_1 / d^2
     4. kinetic energy per grain        < tol_kinetic F_1 d (translational; 'energy total'
      adds rotation, I = m d^2/10)
   and, with 'inertial t_I' (off by default), on the stress-controlled axes of the cell
     5. I = max_a |dL_a/dt| / L_a sqrt(m / (d P))   < t_I
      (the inertial number of the cell strain rate at the prescribed pressure P; catches a
      slow creep that criterion 3 lets pass at P* < 1, where its tolerance is t_s F_0/d^2)
   Each ratio value/limit is reported; the criterion holds when it is < 1.
------------------------------------------------------------------------- */

#include "compute_wetgran_equilibrium.h"

#include "atom.h"
#include "error.h"
#include "fix_wetgran_cell.h"
#include "force.h"
#include "modify.h"
#include "pair_wetgran.h"
#include "update.h"
#include "utils.h"
#include "wetgran_input.h"

#include <cmath>

using namespace LAMMPS_NS;
using namespace LAMMPS_NS::Wetgran;

ComputeWetgranEquilibrium::ComputeWetgranEquilibrium(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), tol_force(1e-4), tol_moment(1e-4), tol_stress(1e-4), tol_kinetic(1e-8),
    tol_inertial(0.0), diameter_user(0.0), f0_user(0.0), pressure_user(-1.0),
    rotational_energy(false), cell(nullptr), cell_strain_rate(nullptr), diameter(0.0), f0(0.0),
    mass(0.0)
{
  scalar_flag = vector_flag = 1;
  size_vector = NVALUES;
  extscalar = extvector = 0;
  for (double &v : values) v = 0.0;
  vector = values;

  int iarg = 3;
  while (iarg < narg) {
    const std::string key = arg[iarg];
    if (iarg + 2 > narg)
      utils::missing_cmd_args(FLERR, "compute wetgran/equilibrium " + key, error);
    const std::string word = arg[iarg + 1];
    if (key == "cell") {
      cell_id = word;
      iarg += 2;
      continue;
    }
    if (key == "energy") {
      if (word != "translational" && word != "total")
        error->all(FLERR,
                   "Compute wetgran/equilibrium: 'energy' expects translational or total, got '{}'",
                   word);
      rotational_energy = word == "total";
      iarg += 2;
      continue;
    }
    const double value = parse_number("Compute wetgran/equilibrium", key, word, error);
    if (key == "force" || key == "moment" || key == "stress" || key == "kinetic") {
      if (value <= 0.0)
        error->all(FLERR, "Compute wetgran/equilibrium: '{}' tolerance must be > 0, got {}", key,
                   value);
      (key == "force"        ? tol_force
           : key == "moment" ? tol_moment
           : key == "stress" ? tol_stress
                             : tol_kinetic) = value;
    } else if (key == "inertial") {
      if (value <= 0.0)
        error->all(FLERR, "Compute wetgran/equilibrium: 'inertial' tolerance must be > 0, got {}",
                   value);
      tol_inertial = value;
    } else if (key == "diameter") {
      if (value <= 0.0)
        error->all(FLERR, "Compute wetgran/equilibrium: 'diameter' must be > 0, got {}", value);
      diameter_user = value;
    } else if (key == "f0") {
      if (value < 0.0)
        error->all(FLERR, "Compute wetgran/equilibrium: 'f0' must be >= 0, got {}", value);
      f0_user = value;
    } else if (key == "pressure") {
      if (value < 0.0)
        error->all(FLERR, "Compute wetgran/equilibrium: 'pressure' must be >= 0, got {}", value);
      pressure_user = value;
    } else {
      error->all(FLERR,
                 "Compute wetgran/equilibrium: unknown keyword '{}' (expected cell, force, moment, "
                 "stress, kinetic, inertial, energy, diameter, f0, pressure)",
                 key);
    }
    iarg += 2;
  }
}

/* ---------------------------------------------------------------------- */

void ComputeWetgranEquilibrium::init()
{
  if (!atom->radius_flag || !atom->rmass_flag || !atom->omega_flag || !atom->torque_flag)
    error->all(FLERR, "Compute wetgran/equilibrium requires atom_style sphere");

  cell = nullptr;
  if (!cell_id.empty()) {
    cell = dynamic_cast<FixWetgranCell *>(modify->get_fix_by_id(cell_id));
    if (!cell)
      error->all(FLERR, "Compute wetgran/equilibrium: {} is not a fix wetgran/cell", cell_id);
  } else {
    auto cells = modify->get_fix_by_style("^wetgran/cell$");
    if (cells.size() > 1)
      error->all(FLERR,
                 "Compute wetgran/equilibrium: several fix wetgran/cell, choose with 'cell'");
    if (!cells.empty()) cell = dynamic_cast<FixWetgranCell *>(cells.front());
  }
  if (tol_inertial > 0.0 && !cell)
    error->all(FLERR,
               "Compute wetgran/equilibrium: 'inertial' needs a fix wetgran/cell (the strain "
               "rate of its stress-controlled axes), and there is none");
  cell_strain_rate = nullptr;
  if (cell) {
    int dim = 0;
    cell_strain_rate = static_cast<const double *>(cell->extract("strain_rate", dim));
    if (!cell_strain_rate || dim != 1)
      error->all(FLERR, "Compute wetgran/equilibrium: fix {} gives no strain rate", cell->id);
  }

  // mean grain diameter and mass of the group
  double local[3] = {0.0, 0.0, 0.0}, total[3];
  for (int i = 0; i < atom->nlocal; i++)
    if (atom->mask[i] & groupbit) {
      local[0] += 2.0 * atom->radius[i];
      local[1] += atom->rmass[i];
      local[2] += 1.0;
    }
  MPI_Allreduce(local, total, 3, MPI_DOUBLE, MPI_SUM, world);
  if (total[2] == 0.0 && (diameter_user == 0.0 || tol_inertial > 0.0))
    error->all(FLERR, "Compute wetgran/equilibrium: the group is empty");
  diameter = diameter_user > 0.0 ? diameter_user : total[0] / total[2];
  mass = total[2] > 0.0 ? total[1] / total[2] : 0.0;

  // F_0 = pi d Gamma cos(theta) of the first wet type pair of pair wetgran (alone or the one
  // wetgran sub-style of hybrid)
  f0 = f0_user;
  if (f0 == 0.0) {
    auto *pair = PairWetgran::find(force);
    if (pair) {
      for (int i = 1; i <= atom->ntypes && f0 == 0.0; i++)
        for (int j = i; j <= atom->ntypes && f0 == 0.0; j++) {
          const auto &b = pair->pair_params(i, j).bridge;
          if (b.wet) f0 = Wetgran::contact_capillary_force(b, diameter);
        }
    }
  }
}

/* ---------------------------------------------------------------------- */

void ComputeWetgranEquilibrium::evaluate()
{
  // the prescribed pressure: the largest controlled |Sigma_a| of the cell, unless given
  double p = pressure_user >= 0.0 ? pressure_user : 0.0;
  if (pressure_user < 0.0 && cell)
    for (int a = 0; a < 3; a++)
      if (cell->controlled(a)) p = std::max(p, std::fabs(cell->target_stress(a)));
  const double d = diameter;
  const double f1 = std::max(f0, p / force->nktv2p * d * d);

  double local[3] = {0.0, 0.0, 0.0};    // max |f|^2, max |torque|^2, sum of kinetic energy
  double count = 0.0;
  const double *const *f = atom->f;
  const double *const *t = atom->torque;
  const double *const *v = atom->v;
  const double *const *w = atom->omega;
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(atom->mask[i] & groupbit)) continue;
    local[0] = std::max(local[0], f[i][0] * f[i][0] + f[i][1] * f[i][1] + f[i][2] * f[i][2]);
    local[1] = std::max(local[1], t[i][0] * t[i][0] + t[i][1] * t[i][1] + t[i][2] * t[i][2]);
    const double m = atom->rmass[i], r = atom->radius[i];
    double twice_ke = m * (v[i][0] * v[i][0] + v[i][1] * v[i][1] + v[i][2] * v[i][2]);
    // spin of a rattler, free in its cage, is never damped: counted only with 'energy total'
    if (rotational_energy)
      twice_ke += 0.4 * m * r * r * (w[i][0] * w[i][0] + w[i][1] * w[i][1] + w[i][2] * w[i][2]);
    local[2] += 0.5 * force->mvv2e * twice_ke;
    count += 1.0;
  }
  double maxima[2], sums[2], partial[2] = {local[2], count};
  MPI_Allreduce(local, maxima, 2, MPI_DOUBLE, MPI_MAX, world);
  MPI_Allreduce(partial, sums, 2, MPI_DOUBLE, MPI_SUM, world);

  double residual = 0.0;
  if (cell)
    for (int a = 0; a < 3; a++)
      if (cell->controlled(a))
        residual = std::max(residual, std::fabs(cell->stress(a) - cell->target_stress(a)));

  if (f1 <= 0.0) {
    for (int k : {FORCE, MOMENT, STRESS, KINETIC}) values[k] = INFINITY;
  } else {
    values[FORCE] = std::sqrt(maxima[0]) / (tol_force * f1);
    values[MOMENT] = std::sqrt(maxima[1]) / (tol_moment * f1 * d);
    values[STRESS] = residual / force->nktv2p / (tol_stress * f1 / (d * d));
    values[KINETIC] = (sums[1] > 0.0 ? sums[0] / sums[1] : 0.0) / (tol_kinetic * f1 * d);
  }

  // criterion 5: the inertial number I = |eps_dot| sqrt(m / (d P)) of the fastest
  // stress-controlled axis (a fixed axis does not move); at P = 0 it is infinite unless the
  // cell is at rest
  double inertial = 0.0;
  if (cell) {
    double fastest = 0.0;
    for (int a = 0; a < 3; a++)
      if (cell->controlled(a)) fastest = std::max(fastest, std::fabs(cell_strain_rate[a]));
    if (fastest > 0.0) {
      const double stress = p / force->nktv2p;
      inertial = (stress > 0.0 && mass > 0.0 && d > 0.0)
          ? fastest * std::sqrt(mass / (d * stress * force->ftm2v))
          : INFINITY;
    }
  }
  values[INERTIAL_RATIO] = tol_inertial > 0.0 ? inertial / tol_inertial : 0.0;
  values[INERTIAL] = inertial;

  values[SATISFIED] = (values[FORCE] < 1.0 && values[MOMENT] < 1.0 && values[STRESS] < 1.0 &&
                       values[KINETIC] < 1.0 && values[INERTIAL_RATIO] < 1.0)
      ? 1.0
      : 0.0;
  values[F1] = f1;
}

/* ---------------------------------------------------------------------- */

double ComputeWetgranEquilibrium::compute_scalar()
{
  invoked_scalar = update->ntimestep;
  evaluate();
  scalar = values[SATISFIED];
  return scalar;
}

/* ---------------------------------------------------------------------- */

void ComputeWetgranEquilibrium::compute_vector()
{
  invoked_vector = update->ntimestep;
  evaluate();
}
