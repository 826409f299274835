// Ordinary LAMMPS workflows with pair wetgran: fix pour into empty boxes and onto beds,
// mechanisms switched on and off between runs, fix adapt of the damping, velocities drawn
// anew between runs, neighbor multi with collection/interval.
#include "wetgran_fixture.h"

#include "atom.h"
#include "force.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "pair_wetgran.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <map>
#include <utility>

using namespace wetgran_test;
using LAMMPS_NS::PairWetgran;
using LAMMPS_NS::Wetgran::PairForces;

namespace {

// What each pair of the pair style's neighbor list exerts now, keyed by the atom IDs a < b of
// the two grains, with n, F_T and moments as exerted on b (single rank: periodic images key
// to the same pair).
std::map<std::pair<int, int>, PairForces> pair_snapshot(Sim &s)
{
  s.cmd("run 0");
  auto *pair = dynamic_cast<PairWetgran *>(s.lmp->force->pair);
  EXPECT_NE(pair, nullptr);
  std::map<std::pair<int, int>, PairForces> out;
  const auto *tag = s.lmp->atom->tag;
  const auto *list = pair->list;
  for (int ii = 0; ii < list->inum; ii++) {
    const int i = list->ilist[ii];
    for (int jj = 0; jj < list->numneigh[i]; jj++) {
      const int j = list->firstneigh[i][jj] & NEIGHMASK;
      PairForces f;
      EXPECT_TRUE(pair->pair_forces(i, j, f));
      const int a = static_cast<int>(std::min(tag[i], tag[j]));
      const int b = static_cast<int>(std::max(tag[i], tag[j]));
      if (tag[i] > tag[j])    // seen from the grain of smaller ID: n, F_T, moment on b
        for (int k = 0; k < 3; k++) {
          f.n[k] = -f.n[k];
          f.ft[k] = -f.ft[k];
          f.moment[k] = -f.moment[k];
        }
      if (f.interacting) out[{a, b}] = f;
    }
  }
  return out;
}

double norm3(const double *v) { return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }

// largest overlap / diameter of any pair, periodic in x and y with period `box`
double largest_relative_overlap(Sim &s, double box)
{
  const auto x = s.gather("x", 3);
  const auto r = s.gather("radius", 1);
  double worst = 0.0;
  for (size_t a = 0; a < r.size(); a++)
    for (size_t b = a + 1; b < r.size(); b++) {
      double d[3];
      for (int k = 0; k < 3; k++) {
        d[k] = x[3 * b + k] - x[3 * a + k];
        if (k < 2) d[k] -= box * std::round(d[k] / box);
      }
      const double overlap = r[a] + r[b] - norm3(d);
      worst = std::max(worst, overlap / (2 * std::min(r[a], r[b])));
    }
  return worst;
}

// A 4 x 4 box open at the top, a frictional floor, gravity 1 (lj units).
void pour_box(Sim &s, const std::string &coeff)
{
  s.cmds("units lj\natom_style sphere\natom_modify map array\nboundary p p fm\n"
         "comm_modify vel yes\nnewton off\n"
         "region box block -2 2 -2 2 0 20 units box\ncreate_box 1 box\n"
         "neighbor 0.2 bin\nneigh_modify delay 0\n");
  s.cmd("pair_style wetgran");
  s.cmd("pair_coeff * * " + coeff);
  s.cmds("timestep 0.001\nfix nve all nve/sphere\nfix grav all gravity 1.0 vector 0 0 -1\n"
         "fix floor all wall/gran hooke/history 2000.0 NULL 50.0 NULL 0.5 0 zplane 0.0 NULL\n");
}

const std::string DRY_LJ = "normal linear kn 2000 damping 0.5 friction 0.5";
const double KN_LJ = 2000.0;
const double GRAIN_MASS_LJ = PI / 6.0;    // d = 1, density 1

}    // namespace

TEST(Workflows, PourIntoEmptyBoxDry)
{
  Sim s;
  pour_box(s, DRY_LJ);
  s.cmd("region slab block -1.5 1.5 -1.5 1.5 8 18 units box");
  s.cmd("fix ins all pour 30 1 4767 vol 0.3 10 diam one 1.0 region slab");
  s.cmd("run 0");
  // the cutoff covers two poured grains: 2 R + skin
  EXPECT_DOUBLE_EQ(s.lmp->neighbor->cutneighmax, 1.0 + 0.2);
  s.cmd("run 12000");
  EXPECT_EQ(s.lmp->atom->natoms, 30);
  // no contact carries more than the weight of all grains (twice, for impacts still
  // damping out): overlap <= 2 N m g / K_N
  const double bound = 2 * 30 * GRAIN_MASS_LJ / KN_LJ;
  EXPECT_LT(largest_relative_overlap(s, 4.0), bound);
}

TEST(Workflows, PourIntoEmptyBoxChecksTheTimeStepOnceGrainsExist)
{
  // the critical step of two poured grains (d = 1, m = pi/6, K_T = K_N) is about 0.012
  const auto msg = error_message([](Sim &s) {
    pour_box(s, DRY_LJ);
    s.cmd("region slab block -1.5 1.5 -1.5 1.5 8 18 units box");
    s.cmd("fix ins all pour 30 1 4767 vol 0.3 10 diam one 1.0 region slab");
    s.cmd("timestep 0.05");
    s.cmd("run 100");
  });
  EXPECT_NE(msg.find("the run would be unstable"), std::string::npos) << msg;
}

TEST(Workflows, PourIntoEmptyBoxWet)
{
  Sim s;
  // D_r = V^(1/3) = 0.1; F_0 = pi d Gamma = 0.314 against a weight of 0.52
  pour_box(s, DRY_LJ + " capillary maugis gamma 0.1 theta 0 volume 1e-3");
  s.cmd("region slab block -1.5 1.5 -1.5 1.5 8 18 units box");
  s.cmd("fix ins all pour 30 1 4767 vol 0.3 10 diam one 1.0 region slab");
  s.cmd("run 0");
  EXPECT_NEAR(s.lmp->neighbor->cutneighmax, 1.0 + 0.1 + 0.2, 1e-12);
  s.cmd("run 12000");
  const auto pairs = pair_snapshot(s);
  int bridges = 0;
  for (const auto &p : pairs) bridges += p.second.bridged;
  EXPECT_GE(bridges, 30) << "settled wet grains are bridged to their neighbours";
  // contact forces: the weight of all grains plus the pull of every bridge, twice
  const double f0 = PI * 0.1;
  const double bound = 2 * (30 * GRAIN_MASS_LJ + bridges * f0) / KN_LJ;
  EXPECT_LT(largest_relative_overlap(s, 4.0), bound);
}

TEST(Workflows, PourLargerGrainsOntoBed)
{
  Sim s;
  pour_box(s, DRY_LJ);
  // a bed of 64 grains of diameter 0.5 in contact (simple cubic, spacing 0.5)
  s.cmds("lattice sc 8\nregion bed block -2.01 1.99 -2.01 1.99 0.3 0.7 units box\n");
  s.cmd("create_atoms 1 region bed");
  s.cmd("set group all diameter 0.5");
  s.cmd("region slab block -1.2 1.2 -1.2 1.2 6 18 units box");
  s.cmd("fix ins all pour 6 1 12345 vol 0.2 10 diam one 1.5 region slab");
  s.cmd("run 0");
  EXPECT_DOUBLE_EQ(s.lmp->neighbor->cutneighmax, 1.5 + 0.2) << "two poured grains";
  s.cmd("run 15000");
  const int n = static_cast<int>(s.lmp->atom->natoms);
  EXPECT_EQ(n, 64 + 6);
  // the large grains rest on the bed, none has sunk into it
  const auto x = s.gather("x", 3);
  const auto r = s.gather("radius", 1);
  for (int a = 0; a < n; a++)
    if (r[a] > 0.5) EXPECT_GT(x[3 * a + 2], 1.0) << "large grain " << a + 1 << " in the bed";
  const double weight = (64 * PI / 6 * 0.125 + 6 * PI / 6 * 3.375);
  EXPECT_LT(largest_relative_overlap(s, 4.0), 2 * weight / KN_LJ / 0.5);
}

TEST(Workflows, MechanismsSwitchBetweenRunsKeepWhatStaysOn)
{
  Sim s;
  wet_gas(s);
  s.cmd("run 7000");    // aggregates with a few dozen contacts
  const auto full = pair_snapshot(s);
  int sliding = 0, rolling = 0, bridged = 0;
  double ft_scale = 0.0;
  for (const auto &p : full) {
    sliding += norm3(p.second.ft) > 0;
    rolling += norm3(p.second.moment) > 0;
    bridged += p.second.bridged;
    ft_scale = std::max(ft_scale, norm3(p.second.ft));
  }
  ASSERT_GT(sliding, 10);
  ASSERT_GT(rolling, 10);
  ASSERT_GT(bridged, 10);

  // dry, no rolling or pivoting: tangential springs keep their values, bridges and
  // moments are gone
  s.cmd("pair_coeff * * normal hertz E 70e9 nu 0.3 damping 0.3 friction 0.3");
  const auto dry = pair_snapshot(s);
  int compared = 0;
  for (const auto &p : full) {
    if (p.second.overlap <= 0.0) continue;
    ASSERT_TRUE(dry.count(p.first)) << "contact " << p.first.first << " " << p.first.second;
    const PairForces &f = dry.at(p.first);
    for (int k = 0; k < 3; k++) EXPECT_NEAR(f.ft[k], p.second.ft[k], 1e-12 * ft_scale);
    EXPECT_EQ(norm3(f.moment), 0.0);
    EXPECT_FALSE(f.bridged);
    compared++;
  }
  EXPECT_GT(compared, 10);
  for (const auto &p : dry) EXPECT_GT(p.second.overlap, 0.0) << "dry grains interact in contact";

  // all mechanisms again: springs kept, moments start at zero, bridges form at contact only
  s.cmd("pair_coeff * * " + full_physics_coeff());
  const auto wet = pair_snapshot(s);
  for (const auto &p : dry) {
    ASSERT_TRUE(wet.count(p.first));
    const PairForces &f = wet.at(p.first);
    for (int k = 0; k < 3; k++) EXPECT_NEAR(f.ft[k], p.second.ft[k], 1e-12 * ft_scale);
    EXPECT_EQ(norm3(f.moment), 0.0);
    EXPECT_TRUE(f.bridged);
  }
  EXPECT_EQ(wet.size(), dry.size()) << "no bridge between distant grains";
  s.cmd("run 500");
}

TEST(Workflows, PairForcesBetweenAMechanismChangeAndTheNextRun)
{
  // rolling and pivoting switched on: write_restart lays the history out anew before any
  // neighbor build; what the pairs exert is then read from the new layout, springs and
  // bridges kept, the moments at zero
  const std::string file = ::testing::TempDir() + "wetgran_relayout_pair_forces.bin";
  Sim s;
  wet_gas(s, "on",
          "normal hertz E 70e9 nu 0.3 damping 0.3 friction 0.3 capillary maugis gamma " +
              num(GAMMA) + " theta 10 volume " + num(VM) + " scaled");
  s.cmd("fix dt all wetgran/timestep 10");
  s.cmd("run 3000");
  auto *pair = dynamic_cast<PairWetgran *>(s.lmp->force->pair);
  ASSERT_NE(pair, nullptr);
  auto *atom = s.lmp->atom;
  // contacts between grains of the box (not through a periodic boundary), by atom IDs
  std::map<std::pair<int, int>, std::array<double, 3>> springs;
  double ft_scale = 0.0;
  for (int a = 1; a <= atom->natoms; a++)
    for (int b = a + 1; b <= atom->natoms; b++) {
      const int i = atom->map(a), j = atom->map(b);
      double rsq = 0.0;
      for (int k = 0; k < 3; k++) rsq += std::pow(atom->x[j][k] - atom->x[i][k], 2);
      if (std::sqrt(rsq) > atom->radius[i] + atom->radius[j]) continue;
      PairForces f;
      ASSERT_TRUE(pair->pair_forces(i, j, f));
      springs[{a, b}] = {f.ft[0], f.ft[1], f.ft[2]};
      ft_scale = std::max(ft_scale, norm3(f.ft));
    }
  ASSERT_GT(springs.size(), 5u);
  ASSERT_GT(ft_scale, 0.0);

  s.cmd("pair_coeff * * " + full_physics_coeff());
  s.cmd("write_restart " + file);
  for (const auto &p : springs) {
    PairForces f;
    EXPECT_TRUE(pair->pair_forces(atom->map(p.first.first), atom->map(p.first.second), f));
    for (int k = 0; k < 3; k++) EXPECT_NEAR(f.ft[k], p.second[k], 1e-12 * ft_scale);
    EXPECT_TRUE(f.bridged) << p.first.first << " " << p.first.second;
    EXPECT_EQ(norm3(f.moment), 0.0);
  }
  std::remove(file.c_str());
}

TEST(Workflows, RestartAfterMechanismChangeContinuesExactly)
{
  const std::string file = ::testing::TempDir() + "wetgran_switch_restart.bin";
  Sim a;
  wet_gas(a, "on", "normal hertz E 70e9 nu 0.3 damping 0.3 friction 0.3");
  a.cmd("run 800");
  // rolling and bridges on; damping driven to zero by fix adapt
  a.cmd("pair_coeff * * " + full_physics_coeff());
  a.cmd("variable zeta equal 0.3*(1-step/1600)");
  a.cmd("fix soften all adapt 1 pair wetgran damping * * v_zeta reset no");
  a.cmd("run 800");
  a.cmd("unfix soften");
  a.cmd("write_restart " + file);
  const auto at_restart = state(a);
  a.cmd("run 800");
  const auto uninterrupted = state(a);

  Sim b;
  read_wet_gas(b, file);
  b.cmd("run 0");
  EXPECT_LT(state_difference(state(b), at_restart), 1e-12);
  b.cmd("run 800");
  EXPECT_LT(state_difference(state(b), uninterrupted), 1e-9);
  std::remove(file.c_str());
}

TEST(Workflows, ReadRestartThenChangeMechanisms)
{
  // a change made right after read_restart equals the same change in the uninterrupted run
  const std::string file = ::testing::TempDir() + "wetgran_restart_then_switch.bin";
  const std::string dry_rolling = "normal hertz E 70e9 nu 0.3 damping 0.3 friction 0.3 rolling " +
                                  num(0.02 * D) + " k 1e-6";
  Sim a;
  wet_gas(a);
  a.cmd("run 1000");
  a.cmd("write_restart " + file);
  a.cmd("pair_coeff * * " + dry_rolling);
  a.cmd("run 600");
  const auto uninterrupted = state(a);

  Sim b;
  read_wet_gas(b, file);
  b.cmd("pair_coeff * * " + dry_rolling);
  b.cmd("run 600");
  EXPECT_LT(state_difference(state(b), uninterrupted), 1e-9);
  std::remove(file.c_str());
}

TEST(Workflows, FixAdaptSwitchesDampingOn)
{
  // linear spring-dashpot: e = exp(-zeta pi / sqrt(1 - zeta^2)) once fix adapt raised zeta
  const double kn = 4e11 * D, zeta = 0.3;
  Sim s;
  two_grains(s, D, D, 1e-13, "normal linear kn " + num(kn) + " damping 0");
  s.cmd("timestep 1e-11");
  s.cmd("variable zeta equal " + num(zeta));
  s.cmd("fix wet all adapt 1 pair wetgran damping * * v_zeta reset no");
  head_on(s, 0.01);
  s.cmd("run 4000");
  ASSERT_GT(s.eval("x[2]-x[1]"), D);
  const double e = s.eval("vx[2]-vx[1]") / 0.01;
  const double expected = std::exp(-zeta * PI / std::sqrt(1 - zeta * zeta));
  EXPECT_NEAR(e, expected, 2e-3 * expected + 1e-4);
}

TEST(Workflows, VelocitiesDrawnAnewResetTheSetupDamping)
{
  Sim s;
  two_grains(s, D, D, 1e-13, "normal hertz E 70e9 nu 0.3 damping 0.5");
  head_on(s, 0.1);
  s.cmd("run 300");
  auto pairs = pair_snapshot(s);
  ASSERT_EQ(pairs.size(), 1u);
  const PairForces moving = pairs.begin()->second;
  ASSERT_GT(moving.overlap, 0.0);
  ASSERT_GT(std::fabs(moving.fn - moving.fne), 1e-3 * moving.fne) << "damping acts";

  // at rest now: the setup force of the next run has no damping part
  s.cmd("velocity all set 0 0 0");
  pairs = pair_snapshot(s);
  const PairForces rest = pairs.begin()->second;
  EXPECT_DOUBLE_EQ(rest.fne, moving.fne);
  EXPECT_NEAR(rest.fn, rest.fne, 1e-12 * rest.fne);
  s.cmd("run 0");
  EXPECT_NEAR(s.eval("fx[2]"), rest.fne, 1e-12 * rest.fne);
}

TEST(Workflows, NeighborMultiCollectionFindsEveryPair)
{
  // radius ratio 10, wet: contacts and bridges counted with neighbor bin and with neighbor
  // multi + collection/interval agree
  auto counts = [](bool multi) {
    Sim s;
    s.cmds("units lj\natom_style sphere\natom_modify map array\nboundary p p p\n"
           "comm_modify vel yes\nregion box block 0 6 0 6 0 6\ncreate_box 2 box\n"
           "create_atoms 1 random 20 4711 NULL overlap 1.0 maxtry 200\n"
           "create_atoms 2 random 300 4712 NULL overlap 0.6 maxtry 200\n"
           "set type 1 diameter 1.0\nset type 2 diameter 0.1\n"
           "velocity all create 0.05 8191 loop geom\n");
    s.cmd("pair_style wetgran");
    s.cmd("pair_coeff * * normal hertz E 1e5 nu 0.3 damping 0.5 friction 0.3 "
          "capillary maugis gamma 0.05 theta 0 volume 1e-4");
    if (multi)
      s.cmds("neighbor 0.05 multi\nneigh_modify delay 0 collection/interval 2 0.2 1.1\n");
    else
      s.cmds("neighbor 0.05 bin\nneigh_modify delay 0\n");
    s.cmds("timestep 0.001\nfix nve all nve/sphere\nrun 3000\n");
    const auto pairs = pair_snapshot(s);
    // contacts and bridges between unlike grains (IDs 1-20 are large), and all bridges
    std::vector<int> n(3, 0);
    for (const auto &p : pairs) {
      const bool unlike = (p.first.first <= 20) != (p.first.second <= 20);
      n[0] += unlike && p.second.overlap > 0.0;
      n[1] += unlike && p.second.bridged;
      n[2] += p.second.bridged;
    }
    return n;
  };
  const auto bin = counts(false);
  const auto multi = counts(true);
  EXPECT_GT(bin[0], 0) << "small-large contacts";
  EXPECT_GT(bin[1], bin[0]) << "small-large bridges, some beyond contact";
  EXPECT_EQ(multi, bin);
}
