/* -*- c++ -*- ----------------------------------------------------------
   SiloCSD: fix nve/sphere/2d, LAMMPS's nve/sphere (same arguments) with an
   integration loop for dimension 2: x, y and the spin about z.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(nve/sphere/2d,FixNVESphere2d);
// clang-format on
#else

#ifndef LMP_FIX_NVE_SPHERE_2D_H
#define LMP_FIX_NVE_SPHERE_2D_H

#include "fix_nve_sphere.h"

namespace LAMMPS_NS {

class FixNVESphere2d : public FixNVESphere {
 public:
  FixNVESphere2d(class LAMMPS *, int, char **);
  void init() override;
  void initial_integrate(int) override;
  void final_integrate() override;
};

} // namespace LAMMPS_NS

#endif
#endif
