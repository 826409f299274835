// Capillary bridges (MODEL 2.3): force laws, hysteresis, separation energy, sticking.
#include "wetgran_fixture.h"

#include <gtest/gtest.h>

using namespace wetgran_test;

namespace {

const std::string DRY_HERTZ = "normal hertz E 70e9 nu 0.3 damping 0 ";

std::string capillary(const std::string &law, double theta_deg, double volume,
                      const std::string &extra = "")
{
  char buf[256];
  snprintf(buf, sizeof(buf), "capillary %s gamma %.17g theta %.17g volume %.17g %s", law.c_str(),
           GAMMA, theta_deg, volume, extra.c_str());
  return buf;
}

// MODEL 2.3, Maugis, written out independently of the package
double maugis(double d1, double d2, double theta, double v, double h)
{
  const double dij = 2 * d1 * d2 / (d1 + d2);
  const double f0 = PI * dij * GAMMA * std::cos(theta);
  if (h <= 0) return -f0;
  return -f0 * (1 - 1 / std::sqrt(1 + 4 * v / (PI * dij * h * h)));
}

// MODEL 2.3, Soulie
double soulie(double d1, double d2, double theta, double v, double h)
{
  const double r1 = 0.5 * std::min(d1, d2), r2 = 0.5 * std::max(d1, d2);
  const double vs = v / (r2 * r2 * r2);
  const double a = -1.1 * std::pow(vs, -0.53);
  const double b = (-0.148 * std::log(vs) - 0.96) * theta * theta - 0.0082 * std::log(vs) + 0.48;
  const double c = 0.0018 * std::log(vs) + 0.078;
  return -PI * GAMMA * std::sqrt(r1 * r2) * (c + std::exp(a * std::max(h, 0.0) / r2 + b));
}

// two grains put into contact so that a bridge forms (run 1 stores it)
void bridged_pair(Sim &s, double d1, double d2, const std::string &coeff)
{
  two_grains(s, d1, d2, -1e-9 * D, coeff);
  s.cmd("run 1");
}

void at_gap(Sim &s, double d1, double d2, double h, int steps = 0)
{
  place_second(s, d1, d2, h);
  s.cmd("run " + std::to_string(steps));
}

}    // namespace

TEST(Capillary, MaugisForceVersusGap)
{
  const double dr = std::cbrt(VM);    // Willett rupture distance
  for (const double d2 : {D, 2 * D}) {
    for (const double theta_deg : {0.0, 30.0}) {
      Sim s;
      bridged_pair(s, D, d2, DRY_HERTZ + capillary("maugis", theta_deg, VM));
      for (int k = 1; k <= 20; k++) {
        const double h = 0.049999 * k * dr;
        at_gap(s, D, d2, h);
        const double expected = maugis(D, d2, theta_deg * PI / 180, VM, h);
        EXPECT_NEAR(s.eval("fx[2]"), expected, 1e-10 * std::fabs(expected))
            << "d2/d " << d2 / D << " theta " << theta_deg << " h/D_r " << h / dr;
        EXPECT_NEAR(s.eval("fx[1]"), -expected, 1e-10 * std::fabs(expected));
      }
    }
  }
}

TEST(Capillary, SoulieForceVersusGap)
{
  const double dr = std::cbrt(VM);
  for (const double d2 : {D, 1.5 * D, 2 * D}) {
    for (const double theta_deg : {0.0, 40.0}) {
      Sim s;
      bridged_pair(s, D, d2, DRY_HERTZ + capillary("soulie", theta_deg, VM));
      for (int k = 0; k < 20; k++) {
        const double h = 0.049999 * k * dr + 1e-3 * dr;
        at_gap(s, D, d2, h);
        const double expected = soulie(D, d2, theta_deg * PI / 180, VM, h);
        EXPECT_NEAR(s.eval("fx[2]"), expected, 1e-10 * std::fabs(expected))
            << "d2/d " << d2 / D << " theta " << theta_deg << " h/D_r " << h / dr;
      }
      // in contact the force is the h = 0 value, added to the elastic repulsion
      place_second(s, D, d2, -1e-6 * D);
      s.cmd("run 0");
      const double dij = 2 * D * d2 / (D + d2);
      const double elastic = E / (1 - NU * NU) / 3 * std::sqrt(dij) * std::pow(1e-6 * D, 1.5);
      const double expected = elastic + soulie(D, d2, theta_deg * PI / 180, VM, 0.0);
      EXPECT_NEAR(s.eval("fx[2]"), expected, 1e-8 * std::fabs(expected));
    }
  }
}

TEST(Capillary, BridgeLivesFromContactToRupture)
{
  const double dr = std::cbrt(VM);
  Sim s;
  bridged_pair(s, D, D, DRY_HERTZ + capillary("maugis", 0, VM));
  at_gap(s, D, D, 0.999 * dr, 1);
  EXPECT_LT(s.eval("fx[2]"), 0.0) << "bridge present just inside D_r";
  at_gap(s, D, D, 1.001 * dr, 1);
  EXPECT_EQ(s.eval("fx[2]"), 0.0) << "bridge ruptured beyond D_r";
  at_gap(s, D, D, 0.5 * dr, 1);
  EXPECT_EQ(s.eval("fx[2]"), 0.0) << "a ruptured bridge does not re-form without contact";
  at_gap(s, D, D, -1e-9 * D, 1);
  at_gap(s, D, D, 0.5 * dr, 1);
  EXPECT_NEAR(s.eval("fx[2]"), maugis(D, D, 0, VM, 0.5 * dr), 1e-10 * F0)
      << "a new contact forms a new bridge";
}

TEST(Capillary, NoBridgeWhenApproachingFromAfar)
{
  const double dr = std::cbrt(VM);
  for (const double h : {0.9 * dr, 0.5 * dr, 0.01 * dr}) {
    Sim s;
    two_grains(s, D, D, h, DRY_HERTZ + capillary("maugis", 0, VM));
    s.cmd("run 1");
    EXPECT_EQ(s.eval("fx[2]"), 0.0) << "h/D_r " << h / dr;
  }
}

TEST(Capillary, CreationDistanceFormsBridgeBeforeContact)
{
  const double dr = std::cbrt(VM);
  Sim s;
  two_grains(s, D, D, 0.2 * dr,
             DRY_HERTZ + capillary("maugis", 0, VM, "creation " + num(0.3 * dr)));
  s.cmd("run 1");
  EXPECT_NEAR(s.eval("fx[2]"), maugis(D, D, 0, VM, 0.2 * dr), 1e-10 * F0);
}

TEST(Capillary, RuptureRules)
{
  const double theta = 30.0 * PI / 180;
  const double r = 0.5 * D;
  const double s3 = std::cbrt(VM / (r * r * r));
  struct Case {
    std::string keyword;
    double dr;
  } cases[] = {{"rupture willett", std::cbrt(VM)},
               {"rupture lian", (1 + theta / 2) * std::cbrt(VM)},
               {"rupture herminghaus", r * (1 + theta / 2) * (s3 + 0.1 * s3 * s3)},
               {"rupture 5e-6", 5e-6}};
  for (const auto &c : cases) {
    Sim s;
    bridged_pair(s, D, D, DRY_HERTZ + capillary("maugis", 30, VM, c.keyword));
    at_gap(s, D, D, (1 - 1e-6) * c.dr, 1);
    EXPECT_LT(s.eval("fx[2]"), 0.0) << c.keyword;
    at_gap(s, D, D, (1 + 1e-6) * c.dr, 1);
    EXPECT_EQ(s.eval("fx[2]"), 0.0) << c.keyword;
  }
}

TEST(Capillary, ScaledMeniscusVolume)
{
  // V_m(ij) = V_0 (R_i^2 + R_j^2) / (2 R_min^2); R_min = smallest radius present
  const double d2 = 2 * D;
  const double v = VM * (0.25 * D * D + 0.25 * d2 * d2) / (2 * 0.25 * D * D);
  const double h = 0.3 * std::cbrt(VM);
  Sim s;
  bridged_pair(s, D, d2, DRY_HERTZ + capillary("maugis", 0, VM, "scaled"));
  at_gap(s, D, d2, h);
  EXPECT_NEAR(s.eval("fx[2]"), maugis(D, d2, 0, v, h), 1e-10 * F0);
  // explicit R_min
  Sim t;
  bridged_pair(t, D, d2, DRY_HERTZ + capillary("maugis", 0, VM, "scaled " + num(0.25 * D)));
  at_gap(t, D, d2, h);
  const double v2 = VM * (0.25 * D * D + 0.25 * d2 * d2) / (2 * 0.0625 * D * D);
  EXPECT_NEAR(t.eval("fx[2]"), maugis(D, d2, 0, v2, h), 1e-10 * F0);
}

TEST(Capillary, SeparationEnergyMatchesClosedForm)
{
  // W = -int_0^{D_r} F_cap dh = k F_0 V^(1/3), k = 1 + sqrt(4 V^(1/3)/(pi d)) - sqrt(1 + ...)
  const double dr = std::cbrt(VM);
  const double a = 4 * dr / (PI * D);
  const double w_exact = (1 + std::sqrt(a) - std::sqrt(1 + a)) * F0 * dr;
  EXPECT_NEAR(w_exact / (F0 * dr), 0.295, 1e-3);
  Sim s;
  bridged_pair(s, D, D, DRY_HERTZ + capillary("maugis", 0, VM));
  const int n = 400;
  double work = 0;
  for (int k = 0; k < n; k++) {
    at_gap(s, D, D, (k + 0.5) * dr / n);
    work -= s.eval("fx[2]") * dr / n;
  }
  EXPECT_NEAR(work, w_exact, 1e-3 * w_exact);
}

TEST(Capillary, CollisionSticksBelowAndRebondsAboveThreshold)
{
  // elastic grains (zeta = 0): the pair leaves contact with its approach speed and
  // separates only if mu v^2 / 2 > W
  const double dr = std::cbrt(VM);
  const double a = 4 * dr / (PI * D);
  const double w = (1 + std::sqrt(a) - std::sqrt(1 + a)) * F0 * dr;
  const double mu = 0.5 * grain_mass(D);
  const double vc = std::sqrt(2 * w / mu);
  for (const double ratio : {0.97, 1.03}) {
    const double v0 = ratio * vc;
    Sim s;
    two_grains(s, D, D, 1e-3 * dr, DRY_HERTZ + capillary("maugis", 0, VM));
    head_on(s, v0);
    s.cmd("run 150000");
    const double gap = s.eval("x[2]-x[1]") - D;
    const double v = s.eval("vx[2]-vx[1]");
    if (ratio < 1) {
      EXPECT_LT(gap, dr) << "below the threshold the bridge holds";
    } else {
      EXPECT_GT(gap, dr) << "above the threshold the grains separate";
      // energy balance: mu v^2/2 = mu v0^2/2 - W
      EXPECT_NEAR(0.5 * mu * v * v, 0.5 * mu * v0 * v0 - w, 2e-3 * w);
    }
  }
}

TEST(Capillary, FixAdaptDriesTheMaterial)
{
  const double h = 0.3 * std::cbrt(VM);
  Sim s;
  bridged_pair(s, D, D, DRY_HERTZ + capillary("maugis", 0, VM));
  at_gap(s, D, D, h);
  EXPECT_LT(s.eval("fx[2]"), 0.0);
  s.cmds("variable g equal 0\nfix dry all adapt 1 pair wetgran gamma * * v_g reset no\n");
  s.cmd("run 1");
  EXPECT_EQ(s.eval("fx[2]"), 0.0);
}
