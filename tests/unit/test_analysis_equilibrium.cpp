// compute wetgran/equilibrium (MODEL.md 4) on wet grains: its force scale F_1 = max(F_0, P d^2)
// takes F_0 = pi d Gamma cos(theta) from pair_style wetgran (alone or as a hybrid sub-style),
// with and without fix wetgran/cell, and a wet pair without a cell is detected at rest.
#include "test_analysis_helpers.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using namespace wetgran_test;

namespace {

enum { FORCE_RATIO, MOMENT_RATIO, STRESS_RATIO, KINETIC_RATIO, SATISFIED, F1 };

const double THETA = 30.0;    // contact angle (degrees)
const double ZETA = 0.7;      // damping ratio
const double F0_THETA = PI * D * GAMMA * std::cos(THETA * PI / 180);

std::string wet_coeff(const std::string &extra = "")
{
  return "normal hertz E 70e9 nu 0.3 " + extra + " capillary maugis gamma " + num(GAMMA) +
      " theta " + num(THETA) + " volume " + num(VM);
}

// 2 x 2 x 2 FCC cells (32 grains of diameter D) with nearest neighbours at distance nn
void wet_crystal(Sim &s, double nn, const std::string &coeff)
{
  const double a = nn * std::sqrt(2.0);
  s.cmds("units si\natom_style sphere\natom_modify map array\nboundary p p p\n"
         "comm_modify vel yes\nlattice fcc " +
         num(a) + "\nregion box block 0 2 0 2 0 2\ncreate_box 1 box\ncreate_atoms 1 box\n");
  s.cmd("set group all diameter " + num(D));
  s.cmd("set group all density 2460");
  s.cmds(coeff);
  s.cmd("neighbor " + num(0.1 * D) + " bin");
  s.cmd("timestep 1e-9");
}

}    // namespace

TEST(Equilibrium, WetPairWithoutCellComesToRest)
{
  // two wet grains touching (h = -1e-6 d): the bridge pulls them together until the Hertz
  // force balances F_0 at the overlap delta with (E~/3) sqrt(d) delta^(3/2) = F_0; damping
  // brings them to rest there. Without a cell F_1 = F_0.
  Sim s;
  two_grains(s, D, D, -1e-6 * D, wet_coeff("damping " + num(ZETA)));
  s.cmds("fix nve all nve/sphere\ncompute eq all wetgran/equilibrium\nvariable eq equal c_eq");
  s.cmd("run 0 post no");
  auto eq = global_vector(s, "eq");
  EXPECT_NEAR(eq[F1], F0_THETA, 1e-12 * F0_THETA);
  // the net force on each grain is F_0 - F_Ne(1e-6 d), about F_0: not at rest
  const double start_ratio = (F0_THETA - hertz_force(1e-6 * D)) / (1e-4 * F0_THETA);
  EXPECT_NEAR(eq[FORCE_RATIO], start_ratio, 1e-6 * start_ratio);
  EXPECT_EQ(eq[SATISFIED], 0.0);

  s.cmd("fix halt all halt 100 v_eq == 1 error continue");
  s.cmd("run 50000 post no");
  eq = global_vector(s, "eq");
  ASSERT_EQ(eq[SATISFIED], 1.0) << "no equilibrium by step " << s.eval("step");
  EXPECT_GT(s.eval("step"), 100) << "halted at once";
  EXPECT_LT(s.eval("step"), 50000) << "fix halt did not stop the run";
  EXPECT_NEAR(eq[F1], F0_THETA, 1e-12 * F0_THETA);

  // the state is the rest state within what the criteria allow: net forces below 1e-4 F_0 and
  // a mean kinetic energy e_k below 1e-8 F_0 d, so relative speeds |dh/dt| <= 2 sqrt(2 e_k/m)
  // and damping forces <= 2 zeta sqrt(m_ij K_N) |dh/dt|: |F_Ne - F_0| is at most their sum,
  // and the overlap departs from delta, where (E~/3) sqrt(d) delta^(3/2) = F_0, by that / K_N
  const double m = grain_mass(D);
  const double delta = std::pow(F0_THETA / (E / (1 - NU * NU) / 3 * std::sqrt(D)), 2.0 / 3);
  const double kn = 1.5 * F0_THETA / delta;
  const double rate = 2 * std::sqrt(2 * 1e-8 * F0_THETA * D / m);
  const double imbalance = 1e-4 * F0_THETA + 2 * ZETA * std::sqrt(0.5 * m * kn) * rate;
  const auto x = s.gather("x", 3), v = s.gather("v", 3), f = s.gather("f", 3);
  EXPECT_NEAR(D - (x[3] - x[0]), delta, 1.01 * imbalance / kn);
  double fmax = 0, ke = 0;
  for (int i = 0; i < 2; i++) {
    fmax = std::max(
        fmax,
        std::sqrt(f[3 * i] * f[3 * i] + f[3 * i + 1] * f[3 * i + 1] + f[3 * i + 2] * f[3 * i + 2]));
    ke +=
        0.5 * m * (v[3 * i] * v[3 * i] + v[3 * i + 1] * v[3 * i + 1] + v[3 * i + 2] * v[3 * i + 2]);
  }
  EXPECT_LT(fmax, 1e-4 * F0_THETA);
  EXPECT_LT(ke / 2, 1e-8 * F0_THETA * D);
  EXPECT_NEAR(eq[FORCE_RATIO], fmax / (1e-4 * F0_THETA), 1e-9);
  EXPECT_NEAR(eq[KINETIC_RATIO], ke / 2 / (1e-8 * F0_THETA * D), 1e-9);
  EXPECT_DOUBLE_EQ(eq[MOMENT_RATIO], 0.0);    // frictionless: no torque
  EXPECT_DOUBLE_EQ(eq[STRESS_RATIO], 0.0);    // no cell: no stress criterion

  // much later the pair rests at delta, and the detector still reports equilibrium
  s.cmd("unfix halt");
  s.cmd("run 20000 post no");
  const auto rest = s.gather("x", 3);
  EXPECT_NEAR(D - (rest[3] - rest[0]), delta, 1e-6 * delta);
  eq = global_vector(s, "eq");
  EXPECT_EQ(eq[SATISFIED], 1.0);
  EXPECT_LT(eq[FORCE_RATIO], 1e-2);
}

TEST(Equilibrium, CellBelowUnitReducedPressureUsesF0)
{
  // a wet crystal in fix wetgran/cell: F_1 = max(F_0, P d^2), i.e. F_0 at P* = P d^2/F_0 < 1
  // and P d^2 above
  for (const double pstar : {0.5, 2.0}) {
    SCOPED_TRACE("P* = " + num(pstar));
    const double p = pstar * F0_THETA / (D * D);
    Sim s;
    wet_crystal(s, 0.999 * D,
                "pair_style wetgran\npair_coeff * * " + wet_coeff("damping " + num(ZETA)));
    s.cmds("fix nve all nve/sphere\nfix cell all wetgran/cell iso " + num(p) +
           "\ncompute eq all wetgran/equilibrium");
    s.cmd("run 0 post no");
    const double f1 = std::max(F0_THETA, p * D * D);
    EXPECT_NEAR(global_vector(s, "eq")[F1], f1, 1e-12 * f1);
  }
}

TEST(Equilibrium, HybridSubStyleGivesF0)
{
  // pair_style hybrid/overlay with wetgran: F_0 is that of the wetgran sub-style
  Sim s;
  wet_crystal(s, 0.999 * D,
              "pair_style hybrid/overlay wetgran zero " + num(1.2 * D) +
                  "\npair_coeff * * wetgran " + wet_coeff() + "\npair_coeff * * zero");
  s.cmd("compute eq all wetgran/equilibrium");
  s.cmd("run 0 post no");
  EXPECT_NEAR(global_vector(s, "eq")[F1], F0_THETA, 1e-12 * F0_THETA);
}
