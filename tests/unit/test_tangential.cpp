// Tangential spring (MODEL 2.4): stiffness, Coulomb limit on the elastic normal force,
// energy of load/unload cycles, objectivity under rigid rotation and spin.
#include "wetgran_fixture.h"

#include <gtest/gtest.h>

#include <array>

using namespace wetgran_test;

namespace {

const double KN = 4e11 * D;    // linear stiffness of the reference RPR scenes


std::array<double, 3> force_on(Sim &s, int id)
{
  const std::string i = std::to_string(id);
  return {s.eval("fx[" + i + "]"), s.eval("fy[" + i + "]"), s.eval("fz[" + i + "]")};
}

std::array<double, 3> unit_axis(Sim &s)
{
  std::array<double, 3> n = {s.eval("x[2]-x[1]"), s.eval("y[2]-y[1]"), s.eval("z[2]-z[1]")};
  const double r = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  for (auto &c : n) c /= r;
  return n;
}

// tangential part of the force on grain 2
std::array<double, 3> tangential_force(Sim &s)
{
  auto f = force_on(s, 2);
  const auto n = unit_axis(s);
  const double fn = f[0] * n[0] + f[1] * n[1] + f[2] * n[2];
  for (int k = 0; k < 3; k++) f[k] -= fn * n[k];
  return f;
}

double norm(const std::array<double, 3> &v) { return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }

}    // namespace

TEST(Tangential, SlidingAtZeroNormalForceResistsUpToMuF0)
{
  // linear law with F_Ne = F_0 balancing the capillary pull: total normal force 0
  const double delta0 = F0 / KN;
  const double mu = 0.3;
  Sim s;
  two_grains(s, D, D, -delta0,
             "normal linear kn " + num(KN) + " damping 0 friction 0.3 capillary maugis gamma " +
                 num(GAMMA) + " theta 0 volume " + num(VM));
  s.cmd("compute t all property/atom tqz");
  const double speed = 1e-5, dt = 1e-9;
  s.cmd("group second id 2");
  s.cmd("fix slide second move linear 0 " + num(speed) + " 0");
  for (int step = 1; step <= 40; step++) {
    s.cmd("run 1");
    const double ft = -tangential_force(s)[1];
    const double expected = std::min(KN * speed * dt * step, mu * F0);
    EXPECT_NEAR(ft, expected, 1e-6 * mu * F0) << "step " << step;
    EXPECT_NEAR(s.eval("fx[2]"), 0.0, 1e-6 * F0) << "total normal force vanishes";
    // moment on grain 2: l_2 F_T x n with F_T = -|F_T| y, n = x
    EXPECT_NEAR(s.atom_value("c_t", 2), (0.5 * D - 0.5 * delta0) * ft, 1e-6 * D * mu * F0);
    EXPECT_NEAR(s.atom_value("c_t", 1), (0.5 * D - 0.5 * delta0) * ft, 1e-6 * D * mu * F0);
  }
  EXPECT_NEAR(-tangential_force(s)[1], mu * F0, 1e-6 * mu * F0) << "sliding at mu F_0";
}

TEST(Tangential, HertzStiffnessRatio)
{
  // K_T = (2 - 2 nu)/(2 - nu) K_N, K_N = (E~/2) sqrt(d) delta^(1/2)
  const double delta = 1e-4 * D;
  const double kn = E / (1 - NU * NU) / 2 * std::sqrt(D * delta);
  const double kt = (2 - 2 * NU) / (2 - NU) * kn;
  Sim s;
  two_grains(s, D, D, -delta, "normal hertz E 70e9 nu 0.3 damping 0 friction 1.0");
  s.cmd("group second id 2");
  s.cmd("fix slide second move linear 0 0 1e-4");
  s.cmd("run 10");
  const double u = 10 * 1e-4 * 1e-9;
  EXPECT_NEAR(-tangential_force(s)[2], kt * u, 1e-6 * kt * u);
}

namespace {

// work done on the tangential spring by the driver along a closed (overlap, shear) path
double cycle_work(const std::vector<std::array<double, 2>> &corners, int steps_per_leg)
{
  const double dt = 1e-9;
  Sim s;
  two_grains(s, D, D, -corners[0][0], "normal hertz E 70e9 nu 0.3 damping 0 friction 10");
  s.cmd("group second id 2");
  s.cmd("run 1");
  double work = 0;
  for (size_t leg = 1; leg <= corners.size(); leg++) {
    const auto &a = corners[leg - 1], &b = corners[leg % corners.size()];
    const double vx = -(b[0] - a[0]) / (steps_per_leg * dt);    // overlap grows: move toward 1
    const double vy = (b[1] - a[1]) / (steps_per_leg * dt);
    s.cmd("fix drive second move linear " + num(vx) + " " + num(vy) + " 0");
    for (int k = 0; k < steps_per_leg; k++) {
      const double x0 = s.eval("x[2]"), y0 = s.eval("y[2]");
      s.cmd("run 1");
      const auto ft = tangential_force(s);
      work -= ft[0] * (s.eval("x[2]") - x0) + ft[1] * (s.eval("y[2]") - y0);
    }
    s.cmd("unfix drive");
  }
  return work;
}

}    // namespace

TEST(Tangential, LoadUnloadCycleCreatesNoEnergy)
{
  const double d1 = 1e-4 * D, d2 = 0.25e-4 * D, u = 0.3 * d2;
  const double k1 = (2 - 2 * NU) / (2 - NU) * E / (1 - NU * NU) / 2 * std::sqrt(D * d1);
  const double k2 = k1 * std::sqrt(d2 / d1);
  const double scale = 0.5 * k1 * u * u;
  // shear at high load, unload, unshear, reload: (K1 - K2) u^2 / 2 is lost, none created
  const double w1 = cycle_work({{d1, 0}, {d1, u}, {d2, u}, {d2, 0}}, 200);
  EXPECT_GT(w1, -1e-3 * scale);
  EXPECT_NEAR(w1, 0.5 * (k1 - k2) * u * u, 0.03 * scale);
  // the reverse order: shear at low load, load, unshear, unload
  const double w2 = cycle_work({{d2, 0}, {d2, u}, {d1, u}, {d1, 0}}, 200);
  EXPECT_GT(w2, -1e-3 * scale);
  EXPECT_NEAR(w2, 0.5 * (k1 - k2) * u * u, 0.03 * scale);
}

TEST(Tangential, RigidRotationKeepsForcesObjective)
{
  // a bonded, sheared pair turned rigidly by 90 degrees about z: normal and tangential
  // forces keep their magnitudes and turn with the pair
  const double delta = 1e-4 * D;
  const std::string coeff = "normal hertz E 70e9 nu 0.3 damping 0 friction 1.0 capillary maugis "
                            "gamma " + num(GAMMA) + " theta 0 volume " + num(VM);
  for (const bool out_of_plane : {false, true}) {
    Sim s;
    two_grains(s, D, D, -delta, coeff);
    s.cmd("group second id 2");
    s.cmd(out_of_plane ? "fix shear second move linear 0 0 1e-4"
                       : "fix shear second move linear 0 1e-4 0");
    s.cmd("run 20");
    s.cmd("unfix shear");
    s.cmd("velocity all set 0 0 0");
    s.cmd("run 0");
    const auto ft0 = tangential_force(s);
    const auto f0 = force_on(s, 2);
    const double fn0 = f0[0];
    ASSERT_GT(norm(ft0), 0.0);

    // rotate both grains about the pair centre, period P: 90 degrees in P/4
    const double period = 4e-5, dt = 1e-9;
    const int steps = static_cast<int>(std::lround(period / 4 / dt));
    const double xc = 0.5 * s.eval("x[2]+x[1]"), yc = 0.5 * s.eval("y[2]+y[1]");
    s.cmd("fix spin all move rotate " + num(xc) + " " + num(yc) + " 0 0 0 1 " + num(period));
    s.cmd("run " + std::to_string(steps));
    const auto n = unit_axis(s);
    EXPECT_NEAR(n[1], 1.0, 1e-9) << "the pair axis turned to +y";
    const auto f = force_on(s, 2);
    const auto ft = tangential_force(s);
    const double fn = f[0] * n[0] + f[1] * n[1] + f[2] * n[2];
    EXPECT_NEAR(fn, fn0, 1e-6 * std::fabs(fn0));
    EXPECT_NEAR(norm(ft), norm(ft0), 1e-6 * norm(ft0));
    // rotated by +90 degrees about z: (x, y, z) -> (-y, x, z)
    EXPECT_NEAR(ft[0], -ft0[1], 1e-4 * norm(ft0));
    EXPECT_NEAR(ft[1], ft0[0], 1e-4 * norm(ft0));
    EXPECT_NEAR(ft[2], ft0[2], 1e-4 * norm(ft0));
  }
}

TEST(Tangential, SpinAboutThePairAxisTurnsTheSpring)
{
  const double delta = 1e-4 * D;
  Sim s;
  two_grains(s, D, D, -delta, "normal hertz E 70e9 nu 0.3 damping 0 friction 1.0");
  s.cmd("group second id 2");
  s.cmd("fix shear second move linear 0 1e-4 0");
  s.cmd("run 20");
  s.cmd("unfix shear");
  s.cmd("velocity all set 0 0 0");
  s.cmd("run 0");
  const auto ft0 = tangential_force(s);
  const double period = 4e-5, dt = 1e-9;
  const int steps = static_cast<int>(std::lround(period / 4 / dt));
  const double yc = s.eval("y[1]");    // both centres on the x axis through y[1]
  s.cmd("fix spin all move rotate 0 " + num(yc) + " 0 1 0 0 " + num(period));
  s.cmd("run " + std::to_string(steps));
  const auto ft = tangential_force(s);
  // +90 degrees about x: (x, y, z) -> (x, -z, y)
  EXPECT_NEAR(norm(ft), norm(ft0), 1e-6 * norm(ft0));
  EXPECT_NEAR(ft[1], -ft0[2], 1e-4 * norm(ft0));
  EXPECT_NEAR(ft[2], ft0[1], 1e-4 * norm(ft0));
}

TEST(Tangential, LeverArmsStayWithinTheRadiiOnDeepOverlap)
{
  // radius ratio 10, the small grain overlapping the large one by more than its diameter:
  // the torques of F_T are l (F_T x n) on both grains, with l the distance from each centre
  // to the contact plane, |r^2 + R_i^2 - R_j^2| / (2 r), at most R_i (MODEL 2.4)
  const double small = 0.1 * D, large = D;
  for (const double rel : {0.2, 1.02, 1.1}) {
    const double overlap = rel * small;
    Sim s;
    two_grains(s, small, large, -overlap, "normal linear kn " + num(KN) + " damping 0 friction 0.5");
    // grain 1 held, grain 2 slid along y at a prescribed velocity
    s.cmd("group slider id 2");
    s.cmd("fix slide slider move linear 0.0 1e-3 0.0");
    s.cmd("timestep 1e-10");
    s.cmd("run 20");
    const auto ft = tangential_force(s);
    ASSERT_GT(norm(ft), 0.0);
    const auto n = unit_axis(s);
    const double r = s.eval("sqrt((x[2]-x[1])^2+(y[2]-y[1])^2+(z[2]-z[1])^2)");
    const double r1 = small / 2, r2 = large / 2;
    const double arm1 = std::min(std::fabs(r * r + r1 * r1 - r2 * r2) / (2 * r), r1);
    const double arm2 = std::min(std::fabs(r * r + r2 * r2 - r1 * r1) / (2 * r), r2);
    const double cross[3] = {ft[1] * n[2] - ft[2] * n[1], ft[2] * n[0] - ft[0] * n[2],
                             ft[0] * n[1] - ft[1] * n[0]};
    const auto torque = s.gather("torque", 3);    // ordered by atom ID
    for (int k = 0; k < 3; k++) {
      const double scale = arm2 * norm(ft);
      EXPECT_NEAR(torque[k], arm1 * cross[k], 1e-9 * scale)
          << "small grain, overlap/d_small " << rel << " axis " << k;
      EXPECT_NEAR(torque[3 + k], arm2 * cross[k], 1e-9 * scale)
          << "large grain, overlap/d_small " << rel << " axis " << k;
    }
  }
}
