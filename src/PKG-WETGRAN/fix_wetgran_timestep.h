/* -*- c++ -*- ----------------------------------------------------------
   WETGRAN - wet granular materials for LAMMPS
   fix wetgran/timestep: every N steps, the time step becomes a fraction of
   the critical step of the stiffest contact present (pair wetgran), so that
   it follows the contact stiffness as a sample is loaded or unloaded.
   See doc/fix_wetgran_timestep.rst.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(wetgran/timestep,FixWetgranTimestep);
// clang-format on
#else

#ifndef LMP_FIX_WETGRAN_TIMESTEP_H
#define LMP_FIX_WETGRAN_TIMESTEP_H

#include "fix.h"

namespace LAMMPS_NS {

class FixWetgranTimestep : public Fix {
 public:
  FixWetgranTimestep(class LAMMPS *, int, char **);
  int setmask() override;
  void init() override;
  void setup(int) override;
  void end_of_step() override;
  double compute_scalar() override;
  double compute_vector(int) override;
  void write_restart(FILE *) override;
  void restart(char *) override;

 private:
  void reset_time_step();

  double fraction;       // dt / critical step
  double min_overlap;    // overlap/d_ij below which contacts count as this deep
  double dt_max;         // upper bound of dt (0: none)
  double critical;       // the critical step found at the last reset
  double deepest;        // largest overlap/d_ij of a contact at the last reset
  double dt_set;         // the time step the last reset chose
  bigint last_reset;     // step of the last reset (-1: never)
  class PairWetgran *pair;
};

}    // namespace LAMMPS_NS

#endif
#endif
