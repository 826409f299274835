// Time step and numerical safety of pair wetgran: the critical time step the pair reports is
// the stability limit of the integration, a time step above it is warned about and one far
// above refused, and a non-finite force stops the run naming the pair.
#include "wetgran_fixture.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <sstream>

using namespace wetgran_test;

namespace {

// velocity Verlet with the damping force taken at the half-step velocity is stable for
// w dt < 2 (sqrt(1 + zeta^2) - zeta), w = sqrt(K / m_ij) (Jury criterion on the one-step map)
double critical_step(double k, double meff, double zeta)
{
  return 2.0 / std::sqrt(k / meff) * (std::sqrt(1.0 + zeta * zeta) - zeta);
}

// the log of a few steps run at time step dt
std::string log_of_run(const std::string &coeff, double dt, const std::string &name)
{
  const std::string file = ::testing::TempDir() + "wetgran_" + name + ".log";
  {
    Sim s;
    s.cmd("log " + file);
    two_grains(s, D, D, -1e-3 * D, coeff);
    s.cmd("fix nve all nve/sphere");
    s.cmd("timestep " + num(dt));
    s.cmd("run 3");
  }
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  std::remove(file.c_str());
  return text.str();
}

}    // namespace

TEST(Stability, CriticalStepIsTheStabilityLimit)
{
  // a linear contact held closed by a Maugis bridge (constant F_0 in contact): a damped
  // oscillator about the overlap F_0 / K_N
  const double kn = 4e11 * D, meff = grain_mass(D) / 2;
  const double gamma = 0.0727, f0 = PI * D * gamma, rest = f0 / kn;
  for (const double zeta : {0.0, 0.5}) {
    const double dtc = critical_step(kn, meff, zeta);
    for (const double fraction : {0.9, 1.1}) {
      Sim s;
      two_grains(s, D, D, -1.2 * rest,
                 "normal linear kn " + num(kn) + " damping " + num(zeta) +
                     " capillary maugis gamma " + num(gamma) + " theta 0 volume " + num(VM));
      s.cmd("fix nve all nve/sphere");
      s.cmd("timestep " + num(fraction * dtc));
      s.cmd("pair_style wetgran dtcheck no");
      s.cmd("pair_coeff * * normal linear kn " + num(kn) + " damping " + num(zeta) +
            " capillary maugis gamma " + num(gamma) + " theta 0 volume " + num(VM));
      double largest = 0.0;
      for (int step = 0; step < 400; step++) {
        s.cmd("run 1 pre no post no");
        largest = std::max(largest, std::fabs(D - s.eval("x[2]-x[1]") - rest) / (0.2 * rest));
        if (largest > 100) break;
      }
      if (fraction < 1)
        EXPECT_LT(largest, 3.0) << "zeta " << zeta << ": stable below the critical step";
      else
        EXPECT_GT(largest, 100.0) << "zeta " << zeta << ": unstable above it";
    }
  }
}

TEST(Stability, TimeStepAboveTheCriticalStepIsWarnedAboutOrRefused)
{
  // Hertz stiffness at overlap/d = 0.01 (the default of dtcheck), damping 0.3, friction:
  // the sliding mode with rolling has the inverse mass 1/m_ij + 2 R^2/I = 3.5/m_ij
  const double zeta = 0.3, etilde = E / (1 - NU * NU);
  const double kn = 0.5 * etilde * std::sqrt(D * 0.01 * D), kt = (2 - 2 * NU) / (2 - NU) * kn;
  const double meff = grain_mass(D) / 2;
  const double dtc =
      std::min(critical_step(kn, meff, zeta), 2.0 / std::sqrt(kt * 3.5 / meff));
  const std::string coeff = "normal hertz E 70e9 nu 0.3 damping 0.3 friction 0.3";
  std::string log = log_of_run(coeff, 0.95 * dtc, "dt_fine");
  EXPECT_NE(log.find("critical time step"), std::string::npos) << log;
  EXPECT_EQ(log.find("WARNING"), std::string::npos) << log;
  log = log_of_run(coeff, 1.05 * dtc, "dt_warn");
  EXPECT_NE(log.find("exceeds the critical step"), std::string::npos) << log;

  auto msg = error_message([&](Sim &s) {
    two_grains(s, D, D, -1e-3 * D, coeff);
    s.cmd("fix nve all nve/sphere");
    s.cmd("timestep " + num(10 * dtc));    // 10x the time step
    s.cmd("run 3");
  });
  EXPECT_NE(msg.find("the run would be unstable"), std::string::npos) << msg;
  msg = error_message([&](Sim &s) {
    // 1000x the Young modulus at the critical time step of the physical one
    two_grains(s, D, D, -1e-6 * D, "normal hertz E 70e12 nu 0.3 damping 0.3 friction 0.3");
    s.cmd("fix nve all nve/sphere");
    s.cmd("timestep " + num(dtc));
    s.cmd("run 3");
  });
  EXPECT_NE(msg.find("the run would be unstable"), std::string::npos) << msg;
}

TEST(Stability, NonFiniteForceStopsTheRun)
{
  const auto msg = error_message([](Sim &s) {
    two_grains(s, D, D, -1e-6 * D,
               "normal hertz E 70e9 nu 0.3 capillary maugis gamma 0.07 theta 0 volume " +
                   num(VM));
    s.cmd("fix nve all nve/sphere");
    s.cmd("variable huge equal 1e308*10");
    s.cmd("fix a all adapt 1 pair wetgran gamma * * v_huge reset no");
    s.cmd("run 2");
  });
  EXPECT_NE(msg.find("non-finite force between atoms 1 and 2"), std::string::npos) << msg;
}

TEST(Stability, SuspiciousInputIsWarnedAbout)
{
  // a contact angle that looks like radians, and a bridge longer than the grains' radius
  std::string log = log_of_run(
      "normal hertz E 70e9 nu 0.3 capillary maugis gamma 0.07 theta 0.5 volume " + num(VM),
      1e-9, "theta");
  EXPECT_NE(log.find("0.5 looks like radians"), std::string::npos) << log;
  log = log_of_run("normal hertz E 70e9 nu 0.3 capillary maugis gamma 0.07 theta 0 volume " +
                       num(0.2 * D * D * D),
                   1e-9, "long_bridge");
  EXPECT_NE(log.find("exceeds the radius"), std::string::npos) << log;
}
