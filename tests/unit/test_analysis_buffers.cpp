// The analysis computes pass distinct send and receive buffers to MPI_Allreduce (or
// MPI_IN_PLACE): aliased buffers are undefined behaviour that Open MPI tolerates for one
// value and MPICH aborts on. This file interposes MPI_Allreduce through the MPI profiling
// interface (PMPI) for the whole test binary: every call goes on to PMPI_Allreduce, and calls
// with sendbuf == recvbuf are counted.
#include "test_analysis_helpers.h"

#include <gtest/gtest.h>

#include <mpi.h>

namespace {

long aliased_allreduce = 0;

}    // namespace

extern "C" int MPI_Allreduce(const void *sendbuf, void *recvbuf, int count, MPI_Datatype datatype,
                             MPI_Op op, MPI_Comm comm)
{
  if (sendbuf != MPI_IN_PLACE && sendbuf == recvbuf && count > 0) aliased_allreduce++;
  return PMPI_Allreduce(sendbuf, recvbuf, count, datatype, op, comm);
}

using namespace wetgran_test;

TEST(AnalysisBuffers, NoAliasedAllreduce)
{
  // a wet chain with every compute and table; init() and every evaluation
  const double box[3] = {40 * D, 10 * D, 10 * D};
  std::vector<Grain> grains;
  for (int k = 0; k < 4; k++) grains.push_back({(2 + k * (1 - 1e-4)) * D, 5 * D, 5 * D, D});
  Sim s;
  const long before = aliased_allreduce;
  build(s, grains, box, analysis_coeff(), "on",
        "comm_modify cutoff " + num(2 * D) +
            "\ncompute c all wetgran/contacts\ncompute zh all wetgran/contacts zh 2 0 0.5\n"
            "compute n all wetgran/contacts pnc 3\n"
            "compute f all wetgran/contacts forces 4 -2 2 mean\ncompute st all wetgran/stress\n"
            "compute k all wetgran/clusters\ncompute eq all wetgran/equilibrium");
  const long setup = aliased_allreduce - before;
  global_vector(s, "c");
  for (const char *id : {"zh", "n", "f", "st"}) global_array(s, id);
  global_vector(s, "st");
  global_vector(s, "k");
  global_vector(s, "eq");
  per_atom(s, "c", 0);
  per_atom(s, "k", -1);
  EXPECT_EQ(setup, 0) << "aliased buffers at the setup of the run (compute init)";
  EXPECT_EQ(aliased_allreduce - before - setup, 0) << "aliased buffers in an evaluation";
}
