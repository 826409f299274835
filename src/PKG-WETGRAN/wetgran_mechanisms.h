/* -*- c++ -*- ----------------------------------------------------------
   WETGRAN - wet granular materials for LAMMPS
   The mechanisms of the interaction law (MODEL.md section 2), each a small
   named piece the pair kernel adds once the pair geometry is known.
   Convention: n points from i to j; forces and moments are those exerted by
   i on j; F_N > 0 is repulsive.
------------------------------------------------------------------------- */

#ifndef LMP_WETGRAN_MECHANISMS_H
#define LMP_WETGRAN_MECHANISMS_H

#include <cmath>

namespace LAMMPS_NS {
namespace Wetgran {

  static constexpr double LENGTH_TOLERANCE = 1e-15;    // relative, below which lengths are kept

  // MODEL 1: a pair is in contact when its gap h <= 0 (the one definition the pair style and
  // the analysis computes share)
  inline bool in_contact(double gap) { return gap <= 0.0; }

  // MODEL 1: the pair diameter d_ij = 2 d_i d_j / (d_i + d_j), from the radii
  inline double pair_diameter(double ri, double rj) { return 4.0 * ri * rj / (ri + rj); }

  // MODEL 1: the reduced mass mu_ij = m_i m_j / (m_i + m_j)
  inline double reduced_mass(double mi, double mj) { return mi * mj / (mi + mj); }

  // The effective mass of the damping as LAMMPS' pair gran/* and granular take it: m_i, m_j
  // are the masses of the rigid bodies the grains belong to (their own outside a body), and
  // against a frozen grain (fix freeze) the effective mass is the mobile grain's mass
  inline double effective_mass(double mi, double mj, bool frozen_i, bool frozen_j)
  {
    if (frozen_j) return mi;
    if (frozen_i) return mj;
    return reduced_mass(mi, mj);
  }

  struct Elastic {
    double force;        // F_Ne
    double stiffness;    // K_N = dF_Ne/d|h|
  };

  // MODEL 2.1 Hertz: F_Ne = (E~/3) sqrt(d_ij) |h|^(3/2), K_N = (E~/2) sqrt(d_ij) |h|^(1/2);
  // coeff = E~/3
  inline Elastic hertz_normal(double coeff, double dij, double overlap)
  {
    const double s = std::sqrt(dij * overlap);
    return {coeff * s * overlap, 1.5 * coeff * s};
  }

  // MODEL 2.1 linear: F_Ne = K_N |h|
  inline Elastic linear_normal(double kn, double overlap) { return {kn * overlap, kn}; }

  // MODEL 2.2: F_Nv = -gamma_n dh/dt, gamma_n = 2 zeta sqrt(mu_ij K_N)
  inline double normal_damping(double zeta, double meff, double kn, double gap_rate)
  {
    return -2.0 * zeta * std::sqrt(meff * kn) * gap_rate;
  }

  inline double dot3(const double *a, const double *b)
  {
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
  }

  // Objectivity (MODEL 2.4, 2.5): carry a stored tangential vector with the rigid motion of
  // the pair. The tilt of n is followed by projecting onto the current tangent plane, the spin
  // about n by turning it through `spin_angle` = dt n.(omega_i + omega_j)/2 (first order,
  // v + a n x v), both at constant length.
  inline void follow_pair_rotation(double *v, const double *n, double spin_angle)
  {
    const double old_sq = dot3(v, v);
    if (old_sq == 0.0) return;
    const double vn = dot3(v, n);
    const double t[3] = {v[0] - vn * n[0], v[1] - vn * n[1], v[2] - vn * n[2]};
    const double nxt[3] = {n[1] * t[2] - n[2] * t[1], n[2] * t[0] - n[0] * t[2],
                           n[0] * t[1] - n[1] * t[0]};
    for (int k = 0; k < 3; k++) v[k] = t[k] + spin_angle * nxt[k];
    // relative change of the squared length: skipped below a few ulp, where rescaling is noise
    if (vn * vn + spin_angle * spin_angle * old_sq < LENGTH_TOLERANCE * old_sq) return;
    const double new_sq = dot3(v, v);
    if (new_sq > 0.0) {
      const double scale = std::sqrt(old_sq / new_sq);
      for (int k = 0; k < 3; k++) v[k] *= scale;
    }
  }

  // Scale a vector back onto the sphere |v| <= limit (Coulomb, rolling, pivoting limits).
  inline void limit_length(double *v, double limit)
  {
    const double mag_sq = dot3(v, v);
    if (mag_sq > limit * limit) {
      const double scale = limit / std::sqrt(mag_sq);
      for (int k = 0; k < 3; k++) v[k] *= scale;
    }
  }

  // MODEL 2.4: incremental tangential spring dF_T = K_T du_T, du_T = (tangential relative
  // velocity of the contact points) dt, then |F_T| <= mu F_Ne.
  inline void tangential_spring(double *ft, double kt, const double *slip_rate, double dt,
                                double limit)
  {
    const double kt_dt = kt * dt;
    for (int k = 0; k < 3; k++) ft[k] += kt_dt * slip_rate[k];
    limit_length(ft, limit);
  }

  // MODEL 2.5: incremental moment spring dGamma = K dOmega dt, then |Gamma| <= mu F_Ne.
  inline void moment_spring(double *moment, double k, const double *rotation_rate, double dt,
                            double limit)
  {
    const double k_dt = k * dt;
    for (int m = 0; m < 3; m++) moment[m] += k_dt * rotation_rate[m];
    limit_length(moment, limit);
  }

}    // namespace Wetgran
}    // namespace LAMMPS_NS

#endif
