// MPI invariance: run under `mpirun -np 2`; each test compares a 2-rank run with the same
// run on one rank. Named Mpi* so that the serial ctest entries skip them.
#include "wetgran_fixture.h"

#include "lammps.h"

#include <gtest/gtest.h>

using namespace wetgran_test;

namespace {

std::vector<double> run_gas(MPI_Comm comm, const std::string &newton, int steps,
                            const std::string &extra = "")
{
  Sim s(comm);
  wet_gas(s, newton);
  if (!extra.empty()) s.cmds(extra);
  s.cmd("run " + std::to_string(steps));
  return state(s);
}

MPI_Comm self_comm()
{
  int me = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &me);
  MPI_Comm one;
  MPI_Comm_split(MPI_COMM_WORLD, me, 0, &one);
  return one;
}

// the wet gas on both ranks against the same run on each rank alone
double two_ranks_against_one(const std::string &newton, const std::string &extra = "")
{
  const auto two = run_gas(MPI_COMM_WORLD, newton, 3000, extra);
  MPI_Comm one = self_comm();
  const auto single = run_gas(one, newton, 3000, extra);
  MPI_Comm_free(&one);
  return state_difference(two, single);
}

}    // namespace

TEST(Mpi, TwoRanksMatchOneRank)
{
  int nprocs = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &nprocs);
  ASSERT_EQ(nprocs, 2) << "run under mpirun -np 2";
  for (const std::string newton : {"on", "off"})
    EXPECT_LT(two_ranks_against_one(newton), 1e-9) << "newton " << newton;
}

TEST(Mpi, HistoryMigratesBetweenRanks)
{
  // grains drift through the processor boundary while bridged and sliding
  EXPECT_LT(two_ranks_against_one("on", "velocity all set 1.5 0 0 sum yes units box"), 1e-9);
}

TEST(Mpi, CellCompressionTwoRanksMatchOneRank)
{
  EXPECT_LT(two_ranks_against_one("on", "fix cell all wetgran/cell iso 2e4"), 1e-9);
}

TEST(Mpi, MechanismChangeBetweenRunsTwoRanksMatchOneRank)
{
  // the history re-laid out between runs (wet -> dry with rolling -> all again) on each rank,
  // with pairs across the processor boundary, then a restart written after the change
  const std::string file = ::testing::TempDir() + "wetgran_mpi_switch.bin";
  auto run = [&](MPI_Comm comm, bool restart) {
    Sim s(comm);
    if (!restart) {
      wet_gas(s, "on");
      s.cmd("run 1500");
      s.cmd("pair_coeff * * normal hertz E 70e9 nu 0.3 damping 0.3 friction 0.3 rolling " +
            num(0.02 * D) + " k 1e-6");
      s.cmd("run 700");
      s.cmd("pair_coeff * * " + full_physics_coeff());
      s.cmd("run 700");
      s.cmd("write_restart " + file);
    } else {
      read_wet_gas(s, file);
    }
    s.cmd("run 600");
    return state(s);
  };
  int me = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &me);
  const auto two = run(MPI_COMM_WORLD, false);
  const auto two_restarted = run(MPI_COMM_WORLD, true);
  MPI_Comm one = self_comm();
  const auto single = me == 0 ? run(one, false) : two;
  MPI_Comm_free(&one);
  EXPECT_LT(state_difference(two, single), 1e-9);
  EXPECT_LT(state_difference(two_restarted, two), 1e-9);
  MPI_Barrier(MPI_COMM_WORLD);
  if (me == 0) std::remove(file.c_str());
}

TEST(Mpi, TimestepFixTwoRanksMatchOneRank)
{
  // the smallest critical step over both ranks' contacts (fraction 0.07: dt near the 1e-8 s of
  // the other tests, which keeps the gas within 1e-9 of the one-rank run for 3000 steps)
  EXPECT_LT(two_ranks_against_one("on", "fix dt all wetgran/timestep 10 fraction 0.07"), 1e-9);
}

TEST(Mpi, TwoRanksTimesTwoThreadsMatchOneRank)
{
  // pair wetgran/omp on 2 ranks x 2 threads against pair wetgran on one rank
  if (!LAMMPS_NS::LAMMPS::is_installed_pkg("OPENMP"))
    GTEST_SKIP() << "LAMMPS without the OPENMP package";
  std::vector<double> hybrid;
  {
    Sim s(MPI_COMM_WORLD);
    s.cmds("package omp 2\nsuffix omp\n");
    wet_gas(s, "on");
    s.cmd("velocity all set 1.5 0 0 sum yes units box");
    s.cmd("run 3000");
    hybrid = state(s);
  }
  MPI_Comm one = self_comm();
  const auto single = run_gas(one, "on", 3000, "velocity all set 1.5 0 0 sum yes units box");
  MPI_Comm_free(&one);
  EXPECT_LT(state_difference(hybrid, single), 1e-9);
}
