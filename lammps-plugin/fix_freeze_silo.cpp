/* ----------------------------------------------------------------------
   SiloCSD: fix freeze/silo

   The granular pair styles treat the group of the first fix whose style
   matches "^freeze" as frozen: a contact with a frozen grain uses the
   moving grain's mass as the effective mass (an immobile, infinitely
   heavy partner). This fix carries that group (all grains of all
   obstacles and floors) and does nothing per step: each fix obstacle
   reads and clears the forces on its own grains. It outlives an unfixed
   obstacle, so it is the one to notice grains that no obstacle holds.
------------------------------------------------------------------------- */

#include "fix_freeze_silo.h"

#include "atom.h"
#include "error.h"
#include "modify.h"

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

/* ---------------------------------------------------------------------- */
// Refuse frozen grains that no fix obstacle holds (one was unfixed, or replaced by a fix on
// another group): they would stay frozen with nobody reporting their load.

void FixFreezeSilo::init() {
  int claimed = 0;
  for (int i = 0; i < modify->nfix; i++)
    if (utils::strmatch(modify->fix[i]->style, "^obstacle$")) claimed |= modify->fix[i]->groupbit;
  int norphan = 0, norphan_all = 0;
  for (int i = 0; i < atom->nlocal; i++)
    if ((atom->mask[i] & groupbit) && !(atom->mask[i] & claimed)) norphan++;
  MPI_Allreduce(&norphan, &norphan_all, 1, MPI_INT, MPI_SUM, world);
  if (norphan_all > 0)
    error->all(FLERR,
               "fix freeze/silo: {} frozen grain(s) belong to no fix obstacle (one was unfixed, "
               "or replaced by a fix on another group); delete them (delete_atoms group ...) or "
               "define the fix obstacle again on their group",
               norphan_all);
}
