/* ----------------------------------------------------------------------
   SiloCSD: fix freeze/silo

   The granular pair styles treat the group of the first fix whose style
   matches "^freeze" as frozen: a contact with a frozen grain uses the
   moving grain's mass as the effective mass (an immobile, infinitely
   heavy partner). This fix carries that group (all grains of all
   obstacles and floors) and does nothing per step: each fix obstacle
   reads and clears the forces on its own grains.
------------------------------------------------------------------------- */

#include "fix_freeze_silo.h"

#include "error.h"

using namespace LAMMPS_NS;

/* ---------------------------------------------------------------------- */
// Parse: no arguments beyond ID, group and style.

FixFreezeSilo::FixFreezeSilo(LAMMPS *lmp, int narg, char **arg) : Fix(lmp, narg, arg) {
  if (narg != 3)
    error->all(FLERR, "fix freeze/silo takes no arguments (it is created by fix obstacle)");
}

/* ---------------------------------------------------------------------- */
// No per-step work at all.

int FixFreezeSilo::setmask() {
  return 0;
}
