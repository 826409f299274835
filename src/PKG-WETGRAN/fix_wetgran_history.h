/* -*- c++ -*- ----------------------------------------------------------
   WETGRAN - wet granular materials for LAMMPS
   Per-pair history of pair wetgran: fix NEIGH_HISTORY with
   - a restart that keeps history of pairs with ghost atoms: write_restart
     first migrates atoms and rebuilds the ghosts, then
     FixNeighHistory::write_restart() copies the history out of the neighbor
     list again; that list still indexes the old ghosts, so partners of ghost
     atoms get the wrong IDs and their history is lost (LAMMPS 4Feb2025).
     Here the copy is made only when the per-atom partner data is out of
     date, i.e. the pair has advanced the history since the last copy;
   - a new layout of its values when the pair's enabled mechanisms change;
     the per-neighbor copy (firstvalue) then points into freed pages until
     the next neighbor build, and the values are read from the per-atom
     partner data instead (partner_values());
   - a fingerprint of the velocities at the end of a run (and in restart
     files), by which the pair tells whether they were set anew since.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(NEIGH_HISTORY/WETGRAN,FixWetgranHistory);
// clang-format on
#else

#ifndef LMP_FIX_WETGRAN_HISTORY_H
#define LMP_FIX_WETGRAN_HISTORY_H

#include "fix_neigh_history.h"

#include <array>
#include <vector>

namespace LAMMPS_NS {

class FixWetgranHistory : public FixNeighHistory {
 public:
  FixWetgranHistory(class LAMMPS *, int, char **);

  void pre_exchange() override;
  void post_neighbor() override;
  void post_run() override;
  void write_restart(FILE *) override;
  void restart(char *) override;

  // the pair advanced the history stored in the neighbor list
  void history_advanced() { partners_current = rates_recorded = false; }

  // Lay the stored values out anew, `values` per pair: value m comes from value source[m]
  // of the current layout, or is zero where source[m] < 0. Between runs only.
  void relayout(int values, const std::vector<int> &source);

  // firstflag/firstvalue hold the history in the current layout (false from relayout() to
  // the next neighbor build, when they point into freed pages)
  bool neighbor_values_current() const { return !neighbor_values_stale; }

  // The values of the pair (i, the grain of ID `partner_tag`) seen from i, from the per-atom
  // partner data (i owned); null when the pair has no history. Valid between runs only.
  const double *partner_values(int i, tagint partner_tag) const;

  // the velocities and angular velocities are those of the last step that advanced the
  // history (the end of the last run with steps, or the restart file; true if unknown)
  bool velocities_unchanged() const;

 private:
  // per component weighted sums of v and omega, and of their magnitudes
  using Fingerprint = std::array<double, 4>;
  Fingerprint fingerprint() const;

  bool partners_current;         // per-atom partner data holds the latest history
  bool neighbor_values_stale;    // relayout() since the last neighbor build
  bool rates_recorded;           // `last` is the fingerprint of the last step that advanced it
  bool have_fingerprint;
  Fingerprint last;
};

}    // namespace LAMMPS_NS

#endif
#endif
