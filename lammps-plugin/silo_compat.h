/* -*- c++ -*- ----------------------------------------------------------
   SiloCSD: what differs between the LAMMPS versions the styles are built
   against, and how other styles' settings are read through public
   interfaces only. The one place with version conditions (silo_compat.cpp).

   Tested: LAMMPS 29 Sep 2021 (Debian bookworm) and 4 Feb 2025 (Debian
   trixie). LAMMPS has no numeric version macro (only the string
   LAMMPS_VERSION and the run-time LAMMPS::num_ver), so
   cmake/SiloLAMMPS.cmake defines LAMMPS_VERSION_NUMBER (YYYYMMDD) from the
   headers' version.h.

   difference                          29 Sep 2021         4 Feb 2025
   fix lookup by style                 find_fix_by_style   get_fix_by_style
                                       (27 Oct 2021 on: get_fix_by_style)
   Atom::sphere_flag                   present             gone
   fix wall/gran style (hooke, ...)    protected           public GranularModel
   fix wall/gran kn, gamman            protected; read     (granular-model
                                       through its public  classes since 2023)
                                       force function
   pair granular models                protected           public models_list
   pair gran/hooke etc. kn, gamman     protected in both: read from the pair's
                                       restart settings (written identically)
------------------------------------------------------------------------- */

#ifndef SILO_COMPAT_H
#define SILO_COMPAT_H

#include <string>
#include <vector>

#ifndef LAMMPS_VERSION_NUMBER
#error "LAMMPS_VERSION_NUMBER (YYYYMMDD) is not defined: build with cmake/SiloLAMMPS.cmake"
#endif

namespace LAMMPS_NS {
class Atom;
class Fix;
class LAMMPS;
class FixWallGran;
class Modify;
} // namespace LAMMPS_NS

namespace SiloCompat {

// Index in Modify::fix of the first fix whose style matches the regex (utils::strmatch), or -1.
int find_fix_by_style(LAMMPS_NS::Modify *modify, const std::string &regex);

// Whether the atoms carry what atom_style sphere gives (radius, rmass, omega, torque); the
// per-property flags exist in every version, Atom::sphere_flag only until 2022.
bool sphere_atoms(const LAMMPS_NS::Atom *atom);

// Whether this LAMMPS has the granular-model classes (2023 on): then pair granular and every
// fix wall/gran model are read, else only the gran/* pair styles and the walls' kn and gamma_n.
bool granular_models();

// A normal contact law in the vocabulary of pair granular's sub-models, whatever style set it:
// pair gran/hooke[/history] is normal "hooke" with damping "mass_velocity", gran/hertz/history
// normal "hertz" with damping "viscoelastic" (as LAMMPS itself maps them since 2023).
struct NormalContact {
  std::string normal;  // normal model: hooke, hertz, hertz/material, dmt, jkr, ...
  std::string damping; // damping model: none, velocity, mass_velocity, viscoelastic, tsuji, ...
  double k = 0.0;      // stiffness as in the force: hooke k delta (force/length), hertz
                       // k sqrt(R_eff delta) delta (force/length^2); hertz/material 4/3 E*
  double damp = 0.0;   // the damping model's coefficient (its own units)
  int itype = 0, jtype = 0; // pair: the atom types it applies to (0 0: every pair); wall: 0 0
  std::string assumed;      // not empty: what was assumed because this LAMMPS does not expose it
};

// The normal contacts of the pair style: one per type pair for pair granular, one for the gran/*
// styles. False, with the reason in why, when the style is not granular or this LAMMPS hides its
// coefficients.
bool pair_contacts(LAMMPS_NS::LAMMPS *lmp, std::vector<NormalContact> &out, std::string &why);

// The normal contact of a fix wall/gran (or wall/gran/region). pair_law is the model the wall is
// assumed to share where this LAMMPS hides the wall's own. False, with the reason in why, when it
// cannot be read.
bool wall_contact(LAMMPS_NS::FixWallGran *wall, const NormalContact &pair_law, NormalContact &out,
                  std::string &why);

} // namespace SiloCompat

#endif
