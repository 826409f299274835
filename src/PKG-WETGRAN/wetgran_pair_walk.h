/* -*- c++ -*- ----------------------------------------------------------
   WETGRAN - wet granular materials for LAMMPS
   The pair walk shared by the analysis computes (wetgran/contacts,
   wetgran/stress, wetgran/clusters): every pair of grains of the group
   from an occasional half neighbor list, with the rules that make each
   pair count once whatever the MPI decomposition and newton setting.
------------------------------------------------------------------------- */

#ifndef LMP_WETGRAN_PAIR_WALK_H
#define LMP_WETGRAN_PAIR_WALK_H

#include "atom.h"
#include "comm.h"
#include "compute.h"
#include "error.h"
#include "force.h"
#include "memory.h"
#include "modify.h"
#include "neigh_list.h"
#include "neigh_request.h"
#include "neighbor.h"
#include "pair_hybrid.h"
#include "pair_wetgran.h"
#include "update.h"
#include "wetgran_mechanisms.h"

#include <cmath>
#include <string>

namespace LAMMPS_NS {
namespace Wetgran {

  // One pair of the walk. i is owned, j owned or ghost; n points from i to j.
  struct PairSample {
    int i = 0, j = 0;
    double del[3] = {0.0, 0.0, 0.0};    // x_j - x_i (the image j is)
    double r = 0.0;                     // |x_j - x_i|
    double gap = 0.0;                   // h = r - R_i - R_j
    // this rank adds the pair to global sums: with newton on a half list holds each pair on
    // one rank; with newton off an owned/ghost pair is on both ranks and the rank owning the
    // smaller atom ID takes it
    bool once = true;
    // this rank adds j's per-grain counts: j owned, or a ghost with newton on (the counts of
    // ghosts are then summed into their owners by reverse communication)
    bool tally_j = true;
  };

  // The pair style the analysis computes read: pair_style wetgran, or the one wetgran
  // sub-style of pair hybrid or hybrid/overlay; else an error naming the compute.
  inline PairWetgran *analysis_pair(LAMMPS *lmp, const char *style)
  {
    auto *pair = PairWetgran::find(lmp->force);
    if (!pair)
      lmp->error->all(FLERR,
                      "Compute {} requires pair_style wetgran, alone or as the only wetgran "
                      "sub-style of pair_style hybrid or hybrid/overlay",
                      style);
    if (!lmp->atom->radius_flag)
      lmp->error->all(FLERR, "Compute {} requires atom attribute radius", style);
    if (lmp->atom->map_style == Atom::MAP_NONE)
      lmp->error->all(FLERR, "Compute {} requires an atom map (atom_modify map array or hash)",
                      style);
    return pair;
  }

  // The occasional half list of an analysis compute, requested with the flags of the pair's
  // own request (size, history, and under pair hybrid the type pairs the sub-style skips) so
  // that it becomes a copy of the pair's list: then each pair is visited on the rank where
  // the pair keeps its history, which pair_forces() reads, and only the type pairs the pair
  // computes are visited. (A list built later from moved atoms could, with newton on, give an
  // owned/ghost pair to the other rank.)
  inline NeighRequest *request_pair_list(LAMMPS *lmp, Compute *compute, PairWetgran *pair,
                                         int id = 0)
  {
    int flags = NeighConst::REQ_OCCASIONAL;
    const NeighRequest *pair_request = lmp->neighbor->find_request(pair);
    if (pair_request && pair_request->get_size()) flags |= NeighConst::REQ_SIZE;
    if (lmp->modify->get_fix_by_id(PairWetgran::HISTORY_FIX_ID)) flags |= NeighConst::REQ_HISTORY;
    auto *req = lmp->neighbor->add_request(compute, flags);
    req->set_id(id);
    // under pair hybrid: the type pairs of the wetgran sub-style only, the skip flags that
    // PairHybrid::init_style() gave the sub-style's own request (after init_one() the map
    // also holds the mixed type pairs)
    auto *hybrid = dynamic_cast<PairHybrid *>(lmp->force->pair);
    if (hybrid) {
      const int ntypes = lmp->atom->ntypes;
      auto *iskip = new int[ntypes + 1];
      int **ijskip;
      lmp->memory->create(ijskip, ntypes + 1, ntypes + 1, "wetgran:ijskip");
      std::string keyword;    // wetgran or wetgran/omp
      PairWetgran::find(lmp->force, &keyword);
      bool skip = false;
      for (int j = 0; j <= ntypes; j++) ijskip[0][j] = 0;
      iskip[0] = 0;
      for (int i = 1; i <= ntypes; i++) {
        ijskip[i][0] = 0;
        iskip[i] = 1;
        for (int j = 1; j <= ntypes; j++) {
          ijskip[i][j] = hybrid->check_ijtype(i, j, keyword.data()) ? 0 : 1;
          if (ijskip[i][j])
            skip = true;
          else
            iskip[i] = 0;
        }
      }
      if (skip) {
        req->set_skip(iskip, ijskip);    // the request frees them
      } else {
        delete[] iskip;
        lmp->memory->destroy(ijskip);
      }
    }
    return req;
  }

  // The lists of the walk hold the atom indices of the last neighbor build. write_restart
  // and write_data call init(), then move atoms between ranks and images and rebuild the
  // ghosts without a neighbor build: until the next run the lists index other atoms (LAMMPS'
  // own compute contact/atom then miscounts as well). init_step: the step of the compute's
  // last init(). Refuses a walk between runs on lists built before that init.
  inline void check_lists_current(LAMMPS *lmp, const char *style, const char *id,
                                  bigint init_step)
  {
    const bigint built = lmp->neighbor->lastcall;
    if (lmp->update->whichflag == 0 && built < init_step)
      lmp->error->all(FLERR,
                      "Compute {} {}: the atoms were exchanged (write_restart, write_data) "
                      "after the neighbor lists were last built (step {}); use 'run 0' "
                      "before this compute is evaluated",
                      style, id, built);
  }

  // After a walk, on all ranks: `missing` pairs of this rank had history that pair_forces()
  // did not find (their forces then came from an empty history). Warns on rank 0, once per
  // compute instance (`warned`), when the sum over the ranks is not zero.
  inline void report_missing_history(LAMMPS *lmp, const char *style, const char *id, bigint missing,
                                     bool &warned)
  {
    bigint total = 0;
    MPI_Allreduce(&missing, &total, 1, MPI_LMP_BIGINT, MPI_SUM, lmp->world);
    if (total == 0 || warned) return;
    warned = true;
    if (lmp->comm->me == 0)
      lmp->error->warning(FLERR,
                          "Compute {} {}: the pair history of {} pair(s) was not found on the "
                          "rank that visited them; their forces were evaluated without history "
                          "(warned once)",
                          style, id, total);
  }

  // Largest gap h = r - R_i - R_j at which the pair can exert a force: its rupture distance
  // when the type pair is wet, else 0 (contacts only).
  inline double interaction_range(const PairParams &p, double ri, double rj)
  {
    if (!p.bridge.wet) return 0.0;
    return pair_rupture_distance(p.bridge, ri, rj);
  }

  // The pair can exert a force: in contact (h <= 0, MODEL 1) or within its interaction range
  inline bool within_reach(const PairParams &p, double ri, double rj, double gap)
  {
    return in_contact(gap) || gap <= interaction_range(p, ri, rj);
  }

  // Calls visit(const PairSample &) for every pair of the list with both grains in the group
  // (self images, a grain paired with its own periodic image, are skipped).
  template <typename Visit>
  void walk_pairs(LAMMPS *lmp, NeighList *list, int groupbit, Visit &&visit)
  {
    Atom *atom = lmp->atom;
    const double *const *x = atom->x;
    const double *radius = atom->radius;
    const int *mask = atom->mask;
    const tagint *tag = atom->tag;
    const int nlocal = atom->nlocal;
    const bool newton = lmp->force->newton_pair != 0;

    PairSample s;
    for (int ii = 0; ii < list->inum; ii++) {
      const int i = list->ilist[ii];
      if (!(mask[i] & groupbit)) continue;
      const int *jlist = list->firstneigh[i];
      const int jnum = list->numneigh[i];
      for (int jj = 0; jj < jnum; jj++) {
        const int j = jlist[jj] & NEIGHMASK;
        if (!(mask[j] & groupbit)) continue;
        if (tag[i] == tag[j]) continue;
        s.i = i;
        s.j = j;
        for (int k = 0; k < 3; k++) s.del[k] = x[j][k] - x[i][k];
        s.r = std::sqrt(s.del[0] * s.del[0] + s.del[1] * s.del[1] + s.del[2] * s.del[2]);
        s.gap = s.r - radius[i] - radius[j];
        s.once = newton || j < nlocal || tag[i] < tag[j];
        s.tally_j = newton || j < nlocal;
        visit(static_cast<const PairSample &>(s));
      }
    }
  }

}    // namespace Wetgran
}    // namespace LAMMPS_NS

#endif
