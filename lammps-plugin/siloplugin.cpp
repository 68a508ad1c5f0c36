/* ----------------------------------------------------------------------
   SiloCSD: registration of all styles, as a LAMMPS plugin
   (lammpsplugin_init) and directly (silo_register_styles, for lmp_silo).
------------------------------------------------------------------------- */

#include "siloplugin.h"

#include "lammps.h"
#include "lammpsplugin.h"
#include "modify.h"
#include "version.h"

#include "fix_freeze_silo.h"
#include "fix_obstacle.h"
#include "fix_outflow.h"
#include "fix_stability.h"

using namespace LAMMPS_NS;

namespace {

template <class T> Fix *fix_creator(LAMMPS *lmp, int narg, char **arg) {
  return new T(lmp, narg, arg);
}

struct FixEntry {
  const char *name, *info;
  Fix *(*creator)(LAMMPS *, int, char **);
};

const FixEntry FIXES[] = {
    {"obstacle", "frozen-grain obstacle or floor that reports its force",
     &fix_creator<FixObstacle>},
    {"outflow", "counts grains through an exit once each", &fix_creator<FixOutflow>},
    {"stability", "time-step and blow-up guard of granular contacts", &fix_creator<FixStability>},
    {"freeze/silo", "marks the frozen group for granular pair styles (internal)",
     &fix_creator<FixFreezeSilo>},
};

} // namespace

/* ---------------------------------------------------------------------- */
// lmp_silo: insert the creators into the maps that `fix` looks styles up in.

void silo_register_styles(LAMMPS *lmp) {
  for (const auto &e : FIXES)
    (*lmp->modify->fix_map)[e.name] = e.creator;
}

/* ---------------------------------------------------------------------- */
// plugin load: hand each style to LAMMPS's plugin registry.

extern "C" void lammpsplugin_init(void *lmp, void *handle, void *regfunc) {
  auto register_plugin = reinterpret_cast<lammpsplugin_regfunc>(regfunc);
  for (const auto &e : FIXES) {
    lammpsplugin_t plugin;
    plugin.version = LAMMPS_VERSION;
    plugin.style = "fix";
    plugin.name = e.name;
    plugin.info = e.info;
    plugin.author = "SiloCSD developers";
    plugin.creator.v2 = reinterpret_cast<lammpsplugin_factory2 *>(e.creator);
    plugin.handle = handle;
    (*register_plugin)(&plugin, lmp);
  }
}
