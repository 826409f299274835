/* ----------------------------------------------------------------------
   WETGRAN - wet granular materials for LAMMPS
   compute wetgran/contacts (MODEL.md section 7, doc/compute_wetgran_contacts.rst)
------------------------------------------------------------------------- */

#include "compute_wetgran_contacts.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "memory.h"
#include "neigh_list.h"
#include "neigh_request.h"
#include "neighbor.h"
#include "pair_wetgran.h"
#include "update.h"
#include "utils.h"
#include "wetgran_input.h"
#include "wetgran_pair_walk.h"

#include <algorithm>
#include <cmath>
#include <string>

using namespace LAMMPS_NS;
using namespace LAMMPS_NS::Wetgran;

static constexpr const char *STYLE = "wetgran/contacts";
static constexpr int PERATOM_COLS = 2;          // contacts, bridges
static constexpr int FORCE_COLS = 5;            // F_N/F_ref, compressive, tensile, zero, distant
static constexpr double REACH_SLACK = 1e-12;    // relative round-off allowed on the list reach
static constexpr double LIST_MARGIN = 1e-6;     // relative margin of an own list cutoff
static constexpr int PAIR_LIST = 0;             // neighbor list ids: the pair's list (copy)
static constexpr int GAP_LIST = 1;              // the list of z(h)

/* ----------------------------------------------------------------------
   compute ID group wetgran/contacts [tolerance F] [zh N h1 ... hN | pnc Nmax |
                                     forces nbins lo hi f0|mean|none]
------------------------------------------------------------------------- */

ComputeWetgranContacts::ComputeWetgranContacts(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), pair(nullptr), list(nullptr), gap_list(nullptr), tolerance(0.0),
    table(Table::NONE), pnc_max(0), nbins(0), force_lo(0.0), force_hi(0.0), scale(Scale::F0),
    mean_diameter(0.0), list_reach(0.0), history_warned(false), values(nullptr),
    table_array(nullptr), nmax(0), counts(nullptr)
{
  std::string table_key;
  auto number = [&](int iarg, const std::string &key) {
    if (iarg >= narg)
      utils::missing_cmd_args(FLERR, fmt::format("compute {} {}", STYLE, key), error);
    return parse_number(fmt::format("Compute {}", STYLE), key, arg[iarg], error);
  };
  auto integer = [&](int iarg, const std::string &key, int lo) {
    if (iarg >= narg)
      utils::missing_cmd_args(FLERR, fmt::format("compute {} {}", STYLE, key), error);
    const int v = parse_integer(fmt::format("Compute {}", STYLE), key, arg[iarg], error);
    if (v < lo)
      error->all(FLERR, "Compute {}: keyword '{}' must be >= {}, got {}", STYLE, key, lo, v);
    return v;
  };
  auto select_table = [&](const std::string &key, Table which) {
    if (table != Table::NONE)
      error->all(FLERR,
                 "Compute {}: keywords '{}' and '{}' both select the global array; use one "
                 "compute per array",
                 STYLE, table_key, key);
    table = which;
    table_key = key;
  };

  int iarg = 3;
  while (iarg < narg) {
    const std::string key = arg[iarg];
    if (key == "tolerance") {
      tolerance = number(iarg + 1, key);
      if (tolerance < 0.0)
        error->all(FLERR, "Compute {}: keyword 'tolerance' must be >= 0, got {}", STYLE, tolerance);
      iarg += 2;
    } else if (key == "zh") {
      select_table(key, Table::ZH);
      const int n = integer(iarg + 1, key, 1);
      for (int k = 0; k < n; k++) zh_values.push_back(number(iarg + 2 + k, key));
      iarg += 2 + n;
    } else if (key == "pnc") {
      select_table(key, Table::PNC);
      pnc_max = integer(iarg + 1, key, 1);
      iarg += 2;
    } else if (key == "forces") {
      select_table(key, Table::FORCES);
      nbins = integer(iarg + 1, key, 1);
      force_lo = number(iarg + 2, key);
      force_hi = number(iarg + 3, key);
      if (force_hi <= force_lo)
        error->all(FLERR, "Compute {}: keyword 'forces' needs lo < hi, got {} {}", STYLE, force_lo,
                   force_hi);
      if (iarg + 4 >= narg)
        utils::missing_cmd_args(FLERR, "compute wetgran/contacts forces", error);
      const std::string how = arg[iarg + 4];
      if (how == "f0")
        scale = Scale::F0;
      else if (how == "mean")
        scale = Scale::MEAN;
      else if (how == "none")
        scale = Scale::NONE;
      else
        error->all(FLERR, "Compute {}: keyword 'forces' scale must be f0, mean or none, got '{}'",
                   STYLE, how);
      iarg += 5;
    } else {
      error->all(FLERR, "Compute {}: unknown keyword '{}' (expected tolerance, zh, pnc or forces)",
                 STYLE, key);
    }
  }

  vector_flag = 1;
  size_vector = NVALUES;
  extvector = -1;
  extlist = new int[NVALUES];
  for (int k = 0; k < NVALUES; k++) extlist[k] = 0;
  for (int k : {N_CONTACTS, N_BRIDGES, N_DISTANT, LIQUID, N_GRAINS}) extlist[k] = 1;
  values = new double[NVALUES];
  for (int k = 0; k < NVALUES; k++) values[k] = 0.0;
  vector = values;

  peratom_flag = 1;
  size_peratom_cols = PERATOM_COLS;
  comm_reverse = PERATOM_COLS;

  if (table != Table::NONE) {
    array_flag = 1;
    extarray = 0;
    if (table == Table::ZH) {
      size_array_rows = static_cast<int>(zh_values.size());
      size_array_cols = 2;
    } else if (table == Table::PNC) {
      size_array_rows = pnc_max + 1;
      size_array_cols = 3;
    } else {
      size_array_rows = nbins;
      size_array_cols = FORCE_COLS;
    }
    memory->create(table_array, size_array_rows, size_array_cols, "wetgran/contacts:array");
    for (int r = 0; r < size_array_rows; r++)
      for (int c = 0; c < size_array_cols; c++) table_array[r][c] = 0.0;
    array = table_array;
  }
}

/* ---------------------------------------------------------------------- */

ComputeWetgranContacts::~ComputeWetgranContacts()
{
  delete[] extlist;
  delete[] values;
  memory->destroy(table_array);
  memory->destroy(counts);
}

/* ---------------------------------------------------------------------- */

void ComputeWetgranContacts::init()
{
  init_step = update->ntimestep;
  pair = analysis_pair(lmp, STYLE);
  if (domain->dimension != 3) error->all(FLERR, "Compute {} requires a 3d system", STYLE);

  // z(h) beyond the pair's reach needs a longer list: 2 R_max + h_max <d>

  double sum = 0.0, n = 0.0, rmax = 0.0;
  for (int i = 0; i < atom->nlocal; i++) {
    if (atom->mask[i] & groupbit) {
      sum += 2.0 * atom->radius[i];
      n += 1.0;
    }
    rmax = std::max(rmax, atom->radius[i]);
  }
  double local[2] = {sum, n}, global[2];
  MPI_Allreduce(local, global, 2, MPI_DOUBLE, MPI_SUM, world);
  MPI_Allreduce(MPI_IN_PLACE, &rmax, 1, MPI_DOUBLE, MPI_MAX, world);
  mean_diameter = global[1] > 0.0 ? global[0] / global[1] : 0.0;

  // (the pair's cutoffs are per type pair: a list of one cutoff for all pairs is simpler)
  list_reach = 0.0;    // 0: the pair's cutoffs
  if (table == Table::ZH) {
    const double hmax = *std::max_element(zh_values.begin(), zh_values.end());
    const double needed = 2.0 * rmax + hmax * mean_diameter;
    list_reach = std::max(pair->cutforce, needed) * (1.0 + LIST_MARGIN);
    // the ghost cutoff follows the whole pair style (all sub-styles under hybrid)
    const double ghost_cut = std::max(force->pair->cutforce + neighbor->skin, comm->cutghostuser);
    if (list_reach > ghost_cut)
      error->all(FLERR,
                 "Compute {}: keyword 'zh' up to h/d = {} needs pairs up to distance {}, beyond "
                 "the communication cutoff {}; extend it with comm_modify cutoff",
                 STYLE, hmax, list_reach, ghost_cut);
  }
  // interactions from a copy of the pair's list; the gaps of z(h) from a list of their own
  request_pair_list(lmp, this, pair, PAIR_LIST);
  if (table == Table::ZH) {
    auto *req = neighbor->add_request(this, NeighConst::REQ_OCCASIONAL);
    req->set_cutoff(list_reach);
    req->set_id(GAP_LIST);
  }
}

/* ---------------------------------------------------------------------- */

void ComputeWetgranContacts::init_list(int id, NeighList *ptr)
{
  if (id == PAIR_LIST)
    list = ptr;
  else
    gap_list = ptr;
}

/* ---------------------------------------------------------------------- */

void ComputeWetgranContacts::ensure_peratom()
{
  const int nall = atom->nlocal + atom->nghost;
  if (atom->nmax > nmax) {
    memory->destroy(counts);
    nmax = atom->nmax;
    memory->create(counts, nmax, PERATOM_COLS, "wetgran/contacts:counts");
  }
  for (int i = 0; i < nall; i++)
    for (int c = 0; c < PERATOM_COLS; c++) counts[i][c] = 0.0;
  array_atom = counts;
}

/* ----------------------------------------------------------------------
   one walk over the pairs: per-grain counts, global vector, the array
------------------------------------------------------------------------- */

void ComputeWetgranContacts::evaluate()
{
  const GroupGrains g = group_grains();
  const int nzh = table == Table::ZH ? static_cast<int>(zh_values.size()) : 0;
  if (nzh > 0) {
    const double hmax = *std::max_element(zh_values.begin(), zh_values.end());
    if (2.0 * g.rmax + hmax * mean_diameter > list_reach * (1.0 + REACH_SLACK))
      error->all(FLERR,
                 "Compute {} {}: z(h) at h/d = {} reaches beyond the neighbor list set up at the "
                 "start of the run (grains grew?); start a new run",
                 STYLE, id, hmax);
  }

  // ghosts must be current (the box may have changed, e.g. fix deform)

  check_lists_current(lmp, STYLE, id, init_step);
  comm->forward_comm();
  neighbor->build_one(list);
  if (nzh > 0) neighbor->build_one(gap_list);
  ensure_peratom();

  std::vector<ForceSample> samples;
  std::vector<double> total = pair_sums(samples);
  if (nzh > 0) {
    const std::vector<double> gaps = gap_counts();
    total.insert(total.end(), gaps.begin(), gaps.end());
  }
  MPI_Allreduce(MPI_IN_PLACE, total.data(), static_cast<int>(total.size()), MPI_DOUBLE, MPI_SUM,
                world);

  global_vector(total, g);
  const double per_grain = g.count > 0.0 ? 2.0 / g.count : 0.0;    // each pair for both grains
  if (table == Table::ZH)
    zh_table(total, per_grain);
  else if (table == Table::PNC)
    pnc_table(g.count);
  else if (table == Table::FORCES)
    force_table(samples, total[S_INTERACTING]);
}

/* ----------------------------------------------------------------------
   the grains of the group: number, volume, mean diameter (kept for z(h)),
   largest radius
------------------------------------------------------------------------- */

ComputeWetgranContacts::GroupGrains ComputeWetgranContacts::group_grains()
{
  const int *mask = atom->mask;
  const double *radius = atom->radius;
  double local[3] = {0.0, 0.0, 0.0}, sums[3];
  GroupGrains g;
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    const double r = radius[i];
    local[0] += 1.0;
    local[1] += 4.0 / 3.0 * PI * r * r * r;
    local[2] += 2.0 * r;
    g.rmax = std::max(g.rmax, r);
  }
  MPI_Allreduce(local, sums, 3, MPI_DOUBLE, MPI_SUM, world);
  MPI_Allreduce(MPI_IN_PLACE, &g.rmax, 1, MPI_DOUBLE, MPI_MAX, world);
  g.count = sums[0];
  g.volume = sums[1];
  mean_diameter = g.count > 0.0 ? sums[2] / g.count : 0.0;
  return g;
}

/* ----------------------------------------------------------------------
   the walk over the interacting pairs: the sums of this rank (each pair
   once over all ranks, indexed by Sum), the per-grain counts (summed into
   the owners of ghosts here), and the samples of the force table
------------------------------------------------------------------------- */

std::vector<double> ComputeWetgranContacts::pair_sums(std::vector<ForceSample> &samples)
{
  const int *type = atom->type;
  const double *radius = atom->radius;
  std::vector<double> sums(NSUMS, 0.0);
  bigint missing = 0;    // pairs whose history pair_forces() did not find

  walk_pairs(lmp, list, groupbit, [&](const PairSample &s) {
    const int i = s.i, j = s.j;
    const PairParams &p = pair->pair_params(type[i], type[j]);
    const double ri = radius[i], rj = radius[j];
    // z(D_r): contacts and pairs within their rupture distance
    if (!within_reach(p, ri, rj, s.gap)) return;
    if (s.once) sums[S_RUPTURE] += 1.0;

    PairForces f;
    if (!pair->pair_forces(i, j, f)) missing++;
    if (!f.interacting) return;
    const bool contact = in_contact(s.gap);

    counts[i][0] += contact ? 1.0 : 0.0;
    counts[i][1] += f.bridged ? 1.0 : 0.0;
    if (s.tally_j) {
      counts[j][0] += contact ? 1.0 : 0.0;
      counts[j][1] += f.bridged ? 1.0 : 0.0;
    }
    if (!s.once) return;

    int cls = DISTANT_PAIR;
    if (contact) {
      sums[S_CONTACTS] += 1.0;
      cls = f.fn > tolerance ? COMPRESSIVE_CONTACT
                             : (f.fn < -tolerance ? TENSILE_CONTACT : ZERO_FORCE_CONTACT);
      sums[cls == COMPRESSIVE_CONTACT ? S_PLUS : (cls == TENSILE_CONTACT ? S_MINUS : S_ZERO)] +=
          1.0;
    } else {
      sums[S_DISTANT] += 1.0;
    }
    if (f.bridged) {
      sums[S_BRIDGES] += 1.0;
      sums[S_LIQUID] += meniscus_volume(p.bridge, ri, rj);
    }
    sums[S_FN] += f.fn;
    sums[S_INTERACTING] += 1.0;
    if (table == Table::FORCES) {
      samples.push_back({f.fn, contact_capillary_force(p.bridge, pair_diameter(ri, rj)), cls});
    }
  });
  report_missing_history(lmp, STYLE, id, missing, history_warned);

  // the counts of ghost grains belong to their owners

  if (force->newton_pair) comm->reverse_comm(this);
  return sums;
}

/* ----------------------------------------------------------------------
   z(h) counts of this rank: pairs with a gap within each h of the table
   (each pair once over all ranks)
------------------------------------------------------------------------- */

std::vector<double> ComputeWetgranContacts::gap_counts()
{
  const int nzh = static_cast<int>(zh_values.size());
  std::vector<double> counted(nzh, 0.0);
  walk_pairs(lmp, gap_list, groupbit, [&](const PairSample &s) {
    if (!s.once) return;
    for (int k = 0; k < nzh; k++)
      if (s.gap <= zh_values[k] * mean_diameter) counted[k] += 1.0;
  });
  return counted;
}

/* ----------------------------------------------------------------------
   the global vector from the sums over all ranks
------------------------------------------------------------------------- */

void ComputeWetgranContacts::global_vector(const std::vector<double> &total, const GroupGrains &g)
{
  const double volume = domain->xprd * domain->yprd * domain->zprd;
  const double per_grain = g.count > 0.0 ? 2.0 / g.count : 0.0;    // each pair for both grains
  values[Z] = per_grain * (total[S_CONTACTS] + total[S_DISTANT]);
  values[Z_C] = per_grain * total[S_CONTACTS];
  values[Z_D] = per_grain * total[S_DISTANT];
  values[Z_PLUS] = per_grain * total[S_PLUS];
  values[Z_MINUS] = per_grain * total[S_MINUS];
  values[Z_ZERO] = per_grain * total[S_ZERO];
  values[N_CONTACTS] = total[S_CONTACTS];
  values[N_BRIDGES] = total[S_BRIDGES];
  values[N_DISTANT] = total[S_DISTANT];
  values[LIQUID] = total[S_LIQUID];
  const double pores = volume - g.volume;
  values[SATURATION] = pores > 0.0 ? total[S_LIQUID] / pores : 0.0;
  values[Z_RUPTURE] = per_grain * total[S_RUPTURE];
  const double near = values[Z_RUPTURE] - values[Z_C];
  values[BRIDGED_FRACTION] = near > 0.0 ? values[Z_D] / near : 0.0;
  values[MEAN_FN] = total[S_INTERACTING] > 0.0 ? total[S_FN] / total[S_INTERACTING] : 0.0;
  values[N_GRAINS] = g.count;
  values[SOLID_FRACTION] = volume > 0.0 ? g.volume / volume : 0.0;
}

/* ----------------------------------------------------------------------
   the z(h) table: h/d, pairs within h per grain (the counts follow the
   sums of the walk in `total`)
------------------------------------------------------------------------- */

void ComputeWetgranContacts::zh_table(const std::vector<double> &total, double per_grain)
{
  for (size_t k = 0; k < zh_values.size(); k++) {
    table_array[k][0] = zh_values[k];
    table_array[k][1] = per_grain * total[NSUMS + k];
  }
}

/* ----------------------------------------------------------------------
   the P(N_c) table: number of contacts, grains with that many, fraction
------------------------------------------------------------------------- */

void ComputeWetgranContacts::pnc_table(double ngrains)
{
  const int *mask = atom->mask;
  std::vector<double> hist(pnc_max + 1, 0.0), all(pnc_max + 1);
  for (int i = 0; i < atom->nlocal; i++)
    if (mask[i] & groupbit)
      hist[std::min(pnc_max, static_cast<int>(std::lround(counts[i][0])))] += 1.0;
  MPI_Allreduce(hist.data(), all.data(), pnc_max + 1, MPI_DOUBLE, MPI_SUM, world);
  for (int k = 0; k <= pnc_max; k++) {
    table_array[k][0] = k;
    table_array[k][1] = all[k];
    table_array[k][2] = ngrains > 0.0 ? all[k] / ngrains : 0.0;
  }
}

/* ----------------------------------------------------------------------
   the force table: the distribution of F_N / F_ref per class of pair,
   normalised by the interacting pairs (`interacting`, all ranks)
------------------------------------------------------------------------- */

void ComputeWetgranContacts::force_table(const std::vector<ForceSample> &samples,
                                         double interacting)
{
  int dry = 0;
  if (scale == Scale::F0)
    for (const auto &f : samples)
      if (f.f0 <= 0.0) dry = 1;
  MPI_Allreduce(MPI_IN_PLACE, &dry, 1, MPI_INT, MPI_MAX, world);
  if (dry)
    error->all(FLERR,
               "Compute {} {}: 'forces ... f0' needs F_0 = pi d Gamma cos(theta) > 0 for every "
               "interacting pair; a dry type pair has none (use mean or none)",
               STYLE, id);
  const double mean = values[MEAN_FN];
  const double width = (force_hi - force_lo) / nbins;
  std::vector<double> hist(NCLASSES * nbins, 0.0), all(NCLASSES * nbins);
  const bool skip = scale == Scale::MEAN && mean <= 0.0;    // no positive mean force
  if (!skip) {
    for (const auto &f : samples) {
      const double ref = scale == Scale::F0 ? f.f0 : (scale == Scale::MEAN ? mean : 1.0);
      const double b = std::floor((f.fn / ref - force_lo) / width);
      if (b >= 0.0 && b < nbins) hist[f.cls * nbins + static_cast<int>(b)] += 1.0;
    }
  }
  MPI_Allreduce(hist.data(), all.data(), NCLASSES * nbins, MPI_DOUBLE, MPI_SUM, world);
  const double norm = interacting > 0.0 ? 1.0 / (interacting * width) : 0.0;
  for (int b = 0; b < nbins; b++) {
    table_array[b][0] = force_lo + (b + 0.5) * width;
    for (int c = 0; c < NCLASSES; c++) table_array[b][1 + c] = norm * all[c * nbins + b];
  }
}

/* ---------------------------------------------------------------------- */

void ComputeWetgranContacts::compute_vector()
{
  invoked_vector = update->ntimestep;
  evaluate();
}

/* ---------------------------------------------------------------------- */

void ComputeWetgranContacts::compute_array()
{
  invoked_array = update->ntimestep;
  evaluate();
}

/* ---------------------------------------------------------------------- */

void ComputeWetgranContacts::compute_peratom()
{
  invoked_peratom = update->ntimestep;
  evaluate();
}

/* ---------------------------------------------------------------------- */

int ComputeWetgranContacts::pack_reverse_comm(int n, int first, double *buf)
{
  int m = 0;
  for (int i = first; i < first + n; i++)
    for (int c = 0; c < PERATOM_COLS; c++) buf[m++] = counts[i][c];
  return m;
}

/* ---------------------------------------------------------------------- */

void ComputeWetgranContacts::unpack_reverse_comm(int n, int *idx, double *buf)
{
  int m = 0;
  for (int k = 0; k < n; k++)
    for (int c = 0; c < PERATOM_COLS; c++) counts[idx[k]][c] += buf[m++];
}

/* ---------------------------------------------------------------------- */

double ComputeWetgranContacts::memory_usage()
{
  return static_cast<double>(nmax) * PERATOM_COLS * sizeof(double);
}
