/* -*- c++ -*- ----------------------------------------------------------
   SiloCSD: fix gravity/2d, LAMMPS's gravity (same arguments) with a force
   loop for dimension 2 and its potential energy summed only when read.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(gravity/2d,FixGravity2d);
// clang-format on
#else

#ifndef LMP_FIX_GRAVITY_2D_H
#define LMP_FIX_GRAVITY_2D_H

#include "fix_gravity.h"

namespace LAMMPS_NS {

class FixGravity2d : public FixGravity {
 public:
  FixGravity2d(class LAMMPS *, int, char **);
  void init() override;
  void post_force(int) override;
  double compute_scalar() override;

 protected:
  int energy_due; // 1: this step's forces were added, their energy not yet summed
};

} // namespace LAMMPS_NS

#endif
#endif
