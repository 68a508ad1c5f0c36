/* -*- c++ -*- ----------------------------------------------------------
   SiloCSD: fix freeze/silo, the marker that tells LAMMPS's granular pair
   styles which grains are frozen. Created by fix obstacle; not for users.
------------------------------------------------------------------------- */

#ifndef LMP_FIX_FREEZE_SILO_H
#define LMP_FIX_FREEZE_SILO_H

#include "fix.h"

namespace LAMMPS_NS {

class FixFreezeSilo : public Fix {
 public:
  FixFreezeSilo(class LAMMPS *, int, char **);
  int setmask() override;
  void init() override;
};

} // namespace LAMMPS_NS

#endif
