/* Hand-built configurations for the tests of the analysis computes (wetgran/contacts,
   wetgran/stress, wetgran/clusters), and access to their outputs on any number of ranks. */
#ifndef WETGRAN_TEST_ANALYSIS_HELPERS_H
#define WETGRAN_TEST_ANALYSIS_HELPERS_H

#include "wetgran_fixture.h"

#include "atom.h"
#include "compute.h"
#include "modify.h"

#include <mpi.h>

#include <string>
#include <vector>

namespace wetgran_test {

struct Grain {
  double x, y, z, d;
};

// Bridges of V_m/d^3 = 1e-3 (so D_r = V_m^(1/3) = 0.1 d) that form at a gap <= 0.05 d: a pair
// is bridged from the start when its gap is below 0.05 d, never between 0.05 d and 0.1 d.
constexpr double CREATION = 0.05 * D;
constexpr double RUPTURE = 0.1 * D;

// Hertz, no damping, no friction, Maugis bridges with the creation distance above
inline std::string analysis_coeff(const std::string &extra = "")
{
  return "normal hertz E 70e9 nu 0.3 " + extra + " capillary maugis gamma " + num(GAMMA) +
      " theta 0 volume " + num(VM) + " creation " + num(CREATION);
}

// Grains created one by one (atom IDs in the given order) in the periodic box
// [0, box[0]) x [0, box[1]) x [0, box[2]), pair wetgran with `coeff`, `extra` commands (e.g.
// the computes), then `run 0`. The processor grid splits x only, so that with 2 ranks the
// boundary between them is the plane x = box[0]/2.
inline void build(Sim &s, const std::vector<Grain> &grains, const double box[3],
                  const std::string &coeff, const std::string &newton, const std::string &extra)
{
  s.cmds("units si\natom_style sphere\natom_modify map array\nboundary p p p\n"
         "comm_modify vel yes\nnewton " +
         newton + "\nprocessors * 1 1\n");
  s.cmd("region box block 0 " + num(box[0]) + " 0 " + num(box[1]) + " 0 " + num(box[2]));
  s.cmd("create_box 1 box");
  for (const auto &g : grains)
    s.cmd("create_atoms 1 single " + num(g.x) + " " + num(g.y) + " " + num(g.z) + " units box");
  for (size_t k = 0; k < grains.size(); k++)
    s.cmd("set atom " + std::to_string(k + 1) + " diameter " + num(grains[k].d));
  s.cmd("set group all density 2460");
  s.cmd("pair_style wetgran");
  s.cmd("pair_coeff * * " + coeff);
  s.cmd("neighbor " + num(0.1 * D) + " bin");
  s.cmd("timestep 1e-9");
  s.cmds(extra);
  s.cmd("run 0 post no");
}

// n grains of diameter D on a circle in the plane z = 10 D of a 20 D box, neighbours
// overlapping by 1e-4 D
inline std::vector<Grain> ring(int n)
{
  const double radius = D * (1 - 1e-4) / (2 * std::sin(PI / n));
  std::vector<Grain> grains;
  for (int k = 0; k < n; k++) {
    const double a = 2 * PI * k / n;
    grains.push_back({10 * D + radius * std::cos(a), 10 * D + radius * std::sin(a), 10 * D, D});
  }
  return grains;
}

// Two grains of diameter 1 at distance 1 along x in lj units: every number exact, so that
// the gap is exactly h = 0, a contact (MODEL 1). `coeff` follows "pair_coeff * *", `extra`
// (e.g. the computes) comes before `run 0`.
inline void touching_pair(Sim &s, const std::string &coeff, const std::string &newton,
                          const std::string &extra)
{
  s.cmds("units lj\natom_style sphere\natom_modify map array\nboundary p p p\n"
         "comm_modify vel yes\nnewton " +
         newton +
         "\nregion box block -5 5 -5 5 -5 5\ncreate_box 1 box\n"
         "create_atoms 1 single 0 0 0 units box\ncreate_atoms 1 single 1 0 0 units box\n"
         "set group all diameter 1\nset group all density 1\npair_style wetgran\n");
  s.cmd("pair_coeff * * " + coeff);
  s.cmds("neighbor 0.1 bin\ntimestep 1e-4\n" + extra);
  s.cmd("run 0 post no");
}

inline LAMMPS_NS::Compute *compute(Sim &s, const std::string &id)
{
  return s.lmp->modify->get_compute_by_id(id);
}

// the global vector, evaluated now
inline std::vector<double> global_vector(Sim &s, const std::string &id)
{
  auto *c = compute(s, id);
  c->compute_vector();
  return std::vector<double>(c->vector, c->vector + c->size_vector);
}

// the global array, evaluated now, row by row
inline std::vector<std::vector<double>> global_array(Sim &s, const std::string &id)
{
  auto *c = compute(s, id);
  c->compute_array();
  std::vector<std::vector<double>> rows;
  for (int r = 0; r < c->size_array_rows; r++)
    rows.emplace_back(c->array[r], c->array[r] + c->size_array_cols);
  return rows;
}

// column `col` (0-based; -1 for a per-atom vector) of a per-atom output, ordered by atom ID,
// gathered over all ranks
inline std::vector<double> per_atom(Sim &s, const std::string &id, int col)
{
  auto *c = compute(s, id);
  c->compute_peratom();
  auto *atom = s.lmp->atom;
  std::vector<double> local(atom->natoms, 0.0), all(atom->natoms, 0.0);
  for (int i = 0; i < atom->nlocal; i++)
    local[atom->tag[i] - 1] = col < 0 ? c->vector_atom[i] : c->array_atom[i][col];
  MPI_Allreduce(local.data(), all.data(), static_cast<int>(all.size()), MPI_DOUBLE, MPI_SUM,
                s.lmp->world);
  return all;
}

// a communicator of this rank alone, for the 1-rank reference inside an MPI test
inline MPI_Comm rank_alone()
{
  int me = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &me);
  MPI_Comm one;
  MPI_Comm_split(MPI_COMM_WORLD, me, 0, &one);
  return one;
}

// Hertz F_Ne at overlap delta for equal grains of diameter D (MODEL 2.1)
inline double hertz_force(double delta)
{
  return E / (1 - NU * NU) / 3 * std::sqrt(D) * std::pow(delta, 1.5);
}

// Maugis F_cap at gap h > 0 for equal grains of diameter D (MODEL 2.3)
inline double maugis_force(double h)
{
  return -F0 * (1 - 1 / std::sqrt(1 + 4 * VM / (PI * D * h * h)));
}

}    // namespace wetgran_test

#endif
