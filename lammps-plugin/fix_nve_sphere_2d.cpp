/* ----------------------------------------------------------------------
   SiloCSD: fix nve/sphere/2d

   LAMMPS's nve/sphere (velocity Verlet for finite-size spheres or discs)
   for dimension 2. Arguments, the disc keyword and the moment of inertia
   are the base class's; the two half steps update x, y, vx, vy and the
   spin about z only, as nve/sphere followed by fix enforce2d would leave
   them: z, vz and the in-plane spins are not touched (they stay zero,
   checked at init). Per atom, the two divisions of each half step (by the
   mass and by the moment of inertia) are one 2-lane division, each lane
   the stock scalar one, and the other operations keep the stock order, so
   the trajectory is the stock one to the bit. With `update dipole` the
   stock loops run.
------------------------------------------------------------------------- */

#include "fix_nve_sphere_2d.h"
#include "silo_vec2.h"

#include "atom.h"
#include "domain.h"
#include "error.h"

using namespace LAMMPS_NS;
using namespace LAMMPS_NS::silo2d;

/* ---------------------------------------------------------------------- */
// Everything (arguments, checks) as the stock style.

FixNVESphere2d::FixNVESphere2d(LAMMPS *lmp, int narg, char **arg) : FixNVESphere(lmp, narg, arg) {}

/* ---------------------------------------------------------------------- */
// Refuse a 3d box and out-of-plane motion, then the stock checks.

void FixNVESphere2d::init() {
  if (domain->dimension != 2)
    error->all(FLERR, "Fix nve/sphere/2d needs a 2d box (dimension 2, this box is 3d); use fix "
                      "nve/sphere in 3d");
  FixNVESphere::init();

  int flag = 0;
  double **x = atom->x, **v = atom->v, **omega = atom->omega;
  for (int i = 0; i < atom->nlocal; i++)
    if ((atom->mask[i] & groupbit) &&
        (x[i][2] != 0.0 || v[i][2] != 0.0 || omega[i][0] != 0.0 || omega[i][1] != 0.0))
      flag = 1;
  int any = 0;
  MPI_Allreduce(&flag, &any, 1, MPI_INT, MPI_MAX, world);
  if (any)
    error->all(FLERR, "Fix nve/sphere/2d: an atom of its group has a non-zero z, vz, omegax or "
                      "omegay; the 2d integrator needs every atom in the plane z = 0 spinning "
                      "about z");
}

/* ---------------------------------------------------------------------- */
// First half step: v += dt/2 f/m, x += dt v, omega_z += dt/2 torque_z / I.

void FixNVESphere2d::initial_integrate(int vflag) {
  if (extra != 0) { // update dipole (the stock enum's NONE is 0)
    FixNVESphere::initial_integrate(vflag);
    return;
  }
  const int nlocal = (igroup == atom->firstgroup) ? atom->nfirst : atom->nlocal;
  if (nlocal == 0) return; // the per-atom arrays may be unallocated
  double *const x = atom->x[0];
  double *const v = atom->v[0];
  const double *const f = atom->f[0];
  double *const omega = atom->omega[0];
  const double *const torque = atom->torque[0];
  const double *const radius = atom->radius;
  const double *const rmass = atom->rmass;
  const int *const mask = atom->mask;
  const vec2 dt_num{dtf, dtf / inertia};
  const double dtv = this->dtv;

  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    // dtf / m and (dtf / inertia) / (r^2 m), the stock divisions, in one
    const vec2 dtm = dt_num / vec2{rmass[i], radius[i] * radius[i] * rmass[i]};
    const vec2 vi = load2(&v[3 * i]) + dtm[0] * load2(&f[3 * i]);
    store2(&v[3 * i], vi);
    store2(&x[3 * i], load2(&x[3 * i]) + dtv * vi);
    omega[3 * i + 2] += dtm[1] * torque[3 * i + 2];
  }
}

/* ---------------------------------------------------------------------- */
// Second half step: v += dt/2 f/m, omega_z += dt/2 torque_z / I.

void FixNVESphere2d::final_integrate() {
  if (extra != 0) {
    FixNVESphere::final_integrate();
    return;
  }
  const int nlocal = (igroup == atom->firstgroup) ? atom->nfirst : atom->nlocal;
  if (nlocal == 0) return;
  double *const v = atom->v[0];
  const double *const f = atom->f[0];
  double *const omega = atom->omega[0];
  const double *const torque = atom->torque[0];
  const double *const radius = atom->radius;
  const double *const rmass = atom->rmass;
  const int *const mask = atom->mask;
  const vec2 dt_num{dtf, dtf / inertia};

  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    const vec2 dtm = dt_num / vec2{rmass[i], radius[i] * radius[i] * rmass[i]};
    store2(&v[3 * i], load2(&v[3 * i]) + dtm[0] * load2(&f[3 * i]));
    omega[3 * i + 2] += dtm[1] * torque[3 * i + 2];
  }
}
