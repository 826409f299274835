// Normal elasticity and damping (MODEL 2.1, 2.2) of pair wetgran against closed forms.
#include "wetgran_fixture.h"

#include <gtest/gtest.h>

using namespace wetgran_test;

namespace {

const std::string HERTZ = "normal hertz E 70e9 nu 0.3 damping 0";

// Hertz: F = (E~/3) sqrt(d_ij) delta^(3/2), E~ = E/(1 - nu^2)
double hertz_force(double d1, double d2, double delta)
{
  const double dij = 2 * d1 * d2 / (d1 + d2);
  return E / (1 - NU * NU) / 3.0 * std::sqrt(dij) * std::pow(delta, 1.5);
}

// coefficient of restitution of the Hertz law with damping gamma_n = 2 zeta sqrt(m K_N),
// integrated independently with RK4: m x'' = -F_Ne(x) - gamma_n(x) x'
double hertz_restitution(double meff, double d, double zeta, double v0)
{
  const double c = E / (1 - NU * NU) / 3.0 * std::sqrt(d);
  auto accel = [&](double x, double v) {
    if (x <= 0) return 0.0;
    const double kn = 1.5 * c * std::sqrt(x);
    return -(c * std::pow(x, 1.5) + 2 * zeta * std::sqrt(meff * kn) * v) / meff;
  };
  double x = 0, v = v0;
  const double h = 1e-12;
  for (int step = 0; step < 100000000; step++) {
    const double k1x = v, k1v = accel(x, v);
    const double k2x = v + 0.5 * h * k1v, k2v = accel(x + 0.5 * h * k1x, v + 0.5 * h * k1v);
    const double k3x = v + 0.5 * h * k2v, k3v = accel(x + 0.5 * h * k2x, v + 0.5 * h * k2v);
    const double k4x = v + h * k3v, k4v = accel(x + h * k3x, v + h * k3v);
    x += h / 6 * (k1x + 2 * k2x + 2 * k3x + k4x);
    v += h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
    if (x < 0 && step > 0) return -v / v0;
  }
  return -1;
}

// head-on collision at relative speed v0; returns the ratio of separation to approach speed
double measured_restitution(const std::string &coeff, double v0, double dt, int steps)
{
  Sim s;
  two_grains(s, D, D, 1e-13, coeff);
  s.cmd("timestep " + num(dt));
  head_on(s, v0);
  s.cmd("run " + std::to_string(steps));
  EXPECT_GT(s.eval("x[2]-x[1]"), D) << "the grains must have separated";
  return s.eval("vx[2]-vx[1]") / v0;
}

}    // namespace

TEST(Normal, HertzForceVersusOverlap)
{
  for (const double d2 : {D, 2 * D}) {
    for (const double rel : {1e-6, 1e-5, 1e-4, 1e-3, 1e-2}) {
      const double delta = rel * D;
      Sim s;
      two_grains(s, D, d2, -delta, HERTZ);
      s.cmd("run 0");
      const double expected = hertz_force(D, d2, delta);
      EXPECT_NEAR(s.eval("fx[2]"), expected, 1e-9 * expected) << "overlap/d " << rel;
      EXPECT_NEAR(s.eval("fx[1]"), -expected, 1e-9 * expected);
      EXPECT_NEAR(s.eval("fy[2]"), 0.0, 1e-12 * expected);
    }
  }
}

TEST(Normal, LinearForceVersusOverlap)
{
  const double kn = 4e11 * D;
  for (const double rel : {1e-6, 1e-4, 1e-2}) {
    Sim s;
    two_grains(s, D, D, -rel * D, "normal linear kn " + num(kn) + " damping 0");
    s.cmd("run 0");
    EXPECT_NEAR(s.eval("fx[2]"), kn * rel * D, 1e-6 * kn * rel * D);
  }
}

TEST(Normal, NoForceAtPositiveGapWhenDry)
{
  Sim s;
  two_grains(s, D, D, 1e-9, HERTZ);
  s.cmd("run 0");
  EXPECT_EQ(s.eval("fx[2]"), 0.0);
}

TEST(Normal, LinearRestitutionFollowsDampingRatio)
{
  // linear spring-dashpot: e = exp(-zeta pi / sqrt(1 - zeta^2))
  const double kn = 4e11 * D;
  for (const double zeta : {0.0, 0.1, 0.3, 0.6, 0.9}) {
    const std::string coeff =
        "normal linear kn " + num(kn) + " damping " + num(zeta);
    const double e = measured_restitution(coeff, 0.01, 1e-11, 4000);
    const double expected = std::exp(-zeta * PI / std::sqrt(1 - zeta * zeta));
    // accuracy relative to the approach speed
    EXPECT_NEAR(e, expected, 2e-3 * expected + 1e-4) << "zeta " << zeta;
  }
}

TEST(Normal, HertzRestitutionIndependentOfVelocity)
{
  const double meff = 0.5 * grain_mass(D);
  for (const double zeta : {0.0, 0.2, 0.5}) {
    const double expected = hertz_restitution(meff, D, zeta, 0.1);
    for (const double v0 : {0.05, 0.2}) {
      const std::string coeff = "normal hertz E 70e9 nu 0.3 damping " + num(zeta);
      const double e = measured_restitution(coeff, v0, 5e-11, 40000);
      EXPECT_NEAR(e, expected, 3e-3 * expected) << "zeta " << zeta << " v0 " << v0;
    }
  }
}

TEST(Normal, UnitSystems)
{
  // the same Hertz contact in si, cgs (E in dyne/cm^2, force in dyne) and real units (E in
  // atm, force in kcal/mol/Angstrom): E is given in pressure units in every system
  const double delta = 1e-4 * D;
  const double si = hertz_force(D, D, delta);
  struct System {
    std::string units;
    double length, pressure, force;    // one SI unit expressed in the system's units
  } systems[] = {{"si", 1.0, 1.0, 1.0},
                 {"cgs", 100.0, 10.0, 1e5},
                 {"real", 1e10, 1.0 / 101325.0, 1.0 / 6.9477e-11}};    // 1 kcal/mol/A = 6.9477e-11 N
  for (const auto &u : systems) {
    Sim s;
    const double d = D * u.length, box = 20 * d;
    s.cmds("units " + u.units + "\natom_style sphere\natom_modify map array\nboundary p p p\n"
           "comm_modify vel yes\n");
    s.cmd("region box block " + num(-box) + " " + num(box) + " " + num(-box) + " " + num(box) +
          " " + num(-box) + " " + num(box));
    s.cmd("create_box 1 box");
    s.cmd("create_atoms 1 single 0 0 0");
    s.cmd("create_atoms 1 single " + num(d - delta * u.length) + " 0 0");
    s.cmd("set group all diameter " + num(d));
    s.cmd("set group all density 1");
    s.cmd("pair_style wetgran");
    s.cmd("pair_coeff * * normal hertz E " + num(E * u.pressure) + " nu 0.3");
    s.cmd("run 0");
    EXPECT_NEAR(s.eval("fx[2]"), si * u.force, 2e-4 * si * u.force) << u.units;
  }
}
