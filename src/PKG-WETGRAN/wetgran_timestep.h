/* -*- c++ -*- ----------------------------------------------------------
   WETGRAN - wet granular materials for LAMMPS
   The critical time step of Velocity Verlet for one pair of grains
   (doc/pair_wetgran.rst, "Time step"): the normal, sliding and rotation
   modes of the contact. The pair's time step check, fix wetgran/timestep
   and compute wetgran/scales all take it from here.
------------------------------------------------------------------------- */

#ifndef LMP_WETGRAN_TIMESTEP_H
#define LMP_WETGRAN_TIMESTEP_H

#include "wetgran_coeff.h"

namespace LAMMPS_NS {
namespace Wetgran {

  struct PairParams;

  // I = INERTIA_FACTOR m R^2: moment of inertia of a solid sphere (MODEL 1, I = m d^2/10)
  static constexpr double INERTIA_FACTOR = 0.4;

  // Velocity Verlet is stable for an oscillator of angular frequency w (w^2 = K / m) while
  // dt < 2/w, with viscous damping ratio zeta while dt < (2/w)(sqrt(1 + zeta^2) - zeta)
  double oscillator_critical_step(double omega_sq, double zeta);

  // The critical step of a pair of masses mi, mj and radii ri, rj in contact at `overlap`
  // (a length; the Hertz K_N is taken there), the smallest of the modes
  //   normal:   K_N (1/m_ij), damped with zeta (MODEL 2.1, 2.2);
  //   sliding with rolling (friction on): K_T (1/m_ij + R_i^2/I_i + R_j^2/I_j) (MODEL 2.4);
  //   relative rotation (rolling or pivoting springs): max(K_R, K_P) (1/I_i + 1/I_j) (MODEL 2.5)
  double pair_critical_step(const PairParams &p, NormalLaw law, bool friction, double mi, double mj,
                            double ri, double rj, double overlap);

}    // namespace Wetgran
}    // namespace LAMMPS_NS

#endif
