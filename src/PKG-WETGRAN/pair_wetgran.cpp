/* ----------------------------------------------------------------------
   WETGRAN - wet granular materials for LAMMPS
   pair_style wetgran (MODEL.md section 2, doc/pair_wetgran.rst)
------------------------------------------------------------------------- */

#include "pair_wetgran.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "fix.h"
#include "fix_wetgran_history.h"
#include "force.h"
#include "memory.h"
#include "modify.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "suffix.h"
#include "update.h"
#include "utils.h"
#include "wetgran_input.h"
#include "wetgran_mechanisms.h"
#include "wetgran_timestep.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

using namespace LAMMPS_NS;
using namespace LAMMPS_NS::Wetgran;

// single() extras: F_N, F_Ne, F_cap, |F_T|, h, bridge, |Gamma_R|, |Gamma_P|
static constexpr int SINGLE_VALUES = 8;
static constexpr int RADIUS_SAMPLES = 9;    // radii sampled per type when bounding D_r

static constexpr double NO_RADIUS = std::numeric_limits<double>::max();    // no grain of a type

// time step check (doc/pair_wetgran.rst, "Time step"): the Hertz stiffness is taken at this
// overlap/d_ij by default; a warning above this fraction of the critical step, an error above
static constexpr double CHECK_OVERLAP = 0.01;
static constexpr double DT_WARN_FRACTION = 1.0;
static constexpr double DT_ERROR_FRACTION = 3.0;

// first word of the pair's restart record: "WG" and the record version 2 (records of the
// versions before began with the cutoff, a double)
static constexpr int RESTART_VERSION = 0x57470002;
// the longest history layout signature a restart record can hold (all slots: about 120)
static constexpr int MAX_SIGNATURE = 4096;

static const std::string HISTORY_DUMMY_ID = std::string(PairWetgran::HISTORY_FIX_ID) + "_DUMMY";

/* ---------------------------------------------------------------------- */

PairWetgran::PairWetgran(LAMMPS *lmp) :
    Pair(lmp), compute_kernel(nullptr), single_kernel(nullptr), cutoff_user(0.0),
    check_overlap(CHECK_OVERLAP), critical_dt_reported(0.0), time_step_checked(false),
    cut(nullptr),
    normal_law(NormalLaw::UNSET), capillary_law(CapillaryLaw::NONE), friction_on(false),
    rpr_on(false), damping_on(false), stored_rates_valid(false), reuse_rates(false),
    smallest_radius(0.0), warned_long_bridge(false), warned_serial_suffix(false),
    fix_rigid(nullptr), frozen_bit(0), body_masses_on(false), body_mass(nullptr), nmax_body(0),
    fix_history(nullptr), cell_strain_rate(nullptr), neighprev(0)
{
  single_enable = 1;
  // the global virial from sum x.f over owned and ghost grains after the force loop (the
  // forces are pairwise, equal and opposite); ev_tally_xyz() only for per-atom virials or
  // newton off
  no_virial_fdotr_compute = 0;
  centroidstressflag = CENTROID_NOTAVAIL;
  finitecutflag = 1;
  nondefault_history_transfer = 1;    // parity per slot, see HistoryLayout
  single_extra = SINGLE_VALUES;
  svector = new double[SINGLE_VALUES];
  comm_forward = 1;    // the body masses of ghost grains

  // placeholder that keeps the history fix at this position in the fix list
  modify->add_fix(HISTORY_DUMMY_ID + " all DUMMY");
}

/* ---------------------------------------------------------------------- */

PairWetgran::~PairWetgran()
{
  if (copymode) return;
  delete[] svector;
  memory->destroy(body_mass);
  const std::string id = fix_history ? HISTORY_FIX_ID : HISTORY_DUMMY_ID;
  if (modify->get_fix_by_id(id)) modify->delete_fix(id);

  if (allocated) {
    memory->destroy(setflag);
    memory->destroy(cutsq);
    memory->destroy(cut);
    for (auto &a : adapted) memory->destroy(a.values);
  }
}

/* ---------------------------------------------------------------------- */

void PairWetgran::allocate()
{
  allocated = 1;
  const int n = atom->ntypes + 1;
  memory->create(setflag, n, n, "pair:setflag");
  memory->create(cutsq, n, n, "pair:cutsq");
  memory->create(cut, n, n, "pair:cut");
  for (auto &a : adapted) memory->destroy(a.values);
  adapted.clear();
  for (const auto &f : coeff_fields()) {
    if (!f.adapt) continue;
    adapted.push_back({&f, nullptr});
    memory->create(adapted.back().values, n, n, fmt::format("pair:{}", f.adapt).c_str());
  }
  for (int i = 0; i < n; i++)
    for (int j = 0; j < n; j++) {
      setflag[i][j] = 0;
      cut[i][j] = 0.0;
      for (auto &a : adapted) a.values[i][j] = 0.0;
    }
  coeffs.assign(n * n, Coeff());
  params.assign(n * n, PairParams());
  minrad.assign(n, 0.0);
  maxrad.assign(n, 0.0);
}

/* ----------------------------------------------------------------------
   pair_style wetgran [cutoff <distance>] [dtoverlap <overlap/d> | dtoverlap no]
------------------------------------------------------------------------- */

void PairWetgran::settings(int narg, char **arg)
{
  cutoff_user = 0.0;
  check_overlap = CHECK_OVERLAP;
  int iarg = 0;
  while (iarg < narg) {
    const std::string key = arg[iarg];
    if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "pair_style wetgran " + key, error);
    const std::string value = arg[iarg + 1];
    if (key == "cutoff") {
      cutoff_user = parse_number("Pair style wetgran", key, value, error);
      if (cutoff_user <= 0.0)
        error->all(FLERR, "Pair style wetgran: 'cutoff' must be > 0, got {}", cutoff_user);
    } else if (key == "dtoverlap") {
      if (value == "no") {
        check_overlap = 0.0;
      } else {
        if (!is_number(value))
          error->all(FLERR,
                     "Pair style wetgran: 'dtoverlap' expects an overlap/d or 'no', got '{}'",
                     value);
        check_overlap = parse_number("Pair style wetgran", key, value, error);
        if (check_overlap <= 0.0 || check_overlap >= 1.0)
          error->all(FLERR, "Pair style wetgran: 'dtoverlap' overlap/d must be in (0, 1), got {}",
                     check_overlap);
      }
    } else {
      error->all(FLERR, "Pair style wetgran: unknown keyword '{}' (expected cutoff or dtoverlap)",
                 key);
    }
    iarg += 2;
  }
}

/* ----------------------------------------------------------------------
   pair_coeff I J [file <path>] <group> ...
------------------------------------------------------------------------- */

void PairWetgran::coeff(int narg, char **arg)
{
  if (narg < 3) utils::missing_cmd_args(FLERR, "pair_coeff (wetgran)", error);
  if (!allocated) allocate();

  int ilo, ihi, jlo, jhi;
  utils::bounds(FLERR, arg[0], 1, atom->ntypes, ilo, ihi, error);
  utils::bounds(FLERR, arg[1], 1, atom->ntypes, jlo, jhi, error);

  std::vector<std::string> words(arg + 2, arg + narg);
  Coeff c;
  size_t first = 0;
  if (words[0] == "file") {
    if (words.size() < 2) utils::missing_cmd_args(FLERR, "pair_coeff wetgran file", error);
    const std::string path = words[1];
    std::string text;
    if (comm->me == 0) {
      FILE *fp = utils::open_potential(path, lmp, nullptr);
      if (!fp) error->one(FLERR, "Pair wetgran: cannot open material file '{}'", path);
      char buf[4096];
      while (fgets(buf, sizeof(buf), fp)) {
        std::string line = utils::trim_comment(buf);
        text += line + " ";
      }
      fclose(fp);
    }
    int n = text.size();
    MPI_Bcast(&n, 1, MPI_INT, 0, world);
    text.resize(n);
    MPI_Bcast(&text[0], n, MPI_CHAR, 0, world);
    std::vector<std::string> seen;
    parse_groups(utils::split_words(text), 0, c, seen, "material file " + path, error);
    first = 2;
  }
  std::vector<std::string> seen;
  parse_groups(words, first, c, seen, fmt::format("pair_coeff {} {}", arg[0], arg[1]), error);

  const std::string invalid = coeff_error(c);
  if (!invalid.empty()) error->all(FLERR, "Pair wetgran: pair_coeff {} {}: {}", arg[0], arg[1], invalid);

  int count = 0;
  const int nt = atom->ntypes + 1;
  for (int i = ilo; i <= ihi; i++) {
    for (int j = std::max(jlo, i); j <= jhi; j++) {
      set_coeff(i, j, c);
      setflag[i][j] = 1;
      count++;
    }
  }
  if (count == 0) error->all(FLERR, "Incorrect args for pair coefficients" + utils::errorurl(21));
}

/* ---------------------------------------------------------------------- */

// one case per law of WETGRAN_CAPILLARY_LAWS
template <NormalLaw NORMAL> void PairWetgran::bind_capillary()
{
#define WETGRAN_BIND_LAW(LAW, keyword) \
  case CapillaryLaw::LAW:              \
    return bind_friction<NORMAL, CapillaryLaw::LAW>();
  switch (capillary_law) {
    WETGRAN_CAPILLARY_LAWS(WETGRAN_BIND_LAW)
  }
#undef WETGRAN_BIND_LAW
}

template <NormalLaw NORMAL, CapillaryLaw CAPILLARY> void PairWetgran::bind_friction()
{
  if (friction_on)
    bind_rpr<NORMAL, CAPILLARY, true>();
  else
    bind_rpr<NORMAL, CAPILLARY, false>();
}

template <NormalLaw NORMAL, CapillaryLaw CAPILLARY, bool FRICTION> void PairWetgran::bind_rpr()
{
  if (rpr_on)
    bind_kernels<NORMAL, CAPILLARY, FRICTION, true>();
  else
    bind_kernels<NORMAL, CAPILLARY, FRICTION, false>();
}

template <NormalLaw NORMAL, CapillaryLaw CAPILLARY, bool FRICTION, bool RPR>
void PairWetgran::bind_kernels()
{
  if (body_masses_on) {
    compute_kernel = &PairWetgran::eval<NORMAL, CAPILLARY, FRICTION, RPR, true>;
    single_kernel = &PairWetgran::single_pair<NORMAL, CAPILLARY, FRICTION, RPR, true>;
  } else {
    compute_kernel = &PairWetgran::eval<NORMAL, CAPILLARY, FRICTION, RPR, false>;
    single_kernel = &PairWetgran::single_pair<NORMAL, CAPILLARY, FRICTION, RPR, false>;
  }
}

/* ---------------------------------------------------------------------- */

void PairWetgran::init_style()
{
  if (!atom->radius_flag || !atom->rmass_flag || !atom->omega_flag || !atom->torque_flag)
    error->all(FLERR,
               "Pair wetgran requires atom attributes radius, rmass, omega and torque "
               "(e.g. atom_style sphere)");
  if (comm->ghost_velocity == 0)
    error->all(FLERR,
               "Pair wetgran requires ghost atoms to store velocities: use 'comm_modify vel yes'");
  // -sf omp selects pair wetgran/omp where this build has it (src/PKG-WETGRAN/OPENMP)
  if (lmp->suffix_enable && !(suffix_flag & Suffix::OMP) && !warned_serial_suffix &&
      comm->me == 0)
    for (const char *suffix : {lmp->suffix, lmp->suffix2})
      if (suffix && strcmp(suffix, "omp") == 0) {
        warned_serial_suffix = true;
        error->warning(FLERR,
                       "Pair wetgran: suffix omp is on, but this build of WETGRAN has no pair "
                       "wetgran/omp (it needs LAMMPS' OPENMP package): pair wetgran runs one "
                       "thread per MPI rank");
        break;
      }
  // no energy is tallied, and the history (bridges, springs) advances with every force
  // evaluation: an energy minimisation would stop at once or follow a path-dependent law
  if (update->whichflag == 2)
    error->all(FLERR,
               "Pair wetgran does not support minimize: it has no energy and its history "
               "advances with time; relax with run and damping (fix viscous) instead");

  // pair granular conducts heat between grains in contact (its heat sub-models), this style
  // conducts none: fix heat/flow would heat or cool the grains only at walls, silently
  for (const auto &ifix : modify->get_fix_by_style("^heat/flow"))
    error->all(FLERR,
               "Pair wetgran conducts no heat between grains, but fix {} (heat/flow) integrates "
               "grain temperatures; use pair_style granular with a heat model (e.g. 'heat area "
               "<conductance>') for heat conduction, or unfix {}",
               ifix->id, ifix->id);

  // one normal law and one capillary law for all type pairs: they select the kernel

  const int ntypes = atom->ntypes;
  const int nt = ntypes + 1;
  normal_law = NormalLaw::UNSET;
  capillary_law = CapillaryLaw::NONE;
  friction_on = rpr_on = damping_on = false;
  bool scaled_default = false;
  int ni = 0, nj = 0, ci = 0, cj = 0;
  for (int i = 1; i <= ntypes; i++) {
    for (int j = i; j <= ntypes; j++) {
      if (!setflag[i][j]) continue;
      const Coeff &c = coeffs[i * nt + j];
      if (normal_law == NormalLaw::UNSET) {
        normal_law = c.normal;
        ni = i;
        nj = j;
      } else if (c.normal != normal_law) {
        error->all(FLERR,
                   "Pair wetgran: types {} {} and {} {} use different normal laws; all type "
                   "pairs must share one",
                   ni, nj, i, j);
      }
      if (c.capillary != CapillaryLaw::NONE) {
        if (capillary_law == CapillaryLaw::NONE) {
          capillary_law = c.capillary;
          ci = i;
          cj = j;
        } else if (c.capillary != capillary_law) {
          error->all(FLERR,
                     "Pair wetgran: types {} {} and {} {} use different capillary laws; wet type "
                     "pairs must share one",
                     ci, cj, i, j);
        }
        if (c.scaled_volume && c.scaled_rmin == 0.0) scaled_default = true;
      }
      friction_on = friction_on || c.friction;
      damping_on = damping_on || c.damped;
      rpr_on = rpr_on || c.rpr();
    }
  }
  if (normal_law == NormalLaw::UNSET) error->all(FLERR, "Pair wetgran: no pair_coeff given");

  const bool wet = capillary_law != CapillaryLaw::NONE;
  layout.build(wet, damping_on, friction_on, normal_law == NormalLaw::HERTZ, rpr_on);

  update_radius_range();
  if (scaled_default && smallest_radius <= 0.0)
    error->all(FLERR,
               "Pair wetgran: 'capillary ... scaled' takes R_min from the grains present and "
               "those fix pour or fix deposit insert, but there are none; give 'scaled <R_min>'");

  // Bridges act beyond contact: they need every pair within the type cutoff, i.e. a list
  // without REQ_SIZE (LAMMPS-INTERNALS 1). Dry contacts use the cheaper size list.

  beyond_contact = wet ? 1 : 0;
  const bool history = layout.total() > 0;
  int flags = wet ? 0 : NeighConst::REQ_SIZE;
  if (history) flags |= NeighConst::REQ_HISTORY;
  neighbor->add_request(this, flags);

  update_history_fix();

  // grain velocities are relative to the affine motion of a wetgran/cell: contacts see
  // the affine relative velocity too
  cell_strain_rate = nullptr;
  for (const auto &ifix : modify->get_fix_by_style("^wetgran/cell$")) {
    int dim = 0;
    cell_strain_rate = static_cast<const double *>(ifix->extract("strain_rate", dim));
  }

  find_rigid_and_frozen();

  if (normal_law == NormalLaw::HERTZ)
    bind_capillary<NormalLaw::HERTZ>();
  else
    bind_capillary<NormalLaw::LINEAR>();
}

/* ----------------------------------------------------------------------
   the effective mass of the damping with rigid bodies and frozen grains,
   as pair gran/* and granular take it: the rigid-body fix (fix rigid,
   rigid/small, ...; one at most) whose body masses count, and the grains
   of the fix freeze groups
------------------------------------------------------------------------- */

void PairWetgran::find_rigid_and_frozen()
{
  fix_rigid = nullptr;
  for (const auto &ifix : modify->get_fix_list()) {
    if (!ifix->rigid_flag) continue;
    if (fix_rigid)
      error->all(FLERR,
                 "Pair wetgran: fix {} and fix {} both integrate rigid bodies; the damping "
                 "takes the body masses of one rigid-body fix (as pair gran/* do)",
                 fix_rigid->id, ifix->id);
    fix_rigid = ifix;
  }
  frozen_bit = 0;
  for (const auto &ifix : modify->get_fix_by_style("^freeze")) frozen_bit |= ifix->groupbit;
  body_masses_on = fix_rigid || frozen_bit;
}

/* ----------------------------------------------------------------------
   the mass of the rigid body of each owned grain (0 outside a body), sent
   to the ghosts; at each neighbor build, where grains change ranks and
   fix pour adds bodies, after the rigid fix's setup (as pair
   gran/hooke/history takes them). A rigid/small fix gives no arrays while
   its rank owns no grains (an empty box before fix pour inserts molecules).
------------------------------------------------------------------------- */

void PairWetgran::update_body_masses()
{
  if (atom->nmax > nmax_body) {
    memory->destroy(body_mass);
    nmax_body = atom->nmax;
    memory->create(body_mass, nmax_body, "pair:body_mass");
  }
  const int nall = atom->nlocal + atom->nghost;
  std::fill(body_mass, body_mass + nall, 0.0);
  if (!fix_rigid) return;
  const int nlocal = atom->nlocal;
  int dim = 0;
  const auto *body = static_cast<const int *>(fix_rigid->extract("body", dim));
  const auto *masstotal = static_cast<const double *>(fix_rigid->extract("masstotal", dim));
  if (nlocal > 0 && !body)
    error->one(FLERR, "Pair wetgran: fix {} gives no rigid body of its grains before its setup",
               fix_rigid->id);
  for (int i = 0; i < nlocal; i++) {
    if (body[i] < 0) continue;
    if (!masstotal)
      error->one(FLERR, "Pair wetgran: fix {} gives no body masses before its setup",
                 fix_rigid->id);
    body_mass[i] = masstotal[body[i]];
  }
  comm->forward_comm(this);
}

int PairWetgran::pack_forward_comm(int n, int *list, double *buf, int /*pbc_flag*/, int * /*pbc*/)
{
  for (int m = 0; m < n; m++) buf[m] = body_mass[list[m]];
  return n;
}

void PairWetgran::unpack_forward_comm(int n, int first, double *buf)
{
  std::copy_n(buf, n, body_mass + first);
}

/* ----------------------------------------------------------------------
   The history fix keeps a stable ID (restart files find it by its ID) and
   the place of the placeholder in the fix list (before fix pour/deposit).
   When the enabled mechanisms change between runs, or differ from those of
   a restart file, its values are laid out anew: the slots of mechanisms
   that stay on keep their values, those of mechanisms switched on start
   at zero (HistoryLayout::source_of).
------------------------------------------------------------------------- */

void PairWetgran::update_history_fix()
{
  if (fix_history && modify->get_fix_by_id(HISTORY_FIX_ID) != fix_history)
    error->all(FLERR,
               "Pair wetgran: fix {} was deleted; it holds the bridges and springs of pair "
               "wetgran and must not be unfixed (give pair_style wetgran again to start "
               "without history)",
               HISTORY_FIX_ID);
  const bool history = layout.total() > 0;
  const std::string wanted = layout.signature();

  if (history && !fix_history) {
    // the history of a restart file is restored into a fix of its own layout
    std::string stored = restart_layout;
    int nstored = 0;
    for (const auto &slot : HistoryLayout::parse(stored)) nstored += slot.size;
    if (nstored == 0) {
      stored = wanted;
      nstored = layout.total();
    }
    const auto cmd = fmt::format("{} all NEIGH_HISTORY/WETGRAN {}", HISTORY_FIX_ID, nstored);
    fix_history = dynamic_cast<FixWetgranHistory *>(modify->replace_fix(HISTORY_DUMMY_ID, cmd, 1));
    if (!fix_history) error->all(FLERR, "Pair wetgran: could not create fix {}", HISTORY_FIX_ID);
    fix_history->pair = this;
    history_signature = stored;
    stored_rates_valid = stored == restart_layout;
  }
  if (history && history_signature != wanted) {
    const std::vector<int> source = layout.source_of(HistoryLayout::parse(history_signature));
    fix_history->relayout(layout.total(), source);
    if (layout.gap_rate != HistoryLayout::ABSENT &&
        source[layout.gap_rate] == HistoryLayout::ABSENT)
      stored_rates_valid = false;
  }
  if (!history && fix_history) {
    modify->replace_fix(HISTORY_FIX_ID, HISTORY_DUMMY_ID + " all DUMMY", 1);
    fix_history = nullptr;
  }
  history_signature = history ? wanted : "none";
  restart_layout.clear();    // used once, at the first run after read_restart
}

/* ----------------------------------------------------------------------
   radius range of each type, including grains fix pour/deposit will insert
------------------------------------------------------------------------- */

void PairWetgran::update_radius_range()
{
  const int ntypes = atom->ntypes;
  std::vector<double> lo(ntypes + 1, NO_RADIUS), hi(ntypes + 1, 0.0);
  // fix pour and fix deposit report the largest radius they insert per type (utils::strmatch
  // has no alternation: one pattern each)
  std::vector<Fix *> inserting = modify->get_fix_by_style("^pour");
  for (auto *ifix : modify->get_fix_by_style("^deposit")) inserting.push_back(ifix);
  for (auto *ifix : inserting) {
    for (int t = 1; t <= ntypes; t++) {
      int itype = t;
      auto *rad = static_cast<double *>(ifix->extract("radius", itype));
      if (rad && *rad > 0.0) hi[t] = std::max(hi[t], *rad);
    }
  }
  const double *radius = atom->radius;
  const int *type = atom->type;
  for (int i = 0; i < atom->nlocal; i++) {
    lo[type[i]] = std::min(lo[type[i]], radius[i]);
    hi[type[i]] = std::max(hi[type[i]], radius[i]);
  }
  MPI_Allreduce(lo.data(), minrad.data(), ntypes + 1, MPI_DOUBLE, MPI_MIN, world);
  MPI_Allreduce(hi.data(), maxrad.data(), ntypes + 1, MPI_DOUBLE, MPI_MAX, world);
  smallest_radius = NO_RADIUS;
  for (int t = 1; t <= ntypes; t++) {
    if (minrad[t] == NO_RADIUS) minrad[t] = maxrad[t];
    if (maxrad[t] > 0.0) smallest_radius = std::min(smallest_radius, minrad[t]);
  }
  if (smallest_radius == NO_RADIUS) smallest_radius = 0.0;
}

/* ----------------------------------------------------------------------
   largest R_i + R_j + D_r over the radius ranges of types i and j; checks
   that bridges can form (D_c <= D_r) for every pair of radii
------------------------------------------------------------------------- */

double PairWetgran::bridge_range(int i, int j)
{
  const Bridge &b = params[i * (atom->ntypes + 1) + j].bridge;
  double range = 0.0;
  for (int a = 0; a < RADIUS_SAMPLES; a++) {
    const double ri = minrad[i] + (maxrad[i] - minrad[i]) * a / (RADIUS_SAMPLES - 1);
    for (int c = 0; c < RADIUS_SAMPLES; c++) {
      const double rj = minrad[j] + (maxrad[j] - minrad[j]) * c / (RADIUS_SAMPLES - 1);
      if (ri <= 0.0 || rj <= 0.0) continue;
      const double dr = pair_rupture_distance(b, ri, rj);
      if (b.creation > dr)
        error->all(FLERR,
                   "Pair wetgran: types {} {}: creation distance {} exceeds the rupture "
                   "distance {} of grains of radii {} and {}",
                   i, j, b.creation, dr, ri, rj);
      // a pendular bridge is small against the grains; a longer one is outside the model
      if (dr > std::min(ri, rj) && !warned_long_bridge) {
        warned_long_bridge = true;
        if (comm->me == 0)
          error->warning(FLERR,
                         "Pair wetgran: types {} {}: rupture distance {} exceeds the radius {} "
                         "of the smaller grain; is the meniscus volume {} meant?",
                         i, j, dr, std::min(ri, rj), meniscus_volume(b, ri, rj));
      }
      range = std::max(range, ri + rj + dr);
    }
  }
  return range;
}

/* ---------------------------------------------------------------------- */

double PairWetgran::init_one(int i, int j)
{
  if (!setflag[i][j] && !setflag[j][i])
    error->all(FLERR,
               "Pair wetgran: no pair_coeff for types {} {}; pair wetgran does not mix unlike "
               "types, give each type pair (wildcards allowed)",
               i, j);
  const int nt = atom->ntypes + 1;
  // with the values fix adapt may have changed since pair_coeff checked them
  const Coeff c = adapted_coeff(i, j);
  const std::string invalid = coeff_error(c);
  if (!invalid.empty()) error->all(FLERR, "Pair wetgran: types {} {}: {}", i, j, invalid);
  PairParams p;

  if (c.normal == NormalLaw::HERTZ) {
    // E is given in pressure units; force/area = pressure / nktv2p in every unit system
    const double etilde =
        c.youngs_modulus / force->nktv2p / (1.0 - c.poisson_ratio * c.poisson_ratio);
    p.hertz = etilde / 3.0;
    // MODEL 2.4: K_T = (2 - 2 nu)/(2 - nu) K_N unless ktratio is given
    p.kt_ratio = c.kt_mode == TangentialStiffness::RATIO
        ? c.kt
        : (2.0 - 2.0 * c.poisson_ratio) / (2.0 - c.poisson_ratio);
  } else {
    p.kn = c.kn;
    p.kt = c.kt_mode == TangentialStiffness::CONSTANT ? c.kt
        : c.kt_mode == TangentialStiffness::RATIO     ? c.kt * c.kn
                                                      : c.kn;
  }
  p.damping = c.damped ? c.damping : 0.0;
  p.mu = c.friction ? c.mu : 0.0;
  if (c.rolling) {
    p.mu_roll = c.mu_roll;
    p.k_roll = c.k_roll;
  }
  if (c.pivoting) {
    p.mu_pivot = c.mu_pivot;
    p.k_pivot = c.k_pivot;
  }
  Bridge &b = p.bridge;
  b.wet = c.capillary != CapillaryLaw::NONE;
  if (b.wet) {
    b.gamma = c.surface_tension;
    b.theta = c.contact_angle;
    b.cos_theta = std::cos(c.contact_angle);
    b.volume = c.volume;
    b.scaled = c.scaled_volume;
    const double rmin = c.scaled_rmin > 0.0 ? c.scaled_rmin : smallest_radius;
    b.rmin_sq = rmin * rmin;
    b.rupture = c.rupture;
    b.rupture_value = c.rupture_distance;
    b.creation = c.creation_distance;
    fix_rupture(b);
  }
  params[i * nt + j] = params[j * nt + i] = p;

  double range = maxrad[i] + maxrad[j];
  if (b.wet) range = std::max(range, bridge_range(i, j));
  if (cutoff_user > 0.0) {
    if (cutoff_user < range)
      error->all(FLERR,
                 "Pair style wetgran: cutoff {} is shorter than the interaction range {} of types "
                 "{} {} (largest radii plus rupture distance)",
                 cutoff_user, range, i, j);
    range = cutoff_user;
  }
  cut[i][j] = cut[j][i] = range;
  return range;
}

/* ----------------------------------------------------------------------
   The interaction law of one pair (MODEL 2): the geometry and the bridge
   life cycle, then the mechanisms of an interacting pair. del = x_j - x_i,
   rsq = |del|^2. History is read from hist and, when g.advance is true,
   advanced in place (never during setup, so that a run continues exactly
   after a restart).
------------------------------------------------------------------------- */

template <NormalLaw NORMAL, CapillaryLaw CAPILLARY, bool FRICTION, bool RPR, bool BODY_MASS>
WETGRAN_INLINE void PairWetgran::interact(int i, int j, const double *del, double rsq,
                                          const KernelInputs &g, const PairParams &p, double *hist,
                                          PairForces &out) const
{
  constexpr bool WET = CAPILLARY != CapillaryLaw::NONE;
  PairMotion m;
  m.ri = g.radius[i];
  m.rj = g.radius[j];
  if (rsq == 0.0) coincident_centres(i, j);
  m.rsq = rsq;
  m.r = std::sqrt(rsq);
  m.rinv = 1.0 / m.r;
  for (int k = 0; k < 3; k++) out.n[k] = del[k] * m.rinv;
  m.gap = m.r - (m.ri + m.rj);
  m.contact = in_contact(m.gap);

  // the bridge life cycle (MODEL 2.3): forms at contact, ruptures once h > D_r
  BridgeState bridge;
  if constexpr (WET) {
    bridge = bridge_life_cycle<CAPILLARY>(p.bridge, hist[g.slots.bridge] != 0.0, m.ri, m.rj, m.gap);
    if (g.advance) hist[g.slots.bridge] = bridge.present ? 1.0 : 0.0;
  }
  out.bridged = bridge.present;
  out.interacting = m.contact || bridge.present;
  if (!out.interacting) return;

  m.dij = pair_diameter(m.ri, m.rj);
  const double *n = out.n;
  const double *vi = g.v[i], *vj = g.v[j];
  m.wi = g.omega[i];
  m.wj = g.omega[j];
  if constexpr (FRICTION || RPR) {
    for (int k = 0; k < 3; k++) m.wsum[k] = m.wi[k] + m.wj[k];
    m.spin = g.dt * 0.5 * dot3(m.wsum, n);
  }
  // velocity of j relative to i, including the affine motion of a stress-controlled cell
  for (int k = 0; k < 3; k++) m.vrel[k] = vj[k] - vi[k];
  if (g.cell_strain_rate)
    for (int k = 0; k < 3; k++) m.vrel[k] += g.cell_strain_rate[k] * del[k];
  if (g.slots.gap_rate != HistoryLayout::ABSENT) m.gap_rate = dot3(m.vrel, n);    // dh/dt

  // the mechanisms (MODEL 2.1-2.5); the overlap of the last step before add_normal stores it
  const bool track_overlap = g.slots.overlap_prev != HistoryLayout::ABSENT;
  const double previous_overlap = track_overlap ? hist[g.slots.overlap_prev] : 0.0;
  // the masses of the damping: of the rigid bodies the grains belong to, and whether a
  // grain is frozen (then the mobile grain's mass is the effective mass), as pair gran/*
  PairMasses mass{g.rmass[i], g.rmass[j], false, false};
  if constexpr (BODY_MASS) {
    if (g.body_mass[i] > 0.0) mass.i = g.body_mass[i];
    if (g.body_mass[j] > 0.0) mass.j = g.body_mass[j];
    mass.frozen_i = g.mask[i] & g.frozen_bit;
    mass.frozen_j = g.mask[j] & g.frozen_bit;
  }
  const double kn = add_normal<NORMAL>(g, m, p, mass, previous_overlap, hist, out);
  if constexpr (WET)
    if (bridge.present) add_capillary<CAPILLARY>(m, p.bridge, bridge.volume, out);
  if constexpr (FRICTION) add_tangential<NORMAL>(g, m, p, kn, previous_overlap, hist, out);
  if constexpr (RPR) add_rolling_pivoting(g, m, p, hist, out);
}

/* ----------------------------------------------------------------------
   normal elasticity and damping (MODEL 2.1, 2.2); returns K_N (0 out of
   contact). Setup reuses the dh/dt of the last step (velocities are then a
   half step later).
------------------------------------------------------------------------- */

template <NormalLaw NORMAL>
WETGRAN_INLINE double PairWetgran::add_normal(const KernelInputs &g, const PairMotion &m,
                                              const PairParams &p, const PairMasses &mass,
                                              double previous_overlap, double *hist,
                                              PairForces &out) const
{
  double overlap = 0.0, kn = 0.0;
  if (m.contact) {
    overlap = -m.gap;
    out.overlap = overlap;
    const Elastic e = NORMAL == NormalLaw::HERTZ ? hertz_normal(p.hertz, m.dij, overlap)
                                                 : linear_normal(p.kn, overlap);
    out.fne = e.force;
    kn = e.stiffness;
    out.fn = e.force;
    if (g.slots.gap_rate != HistoryLayout::ABSENT) {
      double gap_rate = m.gap_rate;
      if (g.advance)
        hist[g.slots.gap_rate] = gap_rate;
      else if (g.reuse_rates && previous_overlap > 0.0)
        gap_rate = hist[g.slots.gap_rate];
      out.fn += normal_damping(
          p.damping, effective_mass(mass.i, mass.j, mass.frozen_i, mass.frozen_j), kn, gap_rate);
    }
  }
  if (g.advance && g.slots.overlap_prev != HistoryLayout::ABSENT)
    hist[g.slots.overlap_prev] = overlap;
  if (g.advance && !m.contact && g.slots.gap_rate != HistoryLayout::ABSENT)
    hist[g.slots.gap_rate] = 0.0;
  return kn;
}

/* ----------------------------------------------------------------------
   capillary bridge force (MODEL 2.3) of a bridge present
------------------------------------------------------------------------- */

template <CapillaryLaw CAPILLARY>
WETGRAN_INLINE void PairWetgran::add_capillary(const PairMotion &m, const Bridge &b,
                                               double volume, PairForces &out) const
{
  out.fcap = CapillaryTraits<CAPILLARY>::force(b, m.ri, m.rj, m.dij, volume, m.gap);
  out.fn += out.fcap;
}

/* ----------------------------------------------------------------------
   tangential spring with Coulomb limit on the elastic normal force
   (MODEL 2.4); the stored force is cleared out of contact
------------------------------------------------------------------------- */

template <NormalLaw NORMAL>
WETGRAN_INLINE void
PairWetgran::add_tangential(const KernelInputs &g, const PairMotion &m, const PairParams &p,
                            double kn, double previous_overlap, double *hist, PairForces &out) const
{
  double *ft = out.ft;
  double *stored = hist + g.slots.tangential;
  if (!m.contact) {
    if (g.advance)
      for (int k = 0; k < 3; k++) stored[k] = 0.0;
    return;
  }
  const double *n = out.n;
  for (int k = 0; k < 3; k++) ft[k] = stored[k];
  follow_pair_rotation(ft, n, m.spin);
  double kt = p.kt;
  if constexpr (NORMAL == NormalLaw::HERTZ) {
    kt = p.kt_ratio * kn;
    // unloading: scale F_T by K_T(new)/K_T(old) = sqrt(overlap/previous overlap)
    if (g.advance && out.overlap < previous_overlap) {
      const double scale = std::sqrt(out.overlap / previous_overlap);
      for (int k = 0; k < 3; k++) ft[k] *= scale;
    }
  }
  // velocity of i's contact point relative to j's (MODEL 2.4):
  // v_i - v_j + (l_i w_i + l_j w_j) x n, lever arms l from the centres to the contact
  // plane, |r^2 + R_i^2 - R_j^2| / (2 r) for i, kept within [0, R_i] (doc: "Lever arms");
  // equal radii: the plane halves the distance, r/2 <= R in contact
  const double ri = m.ri, rj = m.rj;
  const double *wi = m.wi, *wj = m.wj, *vrel = m.vrel;
  double li, lj, w[3];
  if (ri == rj) {
    li = lj = 0.5 * m.r;
    for (int k = 0; k < 3; k++) w[k] = li * m.wsum[k];
  } else {
    const double plane = (m.rsq + ri * ri - rj * rj) * 0.5 * m.rinv;    // signed, from i
    li = std::min(std::fabs(plane), ri);
    lj = std::min(std::fabs(m.r - plane), rj);
    for (int k = 0; k < 3; k++) w[k] = li * wi[k] + lj * wj[k];
  }
  out.arm_i = li;
  out.arm_j = lj;
  // the slip's tangential part, projected on the slip itself rather than taken as -dh/dt along
  // n: the stored F_T is then tangential to the last bit, and the setup of the next run, which
  // projects it again, reproduces the force of the step before exactly
  double slip[3] = {-vrel[0] + w[1] * n[2] - w[2] * n[1], -vrel[1] + w[2] * n[0] - w[0] * n[2],
                    -vrel[2] + w[0] * n[1] - w[1] * n[0]};
  const double sn = dot3(slip, n);
  for (int k = 0; k < 3; k++) slip[k] -= sn * n[k];
  tangential_spring(ft, kt, slip, g.dt, p.mu * out.fne);
  if (g.advance)
    for (int k = 0; k < 3; k++) stored[k] = ft[k];
}

/* ----------------------------------------------------------------------
   rolling and pivoting springs, limits on the elastic normal force
   (MODEL 2.5); the stored moments are cleared out of contact
------------------------------------------------------------------------- */

WETGRAN_INLINE void PairWetgran::add_rolling_pivoting(const KernelInputs &g, const PairMotion &m,
                                                      const PairParams &p, double *hist,
                                                      PairForces &out) const
{
  double *stored_roll = hist + g.slots.rolling;
  double &stored_pivot = hist[g.slots.pivoting];
  if (!m.contact) {
    if (g.advance) {
      for (int k = 0; k < 3; k++) stored_roll[k] = 0.0;
      stored_pivot = 0.0;
    }
    return;
  }
  const double *n = out.n;
  double roll[3] = {stored_roll[0], stored_roll[1], stored_roll[2]};
  follow_pair_rotation(roll, n, m.spin);
  double rate[3] = {m.wi[0] - m.wj[0], m.wi[1] - m.wj[1], m.wi[2] - m.wj[2]};
  const double pivot_rate = dot3(rate, n);
  for (int k = 0; k < 3; k++) rate[k] -= pivot_rate * n[k];
  moment_spring(roll, p.k_roll, rate, g.dt, p.mu_roll * out.fne);
  double pivot = stored_pivot + p.k_pivot * pivot_rate * g.dt;
  const double pivot_limit = p.mu_pivot * out.fne;
  pivot = std::max(-pivot_limit, std::min(pivot, pivot_limit));
  for (int k = 0; k < 3; k++) out.moment[k] = roll[k] + pivot * n[k];
  if (g.advance) {
    for (int k = 0; k < 3; k++) stored_roll[k] = roll[k];
    stored_pivot = pivot;
  }
}

/* ----------------------------------------------------------------------
   The pairs of the neighbor list entries iifrom <= ii < iito, their forces
   and moments added to f and torque (atom->f and atom->torque, or the
   arrays of one thread of pair wetgran/omp: the history of a pair lives
   in the entry of its grain i, so threads over disjoint entries share no
   history). thr: the thread of pair wetgran/omp, for tally_pair().
------------------------------------------------------------------------- */

template <NormalLaw NORMAL, CapillaryLaw CAPILLARY, bool FRICTION, bool RPR, bool BODY_MASS>
void PairWetgran::eval(int iifrom, int iito, double *const *f, double *const *torque,
                       ThrData *thr)
{
  constexpr bool WET = CAPILLARY != CapillaryLaw::NONE;
  const bool update_history = update->setupflag == 0;

  double **x = atom->x;
  const double *radius = atom->radius;
  const int *type = atom->type;
  const int nlocal = atom->nlocal;
  const int newton_pair = force->newton_pair;
  const int nt = atom->ntypes + 1;
  const int nhist = layout.total();
  // friction, bridges, rolling and pivoting always have history slots (known at compile time)
  const bool history = FRICTION || WET || RPR || nhist > 0;

  const KernelInputs grains = kernel_inputs(update_history);
  int **firsttouch = history ? fix_history->firstflag : nullptr;
  double **firsthistory = history ? fix_history->firstvalue : nullptr;

  const int *ilist = list->ilist;
  const int *numneigh = list->numneigh;
  int **firstneigh = list->firstneigh;

  for (int ii = iifrom; ii < iito; ii++) {
    const int i = ilist[ii];
    const double xi = x[i][0], yi = x[i][1], zi = x[i][2];
    const double radi = radius[i];
    const int itype = type[i];
    const int *jlist = firstneigh[i];
    const int jnum = numneigh[i];
    int *touch = history ? firsttouch[i] : nullptr;
    double *allhistory = history ? firsthistory[i] : nullptr;
    const PairParams *params_i = params.data() + itype * nt;    // the type pairs of i

    for (int jj = 0; jj < jnum; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      const double delx = x[j][0] - xi, dely = x[j][1] - yi, delz = x[j][2] - zi;
      const double rsq = delx * delx + dely * dely + delz * delz;
      const PairParams &p = params_i[type[j]];
      double *hist = history ? allhistory + nhist * jj : nullptr;

      double reach = radi + radius[j];
      bool bridged = false;
      if constexpr (WET) {
        bridged = hist[grains.slots.bridge] != 0.0;
        reach += p.bridge.creation;
      }
      PairForces out;
      if (bridged || rsq <= reach * reach) {
        const double del[3] = {delx, dely, delz};
        interact<NORMAL, CAPILLARY, FRICTION, RPR, BODY_MASS>(i, j, del, rsq, grains, p, hist, out);
      }
      if (!out.interacting) {
        if (history && touch[jj] && update_history) {
          touch[jj] = 0;
          for (int m = 0; m < nhist; m++) hist[m] = 0.0;
        }
        continue;
      }
      if (history) touch[jj] = 1;

      // force on j: F = F_N n + F_T; moment on j: l_j F_T x n + Gamma, on i: l_i F_T x n - Gamma,
      // with the lever arms l from the centres to the contact plane
      const double *n = out.n;
      double fj[3], lever[3] = {0.0, 0.0, 0.0};
      for (int k = 0; k < 3; k++) fj[k] = out.fn * n[k] + out.ft[k];
      if (!std::isfinite(fj[0] + fj[1] + fj[2])) non_finite_force(i, j, out.overlap, out.fn);
      if constexpr (FRICTION) {
        lever[0] = out.ft[1] * n[2] - out.ft[2] * n[1];
        lever[1] = out.ft[2] * n[0] - out.ft[0] * n[2];
        lever[2] = out.ft[0] * n[1] - out.ft[1] * n[0];
      }
      // the moment Gamma of rolling and pivoting is 0 without them
      for (int k = 0; k < 3; k++) {
        f[i][k] -= fj[k];
        if constexpr (RPR)
          torque[i][k] += out.arm_i * lever[k] - out.moment[k];
        else
          torque[i][k] += out.arm_i * lever[k];
      }
      if (newton_pair || j < nlocal) {
        for (int k = 0; k < 3; k++) {
          f[j][k] += fj[k];
          if constexpr (RPR)
            torque[j][k] += out.arm_j * lever[k] + out.moment[k];
          else
            torque[j][k] += out.arm_j * lever[k];
        }
      }
      // ev_tally_xyz() takes the force on i and x_i - x_j
      if (evflag)
        tally_pair(i, j, nlocal, newton_pair, -fj[0], -fj[1], -fj[2], -delx, -dely, -delz, thr);
    }
  }
}

void PairWetgran::tally_pair(int i, int j, int nlocal, int newton_pair, double fx, double fy,
                             double fz, double delx, double dely, double delz, ThrData * /*thr*/)
{
  ev_tally_xyz(i, j, nlocal, newton_pair, 0.0, 0.0, fx, fy, fz, delx, dely, delz);
}

/* ---------------------------------------------------------------------- */

template <NormalLaw NORMAL, CapillaryLaw CAPILLARY, bool FRICTION, bool RPR, bool BODY_MASS>
void PairWetgran::single_pair(int i, int j, const PairParams &p, double *hist,
                              PairForces &out) const
{
  const double *xi = atom->x[i], *xj = atom->x[j];
  const double del[3] = {xj[0] - xi[0], xj[1] - xi[1], xj[2] - xi[2]};
  interact<NORMAL, CAPILLARY, FRICTION, RPR, BODY_MASS>(i, j, del, dot3(del, del),
                                                        kernel_inputs(false), p, hist, out);
}

/* ---------------------------------------------------------------------- */

KernelInputs PairWetgran::kernel_inputs(bool advance) const
{
  return {atom->v,     atom->omega,      atom->radius,
          atom->rmass, body_mass,        atom->mask,
          frozen_bit,  layout.offsets(), advance ? update->dt : 0.0,
          advance,     reuse_rates,      cell_strain_rate};
}

/* ---------------------------------------------------------------------- */

void PairWetgran::compute(int eflag, int vflag)
{
  begin_compute(eflag, vflag);
  (this->*compute_kernel)(0, list->inum, atom->f, atom->torque, nullptr);
  if (vflag_fdotr) virial_fdotr_compute();
  end_compute();
}

/* ----------------------------------------------------------------------
   the work of compute() before and after the pair loop, shared with pair
   wetgran/omp
------------------------------------------------------------------------- */

void PairWetgran::begin_compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);
  // Evaluations that do not advance the history (the setup of a run, the analysis computes,
  // single()) reuse the dh/dt of the last step, unless velocities were set anew since
  if (update->setupflag)
    reuse_rates = stored_rates_valid && fix_history && fix_history->velocities_unchanged();
  // grains inserted into an empty box (fix pour): the time step check once they exist
  if (!time_step_checked && atom->natoms > 0) check_time_step();
  if (body_masses_on && neighbor->ago == 0) update_body_masses();
}

void PairWetgran::end_compute()
{
  if (fix_history && update->setupflag == 0) {
    fix_history->history_advanced();
    stored_rates_valid = reuse_rates = true;
  }
}

/* ---------------------------------------------------------------------- */

PairWetgran *PairWetgran::find(Force *force, std::string *keyword)
{
  // pair_match() with exact = 1 compares names, no regex
  for (const char *name : {"wetgran", "wetgran/omp"}) {
    auto *pair = dynamic_cast<PairWetgran *>(force->pair_match(name, 1, 0));
    if (!pair) continue;
    if (keyword) *keyword = name;
    return pair;
  }
  return nullptr;
}

/* ----------------------------------------------------------------------
   errors the kernel raises on one pair (out of line: never taken in a sane run)
------------------------------------------------------------------------- */

void PairWetgran::coincident_centres(int i, int j) const
{
  error->one(FLERR, "Pair wetgran: atoms {} and {} are at the same position at step {}",
             atom->tag[i], atom->tag[j], update->ntimestep);
}

void PairWetgran::non_finite_force(int i, int j, double overlap, double fn) const
{
  error->one(FLERR,
             "Pair wetgran: non-finite force between atoms {} and {} at step {} (overlap {}, "
             "normal force {}); the time step is likely too large for the contact stiffness",
             atom->tag[i], atom->tag[j], update->ntimestep, overlap, fn);
}

/* ----------------------------------------------------------------------
   at the start of each run: the time step against the critical step of the
   stiffest contact (doc/pair_wetgran.rst, "Time step")
------------------------------------------------------------------------- */

void PairWetgran::setup()
{
  // run 0 takes no step
  time_step_checked = check_overlap <= 0.0 || update->nsteps == 0;
  if (!time_step_checked) check_time_step();
}

/* ----------------------------------------------------------------------
   critical steps of the grains present and of the contacts present
   (Wetgran::pair_critical_step, wetgran_timestep.h)
------------------------------------------------------------------------- */

double PairWetgran::critical_time_step(int &ci, int &cj, double overlap_fraction) const
{
  // lightest grain and smallest radius of each type present (`none` where there is none)
  const int ntypes = atom->ntypes;
  const double none = std::numeric_limits<double>::max();
  std::vector<double> local(2 * (ntypes + 1), none), lightest(2 * (ntypes + 1));
  for (int i = 0; i < atom->nlocal; i++) {
    const int t = atom->type[i];
    local[2 * t] = std::min(local[2 * t], atom->rmass[i]);
    local[2 * t + 1] = std::min(local[2 * t + 1], atom->radius[i]);
  }
  MPI_Allreduce(local.data(), lightest.data(), 2 * (ntypes + 1), MPI_DOUBLE, MPI_MIN, world);

  double critical = none;
  ci = cj = 0;
  double overlap = overlap_fraction;
  if (overlap <= 0.0) overlap = check_overlap > 0.0 ? check_overlap : CHECK_OVERLAP;
  const int nt = ntypes + 1;
  for (int i = 1; i <= ntypes; i++) {
    for (int j = i; j <= ntypes; j++) {
      const double mi = lightest[2 * i], mj = lightest[2 * j];
      if (mi == none || mj == none) continue;
      const double ri = lightest[2 * i + 1], rj = lightest[2 * j + 1];
      const double dt = pair_critical_step(params[i * nt + j], normal_law, friction_on, mi, mj, ri,
                                           rj, overlap * pair_diameter(ri, rj));
      if (dt < critical) {
        critical = dt;
        ci = i;
        cj = j;
      }
    }
  }
  return critical;
}

double PairWetgran::contact_critical_step(double overlap_fraction, double &deepest) const
{
  const double none = std::numeric_limits<double>::max();
  double **x = atom->x;
  const double *radius = atom->radius;
  const double *rmass = atom->rmass;
  const int *type = atom->type;
  const int nt = atom->ntypes + 1;
  // local minimum of the critical step, and the largest overlap/d_ij of a contact
  double local[2] = {none, 0.0};
  if (list) {
    for (int ii = 0; ii < list->inum; ii++) {
      const int i = list->ilist[ii];
      const int *jlist = list->firstneigh[i];
      for (int jj = 0; jj < list->numneigh[i]; jj++) {
        const int j = jlist[jj] & NEIGHMASK;
        const double del[3] = {x[j][0] - x[i][0], x[j][1] - x[i][1], x[j][2] - x[i][2]};
        const double ri = radius[i], rj = radius[j];
        const double gap = std::sqrt(dot3(del, del)) - ri - rj;
        if (!in_contact(gap)) continue;
        const double dij = pair_diameter(ri, rj);
        const double fraction = -gap / dij;
        local[1] = std::max(local[1], fraction);
        const double dt =
            pair_critical_step(params[type[i] * nt + type[j]], normal_law, friction_on, rmass[i],
                               rmass[j], ri, rj, std::max(fraction, overlap_fraction) * dij);
        local[0] = std::min(local[0], dt);
      }
    }
  }
  double global[2];
  local[1] = -local[1];    // one MPI_MIN for both
  MPI_Allreduce(local, global, 2, MPI_DOUBLE, MPI_MIN, world);
  deepest = -global[1];
  return global[0];
}

void PairWetgran::check_time_step()
{
  int ci = 0, cj = 0;
  const double critical = critical_time_step(ci, cj);
  if (ci == 0) return;    // no grains yet (fix pour): checked once they are inserted
  time_step_checked = true;

  const double ratio = update->dt / critical;
  const std::string stiffness = normal_law == NormalLaw::HERTZ
      ? fmt::format("Hertz stiffness at overlap/d {}", check_overlap)
      : std::string("linear stiffness");
  if (comm->me == 0 && critical != critical_dt_reported)
    utils::logmesg(lmp,
                   "Pair wetgran: critical time step {:.6g} (types {} {}, {}); dt is {:.3g} of "
                   "it\n",
                   critical, ci, cj, stiffness, ratio);
  critical_dt_reported = critical;
  if (ratio > DT_ERROR_FRACTION)
    error->all(FLERR,
               "Pair wetgran: time step {} is {:.3g} times the critical step {:.6g} of the "
               "stiffest contact (types {} {}): the run would be unstable; reduce dt or the "
               "stiffness (check with pair_style wetgran dtoverlap)",
               update->dt, ratio, critical, ci, cj);
  if (ratio > DT_WARN_FRACTION && comm->me == 0)
    error->warning(FLERR,
                   "Pair wetgran: time step {} exceeds the critical step {:.6g} of the stiffest "
                   "contact (types {} {}, {}); the run is unstable{}",
                   update->dt, critical, ci, cj, stiffness,
                   normal_law == NormalLaw::HERTZ ? " unless overlaps stay smaller" : "");
}

#ifdef WETGRAN_PAIR_HAS_RADII2CUT
/* ----------------------------------------------------------------------
   cutoffs of neighbor multi with collection/interval: the largest range of
   a pair of grains, contact plus the longest bridge
------------------------------------------------------------------------- */

double PairWetgran::atom2cut(int i)
{
  const double r = atom->radius[i];
  return 2.0 * r + rupture_range(r, r);
}

double PairWetgran::radii2cut(double r1, double r2)
{
  return r1 + r2 + rupture_range(r1, r2);
}
#endif

/* ----------------------------------------------------------------------
   longest rupture distance of grains of radii r1, r2 over the wet type pairs
------------------------------------------------------------------------- */

double PairWetgran::rupture_range(double r1, double r2) const
{
  double range = 0.0;
  if (capillary_law == CapillaryLaw::NONE || r1 <= 0.0 || r2 <= 0.0) return range;
  const int ntypes = atom->ntypes;
  for (int i = 1; i <= ntypes; i++)
    for (int j = i; j <= ntypes; j++) {
      const Bridge &b = pair_params(i, j).bridge;
      if (b.wet) range = std::max(range, pair_rupture_distance(b, r1, r2));
    }
  return range;
}

/* ----------------------------------------------------------------------
   what the pair (i, j) exerts now, i owned, j owned or ghost, from the
   stored history, which is read and never advanced; used by single() and
   the analysis computes. After the history fix laid its values out anew
   (a mechanism change, at init) and before the next neighbor build, the
   history comes from the fix's per-atom partner data.
------------------------------------------------------------------------- */

bool PairWetgran::pair_forces(int i, int j, PairForces &out)
{
  std::vector<double> &hist = history_buffer;
  hist.assign(std::max(1, layout.total()), 0.0);
  bool found = !fix_history || layout.total() == 0;
  if (!found && !fix_history->neighbor_values_current()) {
    // laid out anew since the last neighbor build: the per-atom copy holds the history
    const double *src = fix_history->partner_values(i, atom->tag[j]);
    if (src) std::copy_n(src, layout.total(), hist.begin());
    found = true;
  }
  if (!found) {
    // the pair is stored once: under i, or under the owned copy of j (partners are
    // matched by atom ID, since the other one may be a periodic image)
    const tagint *tag = atom->tag;
    for (int pass = 0; pass < 2 && !found; pass++) {
      const int a = pass == 0 ? i : (atom->map_style != Atom::MAP_NONE ? atom->map(tag[j]) : -1);
      const tagint partner = pass == 0 ? tag[j] : tag[i];
      if (a < 0 || a >= atom->nlocal) continue;
      const int jnum = list->numneigh[a];
      const int *jlist = list->firstneigh[a];
      const double *allhistory = fix_history->firstvalue[a];
      for (int jj = 0; jj < jnum && !found; jj++) {
        neighprev = (neighprev + 1) % jnum;
        if (tag[jlist[neighprev] & NEIGHMASK] != partner) continue;
        const double *src = allhistory + layout.total() * neighprev;
        for (int m = 0; m < layout.total(); m++)
          hist[m] = pass == 0 ? src[m] : layout.swapped(m, src[m]);
        found = true;
      }
    }
  }
  out = PairForces();
  const PairParams &p = params[atom->type[i] * (atom->ntypes + 1) + atom->type[j]];
  (this->*single_kernel)(i, j, p, hist.data(), out);
  return found;
}

/* ----------------------------------------------------------------------
   one pair for compute pair/local: svector = F_N, F_Ne, F_cap, |F_T|, gap,
   bridge flag, |Gamma_R|, |Gamma_P|
------------------------------------------------------------------------- */

double PairWetgran::single(int i, int j, int /*itype*/, int /*jtype*/, double rsq,
                           double /*factor_coul*/, double /*factor_lj*/, double &fforce)
{
  PairForces out;
  pair_forces(i, j, out);
  const double r = std::sqrt(rsq);
  svector[0] = out.fn;
  svector[1] = out.fne;
  svector[2] = out.fcap;
  svector[3] = std::sqrt(dot3(out.ft, out.ft));
  svector[4] = r - atom->radius[i] - atom->radius[j];
  svector[5] = out.bridged ? 1.0 : 0.0;
  // the moment on j is Gamma_R (normal to n) + Gamma_P n
  const double pivot = dot3(out.moment, out.n);
  svector[6] = std::sqrt(std::max(0.0, dot3(out.moment, out.moment) - pivot * pivot));
  svector[7] = std::fabs(pivot);
  // force on i is (x_i - x_j) fforce for the normal part
  fforce = out.fn / r;
  return 0.0;
}

/* ----------------------------------------------------------------------
   history seen from j = parity of each slot x history seen from i
------------------------------------------------------------------------- */

void PairWetgran::transfer_history(double *source, double *target, int /*itype*/, int /*jtype*/)
{
  for (int m = 0; m < layout.total(); m++) target[m] = layout.swapped(m, source[m]);
}

/* ---------------------------------------------------------------------- */

void *PairWetgran::extract(const char *str, int &dim)
{
  dim = 2;
  for (auto &a : adapted)
    if (strcmp(str, a.field->adapt) == 0) return (void *) a.values;
  return nullptr;
}

/* ---------------------------------------------------------------------- */

void PairWetgran::write_restart(FILE *fp)
{
  write_restart_settings(fp);
  const int nt = atom->ntypes + 1;
  std::vector<double> buf(packed_size());
  for (int i = 1; i < nt; i++) {
    for (int j = i; j < nt; j++) {
      fwrite(&setflag[i][j], sizeof(int), 1, fp);
      if (!setflag[i][j]) continue;
      pack(adapted_coeff(i, j), buf.data());
      fwrite(buf.data(), sizeof(double), buf.size(), fp);
    }
  }
}

/* ----------------------------------------------------------------------
   the coefficients are checked as pair_coeff checks them: a corrupt record
   is refused, naming the type pair and the value
------------------------------------------------------------------------- */

void PairWetgran::read_restart(FILE *fp)
{
  read_restart_settings(fp);
  allocate();
  const int me = comm->me;
  const int nt = atom->ntypes + 1;
  std::vector<double> buf(packed_size());
  for (int i = 1; i < nt; i++) {
    for (int j = i; j < nt; j++) {
      if (me == 0) utils::sfread(FLERR, &setflag[i][j], sizeof(int), 1, fp, nullptr, error);
      MPI_Bcast(&setflag[i][j], 1, MPI_INT, 0, world);
      if (setflag[i][j] != 0 && setflag[i][j] != 1)
        error->all(FLERR, "Pair wetgran: restart file: types {} {}: corrupt record (flag {})", i,
                   j, setflag[i][j]);
      if (!setflag[i][j]) continue;
      if (me == 0) utils::sfread(FLERR, buf.data(), sizeof(double), buf.size(), fp, nullptr, error);
      MPI_Bcast(buf.data(), buf.size(), MPI_DOUBLE, 0, world);
      Coeff c;
      const std::string invalid = unpack(buf.data(), c);
      if (!invalid.empty())
        error->all(FLERR, "Pair wetgran: restart file: types {} {}: {}", i, j, invalid);
      set_coeff(i, j, c);
    }
  }
}

/* ---------------------------------------------------------------------- */

void PairWetgran::write_restart_settings(FILE *fp)
{
  const int version = RESTART_VERSION, nvalues = packed_size();
  fwrite(&version, sizeof(int), 1, fp);
  fwrite(&nvalues, sizeof(int), 1, fp);
  fwrite(&cutoff_user, sizeof(double), 1, fp);
  fwrite(&check_overlap, sizeof(double), 1, fp);
  const std::string signature = layout.signature();
  const int n = signature.size();
  fwrite(&n, sizeof(int), 1, fp);
  fwrite(signature.data(), sizeof(char), n, fp);
}

/* ---------------------------------------------------------------------- */

void PairWetgran::read_restart_settings(FILE *fp)
{
  int head[2] = {0, 0};    // version, values per type pair
  if (comm->me == 0) utils::sfread(FLERR, head, sizeof(int), 2, fp, nullptr, error);
  MPI_Bcast(head, 2, MPI_INT, 0, world);
  if (head[0] != RESTART_VERSION || head[1] != packed_size())
    error->all(FLERR,
               "Pair wetgran: the restart file holds no pair wetgran record of this version "
               "(version word {:#x}, {} values per type pair; expected {:#x}, {}): written by "
               "another WETGRAN version, or corrupt; write it again with this version",
               static_cast<unsigned>(head[0]), head[1], static_cast<unsigned>(RESTART_VERSION),
               packed_size());
  int n = 0;
  if (comm->me == 0) {
    utils::sfread(FLERR, &cutoff_user, sizeof(double), 1, fp, nullptr, error);
    utils::sfread(FLERR, &check_overlap, sizeof(double), 1, fp, nullptr, error);
    utils::sfread(FLERR, &n, sizeof(int), 1, fp, nullptr, error);
  }
  MPI_Bcast(&cutoff_user, 1, MPI_DOUBLE, 0, world);
  MPI_Bcast(&check_overlap, 1, MPI_DOUBLE, 0, world);
  MPI_Bcast(&n, 1, MPI_INT, 0, world);
  // the checks of pair_style wetgran (settings())
  if (!(cutoff_user >= 0.0) || !(check_overlap >= 0.0 && check_overlap < 1.0) || n < 0 ||
      n > MAX_SIGNATURE)
    error->all(FLERR,
               "Pair wetgran: restart file: corrupt settings (cutoff {}, dtoverlap {}, history "
               "layout of {} characters)",
               cutoff_user, check_overlap, n);
  restart_layout.assign(n, ' ');
  if (comm->me == 0 && n > 0)
    utils::sfread(FLERR, &restart_layout[0], sizeof(char), n, fp, nullptr, error);
  if (n > 0) MPI_Bcast(&restart_layout[0], n, MPI_CHAR, 0, world);
}

/* ----------------------------------------------------------------------
   the Coeff of a type pair with the values fix adapt changes, and setting
   both from one Coeff
------------------------------------------------------------------------- */

Coeff PairWetgran::adapted_coeff(int i, int j) const
{
  Coeff c = coeffs[i * (atom->ntypes + 1) + j];
  for (const auto &a : adapted) a.field->set(c, a.values[i][j]);
  return c;
}

void PairWetgran::set_coeff(int i, int j, const Coeff &c)
{
  const int nt = atom->ntypes + 1;
  coeffs[i * nt + j] = coeffs[j * nt + i] = c;
  for (auto &a : adapted) a.values[i][j] = a.values[j][i] = a.field->get(c);
}

/* ---------------------------------------------------------------------- */

double PairWetgran::memory_usage()
{
  const double nt = atom->ntypes + 1;
  return Pair::memory_usage() +
      nt * nt * (sizeof(Coeff) + sizeof(PairParams) + (adapted.size() + 1) * sizeof(double)) +
      nmax_body * sizeof(double);
}
