// fix wetgran/timestep: the time step it sets is the stated fraction of the critical step of
// the stiffest contact present, computed here from the contact's overlap, masses and radii;
// runs split in two or continued from a restart file take the same steps as one run.
#include "wetgran_fixture.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <utility>
#include <vector>

using namespace wetgran_test;

namespace {

// velocity Verlet with damping ratio zeta: stable for w dt < 2 (sqrt(1 + zeta^2) - zeta);
// with friction the sliding mode with rolling, w^2 = K_T (1/m_ij + R_i^2/I_i + R_j^2/I_j)
// (test_stability.cpp shows each mode to be the real stability limit of a contact)
double critical_step(double d1, double d2, double overlap, double zeta)
{
  const double etilde = E / (1 - NU * NU);
  const double dij = 2 * d1 * d2 / (d1 + d2);
  const double kn = 0.5 * etilde * std::sqrt(dij * overlap);
  const double kt = (2 - 2 * NU) / (2 - NU) * kn;
  const double m1 = grain_mass(d1), m2 = grain_mass(d2), meff = m1 * m2 / (m1 + m2);
  const double normal = 2 / std::sqrt(kn / meff) * (std::sqrt(1 + zeta * zeta) - zeta);
  // R^2 / I = 1 / (0.4 m)
  const double sliding = 2 / std::sqrt(kt * (1 / meff + 2.5 / m1 + 2.5 / m2));
  return std::min(normal, sliding);
}

// the critical step of the stiffest contact of the grains of `s` (periodic box, nearest
// images), Hertz stiffness at each contact's overlap but at least floor d_ij; `contacts`
// counts the contacts
double stiffest_contact_step(Sim &s, double floor, double zeta, int &contacts)
{
  const auto x = s.gather("x", 3);
  const auto radius = s.gather("radius", 1);
  const int n = static_cast<int>(radius.size());
  double box[3];
  for (int k = 0; k < 3; k++) box[k] = s.eval(std::string("l") + "xyz"[k]);
  double expected = 1e300;
  contacts = 0;
  for (int i = 0; i < n; i++)
    for (int j = i + 1; j < n; j++) {
      double rsq = 0;
      for (int k = 0; k < 3; k++) {
        double dx = x[3 * j + k] - x[3 * i + k];
        dx -= box[k] * std::round(dx / box[k]);    // nearest image
        rsq += dx * dx;
      }
      const double overlap = radius[i] + radius[j] - std::sqrt(rsq);
      if (overlap < 0) continue;
      contacts++;
      const double dij = 4 * radius[i] * radius[j] / (radius[i] + radius[j]);
      expected = std::min(expected, critical_step(2 * radius[i], 2 * radius[j],
                                                  std::max(overlap, floor * dij), zeta));
    }
  return expected;
}

const std::string COEFF = "normal hertz E 70e9 nu 0.3 damping 0.3 friction 0.3";

}    // namespace

TEST(Timestep, FollowsTheStiffestContact)
{
  const double d2 = 0.7 * D, overlap = 2e-3 * D;
  Sim s;
  two_grains(s, D, d2, -overlap, COEFF);
  s.cmd("pair_style wetgran dtoverlap 1e-4");
  s.cmd("pair_coeff * * " + COEFF);
  s.cmd("timestep 1e-12");
  s.cmd("fix dt all wetgran/timestep 10 fraction 0.3");
  s.cmd("run 0");
  const double expected = 0.3 * critical_step(D, d2, overlap, 0.3);
  EXPECT_NEAR(s.eval("dt"), expected, 1e-12 * expected);
  EXPECT_NEAR(s.eval("f_dt[2]"), expected / 0.3, 1e-12 * expected);
  const double dij = 2 * D * d2 / (D + d2);
  EXPECT_NEAR(s.eval("f_dt[3]"), overlap / dij, 1e-9 * overlap / dij);

  // a shallower contact counts as deep as the floor `dtoverlap` (default 1e-4 d_ij)
  place_second(s, D, d2, -1e-6 * D);
  s.cmd("run 0");
  const double floor_step = 0.3 * critical_step(D, d2, 1e-4 * dij, 0.3);
  EXPECT_NEAR(s.eval("dt"), floor_step, 1e-12 * floor_step);

  // no contact: the lightest grains of the type pair at the floor, with the smallest radius
  place_second(s, D, d2, 0.1 * D);
  s.cmd("unfix dt");
  s.cmd("fix dt all wetgran/timestep 10 dtoverlap 1e-3");
  s.cmd("run 0");
  const double none = 0.25 * critical_step(d2, d2, 1e-3 * d2, 0.3);
  EXPECT_NEAR(s.eval("dt"), none, 1e-12 * none);
  EXPECT_EQ(s.eval("f_dt[3]"), 0.0);
  // an upper bound
  s.cmd("unfix dt");
  s.cmd("fix dt all wetgran/timestep 10 max " + num(0.5 * none));
  s.cmd("run 0");
  EXPECT_NEAR(s.eval("dt"), 0.5 * none, 1e-15 * none);
}

TEST(Timestep, TheDeepestOfManyContactsSetsTheStep)
{
  // the wet gas: bridges pull the grains into contacts of several depths; the step is that
  // of the deepest (stiffest) overlap between grains whose masses and radii the test reads
  const std::string wet =
      COEFF + " capillary maugis gamma " + num(GAMMA) + " theta 0 volume " + num(VM);
  Sim s;
  wet_gas(s, "on", wet);
  s.cmd("pair_style wetgran dtoverlap 1e-5");
  s.cmd("pair_coeff * * " + wet);
  s.cmd("fix dt all wetgran/timestep 10");
  s.cmd("run 3000");
  s.cmd("unfix dt");
  s.cmd("fix dt all wetgran/timestep 1 fraction 0.5 dtoverlap 1e-9");
  s.cmd("run 0");
  int contacts = 0;
  const double expected = stiffest_contact_step(s, 0.0, 0.3, contacts);
  ASSERT_GT(contacts, 20);
  EXPECT_NEAR(s.eval("dt"), 0.5 * expected, 1e-9 * expected) << contacts << " contacts";
}

TEST(Timestep, SplitRunsAndRestartsTakeTheSameSteps)
{
  const std::string file = ::testing::TempDir() + "wetgran_timestep_restart.bin";
  const std::string fix = "fix dt all wetgran/timestep 7 fraction 0.2";
  Sim a;
  wet_gas(a);
  a.cmd(fix);
  a.cmd("run 1000");
  const double dt_mid = a.eval("dt");
  a.cmd("run 1000");
  const auto continuous = state(a);
  const double dt_end = a.eval("dt"), time_end = a.eval("time");
  EXPECT_NE(dt_mid, dt_end) << "the step follows the collisions";

  Sim b;
  wet_gas(b);
  b.cmd(fix);
  b.cmd("run 600");
  b.cmd("run 400");    // step 1000 is no multiple of 7: both runs keep the last reset
  b.cmd("write_restart " + file);
  Sim c;
  read_wet_gas(c, file);
  c.cmd(fix);
  c.cmd("run 1000");
  EXPECT_LT(state_difference(state(c), continuous), 1e-9);
  EXPECT_DOUBLE_EQ(c.eval("dt"), dt_end);
  EXPECT_NEAR(c.eval("time"), time_end, 1e-12 * time_end);
  std::remove(file.c_str());
}

TEST(Timestep, ATimeStepSetAfterReadRestartIsResetAtSetup)
{
  // a restart written between two resets (step 3001, resets every 7 steps), then a
  // `timestep` command before the fix is defined again: the first run resets dt at once
  const std::string wet =
      COEFF + " capillary maugis gamma " + num(GAMMA) + " theta 0 volume " + num(VM);
  const std::string file = ::testing::TempDir() + "wetgran_timestep_reset.bin";
  const std::string fix = "fix dt all wetgran/timestep 7 fraction 0.2";
  Sim a;
  wet_gas(a, "on", wet);
  a.cmd(fix);
  a.cmd("run 3000");
  a.cmd("run 1");    // step 3001, between two resets
  a.cmd("write_restart " + file);

  Sim b;
  read_wet_gas(b, file);
  b.cmd("timestep 1e-12");
  b.cmd(fix);
  b.cmd("run 0");
  int contacts = 0;
  const double expected = 0.2 * stiffest_contact_step(b, 1e-4, 0.3, contacts);
  ASSERT_GT(contacts, 10);
  EXPECT_NEAR(b.eval("dt"), expected, 1e-9 * expected);
  std::remove(file.c_str());
}

TEST(Timestep, BadInputIsRefused)
{
  // the commands after two grains in contact, and the message each must give
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"fix dt all wetgran/timestep 0", "N must be > 0, got 0"},
      {"fix dt all wetgran/timestep 10 fraction 1.5", "'fraction' must be in (0, 1], got 1.5"},
      {"fix dt all wetgran/timestep 10 skin 2", "unknown keyword 'skin'"},
      {"fix dt all wetgran/timestep 10 dtoverlap 1", "'dtoverlap' must be in (0, 1), got 1"},
      {"fix dt all wetgran/timestep 10 overlap 1e-4",
       "unknown keyword 'overlap' (expected fraction, dtoverlap, max)"},
      {"fix dt all wetgran/timestep 10 fraction abc",
       "Fix wetgran/timestep: 'fraction' expects a number, got 'abc'"},
      {"fix dt all wetgran/timestep 1.5", "Fix wetgran/timestep: 'N' expects an integer, got '1.5'"},
      {"pair_style gran/hertz/history 1e5 NULL 0 NULL 0.3 0\npair_coeff * *\n"
       "fix dt all wetgran/timestep 10\nrun 1",
       "requires pair_style wetgran"}};
  for (const auto &c : cases) {
    const auto msg = error_message([&](Sim &s) {
      two_grains(s, D, D, -1e-4 * D, COEFF);
      s.cmds(c.first);
    });
    EXPECT_NE(msg.find(c.second), std::string::npos) << c.first << ": " << msg;
  }
}
