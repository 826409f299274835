// Invariances of pair wetgran: newton on/off, i<->j order, periodic images, restart.
#include "wetgran_fixture.h"

#include <gtest/gtest.h>

#include <cstdio>

using namespace wetgran_test;

namespace {


double active_bridges(Sim &s)
{
  s.cmd("compute pl all pair/local p6");
  s.cmd("compute nb all reduce sum c_pl inputs local");
  s.cmd("run 0");
  const double n = s.eval("c_nb");
  s.cmd("uncompute nb");
  s.cmd("uncompute pl");
  return n;
}

}    // namespace

TEST(Invariance, WetGasHasContactsBridgesAndSliding)
{
  // the scene used below exercises every mechanism
  Sim s;
  wet_gas(s);
  s.cmd("compute pl all pair/local p1 p4 p5 p6 p7 p8");
  s.cmd("compute sum all reduce sum c_pl[4] inputs local");
  s.cmd("compute big all reduce max c_pl[2] c_pl[5] c_pl[6] inputs local");
  double bridges = 0, tangential = 0, rolling = 0, pivoting = 0;
  for (int chunk = 0; chunk < 30; chunk++) {
    s.cmd("run 100");
    bridges = std::max(bridges, s.eval("c_sum"));
    tangential = std::max(tangential, s.eval("c_big[1]"));
    rolling = std::max(rolling, s.eval("c_big[2]"));
    pivoting = std::max(pivoting, s.eval("c_big[3]"));
  }
  EXPECT_GT(bridges, 5) << "bridges";
  EXPECT_GT(tangential, 0) << "tangential forces";
  EXPECT_GT(rolling, 0) << "rolling moments";
  EXPECT_GT(pivoting, 0) << "pivoting moments";
}

TEST(Invariance, NewtonOnEqualsNewtonOff)
{
  Sim a, b;
  wet_gas(a, "on");
  wet_gas(b, "off");
  a.cmd("run 3000");
  b.cmd("run 3000");
  EXPECT_LT(state_difference(state(a), state(b)), 1e-9);
  EXPECT_EQ(active_bridges(a), active_bridges(b));
}

namespace {

// grain `fixed_id` rests at the origin; the other orbits it in sliding, rolling contact,
// reneighboring every step so that the pair changes its i/j order in the list
std::vector<double> orbit_torques(int fixed_id, const std::string &newton)
{
  const double delta = 1e-4 * D;
  Sim s;
  const double box = 20 * D;
  s.cmds("units si\natom_style sphere\natom_modify map array\nboundary p p p\n"
         "comm_modify vel yes\nnewton " + newton + "\n");
  s.cmd("region box block " + num(-box) + " " + num(box) + " " + num(-box) + " " + num(box) +
        " " + num(-box) + " " + num(box));
  s.cmd("create_box 1 box");
  const std::string at_origin = "create_atoms 1 single 0 0 0";
  const std::string on_orbit = "create_atoms 1 single " + num(D - delta) + " 0 0";
  s.cmd(fixed_id == 1 ? at_origin : on_orbit);
  s.cmd(fixed_id == 1 ? on_orbit : at_origin);
  s.cmd("set group all diameter " + num(D));
  s.cmd("set group all density 2460");
  s.cmd("pair_style wetgran");
  s.cmd("pair_coeff * * " + full_physics_coeff());
  s.cmd("neighbor " + num(0.1 * D) + " bin");
  s.cmd("neigh_modify every 1 delay 0 check no");
  s.cmd("timestep 1e-9");
  s.cmd("group orbit id " + std::to_string(3 - fixed_id));
  s.cmd("fix orbit orbit move rotate 0 0 0 0 0 1 4e-6");
  s.cmd("compute t all property/atom tqz");
  std::vector<double> torques;
  for (int chunk = 0; chunk < 40; chunk++) {
    s.cmd("run 100");
    torques.push_back(s.atom_value("c_t", fixed_id));
  }
  return torques;
}

}    // namespace

TEST(Invariance, SwappingAtomOrderKeepsHistory)
{
  for (const std::string newton : {"on", "off"}) {
    const auto a = orbit_torques(1, newton);
    const auto b = orbit_torques(2, newton);
    ASSERT_EQ(a.size(), b.size());
    const double steady = a.back();
    ASSERT_NE(steady, 0.0);
    for (size_t k = 0; k < a.size(); k++) {
      EXPECT_NEAR(a[k], b[k], 1e-9 * std::fabs(steady)) << "newton " << newton << " chunk " << k;
      // saturated friction and rolling moments: constant torque on the resting grain
      if (k >= 2) EXPECT_NEAR(a[k], steady, 1e-6 * std::fabs(steady)) << "chunk " << k;
    }
  }
}

TEST(Invariance, BridgeAcrossPeriodicBoundary)
{
  const double delta = 1e-5 * D;
  std::vector<std::vector<double>> runs;
  for (const bool straddle : {false, true}) {
    Sim s;
    two_grains(s, D, D, -delta, full_physics_coeff());
    if (straddle) s.cmd("displace_atoms all move " + num(20 * D - 0.5 * D) + " 0 0");
    s.cmd("group second id 2");
    s.cmd("fix pull second move linear " + num(0.05) + " " + num(0.02) + " 0");
    s.cmd("compute t all property/atom tqx tqy tqz");
    std::vector<double> forces;
    for (int chunk = 0; chunk < 30; chunk++) {
      s.cmd("run 100");
      for (const char *q : {"fx[1]", "fy[1]", "fx[2]", "fy[2]"}) forces.push_back(s.eval(q));
      forces.push_back(s.atom_value("c_t[3]", 1));
      forces.push_back(s.atom_value("c_t[3]", 2));
    }
    runs.push_back(forces);
  }
  double scale = 0;
  for (double f : runs[0]) scale = std::max(scale, std::fabs(f));
  ASSERT_GT(scale, 0.0);
  for (size_t k = 0; k < runs[0].size(); k++)
    EXPECT_NEAR(runs[0][k], runs[1][k], 1e-9 * scale) << "value " << k;
}

TEST(Invariance, RestartContinuesExactly)
{
  const std::string file = ::testing::TempDir() + "wetgran_restart_test.bin";
  Sim a;
  wet_gas(a);
  a.cmd("run 1500");
  a.cmd("write_restart " + file);
  const auto at_restart = state(a);
  const double bridges = active_bridges(a);
  ASSERT_GT(bridges, 0);
  a.cmd("run 1500");
  const auto uninterrupted = state(a);

  Sim b;
  read_wet_gas(b, file);
  b.cmd("run 0");
  EXPECT_LT(state_difference(state(b), at_restart), 1e-12)
      << "forces and torques recomputed from the restored history";
  EXPECT_EQ(active_bridges(b), bridges);
  b.cmd("run 1500");
  EXPECT_LT(state_difference(state(b), uninterrupted), 1e-9);
  std::remove(file.c_str());
}
