/* ----------------------------------------------------------------------
   SiloCSD: command contact_time

   Computes the contact duration of two grains (or a grain and a frozen
   grain or a flat wall) from the normal contact law with silo::contact,
   the same function fix stability checks the time step with at every run,
   and stores it in an internal-style variable. inputs/in.silo sets its
   time step from it before the box exists, when fix stability cannot yet
   read the pair style.
------------------------------------------------------------------------- */

#include "contact_time.h"

#include "error.h"
#include "input.h"
#include "math_const.h"
#include "variable.h"

#include "silo/contact.h"

#include <exception>
#include <string>

using namespace LAMMPS_NS;

/* ---------------------------------------------------------------------- */
// Parse the keywords, compute t_c and set the variable.

void ContactTime::command(int narg, char **arg) {
  if (narg < 1)
    error->all(FLERR, "contact_time: missing the variable name (contact_time name kn K ...)");
  const std::string name = arg[0];
  if (!utils::is_id(name))
    error->all(FLERR,
               "contact_time: variable name '{}' may only hold letters, digits and "
               "underscores",
               name);
  silo::ContactInput in;
  bool has_kn = false;
  double diameter = 1.0, density = 1.0;
  int iarg = 1;
  while (iarg < narg) {
    const std::string kw = arg[iarg];
    if (iarg + 1 >= narg) error->all(FLERR, "contact_time: keyword {} needs a value", kw);
    const char *val = arg[iarg + 1];
    if (kw == "kn") {
      in.kn = utils::numeric(FLERR, val, false, lmp);
      has_kn = true;
    } else if (kw == "gamma_n") {
      in.gamma_n = utils::numeric(FLERR, val, false, lmp);
    } else if (kw == "v") {
      in.v = utils::numeric(FLERR, val, false, lmp);
    } else if (kw == "diameter") {
      diameter = utils::numeric(FLERR, val, false, lmp);
    } else if (kw == "density") {
      density = utils::numeric(FLERR, val, false, lmp);
    } else if (kw == "model") {
      const std::string m = val;
      if (m == "hertz")
        in.model = silo::ContactModel::Hertz;
      else if (m == "hooke")
        in.model = silo::ContactModel::Hooke;
      else
        error->all(FLERR, "contact_time: model {} is not hertz or hooke", m);
    } else if (kw == "partner") {
      const std::string p = val;
      if (p == "grain")
        in.partner = silo::Partner::Grain;
      else if (p == "frozen")
        in.partner = silo::Partner::FrozenGrain;
      else if (p == "wall")
        in.partner = silo::Partner::Wall;
      else
        error->all(FLERR, "contact_time: partner {} is not grain, frozen or wall", p);
    } else {
      error->all(FLERR,
                 "contact_time: unknown keyword {} (kn, gamma_n, v, diameter, density, model, "
                 "partner)",
                 kw);
    }
    iarg += 2;
  }
  if (!has_kn) error->all(FLERR, "contact_time: the normal stiffness kn is required");
  if (!(in.kn > 0)) error->all(FLERR, "contact_time: kn {} must be positive", in.kn);
  if (!(diameter > 0) || !(density > 0))
    error->all(FLERR, "contact_time: diameter {} and density {} must be positive", diameter,
               density);
  in.radius = 0.5 * diameter;
  // a sphere's mass, as atom_style sphere gives it in 2d too
  in.mass = density * MathConst::MY_PI / 6.0 * diameter * diameter * diameter;
  silo::ContactResult r;
  try {
    r = silo::contact(in);
  } catch (std::exception &e) {
    error->all(FLERR, "contact_time: {}", e.what());
  }
  // an existing internal variable is updated with internal_set: LAMMPS 29 Sep 2021's `variable
  // name internal` on an existing one writes the value past the table
  Variable *var = input->variable;
  if (const int ivar = var->find(name.c_str()); ivar >= 0) {
    if (!var->internalstyle(ivar))
      error->all(FLERR,
                 "contact_time: variable {} exists and is not internal-style; delete it "
                 "first (variable {} delete)",
                 name, name);
    var->internal_set(ivar, r.contact_time);
  } else {
    var->set(fmt::format("{} internal {:.17g}", name, r.contact_time));
  }
  utils::logmesg(lmp,
                 "contact_time: {} = {:.10g} ({} kn = {:.6g}, gamma_n = {:.6g}, m_eff = {:.6g}, "
                 "R_eff = {:.6g}, v = {:.6g}; restitution {:.4f})\n",
                 name, r.contact_time, in.model == silo::ContactModel::Hertz ? "Hertz" : "Hooke",
                 in.kn, in.gamma_n, r.meff, r.reff, in.v, r.restitution);
}
