// Rolling and pivoting resistance (MODEL 2.5): spring stiffness and limits mu F_Ne.
#include "wetgran_fixture.h"

#include <gtest/gtest.h>

using namespace wetgran_test;

namespace {

const double KN = 4e11 * D;
const double KR = 0.025 * KN * D * D;
const double MUR = 0.02 * D;


const double DELTA = 1e-4 * D;    // overlap of the pair

// two grains in contact, grain 2 spinning at 1000 rad/s about `axis` (x = along n:
// pivoting; z: rolling), grain 1 at rest; torques in compute t
void spinning_pair(Sim &s, const std::string &axis, const std::string &group)
{
  two_grains(s, D, D, -DELTA,
             "normal linear kn " + num(KN) + " damping 0 " + group + " " + num(MUR) + " k " +
                 num(KR));
  s.cmd("compute t all property/atom tqx tqy tqz");
  s.cmd("set atom 2 omega " + std::string(axis == "x" ? "1000 0 0" : "0 0 1000"));
}

// the moment saturates at mu F_Ne on grain 2, opposite on grain 1
void check_moment_spring(const std::string &axis, const std::string &group)
{
  const double fne = KN * DELTA;
  const double w = 1e3, dt = 1e-9;
  Sim s;
  spinning_pair(s, axis, group);
  const int component = axis == "x" ? 1 : 3;
  const double limit = MUR * fne;
  const int saturation = static_cast<int>(limit / (KR * w * dt)) + 1;
  s.cmd("run " + std::to_string(saturation + 10));
  const std::string c = std::to_string(component);
  EXPECT_NEAR(s.atom_value("c_t[" + c + "]", 2), -limit, 1e-9 * limit) << group << " limit on grain 2";
  EXPECT_NEAR(s.atom_value("c_t[" + c + "]", 1), limit, 1e-9 * limit) << group << " opposite on grain 1";
  for (int other = 1; other <= 3; other++)
    if (other != component)
      EXPECT_NEAR(s.atom_value("c_t[" + std::to_string(other) + "]", 2), 0.0, 1e-12 * limit);
  EXPECT_EQ(s.eval("fy[2]"), 0.0) << "no friction group: no tangential force";
}

void check_moment_stiffness(const std::string &axis, const std::string &group)
{
  const double w = 1e3, dt = 1e-9;
  Sim s;
  spinning_pair(s, axis, group);
  s.cmd("run 5");
  const std::string c = axis == "x" ? "1" : "3";
  const double expected = -KR * w * dt * 5;
  EXPECT_NEAR(s.atom_value("c_t[" + c + "]", 2), expected, 1e-9 * std::fabs(expected)) << group;
}

}    // namespace

TEST(Rolling, StiffnessAndLimit)
{
  check_moment_stiffness("z", "rolling");
  check_moment_spring("z", "rolling");
}

TEST(Pivoting, StiffnessAndLimit)
{
  check_moment_stiffness("x", "pivoting");
  check_moment_spring("x", "pivoting");
}

TEST(Rolling, NoMomentOutOfContact)
{
  Sim s;
  two_grains(s, D, D, 1e-3 * D,
             "normal linear kn " + num(KN) + " rolling " + num(MUR) + " k " + num(KR) +
                 " capillary maugis gamma " + num(GAMMA) + " theta 0 volume " + num(VM) +
                 " creation " + num(2e-3 * D));
  s.cmd("compute t all property/atom tqz");
  s.cmd("set atom 2 omega 0 0 1000");
  s.cmd("run 5");
  EXPECT_LT(s.eval("fx[2]"), 0.0) << "bridged";
  EXPECT_EQ(s.atom_value("c_t", 2), 0.0) << "rolling resistance acts in contact only";
}
