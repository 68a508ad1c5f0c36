/* ----------------------------------------------------------------------
   SiloCSD: registration of all styles, as a LAMMPS plugin
   (lammpsplugin_init) and directly (silo_register_styles, for lmp_silo).
------------------------------------------------------------------------- */

#include "siloplugin.h"

#include "force.h"
#include "input.h"
#include "lammps.h"
#include "lammpsplugin.h"
#include "modify.h"
#include "version.h"

#include "compute_obstacle_profile.h"
#include "compute_silo_exit.h"
#include "contact_time.h"
#include "fix_freeze_silo.h"
#include "fix_gravity_2d.h"
#include "fix_nve_sphere_2d.h"
#include "fix_obstacle.h"
#include "fix_outflow.h"
#include "fix_stability.h"
#include "fix_wall_gran_2d.h"
#include "pair_gran_hertz_history_2d.h"

using namespace LAMMPS_NS;

namespace {

template <class Base, class T> Base *creator(LAMMPS *lmp, int narg, char **arg) {
  return new T(lmp, narg, arg);
}

template <class Base> struct Entry {
  const char *name, *info;
  Base *(*creator)(LAMMPS *, int, char **);
};

// pair styles and commands: made from the LAMMPS instance alone
template <class Base> struct PlainEntry {
  const char *name, *info;
  Base *(*creator)(LAMMPS *);
};

template <class Base, class T> Base *plain_creator(LAMMPS *lmp) {
  return new T(lmp);
}

const Entry<Fix> FIXES[] = {
    {"obstacle", "frozen-grain obstacle or floor that reports its force",
     &creator<Fix, FixObstacle>},
    {"outflow", "counts grains through an exit once each", &creator<Fix, FixOutflow>},
    {"stability", "time-step and blow-up guard of granular contacts", &creator<Fix, FixStability>},
    {"gravity/2d", "gravity with a force loop for dimension 2", &creator<Fix, FixGravity2d>},
    {"nve/sphere/2d", "nve/sphere with an integration loop for dimension 2",
     &creator<Fix, FixNVESphere2d>},
    {"wall/gran/2d", "wall/gran hertz/history between planes, for dimension 2",
     &creator<Fix, FixWallGran2d>},
    {"freeze/silo", "marks the frozen group for granular pair styles (internal)",
     &creator<Fix, FixFreezeSilo>},
};

const Entry<Compute> COMPUTES[] = {
    {"obstacle/profile", "load of the moving grains along an obstacle's outline",
     &creator<Compute, ComputeObstacleProfile>},
    {"silo/exit", "packing, velocity and free surface at a silo's exit",
     &creator<Compute, ComputeSiloExit>},
};

const PlainEntry<Pair> PAIRS[] = {
    {"gran/hertz/history/2d", "gran/hertz/history with a contact kernel for dimension 2",
     &plain_creator<Pair, PairGranHertzHistory2d>},
};

const PlainEntry<Command> COMMANDS[] = {
    {"contact_time", "duration of a granular contact into a variable",
     &plain_creator<Command, ContactTime>},
};

/* ---------------------------------------------------------------------- */
// The plugin registry's description of one style, without its creator.

lammpsplugin_t describe(const char *style, const char *name, const char *info, void *handle) {
  lammpsplugin_t plugin;
  plugin.version = LAMMPS_VERSION;
  plugin.style = style;
  plugin.name = name;
  plugin.info = info;
  plugin.author = "SiloCSD developers";
  plugin.handle = handle;
  return plugin;
}

/* ---------------------------------------------------------------------- */
// Hand each style of one table to LAMMPS's plugin registry: fixes and computes through the
// factory of (lmp, narg, arg), pair styles and commands through that of lmp alone.

template <class Base, size_t N>
void register_table(const Entry<Base> (&table)[N], const char *style, void *lmp, void *handle,
                    lammpsplugin_regfunc register_plugin) {
  for (const auto &e : table) {
    lammpsplugin_t plugin = describe(style, e.name, e.info, handle);
    plugin.creator.v2 = reinterpret_cast<lammpsplugin_factory2 *>(e.creator);
    (*register_plugin)(&plugin, lmp);
  }
}

template <class Base, size_t N>
void register_table(const PlainEntry<Base> (&table)[N], const char *style, void *lmp, void *handle,
                    lammpsplugin_regfunc register_plugin) {
  for (const auto &e : table) {
    lammpsplugin_t plugin = describe(style, e.name, e.info, handle);
    plugin.creator.v1 = reinterpret_cast<lammpsplugin_factory1 *>(e.creator);
    (*register_plugin)(&plugin, lmp);
  }
}

} // namespace

/* ---------------------------------------------------------------------- */
// lmp_silo: insert the creators into the maps that `fix`, `compute`, `pair_style` and the input
// look styles and commands up in.

void silo_register_styles(LAMMPS *lmp) {
  for (const auto &e : FIXES)
    (*lmp->modify->fix_map)[e.name] = e.creator;
  for (const auto &e : COMPUTES)
    (*lmp->modify->compute_map)[e.name] = e.creator;
  for (const auto &e : PAIRS)
    (*lmp->force->pair_map)[e.name] = e.creator;
  for (const auto &e : COMMANDS)
    (*lmp->input->command_map)[e.name] = e.creator;
}

/* ---------------------------------------------------------------------- */
// plugin load: hand each style to LAMMPS's plugin registry.

extern "C" void lammpsplugin_init(void *lmp, void *handle, void *regfunc) {
  auto register_plugin = reinterpret_cast<lammpsplugin_regfunc>(regfunc);
  register_table(FIXES, "fix", lmp, handle, register_plugin);
  register_table(COMPUTES, "compute", lmp, handle, register_plugin);
  register_table(PAIRS, "pair", lmp, handle, register_plugin);
  register_table(COMMANDS, "command", lmp, handle, register_plugin);
}
