/* ----------------------------------------------------------------------
   WETGRAN - wet granular materials for LAMMPS
   Plugin entry point: registers every WETGRAN style with a running LAMMPS.
   The style list is the same one the compiled-in build uses: the
   PairStyle/FixStyle/ComputeStyle lines of the package headers, collected
   at configure time into wetgran_style_headers.h.
------------------------------------------------------------------------- */

#include "force.h"
#include "lammps.h"
#include "lammpsplugin.h"
#include "utils.h"
#include "version.h"

#include <cstdio>
#include <string>

#include "wetgran_style_headers.h"

using namespace LAMMPS_NS;

namespace {

template <typename T> void *pair_creator(void *lmp)
{
  return new T(static_cast<LAMMPS *>(lmp));
}

template <typename T> void *styled_creator(void *lmp, int narg, char **arg)
{
  return new T(static_cast<LAMMPS *>(lmp), narg, arg);
}

// Registers the styles with one "Loading plugin" line for the package instead of one per
// style: LAMMPS' own per-style messages are held back while registering, unless the package
// is already known to this LAMMPS (then its notices about overrides and repeated loads count).
class Registrar {
 public:
  Registrar(void *lmp, void *handle, void *regfunc) :
      lmp(lmp), handle(handle), reg(reinterpret_cast<lammpsplugin_regfunc>(regfunc))
  {
    auto *host = static_cast<LAMMPS *>(lmp);
    quiet = host->force->pair_map->count("wetgran") == 0;
    if (quiet) {
      screen = host->screen;
      logfile = host->logfile;
      host->screen = host->logfile = nullptr;
    }
  }

  ~Registrar()
  {
    if (!quiet) return;
    auto *host = static_cast<LAMMPS *>(lmp);
    host->screen = screen;
    host->logfile = logfile;
    utils::logmesg(host, "Loading plugin: WETGRAN wet granular materials, {} styles ({})\n", count,
                   names);
    if (std::string(LAMMPS_VERSION) != host->version)
      utils::logmesg(host, "  compiled for LAMMPS version {}, loaded into LAMMPS version {}\n",
                     LAMMPS_VERSION, host->version);
#if !defined(WETGRAN_PLUGIN_OPENMP)
    if (LAMMPS::is_installed_pkg("OPENMP"))
      utils::logmesg(host,
                     "  pair wetgran/omp is not in this plugin (built for a LAMMPS without the "
                     "OPENMP package): with -sf omp, pair wetgran runs one thread per MPI rank\n");
#endif
  }

  void add(const char *style, const char *name, lammpsplugin_factory1 *creator)
  {
    lammpsplugin_t plugin = base(style, name);
    plugin.creator.v1 = creator;
    (*reg)(&plugin, lmp);
  }

  void add(const char *style, const char *name, lammpsplugin_factory2 *creator)
  {
    lammpsplugin_t plugin = base(style, name);
    plugin.creator.v2 = creator;
    (*reg)(&plugin, lmp);
  }

 private:
  lammpsplugin_t base(const char *style, const char *name)
  {
    names += std::string(count++ ? ", " : "") + style + " " + name;
    lammpsplugin_t plugin;
    plugin.version = LAMMPS_VERSION;
    plugin.style = style;
    plugin.name = name;
    plugin.info = "WETGRAN wet granular materials";
    plugin.author = "WETGRAN developers";
    plugin.handle = handle;
    return plugin;
  }

  void *lmp, *handle;
  lammpsplugin_regfunc reg;
  bool quiet;
  FILE *screen = nullptr, *logfile = nullptr;
  int count = 0;
  std::string names;
};

}    // namespace

extern "C" void lammpsplugin_init(void *lmp, void *handle, void *regfunc)
{
  Registrar registrar(lmp, handle, regfunc);

#define PAIR_CLASS
#define PairStyle(key, Class) registrar.add("pair", #key, &pair_creator<Class>);
#include "wetgran_style_headers.h"
#undef PairStyle
#undef PAIR_CLASS

#define FIX_CLASS
#define FixStyle(key, Class) registrar.add("fix", #key, &styled_creator<Class>);
#include "wetgran_style_headers.h"
#undef FixStyle
#undef FIX_CLASS

#define COMPUTE_CLASS
#define ComputeStyle(key, Class) registrar.add("compute", #key, &styled_creator<Class>);
#include "wetgran_style_headers.h"
#undef ComputeStyle
#undef COMPUTE_CLASS
}
