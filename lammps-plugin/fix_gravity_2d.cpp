/* ----------------------------------------------------------------------
   SiloCSD: fix gravity/2d

   LAMMPS's fix gravity for dimension 2: the same arguments and the same
   accelerations (the base class parses and sets them), with a force loop
   that adds the x and y components only (an in-plane gravity in a 2d box:
   checked) and through flat arrays. The stock fix also sums the group's
   potential energy at every step, a dependency chain as long as the loop;
   here that sum is done when the energy is read (thermo, fix_modify
   energy), from the same positions in the same order (nothing moves the
   atoms between the forces and the end of the step), so its value is the
   stock one. Variable gravities, per-type masses and rRESPA use the stock
   loop.
------------------------------------------------------------------------- */

#include "fix_gravity_2d.h"
#include "silo_vec2.h"

#include "atom.h"
#include "domain.h"
#include "error.h"

using namespace LAMMPS_NS;
using namespace LAMMPS_NS::silo2d;

/* ---------------------------------------------------------------------- */
// Everything (arguments, accelerations) as the stock style.

FixGravity2d::FixGravity2d(LAMMPS *lmp, int narg, char **arg)
    : FixGravity(lmp, narg, arg), energy_due(0) {}

/* ---------------------------------------------------------------------- */
// Refuse a 3d box, then the stock checks.

void FixGravity2d::init() {
  if (domain->dimension != 2)
    error->all(FLERR, "Fix gravity/2d needs a 2d box (dimension 2, this box is 3d); use fix "
                      "gravity in 3d");
  FixGravity::init();
}

/* ---------------------------------------------------------------------- */
// m g on each grain of the group, in the plane.

void FixGravity2d::post_force(int vflag) {
  // variable gravities (the stock varflag is CONSTANT = 0 otherwise), per-type masses, or a
  // component out of the plane: the stock loop
  if (varflag != 0 || !atom->rmass || zacc != 0.0) {
    energy_due = 0;
    FixGravity::post_force(vflag);
    return;
  }
  if (disable) return;
  eflag = 0;
  energy_due = 1;
  const int nlocal = atom->nlocal;
  if (nlocal == 0) return;
  double *const f = atom->f[0];
  const double *const rmass = atom->rmass;
  const int *const mask = atom->mask;
  const vec2 acc{xacc, yacc};
  for (int i = 0; i < nlocal; i++)
    if (mask[i] & groupbit) store2(&f[3 * i], load2(&f[3 * i]) + rmass[i] * acc);
}

/* ---------------------------------------------------------------------- */
// The group's potential energy -m g.x, summed as the stock loop sums it, then reduced.

double FixGravity2d::compute_scalar() {
  if (energy_due) {
    double **x = atom->x;
    const double *rmass = atom->rmass;
    const int *mask = atom->mask;
    egrav = 0.0;
    for (int i = 0; i < atom->nlocal; i++)
      if (mask[i] & groupbit)
        egrav -= rmass[i] * (xacc * x[i][0] + yacc * x[i][1] + zacc * x[i][2]);
    energy_due = 0;
  }
  return FixGravity::compute_scalar();
}
