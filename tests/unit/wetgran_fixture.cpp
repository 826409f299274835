#include "wetgran_fixture.h"

#include "exceptions.h"
#include "input.h"
#include "library.h"
#include "variable.h"

#include <cstdlib>
#include <sstream>

namespace wetgran_test {

std::string num(double v)
{
  char buf[64];
  snprintf(buf, sizeof(buf), "%.17g", v);
  return buf;
}

Sim::Sim(MPI_Comm comm)
{
  const bool verbose = std::getenv("WETGRAN_TEST_VERBOSE") != nullptr;
  std::vector<char *> args;
  static char a0[] = "wetgran_test", a1[] = "-log", a2[] = "none", a3[] = "-screen",
              a4[] = "none", a5[] = "-nocite";
  args = {a0, a1, a2, a5};
  if (!verbose) {
    args.push_back(a3);
    args.push_back(a4);
  }
  lmp = new LAMMPS_NS::LAMMPS(static_cast<int>(args.size()), args.data(), comm);
}

Sim::~Sim() { delete lmp; }

void Sim::cmd(const std::string &line) { lmp->input->one(line); }

void Sim::cmds(const std::string &block)
{
  std::istringstream in(block);
  std::string line;
  while (std::getline(in, line))
    if (line.find_first_not_of(" \t") != std::string::npos) cmd(line);
}

double Sim::eval(const std::string &formula) { return lmp->input->variable->compute_equal(formula); }

double Sim::atom_value(const std::string &formula, int id)
{
  cmd("variable wetgran_test_atom atom " + formula);
  return eval("v_wetgran_test_atom[" + std::to_string(id) + "]");
}

std::vector<double> Sim::gather(const std::string &name, int count)
{
  const int natoms = static_cast<int>(lammps_get_natoms(lmp));
  std::vector<double> data(static_cast<size_t>(natoms) * count);
  lammps_gather_atoms(lmp, name.c_str(), 1, count, data.data());
  return data;
}

std::string error_message(const std::function<void(Sim &)> &body)
{
  Sim s;
  try {
    body(s);
  } catch (LAMMPS_NS::LAMMPSException &e) {
    return e.what();
  }
  return "";
}

void two_grains(Sim &s, double d1, double d2, double gap, const std::string &coeff,
                const std::string &newton)
{
  const double box = 20 * std::max(d1, d2);
  s.cmds("units si\natom_style sphere\natom_modify map array\nboundary p p p\n"
         "comm_modify vel yes\nnewton " + newton + "\n");
  s.cmd("region box block " + num(-box) + " " + num(box) + " " +
        num(-box) + " " + num(box) + " " + num(-box) + " " +
        num(box));
  s.cmds("create_box 2 box\ncreate_atoms 1 single 0 0 0\ncreate_atoms 1 single 0.001 0 0\n");
  char line[256];
  snprintf(line, sizeof(line), "set atom 1 diameter %.17g", d1);
  s.cmd(line);
  snprintf(line, sizeof(line), "set atom 2 diameter %.17g", d2);
  s.cmd(line);
  s.cmd("set group all density 2460");
  place_second(s, d1, d2, gap);
  s.cmd("pair_style wetgran");
  s.cmd("pair_coeff * * " + coeff);
  s.cmd("neighbor " + num(0.1 * std::min(d1, d2)) + " bin");
  s.cmd("timestep 1e-9");
}

void head_on(Sim &s, double v0)
{
  s.cmd("set atom 1 vx " + num(0.5 * v0));
  s.cmd("set atom 2 vx " + num(-0.5 * v0));
  s.cmd("fix nve all nve/sphere");
}

void place_second(Sim &s, double d1, double d2, double h)
{
  char line[256];
  snprintf(line, sizeof(line), "set atom 2 x %.17g y 0 z 0", 0.5 * (d1 + d2) + h);
  s.cmd(line);
}

}    // namespace wetgran_test

namespace wetgran_test {

std::string full_physics_coeff()
{
  char buf[512];
  const double kn = E / (1 - NU * NU) / 2 * std::sqrt(D * 1e-4 * D);    // K_N at overlap 1e-4 d
  snprintf(buf, sizeof(buf),
           "normal hertz E 70e9 nu 0.3 damping 0.3 friction 0.3 rolling %.17g k %.17g "
           "pivoting %.17g k %.17g capillary maugis gamma %.17g theta 10 volume %.17g scaled",
           0.02 * D, 0.025 * kn * D * D, 0.02 * D, 0.025 * kn * D * D, GAMMA, VM);
  return buf;
}

void wet_gas(Sim &s, const std::string &newton, const std::string &coeff)
{
  // 3x3x3 FCC cells (108 grains) at solid fraction 0.4, diameters 0.85-1.15 d
  const double a = D * std::cbrt(4 * PI / 6 / 0.4);
  s.cmds("units si\natom_style sphere\natom_modify map array\nboundary p p p\n"
         "comm_modify vel yes\nnewton " + newton + "\n");
  s.cmd("region box block 0 " + num(3 * a) + " 0 " + num(3 * a) + " 0 " + num(3 * a));
  s.cmd("create_box 1 box");
  // one by one, so that atom IDs do not depend on the number of ranks
  const double basis[4][3] = {{0.25, 0.25, 0.25}, {0.75, 0.75, 0.25}, {0.75, 0.25, 0.75},
                              {0.25, 0.75, 0.75}};
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++)
      for (int k = 0; k < 3; k++)
        for (const auto &b : basis)
          s.cmd("create_atoms 1 single " + num((i + b[0]) * a) + " " + num((j + b[1]) * a) + " " +
                num((k + b[2]) * a) + " units box");
  // pseudo-random numbers in [0,1) from the atom ID, the same on any number of ranks
  s.cmd("variable hash atom 43758.5453*sin(id*12.9898)");
  s.cmd("variable uniform atom v_hash-floor(v_hash)");
  s.cmd("variable dia atom " + num(D) + "*(0.85+0.3*v_uniform)");
  s.cmd("set group all diameter v_dia");
  s.cmd("set group all density 2460");
  s.cmds("velocity all create 5e13 4711 dist gaussian loop geom\n"
         "variable wz atom 40000*(v_uniform-0.5)\nset group all omega 0 0 v_wz\n");
  s.cmd("pair_style wetgran");
  s.cmd("pair_coeff * * " + (coeff.empty() ? full_physics_coeff() : coeff));
  s.cmd("neighbor " + num(0.1 * D) + " bin");
  s.cmd("neigh_modify every 1 delay 0 check yes");
  s.cmd("timestep 1e-8");
  s.cmd("fix nve all nve/sphere");
}

void read_wet_gas(Sim &s, const std::string &file)
{
  s.cmd("read_restart " + file);
  s.cmd("neighbor " + num(0.1 * D) + " bin");
  s.cmd("neigh_modify every 1 delay 0 check yes");
  s.cmd("fix nve all nve/sphere");
}

std::vector<double> state(Sim &s)
{
  std::vector<double> all;
  for (const char *name : {"x", "v", "omega", "f", "torque"}) {
    auto q = s.gather(name, 3);
    all.insert(all.end(), q.begin(), q.end());
  }
  return all;
}

double state_difference(const std::vector<double> &a, const std::vector<double> &b)
{
  if (a.size() != b.size() || a.empty()) return 1e300;
  const size_t block = a.size() / 5;
  double worst = 0;
  for (size_t q = 0; q < 5; q++) {
    double scale = 0, diff = 0;
    for (size_t k = q * block; k < (q + 1) * block; k++) {
      scale = std::max(scale, std::fabs(a[k]));
      diff = std::max(diff, std::fabs(a[k] - b[k]));
    }
    if (scale > 0) worst = std::max(worst, diff / scale);
  }
  return worst;
}

}    // namespace wetgran_test
