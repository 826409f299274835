/* -*- c++ -*- ----------------------------------------------------------
   WETGRAN - wet granular materials for LAMMPS
   Per-pair history of pair wetgran: fix NEIGH_HISTORY with a restart that
   keeps history of pairs with ghost atoms.

   write_restart first migrates atoms and rebuilds the ghosts, then
   FixNeighHistory::write_restart() copies the history out of the neighbor
   list again; that list still indexes the old ghosts, so partners of ghost
   atoms get the wrong IDs and their history is lost (LAMMPS 4Feb2025). Here
   the copy is made only when the per-atom partner data is out of date, i.e.
   the pair has advanced the history since the last copy.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(NEIGH_HISTORY/WETGRAN,FixWetgranHistory);
// clang-format on
#else

#ifndef LMP_FIX_WETGRAN_HISTORY_H
#define LMP_FIX_WETGRAN_HISTORY_H

#include "fix_neigh_history.h"

namespace LAMMPS_NS {

class FixWetgranHistory : public FixNeighHistory {
 public:
  FixWetgranHistory(class LAMMPS *, int, char **);

  void pre_exchange() override;
  void write_restart(FILE *) override;

  // the pair advanced the history stored in the neighbor list
  void history_advanced() { partners_current = false; }

 private:
  bool partners_current;    // per-atom partner data holds the latest history
};

}    // namespace LAMMPS_NS

#endif
#endif
