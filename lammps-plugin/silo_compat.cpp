/* ----------------------------------------------------------------------
   SiloCSD: the LAMMPS version differences (see silo_compat.h). Every
   version condition of the styles is here.
------------------------------------------------------------------------- */

#include "silo_compat.h"

#include "atom.h"
#include "fix.h"
#include "force.h"
#include "lammps.h"
#include "modify.h"
#include "pair.h"
#include "utils.h"
#include "version.h"

#include "GRANULAR/fix_wall_gran.h"
#include "GRANULAR/pair_gran_hooke_history.h"

// The granular-model classes (GranularModel and its sub-models) replaced fix wall/gran's own
// contact code and pair granular's coefficient tables in 2023; detected by their header, which
// is exact for every release (a release date would have to be guessed to the month).
#if __has_include("GRANULAR/granular_model.h")
#define SILO_GRANULAR_MODELS 1
#include "GRANULAR/gran_sub_mod.h"
#include "GRANULAR/gran_sub_mod_damping.h"
#include "GRANULAR/gran_sub_mod_normal.h"
#include "GRANULAR/granular_model.h"
#include "GRANULAR/pair_granular.h"
#else
#define SILO_GRANULAR_MODELS 0
#endif

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

using namespace LAMMPS_NS;

namespace SiloCompat {

/* ---------------------------------------------------------------------- */
// First fix of a style: get_fix_by_style came with LAMMPS 27 Oct 2021 (find_fix_by_style later
// went away).

int find_fix_by_style(Modify *modify, const std::string &regex) {
#if LAMMPS_VERSION_NUMBER >= 20211027
  const auto fixes = modify->get_fix_by_style(regex);
  return fixes.empty() ? -1 : modify->find_fix(fixes.front()->id);
#else
  return modify->find_fix_by_style(regex.c_str());
#endif
}

/* ---------------------------------------------------------------------- */
// atom_style sphere's per-atom data (hybrid styles with sphere included).

bool sphere_atoms(const Atom *atom) {
  return atom->radius_flag && atom->rmass_flag && atom->omega_flag && atom->torque_flag;
}

/* ---------------------------------------------------------------------- */
// The granular-model classes, detected at compile time.

bool granular_models() {
  return SILO_GRANULAR_MODELS;
}

namespace {

/* ---------------------------------------------------------------------- */
// kn and gamma_n of a pair gran/hooke, gran/hooke/history or gran/hertz/history (and their
// subclasses): the first and third doubles of its restart settings, the same in every version.

bool classic_pair(Pair *pair, double &kn, double &gamman) {
  char *buf = nullptr;
  size_t size = 0;
  FILE *fp = open_memstream(&buf, &size);
  if (!fp) return false;
  pair->write_restart_settings(fp);
  std::fclose(fp);
  double v[3] = {0.0, 0.0, 0.0}; // kn, kt, gamman
  const bool ok = size >= sizeof(v);
  if (ok) std::memcpy(v, buf, sizeof(v));
  std::free(buf);
  kn = v[0];
  gamman = v[2];
  return ok;
}

#if SILO_GRANULAR_MODELS
/* ---------------------------------------------------------------------- */
// A GranularModel's normal contact; mixed: its coefficients were mixed from two types' (for
// hertz/material coeffs[0] is then already the effective modulus E*).

NormalContact from_model(Granular_NS::GranularModel *model, bool mixed) {
  NormalContact c;
  const auto *normal = model->normal_model;
  c.normal = normal->name;
  c.damping = model->damping_model ? model->damping_model->name : "viscoelastic";
  // coeffs of hooke, hertz: k, damp; hertz/material, dmt, jkr: E, damp, poisson[, cohesion]
  c.k = normal->num_coeffs > 0 ? normal->coeffs[0] : 0.0;
  c.damp = normal->num_coeffs > 1 ? normal->coeffs[1] : 0.0;
  if (c.normal == "hertz/material") {
    const double nu = normal->coeffs[2];
    // LAMMPS: k = 4/3 E*, E* = E / (2 (1 - nu^2)) for equal materials and for walls
    c.k = 4.0 / 3.0 * (mixed ? c.k : c.k / (2.0 * (1.0 - nu * nu)));
  }
  return c;
}
#endif

} // namespace

/* ---------------------------------------------------------------------- */
// Normal contacts of the pair style.

bool pair_contacts(LAMMPS *lmp, std::vector<NormalContact> &out, std::string &why) {
  out.clear();
  Pair *pair = lmp->force->pair;
  const std::string name = lmp->force->pair_style ? lmp->force->pair_style : "none";
  if (dynamic_cast<PairGranHookeHistory *>(pair) && utils::strmatch(name, "^gran/h")) {
    NormalContact c;
    const bool hertz = utils::strmatch(name, "^gran/hertz");
    c.normal = hertz ? "hertz" : "hooke";
    c.damping = hertz ? "viscoelastic" : "mass_velocity";
    if (!classic_pair(pair, c.k, c.damp)) {
      why = "its restart settings could not be read";
      return false;
    }
    out.push_back(c);
    return true;
  }
#if SILO_GRANULAR_MODELS
  if (auto granular = dynamic_cast<PairGranular *>(pair)) {
    const int ntypes = lmp->atom->ntypes;
    for (int i = 1; i <= ntypes; i++)
      for (int j = i; j <= ntypes; j++) {
        NormalContact c = from_model(granular->models_list[granular->types_indices[i][j]],
                                     pair->setflag[i][j] == 0);
        c.itype = i;
        c.jtype = j;
        out.push_back(c);
      }
    return true;
  }
  why = "it is not a granular pair style (gran/hooke, gran/hooke/history, gran/hertz/history or "
        "granular)";
#else
  why = "it is not gran/hooke, gran/hooke/history or gran/hertz/history (pair granular is read "
        "from the granular-model classes of LAMMPS 2023 and later)";
#endif
  return false;
}

/* ---------------------------------------------------------------------- */
// Normal contact of a fix wall/gran.

bool wall_contact(FixWallGran *wall, const NormalContact &pair_law, NormalContact &out,
                  std::string &why) {
#if SILO_GRANULAR_MODELS
  (void)pair_law;
  (void)why;
  out = from_model(wall->model, false);
  return true;
#else
  // Its style is protected; its kn and gamma_n (as scaled for the force) are what its public
  // Hookean force function applies to a resting and to an approaching grain: with unit radius
  // and mass, overlap delta and approach speed 1, F = kn delta, then kn delta + gamma_n.
  const double radius = 1.0, delta = 1e-3, r = radius - delta;
  double vwall[3] = {0, 0, 0}, omega[3] = {0, 0, 0}, contact[8] = {0};
  double f_rest[3] = {0, 0, 0}, f_move[3] = {0, 0, 0}, torque[3] = {0, 0, 0};
  double v_rest[3] = {0, 0, 0}, v_move[3] = {-1, 0, 0};
  wall->hooke(r * r, r, 0, 0, vwall, v_rest, f_rest, omega, torque, radius, 1.0, contact);
  wall->hooke(r * r, r, 0, 0, vwall, v_move, f_move, omega, torque, radius, 1.0, contact);
  out = NormalContact();
  out.k = f_rest[0] / delta;
  out.damp = f_move[0] - f_rest[0];
  if (!std::isfinite(out.k) || !(out.k > 0.0) || !std::isfinite(out.damp) || out.damp < 0.0) {
    why = "its coefficients could not be read (fix wall/gran granular is not supported by this "
          "LAMMPS version's interface)";
    return false;
  }
  // restart_peratom is off only for the history-free hooke style
  if (!wall->restart_peratom) {
    out.normal = "hooke";
    out.damping = "mass_velocity";
  } else {
    out.normal = pair_law.normal;
    out.damping = pair_law.damping;
    out.assumed =
        "model as the pair style's: LAMMPS " LAMMPS_VERSION " does not expose fix wall/gran's";
  }
  return true;
#endif
}

} // namespace SiloCompat
