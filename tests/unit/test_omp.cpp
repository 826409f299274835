// pair wetgran/omp (the OPENMP package's threads) against pair wetgran: the same trajectory to
// round-off (the threads only change the order in which forces are summed), the same pair
// history, newton on and off, 1-4 threads, restarts across the two styles, and the warning
// where a suffix asks for a variant this build lacks. Named Omp* (serial ctest entries); the
// Mpi* test of 2 ranks x 2 threads is in test_mpi.cpp.
#include "wetgran_fixture.h"

#include "force.h"
#include "lammps.h"
#include "pair.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <string>

using namespace wetgran_test;

namespace {

// skips where the LAMMPS of the tests has no OPENMP package (then pair wetgran/omp is not
// built); where it has, the style must be there
bool openmp_built()
{
  const bool installed = LAMMPS_NS::LAMMPS::is_installed_pkg("OPENMP");
  EXPECT_EQ(installed, WETGRAN_LAMMPS_OPENMP == 1)
      << "the OPENMP package of the LAMMPS the tests link against";
  return installed;
}

// the wet gas of wet_gas() with `threads` OpenMP threads and the omp suffix on (every style
// that has an /omp variant uses it, as with -sf omp -pk omp N)
void threaded_gas(Sim &s, int threads, const std::string &newton = "on")
{
  s.cmd("package omp " + std::to_string(threads));
  s.cmd("suffix omp");
  wet_gas(s, newton);
}

// history-derived sums of the pair/local quantities of single(): forces, the bridge flag,
// the tangential spring, the rolling and pivoting moments
std::vector<double> pair_sums(Sim &s)
{
  s.cmd("compute pl all pair/local p1 p4 p5 p6 p7 p8");
  s.cmd("compute sums all reduce sum c_pl[1] c_pl[2] c_pl[3] c_pl[4] c_pl[5] c_pl[6] inputs local");
  s.cmd("run 0");
  std::vector<double> sums;
  for (int k = 1; k <= 6; k++) sums.push_back(s.eval("c_sums[" + std::to_string(k) + "]"));
  s.cmd("uncompute sums");
  s.cmd("uncompute pl");
  return sums;
}

double largest_relative(const std::vector<double> &a, const std::vector<double> &b)
{
  double worst = 0;
  for (size_t k = 0; k < a.size(); k++)
    worst = std::max(worst, std::fabs(a[k] - b[k]) / std::max(std::fabs(a[k]), 1e-300));
  return worst;
}

}    // namespace

TEST(Omp, ThreadedStyleIsChosenBySuffix)
{
  if (!openmp_built()) GTEST_SKIP() << "LAMMPS without the OPENMP package";
  Sim s;
  threaded_gas(s, 2);
  EXPECT_STREQ(s.lmp->force->pair_style, "wetgran/omp");
}

TEST(Omp, ThreadsMatchSerial)
{
  if (!openmp_built()) GTEST_SKIP() << "LAMMPS without the OPENMP package";
  for (const std::string newton : {"on", "off"}) {
    Sim serial;
    wet_gas(serial, newton);
    serial.cmd("run 3000");
    const auto reference = state(serial);
    const auto reference_pairs = pair_sums(serial);
    ASSERT_GT(reference_pairs[3], 5) << "bridges present";
    for (const int threads : {1, 2, 4}) {
      Sim s;
      threaded_gas(s, threads, newton);
      s.cmd("run 3000");
      EXPECT_LT(state_difference(state(s), reference), 1e-9)
          << threads << " threads, newton " << newton;
      const auto pairs = pair_sums(s);
      EXPECT_EQ(pairs[3], reference_pairs[3]) << "bridges, " << threads << " threads";
      EXPECT_LT(largest_relative(pairs, reference_pairs), 1e-8)
          << "pair history, " << threads << " threads, newton " << newton;
    }
  }
}

TEST(Omp, VirialMatchesSerial)
{
  // the cell's stress control reads the pair virial each step: per-thread tallies (newton
  // off) and the threads' f.r sum (newton on) against the serial pair
  if (!openmp_built()) GTEST_SKIP() << "LAMMPS without the OPENMP package";
  for (const std::string newton : {"on", "off"}) {
    Sim serial, threaded;
    wet_gas(serial, newton);
    threaded_gas(threaded, 2, newton);
    for (Sim *s : {&serial, &threaded}) {
      s->cmd("fix cell all wetgran/cell iso 2e4");
      s->cmd("compute p all pressure NULL pair");
      s->cmd("thermo_style custom step c_p[1] c_p[2] c_p[3] c_p[4] c_p[5] c_p[6]");
      s->cmd("run 2000");
    }
    EXPECT_LT(state_difference(state(threaded), state(serial)), 1e-9) << "newton " << newton;
    for (int k = 1; k <= 6; k++) {
      const std::string c = "c_p[" + std::to_string(k) + "]";
      EXPECT_NEAR(threaded.eval(c), serial.eval(c), 1e-9 * std::fabs(serial.eval("c_p[1]")))
          << c << ", newton " << newton;
    }
  }
}

TEST(Omp, RestartWrittenThreadedReadSerial)
{
  if (!openmp_built()) GTEST_SKIP() << "LAMMPS without the OPENMP package";
  const std::string file = ::testing::TempDir() + "wetgran_omp_restart.bin";
  Sim a;
  threaded_gas(a, 2);
  a.cmd("run 1500");
  a.cmd("write_restart " + file);
  const auto at_restart = state(a);
  a.cmd("run 1500");
  const auto uninterrupted = state(a);

  Sim b;
  read_wet_gas(b, file);
  EXPECT_STREQ(b.lmp->force->pair_style, "wetgran");
  b.cmd("run 0");
  EXPECT_LT(state_difference(state(b), at_restart), 1e-12)
      << "forces and torques from the restored history";
  b.cmd("run 1500");
  EXPECT_LT(state_difference(state(b), uninterrupted), 1e-9);
  std::remove(file.c_str());
}

TEST(Omp, ErrorInAThreadIsALammpsError)
{
  // coincident centres found by one thread: the error of pair wetgran, not a crash
  if (!openmp_built()) GTEST_SKIP() << "LAMMPS without the OPENMP package";
  const auto msg = error_message([](Sim &s) {
    threaded_gas(s, 2);
    s.cmd("set atom 2 x 0 y 0 z 0");
    s.cmd("set atom 1 x 0 y 0 z 0");
    s.cmd("run 1");
  });
  EXPECT_NE(msg.find("Pair wetgran: atoms"), std::string::npos) << msg;
  EXPECT_NE(msg.find("are at the same position"), std::string::npos) << msg;
}

TEST(Omp, AnalysisComputesAndFixesTakeTheThreadedPair)
{
  // the WETGRAN computes and fix wetgran/timestep read pair wetgran/omp as pair wetgran, alone
  // and as a sub-style of pair hybrid/overlay
  if (!openmp_built()) GTEST_SKIP() << "LAMMPS without the OPENMP package";
  auto counts = [](Sim &s) {
    s.cmds("compute c all wetgran/contacts\ncompute st all wetgran/stress\n"
           "compute sc all wetgran/scales\ncompute eq all wetgran/equilibrium\n"
           "fix dt all wetgran/timestep 50 fraction 0.2\nrun 500\n");
    return std::vector<double>{s.eval(slot("c_c", slots::contacts::N_CONTACTS)),
                               s.eval(slot("c_c", slots::contacts::N_BRIDGES)),
                               s.eval(slot("c_st", slots::stress::TOTAL, slots::stress::XX)),
                               s.eval(slot("c_sc", slots::scales::F0)), s.eval("dt")};
  };
  Sim serial, threaded, hybrid;
  wet_gas(serial);
  threaded_gas(threaded, 2);
  threaded_gas(hybrid, 2);
  hybrid.cmd("pair_style hybrid/overlay wetgran");
  hybrid.cmd("pair_coeff * * wetgran " + full_physics_coeff());
  EXPECT_STREQ(hybrid.lmp->force->pair_style, "hybrid/overlay/omp");
  const auto reference = counts(serial);
  for (Sim *s : {&threaded, &hybrid}) {
    const auto got = counts(*s);
    EXPECT_EQ(got[0], reference[0]) << "contacts";
    EXPECT_EQ(got[1], reference[1]) << "bridges";
    EXPECT_NEAR(got[2], reference[2], 1e-9 * std::fabs(reference[2])) << "pair stress";
    EXPECT_EQ(got[3], reference[3]) << "F_0";
    EXPECT_NEAR(got[4], reference[4], 1e-9 * reference[4]) << "time step";
  }
}
