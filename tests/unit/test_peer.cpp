// Against a peer: where the models coincide (Hertz, no damping, Mindlin tangential spring
// stored as a force and rescaled on unloading, Coulomb limit), pair wetgran follows LAMMPS'
// pair granular. The remaining differences are by design (doc/pair_wetgran.rst): pair
// wetgran computes the slip velocity with the lever arms R - delta/2 (pair granular uses R
// there and R - delta/2 only for torques) and also turns the stored spring with the spin
// about n.
#include "wetgran_fixture.h"

#include <gtest/gtest.h>

using namespace wetgran_test;

namespace {

std::vector<double> gas_run(const std::string &style, const std::string &coeff, int steps)
{
  Sim s;
  wet_gas(s, "on", "normal hertz E 70e9 nu 0.3 damping 0");
  s.cmd("pair_style " + style);
  s.cmd("pair_coeff * * " + coeff);
  s.cmd("run " + std::to_string(steps));
  return state(s);
}

// grain 2 hits grain 1 obliquely (impact parameter b) with a spin; returns v and omega
// of both grains after the collision
std::vector<double> oblique_impact(const std::string &style, const std::string &coeff, double b)
{
  Sim s;
  two_grains(s, D, D, 0.0, "normal hertz E 70e9 nu 0.3");
  s.cmd("pair_style " + style);
  s.cmd("pair_coeff * * " + coeff);
  // just out of contact, offset by the impact parameter b
  s.cmd("set atom 2 x " + num(std::sqrt(1.0001 * D * 1.0001 * D - b * b)) + " y " + num(b) + " z 0");
  s.cmd("set atom 2 vx -0.5 vy 0 vz 0");
  s.cmd("set atom 2 omega 0 2000 3000");
  s.cmd("fix nve all nve/sphere");
  s.cmd("timestep 1e-9");
  s.cmd("run 20000");
  std::vector<double> out;
  for (const char *name : {"v", "omega"}) {
    auto q = s.gather(name, 3);
    out.insert(out.end(), q.begin(), q.end());
  }
  return out;
}

double largest_difference(const std::vector<double> &a, const std::vector<double> &b,
                          size_t first, size_t count)
{
  double scale = 0, diff = 0;
  for (size_t k = first; k < first + count; k++) {
    scale = std::max(scale, std::fabs(a[k]));
    diff = std::max(diff, std::fabs(a[k] - b[k]));
  }
  return diff / scale;
}

}    // namespace

TEST(Peer, FrictionlessHertzMatchesPairGranular)
{
  const auto ours = gas_run("wetgran", "normal hertz E 70e9 nu 0.3 damping 0", 3000);
  const auto theirs =
      gas_run("granular", "hertz/material 70e9 0.0 0.3 tangential linear_nohistory 0.0 0.0", 3000);
  EXPECT_LT(state_difference(ours, theirs), 1e-9);
}

TEST(Peer, ObliqueFrictionalImpactsMatchPairGranular)
{
  const std::string wetgran = "normal hertz E 70e9 nu 0.3 damping 0 friction 0.3";
  const std::string granular =
      "hertz/material 70e9 0.0 0.3 tangential mindlin_rescale/force NULL 0.0 0.3";
  for (const double b : {0.2 * D, 0.5 * D, 0.8 * D}) {
    const auto ours = oblique_impact("wetgran", wetgran, b);
    const auto theirs = oblique_impact("granular", granular, b);
    const auto frictionless =
        oblique_impact("wetgran", "normal hertz E 70e9 nu 0.3 damping 0", b);
    // velocities and spins after the impact agree to the order of delta/R
    const double dv = largest_difference(ours, theirs, 0, 6);
    const double dw = largest_difference(ours, theirs, 6, 6);
    EXPECT_LT(dv, 2e-3) << "b/d " << b / D;
    EXPECT_LT(dw, 2e-3) << "b/d " << b / D;
    // friction changed the outcome far more than the models differ
    EXPECT_GT(largest_difference(ours, frictionless, 0, 12), 20 * std::max(dv, dw));
  }
}
