/* -*- c++ -*- ----------------------------------------------------------
   SiloCSD: the one list of styles, used by `plugin load` (siloplugin.so)
   and by lmp_silo (LAMMPS builds without the PLUGIN package).
------------------------------------------------------------------------- */

#ifndef SILO_SILOPLUGIN_H
#define SILO_SILOPLUGIN_H

namespace LAMMPS_NS {
class LAMMPS;
}

// Add every SiloCSD style to this LAMMPS instance's style maps.
void silo_register_styles(LAMMPS_NS::LAMMPS *lmp);

#endif
