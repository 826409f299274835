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

#include <string>
#include <vector>

// the per-pair law is inlined into the neighbor loop of each kernel
#if defined(__GNUC__) || defined(__clang__)
#define WETGRAN_INLINE inline __attribute__((always_inline))
#else
#define WETGRAN_INLINE inline
#endif

namespace LAMMPS_NS {

namespace Wetgran {
  // Per type pair constants the kernel reads, derived in init_one() from the Coeff of
  // pair_coeff and the adaptable arrays (surface tension, damping, friction).
  struct PairParams {
    double hertz = 0.0;       // E~/3 with E~ = E/(1 - nu^2): F_Ne = hertz sqrt(d_ij) |h|^(3/2)
    double kn = 0.0;          // K_N of the linear law
    double damping = 0.0;     // zeta
    double mu = 0.0;          // Coulomb coefficient (0 without friction)
    double kt_ratio = 0.0;    // K_T/K_N (Hertz, or linear with ktratio)
    double kt = 0.0;          // K_T of the linear law
    double mu_roll = 0.0, k_roll = 0.0;
    double mu_pivot = 0.0, k_pivot = 0.0;
    Bridge bridge;
  };

  // The per-atom arrays the pair law reads, fetched once per force evaluation.
  struct GrainArrays {
    const double *const *v;
    const double *const *omega;
    const double *radius;
    const double *rmass;
    // kernels with BODY_MASS: the mass of the rigid body of each owned and ghost grain (0
    // outside a body), and the grains of fix freeze groups (mask & frozen_bit)
    const double *body_mass;
    const int *mask;
    int frozen_bit;
  };

  // The masses of a pair for its damping (Wetgran::effective_mass): of the grains or of the
  // rigid bodies they belong to, and whether each grain is frozen (fix freeze).
  struct PairMasses {
    double i, j;
    bool frozen_i, frozen_j;
  };

  // The geometry and relative motion of one interacting pair, found once by the kernel and
  // read by each mechanism.
  struct PairMotion {
    double ri = 0.0, rj = 0.0;
    double rsq = 0.0, r = 0.0, rinv = 0.0;    // |x_j - x_i|^2, |x_j - x_i|, 1/|x_j - x_i|
    double gap = 0.0;                         // h
    bool contact = false;                     // h <= 0
    double dij = 0.0;                         // d_ij
    double vrel[3] = {0.0, 0.0, 0.0};         // v_j - v_i, with the affine cell motion
    const double *wi = nullptr, *wj = nullptr;    // angular velocities
    double dt = 0.0;      // the step the history advances by (0 where it is only read)
    double spin = 0.0;    // dt n.(omega_i + omega_j)/2, the spin of the pair about n
  };

  // What one pair exerts, as computed by the kernel and reported by single().
  struct PairForces {
    double fn = 0.0;                       // total normal force F_N (positive = repulsive)
    double fne = 0.0;                      // elastic normal force F_Ne
    double fcap = 0.0;                     // capillary force F_cap (<= 0)
    double overlap = 0.0;                  // -h in contact, else 0
    double arm_i = 0.0, arm_j = 0.0;       // lever arms of F_T: centres to the contact plane
    double n[3] = {0.0, 0.0, 0.0};         // unit vector from i to j
    double ft[3] = {0.0, 0.0, 0.0};        // tangential force on j
    double moment[3] = {0.0, 0.0, 0.0};    // rolling + pivoting moment on j
    bool bridged = false;
    bool interacting = false;    // in contact or bridged
  };
}    // namespace Wetgran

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
  Wetgran::GrainArrays grain_arrays() const;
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

  template <Wetgran::NormalLaw NORMAL, Wetgran::CapillaryLaw CAPILLARY, bool FRICTION, bool RPR,
            bool BODY_MASS>
  void eval(int, int);

  template <Wetgran::NormalLaw NORMAL, Wetgran::CapillaryLaw CAPILLARY, bool FRICTION, bool RPR,
            bool BODY_MASS>
  WETGRAN_INLINE void interact(int, int, const double *, double, const Wetgran::GrainArrays &,
                               const Wetgran::PairParams &, double *, bool,
                               Wetgran::PairForces &) const;

  // the mechanisms interact() adds to `out` (MODEL 2.1-2.5)
  template <Wetgran::NormalLaw NORMAL>
  WETGRAN_INLINE double add_normal(const Wetgran::PairMotion &, const Wetgran::PairParams &,
                                   const Wetgran::PairMasses &, double, double *, bool,
                                   Wetgran::PairForces &) const;
  template <Wetgran::CapillaryLaw CAPILLARY>
  WETGRAN_INLINE void add_capillary(const Wetgran::PairMotion &, const Wetgran::Bridge &, double,
                                    Wetgran::PairForces &) const;
  template <Wetgran::NormalLaw NORMAL>
  WETGRAN_INLINE void add_tangential(const Wetgran::PairMotion &, const Wetgran::PairParams &,
                                     double, double, double *, bool, Wetgran::PairForces &) const;
  WETGRAN_INLINE void add_rolling_pivoting(const Wetgran::PairMotion &,
                                           const Wetgran::PairParams &, double *, bool,
                                           Wetgran::PairForces &) const;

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

  using ComputeKernel = void (PairWetgran::*)(int, int);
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
