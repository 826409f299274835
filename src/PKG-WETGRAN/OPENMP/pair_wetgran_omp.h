/* -*- c++ -*- ----------------------------------------------------------
   WETGRAN - wet granular materials for LAMMPS
   pair_style wetgran/omp: pair wetgran with the pair loop shared among the
   OpenMP threads of each MPI rank, in the convention of LAMMPS' OPENMP
   package (-sf omp, package omp N). See doc/pair_wetgran.rst.
------------------------------------------------------------------------- */

#ifdef PAIR_CLASS
// clang-format off
PairStyle(wetgran/omp,PairWetgranOMP);
// clang-format on
#else

#ifndef LMP_PAIR_WETGRAN_OMP_H
#define LMP_PAIR_WETGRAN_OMP_H

#include "pair_wetgran.h"
#include "thr_omp.h"

namespace LAMMPS_NS {

class PairWetgranOMP : public PairWetgran, public ThrOMP {
 public:
  PairWetgranOMP(class LAMMPS *);

  void compute(int, int) override;
  double memory_usage() override;

 protected:
  void tally_pair(int, int, int, int, double, double, double, double, double, double,
                  ThrData *) override;
};

}    // namespace LAMMPS_NS

#endif
#endif
