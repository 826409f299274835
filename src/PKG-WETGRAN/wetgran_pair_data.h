/* -*- c++ -*- ----------------------------------------------------------
   WETGRAN - wet granular materials for LAMMPS
   The values the pair law of pair_style wetgran works on (MODEL.md section 2):
   the constants of a type pair (PairParams), what it reads once per force
   evaluation (KernelInputs), the masses of a pair, the geometry and relative
   motion of an interacting pair (PairMotion) and what the pair exerts
   (PairForces).
------------------------------------------------------------------------- */

#ifndef LMP_WETGRAN_PAIR_DATA_H
#define LMP_WETGRAN_PAIR_DATA_H

#include "wetgran_capillary.h"
#include "wetgran_history.h"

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

  // What the pair law reads besides the values of one pair, fetched once per force evaluation
  // into a local of the kernel (where no store of the pair loop can alias it): the per-atom
  // arrays, the history slots, the step and the cell's strain rate.
  struct KernelInputs {
    const double *const *v;
    const double *const *omega;
    const double *radius;
    const double *rmass;
    // kernels with BODY_MASS: the mass of the rigid body of each owned and ghost grain (0
    // outside a body), and the grains of fix freeze groups (mask & frozen_bit)
    const double *body_mass;
    const int *mask;
    int frozen_bit;
    HistoryLayout::Offsets slots;
    double dt;                         // the step the history advances by (0: only read)
    bool advance;                      // the history advances (not during setup or single())
    bool reuse_rates;                  // an evaluation that does not advance reuses dh/dt
    const double *cell_strain_rate;    // (dL/dt)/L of fix wetgran/cell per axis, or null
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
    double gap_rate = 0.0;                    // dh/dt = vrel.n
    const double *wi = nullptr, *wj = nullptr;    // angular velocities
    double wsum[3] = {0.0, 0.0, 0.0};             // omega_i + omega_j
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
}    // namespace LAMMPS_NS

#endif
