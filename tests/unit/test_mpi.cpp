// MPI invariance: run under `mpirun -np 2`; each test compares a 2-rank run with the same
// run on one rank. Named Mpi* so that the serial ctest entries skip them.
#include "wetgran_fixture.h"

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
