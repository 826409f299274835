// Bad input: each class of malformed line, and a corrupt restart file, ends in a LAMMPS error
// naming what failed; the coefficients survive a restart file unchanged.
#include "wetgran_fixture.h"

#include "force.h"
#include "pair_wetgran.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <tuple>
#include <vector>

using namespace wetgran_test;

namespace {

std::string coeff_error(const std::string &coeff)
{
  return error_message([&](Sim &s) { two_grains(s, D, D, 1e-6, coeff); });
}

const std::string NORMAL = "normal hertz E 70e9 nu 0.3 ";

}    // namespace

TEST(Errors, MissingValue)
{
  EXPECT_NE(coeff_error("normal hertz E").find("missing value after 'normal hertz E'"),
            std::string::npos);
  EXPECT_NE(coeff_error(NORMAL + "friction").find("missing value after 'friction mu'"),
            std::string::npos);
}

TEST(Errors, NonNumericValue)
{
  const auto msg = coeff_error("normal hertz E abc nu 0.3");
  EXPECT_NE(msg.find("'normal hertz E' expects a number, got 'abc'"), std::string::npos) << msg;
}

TEST(Errors, NegativeModulus)
{
  const auto msg = coeff_error("normal hertz E -70e9 nu 0.3");
  EXPECT_NE(msg.find("'normal hertz E' must be > 0, got -70000000000"), std::string::npos) << msg;
  EXPECT_NE(coeff_error("normal linear kn -1").find("'normal linear kn' must be > 0, got -1"),
            std::string::npos);
}

TEST(Errors, PoissonRatioOutOfRange)
{
  for (const char *nu : {"0.6", "-1"}) {
    const auto msg = coeff_error(std::string("normal hertz E 70e9 nu ") + nu);
    EXPECT_NE(msg.find("'normal hertz nu' must be in (-1, 0.5], got " + std::string(nu)),
              std::string::npos)
        << msg;
  }
}

TEST(Errors, ContactAngleOutOfRange)
{
  for (const char *theta : {"90", "-5"}) {
    const auto msg = coeff_error(NORMAL + "capillary maugis gamma 0.07 theta " + theta +
                                 " volume 1e-15");
    EXPECT_NE(msg.find("'capillary maugis theta' must be in [0, 90) degrees, got " +
                       std::string(theta)),
              std::string::npos)
        << msg;
  }
}

TEST(Errors, UnknownKeyword)
{
  auto msg = coeff_error(NORMAL + "sticky 1");
  EXPECT_NE(msg.find("unknown keyword 'sticky'"), std::string::npos) << msg;
  msg = coeff_error(NORMAL + "capillary maugis gamma 0.07 theta 0 volume 1e-15 colour red");
  EXPECT_NE(msg.find("unknown keyword 'colour' in 'capillary maugis'"), std::string::npos) << msg;
  msg = coeff_error("normal hooke kn 1");
  EXPECT_NE(msg.find("unknown normal law 'hooke'"), std::string::npos) << msg;
  msg = error_message([](Sim &s) {
    two_grains(s, D, D, 1e-6, NORMAL);
    s.cmd("pair_style wetgran cutof 1");
  });
  EXPECT_NE(msg.find("unknown keyword 'cutof'"), std::string::npos) << msg;
}

TEST(Errors, DuplicateGroup)
{
  const auto msg = coeff_error(NORMAL + "damping 0.5 damping 0.6");
  EXPECT_NE(msg.find("group 'damping' given twice"), std::string::npos) << msg;
}

TEST(Errors, MissingNormalGroup)
{
  const auto msg = coeff_error("damping 0.5");
  EXPECT_NE(msg.find("needs a 'normal' group"), std::string::npos) << msg;
}

TEST(Errors, AtomStyleWithoutRadius)
{
  const auto msg = error_message([](Sim &s) {
    s.cmds("units si\natom_style atomic\nregion box block 0 1 0 1 0 1\ncreate_box 1 box\n"
           "create_atoms 1 single 0.5 0.5 0.5\nmass 1 1\ncomm_modify vel yes\n"
           "pair_style wetgran\npair_coeff * * normal linear kn 1\nrun 0\n");
  });
  EXPECT_NE(msg.find("requires atom attributes radius, rmass, omega and torque"),
            std::string::npos)
      << msg;
}

TEST(Errors, GhostVelocitiesMissing)
{
  const auto msg = error_message([](Sim &s) {
    two_grains(s, D, D, 1e-6, NORMAL);
    s.cmd("comm_modify vel no");
    s.cmd("run 0");
  });
  EXPECT_NE(msg.find("comm_modify vel yes"), std::string::npos) << msg;
}

TEST(Errors, CutoffShorterThanBridgeRange)
{
  const auto msg = error_message([](Sim &s) {
    two_grains(s, D, D, 1e-6, NORMAL + "capillary maugis gamma 0.07 theta 0 volume 1.6e-15");
    s.cmd("pair_style wetgran cutoff 1.1e-4");
    s.cmd("pair_coeff * * " + NORMAL + "capillary maugis gamma 0.07 theta 0 volume 1.6e-15");
    s.cmd("run 0");
  });
  EXPECT_NE(msg.find("cutoff 0.00011 is shorter than the interaction range"), std::string::npos)
      << msg;
}

TEST(Errors, KtWithHertz)
{
  const auto msg = coeff_error(NORMAL + "friction 0.3 kt 1e5");
  EXPECT_NE(msg.find("'friction kt' needs 'normal linear'"), std::string::npos) << msg;
}

TEST(Errors, CreationBeyondRupture)
{
  const auto msg =
      coeff_error(NORMAL + "capillary maugis gamma 0.07 theta 0 volume 1e-15 rupture 1e-6 "
                           "creation 2e-6");
  EXPECT_NE(msg.find("creation' distance 2e-06 exceeds the rupture distance 1e-06"),
            std::string::npos)
      << msg;
}

TEST(Errors, MissingPairCoeffForTypePair)
{
  const auto msg = error_message([](Sim &s) {
    s.cmds("units si\natom_style sphere\nregion box block 0 1e-3 0 1e-3 0 1e-3\n"
           "create_box 2 box\ncreate_atoms 1 single 5e-4 5e-4 5e-4\n"
           "create_atoms 2 single 2e-4 2e-4 2e-4\nset group all diameter 1e-4\n"
           "set group all density 2460\ncomm_modify vel yes\npair_style wetgran\n");
    s.cmd("pair_coeff 1 1 " + NORMAL);
    s.cmd("pair_coeff 2 2 " + NORMAL);
    s.cmd("run 0");
  });
  EXPECT_NE(msg.find("no pair_coeff for types 1 2"), std::string::npos) << msg;
}

TEST(Errors, CoincidentCentres)
{
  const auto msg = error_message([](Sim &s) {
    two_grains(s, D, D, -D, NORMAL);
    s.cmd("run 0");
  });
  EXPECT_NE(msg.find("atoms 1 and 2 are at the same position"), std::string::npos) << msg;
}

TEST(Errors, UnfixOfTheHistoryFix)
{
  const auto msg = error_message([](Sim &s) {
    two_grains(s, D, D, -1e-6, NORMAL + "friction 0.3");
    s.cmd("run 0");
    s.cmd("unfix WETGRAN_HISTORY");
    s.cmd("run 0");
  });
  EXPECT_NE(msg.find("fix WETGRAN_HISTORY was deleted"), std::string::npos) << msg;
}

TEST(Errors, Minimize)
{
  const auto msg = error_message([](Sim &s) {
    two_grains(s, D, D, -1e-6, NORMAL);
    s.cmd("minimize 1e-8 1e-8 100 1000");
  });
  EXPECT_NE(msg.find("does not support minimize"), std::string::npos) << msg;
}

TEST(Errors, DampingNoneRaisedByFixAdapt)
{
  const auto msg = error_message([](Sim &s) {
    two_grains(s, D, D, -1e-6, NORMAL + "damping none");
    s.cmd("fix nve all nve/sphere");
    s.cmd("variable zeta equal 0.5");
    s.cmd("fix a all adapt 1 pair wetgran damping * * v_zeta reset no");
    s.cmd("run 2");
  });
  EXPECT_NE(msg.find("damping is 'none'"), std::string::npos) << msg;
}

TEST(Errors, BadTimeStepCheck)
{
  auto msg = error_message([](Sim &s) {
    two_grains(s, D, D, -1e-6, NORMAL);
    s.cmd("pair_style wetgran dtoverlap 2");
  });
  EXPECT_NE(msg.find("'dtoverlap' overlap/d must be in (0, 1), got 2"), std::string::npos) << msg;
  msg = error_message([](Sim &s) {
    two_grains(s, D, D, -1e-6, NORMAL);
    s.cmd("pair_style wetgran dtoverlap often");
  });
  EXPECT_NE(msg.find("'dtoverlap' expects an overlap/d or 'no', got 'often'"), std::string::npos)
      << msg;
  msg = error_message([](Sim &s) {
    two_grains(s, D, D, -1e-6, NORMAL);
    s.cmd("pair_style wetgran dtcheck 1e-5");
  });
  EXPECT_NE(msg.find("unknown keyword 'dtcheck' (expected cutoff or dtoverlap)"),
            std::string::npos)
      << msg;
}

namespace {

// every coefficient away from its default; surface tension then changed by fix adapt
const std::string ALL_SET = "normal hertz E 70e9 nu 0.3 damping 0.3 friction 0.4 ktratio 0.8 "
                            "rolling 2.5e-6 k 1e-7 pivoting 3e-6 k 2e-7 capillary soulie gamma "
                            "0.0727 theta 20 volume 1.6e-15 scaled 5e-5 rupture 2e-6 creation 1e-7";
constexpr double ADAPTED_GAMMA = 0.05;

std::string file_bytes(const std::string &path)
{
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

void write_bytes(const std::string &path, const std::string &bytes)
{
  std::ofstream(path, std::ios::binary) << bytes;
}

// the restart file of two grains with ALL_SET and the adapted surface tension
std::string write_all_set(const std::string &name)
{
  const std::string file = ::testing::TempDir() + name;
  Sim s;
  two_grains(s, D, D, -1e-6, ALL_SET);
  s.cmd("fix nve all nve/sphere");
  s.cmd("variable gamma equal " + num(ADAPTED_GAMMA));
  s.cmd("fix a all adapt 1 pair wetgran gamma * * v_gamma reset no");
  s.cmd("run 1");
  s.cmd("unfix a");
  s.cmd("write_restart " + file);
  return file;
}

// the record of pair wetgran in a restart file: from the style name to the next fix record
std::string pair_record(const std::string &bytes)
{
  const size_t from = bytes.find(std::string("wetgran", 8));
  const size_t to = bytes.find("WETGRAN_HISTORY", from);
  EXPECT_NE(from, std::string::npos);
  EXPECT_NE(to, std::string::npos);
  return bytes.substr(from, to - from);
}

// the bytes of a value as written to a binary file
template <typename T> std::string bytes_of(T value)
{
  return std::string(reinterpret_cast<const char *>(&value), sizeof(T));
}

}    // namespace

TEST(Restart, CoefficientsRoundTrip)
{
  const std::string first = write_all_set("wetgran_coeff_first.bin");
  const std::string second = ::testing::TempDir() + "wetgran_coeff_second.bin";
  Sim s;
  s.cmd("read_restart " + first);
  s.cmd("write_restart " + second);
  EXPECT_EQ(pair_record(file_bytes(first)), pair_record(file_bytes(second)))
      << "the pair's record written again is the same";

  // and the constants of the type pair are those of the input
  s.cmd("fix nve all nve/sphere");
  s.cmd("run 0");
  auto *pair = dynamic_cast<LAMMPS_NS::PairWetgran *>(s.lmp->force->pair);
  ASSERT_NE(pair, nullptr);
  const auto &p = pair->pair_params(1, 1);
  EXPECT_EQ(p.hertz, 70e9 / (1 - 0.09) / 3);
  EXPECT_EQ(p.damping, 0.3);
  EXPECT_EQ(p.mu, 0.4);
  EXPECT_EQ(p.kt_ratio, 0.8);
  EXPECT_EQ(p.mu_roll, 2.5e-6);
  EXPECT_EQ(p.k_roll, 1e-7);
  EXPECT_EQ(p.mu_pivot, 3e-6);
  EXPECT_EQ(p.k_pivot, 2e-7);
  EXPECT_TRUE(p.bridge.wet);
  EXPECT_EQ(p.bridge.gamma, ADAPTED_GAMMA);
  EXPECT_DOUBLE_EQ(p.bridge.theta, 20 * PI / 180);
  EXPECT_EQ(p.bridge.volume, 1.6e-15);
  EXPECT_TRUE(p.bridge.scaled);
  EXPECT_EQ(p.bridge.rmin_sq, 5e-5 * 5e-5);
  EXPECT_EQ(p.bridge.rupture_value, 2e-6);
  EXPECT_EQ(p.bridge.creation, 1e-7);
  std::remove(first.c_str());
  std::remove(second.c_str());
}

TEST(Restart, TamperedCoefficientsAreRefused)
{
  const std::string file = write_all_set("wetgran_coeff_tampered.bin");
  const std::string good = file_bytes(file);
  // (what is replaced, by what, the message)
  const std::vector<std::tuple<std::string, std::string, std::string>> cases = {
      {bytes_of(70e9), bytes_of(-1.0),
       "restart file: types 1 1: 'normal hertz E' must be > 0, got -1"},
      {bytes_of(0.4), bytes_of(std::nan("")),
       "restart file: types 1 1: 'friction mu' must be >= 0, got nan"},
      {bytes_of(2e-6) + bytes_of(1e-7), bytes_of(2e-6) + bytes_of(3e-6),
       "'capillary soulie creation' distance 3e-06 exceeds the rupture distance 2e-06"},
      {bytes_of(0x57470002), bytes_of(0x57470001),
       "the restart file holds no pair wetgran record of this version"}};
  for (const auto &c : cases) {
    std::string bytes = good;
    // the first after the style name: types 1 1
    const size_t at = bytes.find(std::get<0>(c), bytes.find(std::string("wetgran", 8)));
    ASSERT_NE(at, std::string::npos) << std::get<2>(c);
    bytes.replace(at, std::get<0>(c).size(), std::get<1>(c));
    write_bytes(file, bytes);
    const auto msg = error_message([&](Sim &s) { s.cmd("read_restart " + file); });
    EXPECT_NE(msg.find(std::get<2>(c)), std::string::npos) << std::get<2>(c) << ": " << msg;
  }
  std::remove(file.c_str());
}
