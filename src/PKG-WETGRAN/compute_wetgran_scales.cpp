/* ----------------------------------------------------------------------
   WETGRAN - wet granular materials for LAMMPS
   compute wetgran/scales (doc/compute_wetgran_scales.rst). With <d>, <d^2>,
   <m> the means over the grains of the group and a pair of grains of
   diameter <d> of types I J:
     1. F_0 = pi <d> Gamma cos(theta)                         (MODEL 2.3, 5)
     2. P_unit = F_0 / <d^2>, so that P* = P / P_unit         (MODEL 5)
     3. D_r, the rupture distance of that pair                 (MODEL 2.3)
     4. W = -int_0^D_r F_cap dh, its separation energy         (MODEL 2.3)
     5. V* = sqrt(F_0 D_r / <m>), the agitation unit           (MODEL 2.3, thesis Eq. 3.8)
     6. <d>, 7. <d^2>, 8. <m>
     9. the critical time step of the stiffest contact (pair_style wetgran)
    10. sqrt(W / <m>), the separation threshold: two grains
        that collide slower than this stick               (MODEL 2.3, thesis Eq. 3.10)
------------------------------------------------------------------------- */

#include "compute_wetgran_scales.h"

#include "atom.h"
#include "error.h"
#include "force.h"
#include "group.h"
#include "pair_wetgran.h"
#include "update.h"
#include "utils.h"
#include "wetgran_capillary.h"
#include "wetgran_input.h"

#include <cmath>

using namespace LAMMPS_NS;
using namespace LAMMPS_NS::Wetgran;

// Simpson intervals of the separation energy integral: F_cap is smooth on [0, D_r] for both
// laws, so the error is far below 1e-12 W
static constexpr int SIMPSON_INTERVALS = 4096;

/* ---------------------------------------------------------------------- */

ComputeWetgranScales::ComputeWetgranScales(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), itype(1), jtype(1), pair(nullptr)
{
  vector_flag = 1;
  size_vector = NVALUES;
  extvector = 0;
  for (double &v : values) v = 0.0;
  vector = values;

  int iarg = 3;
  while (iarg < narg) {
    const std::string key = arg[iarg];
    if (key == "types") {
      if (iarg + 3 > narg) utils::missing_cmd_args(FLERR, "compute wetgran/scales types", error);
      itype = parse_integer("Compute wetgran/scales", key, arg[iarg + 1], error);
      jtype = parse_integer("Compute wetgran/scales", key, arg[iarg + 2], error);
      if (itype < 1 || itype > atom->ntypes || jtype < 1 || jtype > atom->ntypes)
        error->all(FLERR, "Compute wetgran/scales: 'types' {} {} must be in [1, {}]", itype,
                   jtype, atom->ntypes);
      iarg += 3;
    } else {
      error->all(FLERR, "Compute wetgran/scales: unknown keyword '{}' (expected types)", key);
    }
  }
}

/* ---------------------------------------------------------------------- */

void ComputeWetgranScales::init()
{
  pair = PairWetgran::find(force);
  if (!pair) error->all(FLERR, "Compute wetgran/scales requires pair_style wetgran");
  if (!atom->radius_flag || !atom->rmass_flag)
    error->all(FLERR, "Compute wetgran/scales requires atom attributes radius and rmass");
}

/* ---------------------------------------------------------------------- */

void ComputeWetgranScales::compute_vector()
{
  invoked_vector = update->ntimestep;

  double local[4] = {0.0, 0.0, 0.0, 0.0}, sums[4];
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(atom->mask[i] & groupbit)) continue;
    const double d = 2.0 * atom->radius[i];
    local[0] += 1.0;
    local[1] += d;
    local[2] += d * d;
    local[3] += atom->rmass[i];
  }
  MPI_Allreduce(local, sums, 4, MPI_DOUBLE, MPI_SUM, world);
  if (sums[0] == 0.0)
    error->all(FLERR, "Compute wetgran/scales: group {} has no grains", group->names[igroup]);
  const double d = sums[1] / sums[0], d2 = sums[2] / sums[0], m = sums[3] / sums[0];

  const Bridge &b = pair->pair_params(itype, jtype).bridge;
  double f0 = 0.0, rupture = 0.0, energy = 0.0;
  if (b.wet) {
    const double r = 0.5 * d;
    f0 = contact_capillary_force(b, d);
    const double volume = meniscus_volume(b, r, r);
    rupture = rupture_distance(b, r, r, volume);
    // W = -int_0^D_r F_cap(h) dh, composite Simpson
    const double step = rupture / SIMPSON_INTERVALS;
    for (int k = 0; k <= SIMPSON_INTERVALS; k++) {
      const double weight = (k == 0 || k == SIMPSON_INTERVALS) ? 1.0 : (k % 2 ? 4.0 : 2.0);
      energy -= weight * capillary_force(pair->capillary(), b, r, r, d, volume, k * step);
    }
    energy *= step / 3.0;
  }
  int ci = 0, cj = 0;
  const double critical = pair->critical_time_step(ci, cj);

  values[F0] = f0;
  values[P_UNIT] = f0 / d2;
  values[D_R] = rupture;
  values[W] = energy;
  values[V_STAR] = std::sqrt(f0 * rupture / m);
  values[D_MEAN] = d;
  values[D2_MEAN] = d2;
  values[M_MEAN] = m;
  values[DT_CRITICAL] = critical;
  values[V_SEPARATION] = std::sqrt(energy / m);
}
