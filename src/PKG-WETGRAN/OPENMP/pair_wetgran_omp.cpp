/* ----------------------------------------------------------------------
   WETGRAN - wet granular materials for LAMMPS
   pair_style wetgran/omp (pair_wetgran_omp.h)
------------------------------------------------------------------------- */

#include "pair_wetgran_omp.h"

#include "atom.h"
#include "comm.h"
#include "fix_omp.h"
#include "neigh_list.h"
#include "suffix.h"
#include "thr_data.h"
#include "timer.h"

#include "omp_compat.h"

#include <exception>

using namespace LAMMPS_NS;

/* ---------------------------------------------------------------------- */

PairWetgranOMP::PairWetgranOMP(LAMMPS *lmp) : PairWetgran(lmp), ThrOMP(lmp, THR_PAIR)
{
  suffix_flag |= Suffix::OMP;
  respa_enable = 0;
}

/* ----------------------------------------------------------------------
   The serial work of pair wetgran (body masses, time step check, history
   bookkeeping) around the pair loop, which the threads share by neighbor
   list entries as the /omp granular styles do: each thread adds forces and
   moments to arrays of its own (summed by reduce_thr), and the history of a
   pair, kept in the entry of its grain i, is touched by one thread only.
   An error raised on a pair in a thread is raised again after the threads
   have joined.
------------------------------------------------------------------------- */

void PairWetgranOMP::compute(int eflag, int vflag)
{
  begin_compute(eflag, vflag);

  const int nall = atom->nlocal + atom->nghost;
  const int nthreads = comm->nthreads;
  const int inum = list->inum;
  std::exception_ptr failure;

#if defined(_OPENMP)
#pragma omp parallel LMP_DEFAULT_NONE LMP_SHARED(eflag, vflag, failure)
#endif
  {
    int ifrom, ito, tid;
    loop_setup_thr(ifrom, ito, tid, inum, nthreads);
    ThrData *thr = fix->get_thr(tid);
    thr->timer(Timer::START);
    ev_setup_thr(eflag, vflag, nall, eatom, vatom, nullptr, thr);
    try {
      (this->*compute_kernel)(ifrom, ito, thr->get_f(), thr->get_torque(), thr);
    } catch (...) {
#if defined(_OPENMP)
#pragma omp critical(wetgran_failure)
#endif
      if (!failure) failure = std::current_exception();
    }
    thr->timer(Timer::PAIR);
    reduce_thr(this, eflag, vflag, thr);
  }
  if (failure) std::rethrow_exception(failure);

  end_compute();
}

/* ---------------------------------------------------------------------- */

void PairWetgranOMP::tally_pair(int i, int j, int nlocal, int newton_pair, double fx, double fy,
                                double fz, double delx, double dely, double delz, ThrData *thr)
{
  ev_tally_xyz_thr(this, i, j, nlocal, newton_pair, 0.0, 0.0, fx, fy, fz, delx, dely, delz, thr);
}

/* ---------------------------------------------------------------------- */

double PairWetgranOMP::memory_usage()
{
  return memory_usage_thr() + PairWetgran::memory_usage();
}
