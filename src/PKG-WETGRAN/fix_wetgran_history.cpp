/* ----------------------------------------------------------------------
   WETGRAN - wet granular materials for LAMMPS
------------------------------------------------------------------------- */

#include "fix_wetgran_history.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "my_page.h"

#include <algorithm>
#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;

// relative difference of two velocity fingerprints below which they are the same velocities
// (summation order changes when atoms are sorted or migrate)
static constexpr double FINGERPRINT_TOLERANCE = 1e-9;
// period of the per-atom weights of the fingerprint
static constexpr int WEIGHT_PERIOD = 7919;

FixWetgranHistory::FixWetgranHistory(LAMMPS *lmp, int narg, char **arg) :
    FixNeighHistory(lmp, narg, arg), partners_current(true), neighbor_values_stale(false),
    rates_recorded(true),
    have_fingerprint(false), last{}
{
}

/* ---------------------------------------------------------------------- */

void FixWetgranHistory::pre_exchange()
{
  FixNeighHistory::pre_exchange();
  partners_current = true;
}

/* ---------------------------------------------------------------------- */

void FixWetgranHistory::post_neighbor()
{
  FixNeighHistory::post_neighbor();
  neighbor_values_stale = false;
}

/* ---------------------------------------------------------------------- */

const double *FixWetgranHistory::partner_values(int i, tagint partner_tag) const
{
  for (int k = 0; k < npartner[i]; k++)
    if (partner[i][k] == partner_tag) return &valuepartner[i][dnum * k];
  return nullptr;
}

/* ---------------------------------------------------------------------- */

void FixWetgranHistory::post_run()
{
  FixNeighHistory::post_run();
  partners_current = true;
  if (!rates_recorded) {
    last = fingerprint();
    have_fingerprint = rates_recorded = true;
  }
}

/* ---------------------------------------------------------------------- */

void FixWetgranHistory::write_restart(FILE *fp)
{
  if (!partners_current) pre_exchange();
  // mid-run the velocities are those of the last step; between runs they may have been set
  // anew since, and the file keeps the fingerprint of those the stored dh/dt came from
  const double known = (have_fingerprint || !rates_recorded) ? 1.0 : 0.0;
  const Fingerprint now = rates_recorded ? last : fingerprint();
  if (comm->me == 0) {
    int size = sizeof(double) + sizeof(Fingerprint);
    fwrite(&size, sizeof(int), 1, fp);
    fwrite(&known, sizeof(double), 1, fp);
    fwrite(now.data(), sizeof(double), now.size(), fp);
  }
}

/* ---------------------------------------------------------------------- */

void FixWetgranHistory::restart(char *buf)
{
  double known = 0.0;
  memcpy(&known, buf, sizeof(double));
  memcpy(last.data(), buf + sizeof(double), sizeof(Fingerprint));
  have_fingerprint = known != 0.0;
}

/* ----------------------------------------------------------------------
   sums over the grains of w(ID) (v_x + 2 v_y + 3 v_z), of its magnitude, and
   the same for omega: a new draw of the velocities changes them, even one of
   the same kinetic energy
------------------------------------------------------------------------- */

FixWetgranHistory::Fingerprint FixWetgranHistory::fingerprint() const
{
  Fingerprint local{}, total{};
  const double *const *v = atom->v;
  const double *const *omega = atom->omega;
  for (int i = 0; i < atom->nlocal; i++) {
    const double w = 1.0 + static_cast<double>(atom->tag[i] % WEIGHT_PERIOD) / WEIGHT_PERIOD;
    for (int k = 0; k < 3; k++) {
      local[0] += w * (k + 1) * v[i][k];
      local[1] += w * (k + 1) * std::fabs(v[i][k]);
      if (omega) {
        local[2] += w * (k + 1) * omega[i][k];
        local[3] += w * (k + 1) * std::fabs(omega[i][k]);
      }
    }
  }
  MPI_Allreduce(local.data(), total.data(), static_cast<int>(local.size()), MPI_DOUBLE, MPI_SUM,
                world);
  return total;
}

/* ---------------------------------------------------------------------- */

bool FixWetgranHistory::velocities_unchanged() const
{
  const Fingerprint now = fingerprint();
  if (!have_fingerprint) return true;
  for (int k = 0; k < 4; k += 2)
    if (std::fabs(now[k] - last[k]) > FINGERPRINT_TOLERANCE * (now[k + 1] + last[k + 1]) ||
        std::fabs(now[k + 1] - last[k + 1]) > FINGERPRINT_TOLERANCE * (now[k + 1] + last[k + 1]))
      return false;
  return true;
}

/* ---------------------------------------------------------------------- */

void FixWetgranHistory::relayout(int values, const std::vector<int> &source)
{
  if (!partners_current) pre_exchange();

  // copy the partner data of the owned atoms out in the new layout
  const int nlocal = atom->nlocal;
  std::vector<int> count(nlocal);
  std::vector<tagint> tags;
  std::vector<double> data;
  for (int i = 0; i < nlocal; i++) {
    count[i] = npartner[i];
    for (int k = 0; k < npartner[i]; k++) {
      tags.push_back(partner[i][k]);
      for (int m = 0; m < values; m++)
        data.push_back(source[m] < 0 ? 0.0 : valuepartner[i][dnum * k + source[m]]);
    }
  }

  dnum = values;
  dnumbytes = dnum * sizeof(double);
  delete[] zeroes;
  zeroes = new double[dnum];
  std::fill(zeroes, zeroes + dnum, 0.0);
  delete[] ipage_atom;
  ipage_atom = nullptr;    // makes allocate_pages() size the pages for the new layout
  allocate_pages();        // frees the pages firstflag and firstvalue point into
  neighbor_values_stale = true;

  maxpartner = 0;
  size_t t = 0;
  for (int i = 0; i < nlocal; i++) {
    npartner[i] = count[i];
    maxpartner = std::max(maxpartner, count[i]);
    partner[i] = ipage_atom->get(count[i]);
    valuepartner[i] = dpage_atom->get(dnum * count[i]);
    if (!partner[i] || !valuepartner[i])
      error->one(FLERR, "Neighbor history overflow, boost neigh_modify one");
    for (int k = 0; k < count[i]; k++, t++) {
      partner[i][k] = tags[t];
      std::copy_n(&data[t * dnum], dnum, &valuepartner[i][dnum * k]);
    }
  }
}
