// Parity with LAMMPS' granular pair styles on the same input: the effective mass of the damping
// with rigid bodies and frozen grains (restitution against the closed form for the mass the
// stock styles use, and equal to pair gran/hooke/history where the laws coincide).
#include "wetgran_fixture.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <string>
#include <vector>

using namespace wetgran_test;

namespace {

const double KN = 4e11 * D;    // linear stiffness (force/distance)
const double ZETA = 0.3;
const double V0 = 0.01;    // approach speed
const double DT = 1e-11;
const int STEPS = 4000;    // about two contact durations

// restitution of a linear spring-dashpot K x, gamma x' acting on a pair of reduced mass mu
double linear_restitution(double gamma, double mu)
{
  const double zeta = gamma / (2 * std::sqrt(mu * KN));
  return std::exp(-PI * zeta / std::sqrt(1 - zeta * zeta));
}

// grains of diameter D on the x axis at the given centres, atom IDs 1, 2, ... in order
void grains_on_axis(Sim &s, const std::vector<double> &xs)
{
  const double box = 20 * D;
  s.cmds("units si\natom_style sphere\natom_modify map array\nboundary p p p\n"
         "comm_modify vel yes\n");
  s.cmd("region box block " + num(-box) + " " + num(box) + " " + num(-box) + " " + num(box) + " " +
        num(-box) + " " + num(box));
  s.cmd("create_box 1 box");
  for (const double x : xs) s.cmd("create_atoms 1 single " + num(x) + " 0 0");
  s.cmd("set group all diameter " + num(D));
  s.cmd("set group all density 2460");
  s.cmd("neighbor " + num(0.1 * D) + " bin");
  s.cmd("timestep " + num(DT));
}

// pair wetgran, or pair gran/hooke/history with the damping gamma_n = 2 zeta sqrt(K/m_eff)
// that gives the same force for the effective mass m_eff of the stock style
void linear_pair(Sim &s, bool stock, double meff)
{
  if (stock) {
    s.cmd("pair_style gran/hooke/history " + num(KN) + " 0 " +
          num(2 * ZETA * std::sqrt(KN / meff)) + " 0 0 0");
    s.cmd("pair_coeff * *");
  } else {
    s.cmd("pair_style wetgran");
    s.cmd("pair_coeff * * normal linear kn " + num(KN) + " damping " + num(ZETA));
  }
}

// The grains meet half a step after the start: no step falls on a zero gap, where wetgran
// (contact at h <= 0) and the stock styles (h < 0) differ by one step of damping.

// grain 2 hits frozen grain 1 at speed V0; returns the velocity of grain 2 after the bounce
double bounce_on_frozen(bool stock)
{
  Sim s;
  grains_on_axis(s, {0.0, D + 1.5e-13});
  const double m = grain_mass(D);
  linear_pair(s, stock, m);    // the mobile grain's mass
  s.cmds("group frozen id 1\nfix freeze frozen freeze\nfix nve all nve/sphere\n");
  s.cmd("set atom 2 vx " + num(-V0));
  s.cmd("run " + std::to_string(STEPS));
  EXPECT_GT(s.eval("x[2]-x[1]"), D) << "the grains must have separated";
  EXPECT_EQ(s.eval("vx[1]"), 0.0);
  return s.eval("vx[2]");
}

// a rigid dimer (grains 1, 2, along x) hits grain 3 head on at speed V0; returns the
// velocities of the body and of grain 3 after the impact
std::vector<double> dimer_impact(bool stock, const std::string &rigid)
{
  Sim s;
  // the grains of the dimer just apart (no contact inside the body)
  grains_on_axis(s, {-2.001 * D - 1.5e-13, -D - 1.5e-13, 0.0});
  const double m = grain_mass(D);
  linear_pair(s, stock, 2 * m * m / (3 * m));    // body 2m against grain m
  s.cmds("group dimer id 1 2\ngroup target id 3\nfix body_id all property/atom i_body\n"
         "set group dimer i_body 1\n");
  s.cmd("velocity dimer set " + num(V0) + " 0 0");
  s.cmd("fix body dimer " + rigid);
  s.cmd("fix nve target nve/sphere");
  s.cmd("run " + std::to_string(STEPS));
  EXPECT_GT(s.eval("x[3]-x[2]"), D) << "the grains must have separated";
  EXPECT_NEAR(s.eval("vx[1]"), s.eval("vx[2]"), 1e-12 * V0) << "the dimer moves as one body";
  return {s.eval("vx[2]"), s.eval("vx[3]")};
}

// A rigid/small fix in a box that is empty in a first run, as where fix pour inserts molecules
// into an empty box (LAMMPS' examples/pour/in.pour.2d.molecule), then two rigid dimers
// (molecule template, grains just apart) meeting end on at relative speed V0; returns their
// velocities after the impact
std::vector<double> dimers_inserted_later(bool stock)
{
  Sim s;
  const double box = 20 * D;
  const double m = grain_mass(D);
  const double a = 0.5005 * D;    // the grains' distance from the dimer's centre
  const std::string mol = ::testing::TempDir() + "parity_dimer.mol";
  std::ofstream(mol) << "# two grains on the x axis\n\n2 atoms\n\nCoords\n\n1 " << num(-a)
                     << " 0 0\n2 " << num(a) << " 0 0\n\nTypes\n\n1 1\n2 1\n\nDiameters\n\n1 "
                     << num(D) << "\n2 " << num(D) << "\n\nMasses\n\n1 " << num(m) << "\n2 "
                     << num(m) << "\n";
  s.cmds("units si\natom_style sphere\natom_modify map array\nboundary p p p\n"
         "fix prop all property/atom mol ghost yes\n");
  s.cmd("comm_modify vel yes cutoff " + num(4 * D));    // the ghosts hold whole dimers
  s.cmd("region box block " + num(-box) + " " + num(box) + " " + num(-box) + " " + num(box) + " " +
        num(-box) + " " + num(box));
  s.cmd("create_box 1 box");
  s.cmd("neighbor " + num(0.1 * D) + " bin");
  s.cmd("timestep " + num(DT));
  s.cmd("molecule dimer " + mol);
  linear_pair(s, stock, m);    // body 2m against body 2m
  s.cmd("fix bodies all rigid/small molecule mol dimer");
  s.cmd("run 10");    // no grain yet
  // the facing grains 1.5e-13 apart: they meet half a step after the start
  const double centre = 0.5 * D + a + 0.75e-13;
  s.cmd("create_atoms 0 single " + num(-centre) + " 0 0 mol dimer 4721 rotate 0 0 0 1 units box");
  s.cmd("create_atoms 0 single " + num(centre) + " 0 0 mol dimer 4721 rotate 0 0 0 1 units box");
  // create_atoms adds no bodies to a rigid/small fix (fix pour does): the fix anew
  s.cmds("unfix bodies\nfix bodies all rigid/small molecule\ngroup left id 1 2\n"
         "group right id 3 4\ncompute_modify thermo_temp extra/dof 0\n");
  s.cmd("velocity left set " + num(0.5 * V0) + " 0 0");
  s.cmd("velocity right set " + num(-0.5 * V0) + " 0 0");
  s.cmd("run " + std::to_string(STEPS));
  EXPECT_GT(s.eval("x[3]-x[2]"), D) << "the dimers must have separated";
  EXPECT_NEAR(s.eval("vx[1]"), s.eval("vx[2]"), 1e-12 * V0) << "each dimer moves as one body";
  return {s.eval("vx[2]"), s.eval("vx[3]")};
}

}    // namespace

TEST(Parity, GrainBouncingOnFrozenGrain)
{
  // the stock styles damp against a frozen grain with the mobile grain's mass: the grain
  // alone (mass m) is the oscillator
  const double m = grain_mass(D);
  const double gamma = 2 * ZETA * std::sqrt(m * KN);
  const double v = bounce_on_frozen(false);
  const double expected = linear_restitution(gamma, m);
  EXPECT_NEAR(v / V0, expected, 2e-3 * expected);
  EXPECT_NEAR(v, bounce_on_frozen(true), 1e-9 * V0) << "pair gran/hooke/history";
}

TEST(Parity, RigidDimerHittingGrain)
{
  // the stock styles damp with the mass of the body (2m) against the grain (m); the pair
  // oscillates with the reduced mass of body and grain
  const double m = grain_mass(D);
  const double body = 2 * m;
  const double gamma = 2 * ZETA * std::sqrt(body * m / (body + m) * KN);
  const double expected = linear_restitution(gamma, body * m / (body + m));
  for (const std::string rigid : {"rigid single", "rigid/small custom i_body"}) {
    const auto v = dimer_impact(false, rigid);
    EXPECT_NEAR((v[1] - v[0]) / V0, expected, 2e-3 * expected) << rigid;
    // momentum: the body is twice as heavy as the grain
    EXPECT_NEAR(body * v[0] + m * v[1], body * V0, 1e-9 * body * V0) << rigid;
    const auto stock = dimer_impact(true, rigid);
    EXPECT_NEAR(v[0], stock[0], 1e-9 * V0) << rigid << ": pair gran/hooke/history";
    EXPECT_NEAR(v[1], stock[1], 1e-9 * V0) << rigid << ": pair gran/hooke/history";
  }
}

// pair granular's heat sub-models conduct heat between grains, pair wetgran conducts none: fix
// heat/flow with it is refused rather than heating the grains only at walls
TEST(Parity, HeatFlowIsRefused)
{
  const auto msg = error_message([](Sim &s) {
    two_grains(s, D, D, -1e-6 * D, "normal hertz E 70e9 nu 0.3");
    s.cmds("fix temp all property/atom temperature heatflow\nfix heat all heat/flow constant 1\n"
           "fix nve all nve/sphere\nrun 0\n");
  });
  EXPECT_NE(msg.find("Pair wetgran conducts no heat between grains, but fix heat (heat/flow) "
                     "integrates grain temperatures; use pair_style granular with a heat model"),
            std::string::npos)
      << msg;
}

// the names of pair granular: what pair wetgran calls them, or that it has no such model
TEST(Parity, NamesOfPairGranularInErrors)
{
  const std::string normal = "normal hertz E 70e9 nu 0.3 ";
  const std::string groups =
      "the groups are normal, damping, friction, rolling, pivoting, capillary";
  auto err = [](const std::string &coeff) {
    return error_message([&](Sim &s) {
      two_grains(s, D, D, 1e-6, coeff);
    });
  };
  struct Case {
    std::string coeff;
    std::vector<std::string> parts;    // each must be in the message
  } cases[] = {
      {normal + "friction 0.3 heat area 1",
       {"unknown keyword 'heat' after group 'friction' (" + groups +
            "; 'friction' takes <mu> [kt <K_T> | ktratio <K_T/K_N>] | none)",
        "pair granular's 'heat' is not offered: pair wetgran conducts no heat between grains"}},
      {normal + "twisting sds 1 0 0.1",
       {"unknown keyword 'twisting' after group 'normal'",
        "pair granular's 'twisting' is the 'pivoting' group of pair wetgran: 'pivoting <mu_P> k "
        "<K_P>'"}},
      {normal + "tangential linear_history 1 0 0.3",
       {"pair granular's 'tangential' is the 'friction' group of pair wetgran"}},
      {normal + "rolling sds 1 0 0.1",
       {"'rolling' takes <mu_R> k <K_R> | none, got 'sds'",
        "mu_R and mu_P are lengths (about mu R_eff of sds)"}},
      {normal + "damping tsuji 0.5",
       {"'damping' takes <zeta> | none, got 'tsuji'",
        "pair granular's 'tsuji' (damping model) is not offered"}},
      {"hertz/material 70e9 0.3 0.3",
       {"unknown keyword 'hertz/material' (" + groups + ")",
        "pair granular's 'hertz/material' is 'normal hertz E <E> nu <nu>' in pair wetgran"}},
      {"normal hooke 1000 0.5", {"pair granular's 'hooke' is 'normal linear kn <K_N>'"}},
      {"normal jkr 70e9 0.3 0.3 0.1",
       {"unknown normal law 'jkr' (expected hertz or linear)",
        "not offered: the adhesion of pair wetgran is the capillary bridge",
        "use pair_style granular for jkr"}},
      {"normal dmt 70e9 0.3 0.3 0.1", {"use pair_style granular for dmt"}},
      {"normal mdr 70e9 0.3 1e8 0.5 0.1 0.1", {"not offered: use pair_style granular for mdr"}},
      {normal + "cutoff 1e-4",
       {"pair granular's 'cutoff' is a setting of pair_style wetgran: 'pair_style wetgran cutoff "
        "<distance>'"}},
  };
  for (const auto &c : cases) {
    const auto msg = err(c.coeff);
    for (const auto &part : c.parts) EXPECT_NE(msg.find(part), std::string::npos) << msg;
  }
}

// Bridges inside a rigid body: the pairs of one body act on the body as on any grains (their
// forces cancel), as in pair gran/*; neigh_modify exclude drops them from the neighbor list,
// and the analysis then counts only the bridge that acts
TEST(Parity, BridgesInsideARigidBodyExcluded)
{
  for (const bool exclude : {false, true}) {
    Sim s;
    // a dimer of touching wet grains 1, 2 and grain 3 touching grain 2
    grains_on_axis(s, {-D, 0.0, D * (1 - 1e-6)});
    s.cmd("pair_style wetgran");
    s.cmd("pair_coeff * * normal hertz E 70e9 nu 0.3 capillary maugis gamma " + num(GAMMA) +
          " theta 0 volume " + num(VM));
    s.cmds("group dimer id 1 2\ngroup target id 3\nfix body dimer rigid single\n"
           "fix nve target nve/sphere\ncompute c all wetgran/contacts\n");
    if (exclude) s.cmd("neigh_modify exclude group dimer dimer");
    s.cmd("run 0");
    EXPECT_EQ(s.eval(slot("c_c", slots::contacts::N_BRIDGES)), exclude ? 1.0 : 2.0) << "bridges, exclude " << exclude;
    EXPECT_EQ(s.eval(slot("c_c", slots::contacts::N_CONTACTS)), exclude ? 1.0 : 2.0) << "contacts, exclude " << exclude;
  }
}

// 2d runs with the 3d sphere laws, as LAMMPS' granular styles do: two grains held by a Maugis
// bridge (F_cap = -F_0 in contact) settle at the overlap where the Hertz force balances F_0
TEST(Parity, TwoDimensionalEquilibriumOfABridgedContact)
{
  Sim s;
  s.cmd("dimension 2");
  two_grains(s, D, D, 0.0,
             "normal hertz E 70e9 nu 0.3 damping 0.5 capillary maugis gamma " + num(GAMMA) +
                 " theta 0 volume " + num(VM));
  s.cmds("fix nve all nve/sphere\nfix 2d all enforce2d\n");
  s.cmd("run 20000");
  // (E~/3) sqrt(d) delta^(3/2) = F_0 = pi d Gamma
  const double etilde = E / (1 - NU * NU);
  const double expected = std::pow(3 * F0 / (etilde * std::sqrt(D)), 2.0 / 3.0);
  EXPECT_NEAR(D - s.eval("x[2]-x[1]"), expected, 1e-6 * expected);
  EXPECT_NEAR(s.eval("vx[2]-vx[1]"), 0.0, 1e-12);
}

// A rigid/small fix without grains (it has no body arrays while its rank owns none) in a first
// run, then bodies: the damping of two dimers meeting end on takes the
// reduced mass of the two bodies, (2m)(2m)/(4m) = m, as pair gran/hooke/history does; with the
// grains' own masses it would be m/2, and the restitution exp(-pi zeta') with zeta' =
// zeta/sqrt(2)
TEST(Parity, RigidMoleculesInsertedIntoAnEmptyBox)
{
  const double m = grain_mass(D);
  const double expected = linear_restitution(2 * ZETA * std::sqrt(m * KN), m);
  const auto v = dimers_inserted_later(false);
  EXPECT_NEAR((v[1] - v[0]) / V0, expected, 2e-3 * expected);
  EXPECT_NEAR(v[0] + v[1], 0.0, 1e-9 * V0) << "momentum of two equal bodies";
  const auto stock = dimers_inserted_later(true);
  EXPECT_NEAR(v[0], stock[0], 1e-9 * V0) << "pair gran/hooke/history";
  EXPECT_NEAR(v[1], stock[1], 1e-9 * V0) << "pair gran/hooke/history";
}
