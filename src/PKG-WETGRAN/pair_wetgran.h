/* -*- c++ -*- ----------------------------------------------------------
   WETGRAN - wet granular materials for LAMMPS
   pair_style wetgran: contact elasticity (Hertz or linear), normal damping,
   Coulomb friction, rolling/pivoting resistance and hysteretic capillary
   bridges (MODEL.md section 2). See doc/pair_wetgran.rst.
------------------------------------------------------------------------- */

#ifdef PAIR_CLASS
// clang-format off
PairStyle(wetgran,PairWetgran);
// clang-format on
#else

#ifndef LMP_PAIR_WETGRAN_H
#define LMP_PAIR_WETGRAN_H

#include "atom.h"
#include "pair.h"
#include "wetgran_capillary.h"
#include "wetgran_coeff.h"
#include "wetgran_history.h"
#include "wetgran_pair_data.h"

#include <string>
#include <vector>

// the per-pair law is inlined into the neighbor loop of each kernel
#if defined(__GNUC__) || defined(__clang__)
#define WETGRAN_INLINE inline __attribute__((always_inline))
#else
#define WETGRAN_INLINE inline
#endif

namespace LAMMPS_NS {

class ThrData;    // the thread data of the OPENMP package (pair wetgran/omp)

class PairWetgran : public Pair {
 public:
  PairWetgran(class LAMMPS *);
  ~PairWetgran() override;

  void compute(int, int) override;
  void settings(int, char **) override;
  void coeff(int, char **) override;
  void init_style() override;
  double init_one(int, int) override;
  double single(int, int, int, int, double, double, double, double &) override;
  void *extract(const char *, int &) override;
  void transfer_history(double *, double *, int, int) override;
  void setup() override;
#ifdef WETGRAN_PAIR_HAS_RADII2CUT
  double atom2cut(int) override;
  double radii2cut(double, double) override;
#endif

  int pack_forward_comm(int, int *, double *, int, int *) override;
  void unpack_forward_comm(int, int, double *) override;

  void write_restart(FILE *) override;
  void read_restart(FILE *) override;
  void write_restart_settings(FILE *) override;
  void read_restart_settings(FILE *) override;
  double memory_usage() override;

  // What the pair (i, j) exerts now (i owned, j owned or ghost), from the stored history;
  // n points from i to j, forces and moments are those on j. Returns false when the pair
  // has history but this rank's neighbor list does not hold the pair (then none is used).
  bool pair_forces(int i, int j, Wetgran::PairForces &out);
  Wetgran::KernelInputs kernel_inputs(bool) const;
  // the constants of a type pair (valid after init)
  const Wetgran::PairParams &pair_params(int itype, int jtype) const
  {
    return params[itype * (atom->ntypes + 1) + jtype];
  }

  Wetgran::CapillaryLaw capillary() const
  {
    return capillary_law;
  }
  // Critical time step of the stiffest contact among the grains present (doc: "Time step"),
  // Hertz stiffness at overlap/d_ij = overlap_fraction (0: the dtoverlap value), and the type
  // pair it belongs to; the largest double when there are no grains. Collective.
  double critical_time_step(int &itype, int &jtype, double overlap_fraction = 0.0) const;
  // Critical time step of the stiffest contact present now (pairs of the pair's neighbor
  // list with h <= 0), Hertz stiffness at each contact's overlap but at least
  // overlap_fraction d_ij; the largest double when there is no contact. deepest: the largest
  // overlap/d_ij of a contact (0 when none). Collective.
  double contact_critical_step(double overlap_fraction, double &deepest) const;

  static constexpr const char *HISTORY_FIX_ID = "WETGRAN_HISTORY";    // stable across restarts

  // pair_style wetgran or its threaded variant wetgran/omp, alone or as the one such
  // sub-style of pair_style hybrid or hybrid/overlay; null where there is none. keyword: the
  // style's name there (the sub-style keyword under hybrid).
  static PairWetgran *find(class Force *, std::string *keyword = nullptr);

 protected:
  void allocate();
  void update_radius_range();
  double bridge_range(int, int);
  double rupture_range(double, double) const;
  void update_history_fix();
  void check_time_step();
  void find_rigid_and_frozen();
  void update_body_masses();
  Wetgran::Coeff adapted_coeff(int, int) const;
  void set_coeff(int, int, const Wetgran::Coeff &);
  [[noreturn]] void coincident_centres(int, int) const;
  [[noreturn]] void non_finite_force(int, int, double, double) const;

  void begin_compute(int, int);
  void end_compute();
  template <Wetgran::NormalLaw NORMAL, Wetgran::CapillaryLaw CAPILLARY, bool FRICTION, bool RPR,
            bool BODY_MASS>
  void eval(int, int, double *const *, double *const *, ThrData *);
  // the virial of one pair (ev_tally_xyz; pair wetgran/omp: per thread)
  virtual void tally_pair(int, int, int, int, double, double, double, double, double, double,
                          ThrData *);

  template <Wetgran::NormalLaw NORMAL, Wetgran::CapillaryLaw CAPILLARY, bool FRICTION, bool RPR,
            bool BODY_MASS>
  WETGRAN_INLINE void interact(int, int, const double *, double, const Wetgran::KernelInputs &,
                               const Wetgran::PairParams &, double *, Wetgran::PairForces &) const;

  // the mechanisms interact() adds to `out` (MODEL 2.1-2.5)
  template <Wetgran::NormalLaw NORMAL>
  WETGRAN_INLINE double add_normal(const Wetgran::KernelInputs &, const Wetgran::PairMotion &,
                                   const Wetgran::PairParams &, const Wetgran::PairMasses &, double,
                                   double *, Wetgran::PairForces &) const;
  template <Wetgran::CapillaryLaw CAPILLARY>
  WETGRAN_INLINE void add_capillary(const Wetgran::PairMotion &, const Wetgran::Bridge &, double,
                                    Wetgran::PairForces &) const;
  template <Wetgran::NormalLaw NORMAL>
  WETGRAN_INLINE void add_tangential(const Wetgran::KernelInputs &, const Wetgran::PairMotion &,
                                     const Wetgran::PairParams &, double, double, double *,
                                     Wetgran::PairForces &) const;
  WETGRAN_INLINE void add_rolling_pivoting(const Wetgran::KernelInputs &,
                                           const Wetgran::PairMotion &, const Wetgran::PairParams &,
                                           double *, Wetgran::PairForces &) const;

  template <Wetgran::NormalLaw NORMAL, Wetgran::CapillaryLaw CAPILLARY, bool FRICTION, bool RPR,
            bool BODY_MASS>
  void single_pair(int, int, const Wetgran::PairParams &, double *, Wetgran::PairForces &) const;

  // the kernel is chosen once per run: normal law x capillary law x friction x RPR x the
  // effective mass of rigid bodies and frozen grains
  template <Wetgran::NormalLaw NORMAL> void bind_capillary();
  template <Wetgran::NormalLaw NORMAL, Wetgran::CapillaryLaw CAPILLARY> void bind_friction();
  template <Wetgran::NormalLaw NORMAL, Wetgran::CapillaryLaw CAPILLARY, bool FRICTION>
  void bind_rpr();
  template <Wetgran::NormalLaw NORMAL, Wetgran::CapillaryLaw CAPILLARY, bool FRICTION, bool RPR>
  void bind_kernels();

  using ComputeKernel = void (PairWetgran::*)(int, int, double *const *, double *const *,
                                              ThrData *);
  using SingleKernel = void (PairWetgran::*)(int, int, const Wetgran::PairParams &, double *,
                                             Wetgran::PairForces &) const;
  ComputeKernel compute_kernel;
  SingleKernel single_kernel;

  double cutoff_user;             // pair_style cutoff, 0 = derived from radii and D_r
  double check_overlap;           // overlap/d_ij at which the time step check takes the Hertz K_N
  double critical_dt_reported;    // the last critical time step written to the log
  bool time_step_checked;         // in this run

  std::vector<Wetgran::Coeff> coeffs;         // [i*(ntypes+1)+j], as given by pair_coeff
  std::vector<Wetgran::PairParams> params;    // [i*(ntypes+1)+j], derived in init_one
  // the fields fix adapt may change (CoeffField::adapt), each a per type pair array
  // [i][j] that extract() hands out; coeffs holds the values pair_coeff gave
  struct Adapted {
    const Wetgran::CoeffField *field;
    double **values;
  };
  std::vector<Adapted> adapted;
  double **cut;

  Wetgran::NormalLaw normal_law;
  Wetgran::CapillaryLaw capillary_law;
  bool friction_on, rpr_on, damping_on;
  Wetgran::HistoryLayout layout;
  std::string restart_layout;       // history layout stored in the restart file, if any
  std::string history_signature;    // layout of the values the history fix holds
  bool stored_rates_valid;          // the history holds the dh/dt of the last step of a run
  bool reuse_rates;                 // this setup reuses them (velocities unchanged since)

  std::vector<double> minrad, maxrad;    // radius range of each type
  double smallest_radius;                // over all grains (scaled meniscus volume)
  bool warned_long_bridge;               // D_r > R was reported
  bool warned_serial_suffix;             // suffix omp without pair wetgran/omp was reported

  // effective mass of the damping as pair gran/* take it (doc: "Rigid bodies and frozen
  // grains"): the rigid-body fix, the group bits of the fix freeze groups, and the mass of
  // the body of each owned and ghost grain (0 outside a body), updated at each neighbor build
  class Fix *fix_rigid;
  int frozen_bit;
  bool body_masses_on;    // the BODY_MASS kernels: a rigid-body fix or a fix freeze
  double *body_mass;
  int nmax_body;

  class FixWetgranHistory *fix_history;
  const double *cell_strain_rate;        // (dL/dt)/L of fix wetgran/cell per axis, or null
  int neighprev;                         // pair_forces(): where the last partner was found
  std::vector<double> history_buffer;    // pair_forces(): the history of one pair
};

}    // namespace LAMMPS_NS

#endif
#endif
