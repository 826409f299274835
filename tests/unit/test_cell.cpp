// fix wetgran/cell (MODEL.md 3) and compute wetgran/equilibrium (MODEL.md 4).
#include "wetgran_fixture.h"

#include <gtest/gtest.h>

#include <cstdio>

using namespace wetgran_test;

namespace {

const std::string HERTZ_DAMPED = "normal hertz E 70e9 nu 0.3 damping 0.7";

// n x n x n FCC cells of grains of diameter D with nearest-neighbour distance nn, placed one
// by one so that atom IDs do not depend on the number of ranks; `jitter` perturbs positions
void fcc_crystal(Sim &s, int n, double nn, const std::string &coeff, double jitter = 0.0,
                 const std::string &newton = "on")
{
  const double a = nn * std::sqrt(2.0);
  s.cmds("units si\natom_style sphere\natom_modify map array\nboundary p p p\n"
         "comm_modify vel yes\nnewton " + newton + "\n");
  s.cmd("region box block 0 " + num(n * a) + " 0 " + num(n * a) + " 0 " + num(n * a));
  s.cmd("create_box 1 box");
  const double basis[4][3] = {{0.25, 0.25, 0.25}, {0.75, 0.75, 0.25}, {0.75, 0.25, 0.75},
                              {0.25, 0.75, 0.75}};
  int id = 0;
  for (int i = 0; i < n; i++)
    for (int j = 0; j < n; j++)
      for (int k = 0; k < n; k++)
        for (const auto &b : basis) {
          id++;
          const double shift = jitter * std::sin(12.9898 * id) * nn;
          s.cmd("create_atoms 1 single " + num((i + b[0]) * a + shift) + " " +
                num((j + b[1]) * a - shift) + " " + num((k + b[2]) * a + 0.5 * shift) +
                " units box");
        }
  s.cmd("set group all diameter " + num(D));
  if (jitter > 0.0) {
    // disorder: diameters 0.9-1.0 d from the atom ID (the same on any number of ranks)
    s.cmd("variable hash atom 43758.5453*sin(id*78.233)");
    s.cmd("variable dia atom " + num(D) + "*(0.9+0.1*(v_hash-floor(v_hash)))");
    s.cmd("set group all diameter v_dia");
  }
  s.cmd("set group all density 2460");
  s.cmd("pair_style wetgran");
  s.cmd("pair_coeff * * " + coeff);
  s.cmd("neighbor " + num(0.1 * D) + " bin");
  s.cmd("timestep 2e-8");
  s.cmd("fix nve all nve/sphere");
}

// Hertz FCC under isotropic pressure P: P = 2 sqrt(2) F / a_nn^2 with a_nn = d - delta
// and F = (E~/3) sqrt(d) delta^(3/2); returns delta/d, the isotropic strain
double fcc_strain(double p)
{
  const double c = E / (1 - NU * NU) / 3 * std::sqrt(D);
  double lo = 0, hi = 0.1 * D;
  for (int it = 0; it < 200; it++) {
    const double delta = 0.5 * (lo + hi);
    const double pressure = 2 * std::sqrt(2.0) * c * std::pow(delta, 1.5) / ((D - delta) * (D - delta));
    (pressure < p ? lo : hi) = delta;
  }
  return 0.5 * (lo + hi) / D;
}

}    // namespace

TEST(Cell, FccCrystalSettlesToLatticeStrain)
{
  const double p = 1e5;
  Sim s;
  fcc_crystal(s, 3, D, HERTZ_DAMPED);
  s.cmd("fix cell all wetgran/cell iso " + num(p));
  s.cmd("run 30000");
  const double expected = fcc_strain(p);
  for (int a = 0; a < 3; a++) {
    EXPECT_NEAR(s.eval("f_cell[" + std::to_string(10 + a) + "]"), expected, 1e-3 * expected)
        << "axis " << a;
    EXPECT_NEAR(s.eval("f_cell[" + std::to_string(7 + a) + "]"), p, 1e-4 * p);
  }
  // the perfect crystal moved only affinely: no velocity relative to the cell
  EXPECT_LT(s.eval("ke"), 1e-25);
}

TEST(Cell, OedometricKeepsLateralLengths)
{
  const double p = 1e5;
  Sim s;
  fcc_crystal(s, 3, D, HERTZ_DAMPED);
  const double ly = s.eval("ly"), lz = s.eval("lz");
  s.cmd("fix cell all wetgran/cell x stress " + num(p) + " y fixed z fixed");
  s.cmd("compute p all pressure NULL virial");
  s.cmd("run 30000");
  EXPECT_EQ(s.eval("ly"), ly);
  EXPECT_EQ(s.eval("lz"), lz);
  EXPECT_NEAR(s.eval("f_cell[7]"), p, 1e-4 * p);
  EXPECT_GT(s.eval("f_cell[10]"), 0.0) << "compressed along x";
  EXPECT_EQ(s.eval("f_cell[11]"), 0.0);
  // K_0 = mean lateral / axial stress, as compute pressure gives them
  const double k0 = 0.5 * (s.eval("c_p[2]") + s.eval("c_p[3]")) / s.eval("c_p[1]");
  EXPECT_NEAR(s.eval("f_cell[17]"), k0, 1e-6 * k0);
  EXPECT_GT(k0, 0.1);
  EXPECT_LT(k0, 1.0);
}

TEST(Cell, DisorderedPackingReachesEquilibrium)
{
  const double p = 2e4;
  Sim s;
  fcc_crystal(s, 3, 1.02 * D, "normal hertz E 70e9 nu 0.3 damping 0.7 friction 0.3", 0.005);
  s.cmd("fix cell all wetgran/cell iso " + num(p));
  s.cmd("compute eq all wetgran/equilibrium");
  s.cmd("variable eq equal c_eq");
  s.cmd("fix halt all halt 100 v_eq == 1 error continue");
  s.cmd("run 400000");
  ASSERT_EQ(s.eval("c_eq"), 1.0) << "equilibrium within the step limit, step " << s.eval("step");
  double dmean = 0;
  const auto radius = s.gather("radius", 1);
  for (double r : radius) dmean += 2 * r / radius.size();
  const double f1 = p * dmean * dmean;    // dry: F_1 = P d^2, d the mean diameter
  for (int a = 0; a < 3; a++)
    EXPECT_LT(std::fabs(s.eval("f_cell[" + std::to_string(13 + a) + "]")),
              1e-4 * f1 / (dmean * dmean));
  EXPECT_LT(s.eval("c_eq[1]"), 1.0);
  EXPECT_LT(s.eval("c_eq[4]"), 1.0);
  EXPECT_NEAR(s.eval("c_eq[6]"), f1, 1e-9 * f1);
}

TEST(Cell, MomentumIsConserved)
{
  Sim s;
  fcc_crystal(s, 3, 1.02 * D, "normal hertz E 70e9 nu 0.3 damping 0.3 friction 0.3", 0.005);
  s.cmd("velocity all create 5e9 4711 dist gaussian loop geom");
  s.cmd("fix cell all wetgran/cell iso 5e4");
  s.cmd("variable px equal sum(v_mvx)");
  s.cmd("variable mvx atom mass*vx");
  s.cmd("variable mvy atom mass*vy");
  s.cmd("compute p all reduce sum v_mvx v_mvy");
  s.cmd("run 0");
  const double p0 = s.eval("c_p[1]"), scale = s.eval("mass[1]") * s.eval("sqrt(ke/mass[1])");
  s.cmd("run 5000");
  EXPECT_NEAR(s.eval("c_p[1]"), p0, 1e-10 * scale);
  EXPECT_NE(s.eval("f_cell[10]"), 0.0) << "the cell moved";
}

TEST(Cell, ForceFreeGasFollowsTheCellAffinely)
{
  // grains far apart, at rest relative to the cell: the cell shrinks (sigma = 0 < P), the
  // grains follow affinely, no force or velocity appears
  Sim s;
  fcc_crystal(s, 2, 2 * D, "normal hertz E 70e9 nu 0.3 damping 0.7");
  const double x5 = s.eval("(x[5]-xlo)/lx"), y7 = s.eval("(y[7]-ylo)/ly");
  s.cmd("fix cell all wetgran/cell iso 1e3");
  s.cmd("run 2000");
  EXPECT_GT(s.eval("f_cell[10]"), 1e-6) << "the cell shrank";
  EXPECT_EQ(s.eval("ke"), 0.0);
  EXPECT_EQ(s.eval("fmax"), 0.0);
  // reduced coordinates are kept
  EXPECT_NEAR(s.eval("(x[5]-xlo)/lx"), x5, 1e-12);
  EXPECT_NEAR(s.eval("(y[7]-ylo)/ly"), y7, 1e-12);
}

TEST(Cell, AffineVelocityAcrossPeriodicImages)
{
  // a contact compressed by the cell feels the affine relative velocity in its damping,
  // the same in the interior and across the periodic boundary
  std::vector<double> forces[2];
  for (const bool straddle : {false, true}) {
    Sim s;
    two_grains(s, D, D, -1e-5 * D, HERTZ_DAMPED);
    if (straddle) s.cmd("displace_atoms all move " + num(20 * D - 0.5 * D) + " 0 0");
    s.cmd("fix nve all nve/sphere");
    s.cmd("fix cell all wetgran/cell x stress 1e4 y fixed z fixed mass 1e-12");
    for (int k = 0; k < 10; k++) {
      s.cmd("run 10");
      forces[straddle].push_back(s.eval("fx[2]"));
      forces[straddle].push_back(s.eval("f_cell[4]"));
    }
  }
  for (size_t k = 0; k < forces[0].size(); k++)
    EXPECT_NEAR(forces[0][k], forces[1][k], 1e-9 * std::fabs(forces[0][k]) + 1e-30) << k;
}

TEST(Cell, InertialNumberCapHolds)
{
  const double imax = 1e-3;
  Sim s;
  fcc_crystal(s, 2, 1.2 * D, HERTZ_DAMPED);
  s.cmd("fix cell all wetgran/cell iso 1e6 imax " + num(imax) + " mass 1e-12");
  double largest = 0;
  for (int k = 0; k < 20; k++) {
    s.cmd("run 50");
    const double inertial = s.eval("f_cell[16]");
    largest = std::max(largest, inertial);
    EXPECT_LE(inertial, imax * (1 + 1e-12)) << "chunk " << k;
  }
  EXPECT_GT(largest, 0.99 * imax) << "the cap was reached";
}

TEST(Cell, RestartMidCompressionContinuesExactly)
{
  const std::string file = ::testing::TempDir() + "wetgran_cell_restart.bin";
  const std::string coeff = "normal hertz E 70e9 nu 0.3 damping 0.5 friction 0.3 capillary maugis "
                            "gamma 0.0727 theta 0 volume " + num(VM);
  Sim a;
  fcc_crystal(a, 3, 1.02 * D, coeff, 0.005);
  a.cmd("fix cell all wetgran/cell iso 2e4");
  a.cmd("run 3000");
  a.cmd("write_restart " + file);
  a.cmd("run 3000");
  const auto uninterrupted = state(a);
  const double lx = a.eval("lx"), rate = a.eval("f_cell[4]");

  Sim b;
  b.cmd("read_restart " + file);
  b.cmd("neighbor " + num(0.1 * D) + " bin");
  b.cmd("fix nve all nve/sphere");
  b.cmd("fix cell all wetgran/cell iso 2e4");
  b.cmd("run 3000");
  EXPECT_LT(state_difference(state(b), uninterrupted), 1e-9);
  EXPECT_NEAR(b.eval("lx"), lx, 1e-12 * lx);
  EXPECT_NEAR(b.eval("f_cell[4]"), rate, 1e-9 * std::fabs(rate) + 1e-30);
  std::remove(file.c_str());
}

TEST(Cell, EquilibriumDetectorFlagsMotion)
{
  Sim s;
  fcc_crystal(s, 2, D, HERTZ_DAMPED);
  s.cmd("fix cell all wetgran/cell iso 1e5");
  s.cmd("compute eq all wetgran/equilibrium");
  s.cmd("run 200");
  EXPECT_EQ(s.eval("c_eq"), 0.0) << "the cell is still moving";
  EXPECT_GT(s.eval("c_eq[3]"), 1.0) << "stress residual above tolerance";
  s.cmd("run 30000");
  EXPECT_EQ(s.eval("c_eq"), 1.0);
}

TEST(CellErrors, BadInput)
{
  auto err = [](const std::string &fix) {
    return error_message([&](Sim &s) {
      fcc_crystal(s, 1, D, HERTZ_DAMPED);
      s.cmds(fix);
      s.cmd("run 0");
    });
  };
  EXPECT_NE(err("fix c all wetgran/cell iso 1e4 x stress 1").find("'iso' cannot be combined"),
            std::string::npos);
  EXPECT_NE(err("fix c all wetgran/cell x stress abc").find("'x stress' expects a number or v_name, got 'abc'"),
            std::string::npos);
  EXPECT_NE(err("fix c all wetgran/cell x fixed").find("no axis is under stress control"),
            std::string::npos);
  EXPECT_NE(err("fix c all wetgran/cell iso 1 mass -1").find("'mass' must be > 0, got -1"),
            std::string::npos);
  EXPECT_NE(err("fix c all wetgran/cell iso 1 imax 0").find("'imax' must be > 0, got 0"),
            std::string::npos);
  EXPECT_NE(err("fix c all wetgran/cell iso 1 speed 3").find("unknown keyword 'speed'"),
            std::string::npos);
  EXPECT_NE(err("fix c all wetgran/cell x stress v_nothing").find("variable nothing"),
            std::string::npos);
  EXPECT_NE(err("fix c all wetgran/cell x stress 1 y fixed z fixed\nfix d all deform 1 x scale 0.9")
                .find("Must not have multiple fixes change box parameter x"),
            std::string::npos);
  const auto nonperiodic = error_message([](Sim &s) {
    s.cmds("units si\natom_style sphere\nboundary f p p\nregion b block 0 1 0 1 0 1\n"
           "create_box 1 b\nfix c all wetgran/cell x stress 1\n");
  });
  EXPECT_NE(nonperiodic.find("axis x is under stress control but not periodic"), std::string::npos)
      << nonperiodic;
  const auto triclinic = error_message([](Sim &s) {
    s.cmds("units si\natom_style sphere\nregion b prism 0 1 0 1 0 1 0.1 0 0\n"
           "create_box 1 b\nfix c all wetgran/cell iso 1\n");
  });
  EXPECT_NE(triclinic.find("does not support triclinic"), std::string::npos) << triclinic;
}
