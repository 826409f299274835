/* ----------------------------------------------------------------------
   WETGRAN - wet granular materials for LAMMPS
------------------------------------------------------------------------- */

#include "fix_wetgran_history.h"

#include "comm.h"

using namespace LAMMPS_NS;

FixWetgranHistory::FixWetgranHistory(LAMMPS *lmp, int narg, char **arg) :
    FixNeighHistory(lmp, narg, arg), partners_current(true)
{
}

/* ---------------------------------------------------------------------- */

void FixWetgranHistory::pre_exchange()
{
  FixNeighHistory::pre_exchange();
  partners_current = true;
}

/* ---------------------------------------------------------------------- */

void FixWetgranHistory::write_restart(FILE *fp)
{
  if (!partners_current) pre_exchange();
  if (comm->me == 0) {
    int size = 0;
    fwrite(&size, sizeof(int), 1, fp);
  }
}
