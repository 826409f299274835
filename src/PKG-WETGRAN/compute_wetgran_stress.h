/* -*- c++ -*- ----------------------------------------------------------
   WETGRAN - wet granular materials for LAMMPS
   compute wetgran/stress: the pair (virial) stress split into contacts and
   distant pairs and into capillary, normal elastic, normal viscous and
   tangential parts, with the fabric tensor of the contact normals
   (MODEL.md section 7). See doc/compute_wetgran_stress.rst.
------------------------------------------------------------------------- */

#ifdef COMPUTE_CLASS
// clang-format off
ComputeStyle(wetgran/stress,ComputeWetgranStress);
// clang-format on
#else

#ifndef LMP_COMPUTE_WETGRAN_STRESS_H
#define LMP_COMPUTE_WETGRAN_STRESS_H

#include "compute.h"

namespace LAMMPS_NS {

class ComputeWetgranStress : public Compute {
 public:
  ComputeWetgranStress(class LAMMPS *, int, char **);
  ~ComputeWetgranStress() override;
  void init() override;
  void init_list(int, class NeighList *) override;
  void compute_vector() override;
  void compute_array() override;

  // rows of the global array (columns: xx, yy, zz, xy, xz, yz)
  enum Part { TOTAL, CONTACT, DISTANT, CAPILLARY, ELASTIC, VISCOUS, TANGENTIAL, NPARTS };
  // the global vector
  enum Value {
    FABRIC_XX,               // fabric tensor <n_a n_b> over contacts: xx, yy, zz, xy, xz, yz
    FABRIC_PRINCIPAL = 6,    // its eigenvalues, largest first (3 values)
    N_CONTACTS = 9,          // contacts the fabric is built from
    MEAN_STRESS,             // (sigma_xx + sigma_yy + sigma_zz)/3 of the total
    NVALUES
  };
  static constexpr int NCOMP = 6;    // tensor components stored

 private:
  bigint init_step = -1;    // step of the last init() (check_lists_current)
  void evaluate();

  class PairWetgran *pair;
  class NeighList *list;
  bool history_warned;    // the warning on pairs without history was given
  double *values;
  double **parts;
};

}    // namespace LAMMPS_NS

#endif
#endif
