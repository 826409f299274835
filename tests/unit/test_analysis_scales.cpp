// compute wetgran/scales: F_0, P_unit, D_r, the separation energy W, V* and the critical time
// step against closed forms and integrals computed in the test.
#include "wetgran_fixture.h"

#include <gtest/gtest.h>

using namespace wetgran_test;
namespace sc = slots::scales;    // the global vector (wetgran_slots.h)

namespace {

std::vector<double> scales(Sim &s)
{
  s.cmd("compute sc all wetgran/scales");
  s.cmd("run 0");
  std::vector<double> v;
  for (int k = 1; k <= sc::NVALUES; k++) v.push_back(s.eval("c_sc[" + std::to_string(k) + "]"));
  return v;
}

}    // namespace

TEST(Scales, MaugisSeparationEnergyHasItsClosedForm)
{
  // MODEL 2.3: W = k F_0 V^(1/3), k = 1 + sqrt(4 V^(1/3)/(pi d)) - sqrt(1 + 4 V^(1/3)/(pi d))
  for (const double theta : {0.0, 30.0}) {
    Sim s;
    two_grains(s, D, D, 1e-3 * D,
               "normal hertz E 70e9 nu 0.3 capillary maugis gamma " + num(GAMMA) + " theta " +
                   num(theta) + " volume " + num(VM));
    const auto v = scales(s);
    const double f0 = PI * D * GAMMA * std::cos(theta * PI / 180);
    const double c = std::cbrt(VM);
    const double k = 1 + std::sqrt(4 * c / (PI * D)) - std::sqrt(1 + 4 * c / (PI * D));
    EXPECT_NEAR(v[sc::F0], f0, 1e-12 * f0);
    EXPECT_NEAR(v[sc::P_UNIT], f0 / (D * D), 1e-12 * f0 / (D * D));
    EXPECT_NEAR(v[sc::D_R], c, 1e-12 * c) << "Willett rupture distance V^(1/3)";
    EXPECT_NEAR(v[sc::W], k * f0 * c, 1e-10 * k * f0 * c);
    // the agitation unit V* = sqrt(F_0 D_r / m) (thesis Eq. 3.8) and the separation threshold
    // sqrt(W / m) (Eq. 3.10), smaller by sqrt(k)
    EXPECT_NEAR(v[sc::V_STAR], std::sqrt(f0 * c / grain_mass(D)), 1e-12 * v[sc::V_STAR]);
    EXPECT_NEAR(v[sc::V_SEPARATION], std::sqrt(k * f0 * c / grain_mass(D)),
                1e-10 * v[sc::V_SEPARATION]);
    EXPECT_NEAR(v[sc::D_MEAN], D, 1e-15);
    EXPECT_NEAR(v[sc::M_MEAN], grain_mass(D), 1e-12 * grain_mass(D));
  }
}

TEST(Scales, SoulieSeparationEnergyMatchesTheIntegral)
{
  // the Soulie law integrated in the test with the midpoint rule, Lian rupture
  const double theta = 20.0 * PI / 180, r = D / 2;
  Sim s;
  two_grains(s, D, D, 1e-3 * D,
             "normal hertz E 70e9 nu 0.3 capillary soulie gamma " + num(GAMMA) +
                 " theta 20 volume " + num(VM) + " rupture lian");
  const auto v = scales(s);
  const double vstar = VM / (r * r * r), lnv = std::log(vstar);
  const double a = -1.1 * std::pow(vstar, -0.53);
  const double b = (-0.148 * lnv - 0.96) * theta * theta - 0.0082 * lnv + 0.48;
  const double c = 0.0018 * lnv + 0.078;
  const double dr = (1 + theta / 2) * std::cbrt(VM);
  const int n = 200000;
  double w = 0;
  for (int k = 0; k < n; k++) {
    const double h = (k + 0.5) * dr / n;
    w += PI * GAMMA * r * (c + std::exp(a * h / r + b)) * dr / n;
  }
  EXPECT_NEAR(v[sc::D_R], dr, 1e-12 * dr);
  EXPECT_NEAR(v[sc::W], w, 1e-8 * w);
}

TEST(Scales, PolydisperseMeansAndCriticalStep)
{
  // grains of diameters D and 2D, linear undamped frictionless contacts: P_unit = F_0/<d^2>
  // with F_0 = pi <d> Gamma; the critical step 2 sqrt(m_ij/K_N) of the lightest pair (two
  // small grains)
  const double kn = 4e11 * D;
  Sim s;
  two_grains(s, D, 2 * D, 1e-3 * D,
             "normal linear kn " + num(kn) + " damping 0 capillary maugis gamma " + num(GAMMA) +
                 " theta 0 volume " + num(VM));
  const auto v = scales(s);
  const double dmean = 1.5 * D, d2 = 2.5 * D * D;
  const double mmean = 0.5 * (grain_mass(D) + grain_mass(2 * D));
  EXPECT_NEAR(v[sc::F0], PI * dmean * GAMMA, 1e-12 * v[sc::F0]);
  EXPECT_NEAR(v[sc::P_UNIT], PI * dmean * GAMMA / d2, 1e-12 * v[sc::P_UNIT]);
  EXPECT_NEAR(v[sc::D_MEAN], dmean, 1e-12 * dmean);
  EXPECT_NEAR(v[sc::D2_MEAN], d2, 1e-12 * d2);
  EXPECT_NEAR(v[sc::M_MEAN], mmean, 1e-12 * mmean);
  const double dtc = 2 * std::sqrt(grain_mass(D) / 2 / kn);
  EXPECT_NEAR(v[sc::DT_CRITICAL], dtc, 1e-12 * dtc);
}

TEST(Scales, PolydisperseSeparationEnergyMatchesTheIntegral)
{
  // grains of diameters D and 2D with a meniscus volume scaled by the pair surface: the scales
  // are those of a pair of grains of the mean diameter <d> = 1.5 D, whose meniscus volume is
  // V_m = V_0 (R^2 + R^2) / (2 R_min^2) = 2.25 V_0 (R = 0.75 D, R_min = D/2), D_r = V_m^(1/3)
  // (Willett), and W = -int_0^D_r F_cap dh with the Maugis force of diameter <d>, integrated
  // here with the midpoint rule
  Sim s;
  two_grains(s, D, 2 * D, 1e-3 * D,
             "normal hertz E 70e9 nu 0.3 capillary maugis gamma " + num(GAMMA) +
                 " theta 0 volume " + num(VM) + " scaled");
  const auto v = scales(s);
  const double d = 1.5 * D, volume = 2.25 * VM, dr = std::cbrt(volume);
  const double f0 = PI * d * GAMMA;
  const int n = 200000;
  double w = 0;
  for (int k = 0; k < n; k++) {
    const double h = (k + 0.5) * dr / n;
    w += f0 * (1 - 1 / std::sqrt(1 + 4 * volume / (PI * d * h * h))) * dr / n;
  }
  const double mmean = 0.5 * (grain_mass(D) + grain_mass(2 * D));
  EXPECT_NEAR(v[sc::F0], f0, 1e-12 * f0);
  EXPECT_NEAR(v[sc::D_R], dr, 1e-12 * dr);
  EXPECT_NEAR(v[sc::W], w, 1e-8 * w);
  EXPECT_NEAR(v[sc::V_STAR], std::sqrt(f0 * dr / mmean), 1e-12 * v[sc::V_STAR]);
  EXPECT_NEAR(v[sc::V_SEPARATION], std::sqrt(w / mmean), 1e-8 * v[sc::V_SEPARATION]);
}

TEST(Scales, DryGrainsHaveNoCapillaryScales)
{
  Sim s;
  two_grains(s, D, D, 1e-3 * D, "normal hertz E 70e9 nu 0.3");
  const auto v = scales(s);
  EXPECT_EQ(v[sc::F0], 0.0);
  EXPECT_EQ(v[sc::W], 0.0);
  EXPECT_EQ(v[sc::V_STAR], 0.0);
  EXPECT_EQ(v[sc::V_SEPARATION], 0.0);
  EXPECT_GT(v[sc::DT_CRITICAL], 0.0);
}

TEST(Scales, Errors)
{
  auto msg = error_message([](Sim &s) {
    two_grains(s, D, D, 1e-3 * D, "normal hertz E 70e9 nu 0.3");
    s.cmd("compute sc all wetgran/scales types 1 3");
  });
  EXPECT_NE(msg.find("'types' 1 3 must be in [1, 2]"), std::string::npos) << msg;
  msg = error_message([](Sim &s) {
    two_grains(s, D, D, 1e-3 * D, "normal hertz E 70e9 nu 0.3");
    s.cmd("compute sc all wetgran/scales size 1");
  });
  EXPECT_NE(msg.find("unknown keyword 'size'"), std::string::npos) << msg;
  msg = error_message([](Sim &s) {
    two_grains(s, D, D, 1e-3 * D, "normal hertz E 70e9 nu 0.3");
    s.cmd("compute sc all wetgran/scales types one 1");
  });
  EXPECT_NE(msg.find("Compute wetgran/scales: 'types' expects an integer, got 'one'"),
            std::string::npos)
      << msg;
  msg = error_message([](Sim &s) {
    two_grains(s, D, D, 1e-3 * D, "normal hertz E 70e9 nu 0.3");
    s.cmd("pair_style zero 1e-4");
    s.cmd("pair_coeff * *");
    s.cmd("compute sc all wetgran/scales");
    s.cmd("run 0");
  });
  EXPECT_NE(msg.find("requires pair_style wetgran"), std::string::npos) << msg;
}
