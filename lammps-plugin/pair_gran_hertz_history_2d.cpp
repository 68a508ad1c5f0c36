/* ----------------------------------------------------------------------
   SiloCSD: pair_style gran/hertz/history/2d

   LAMMPS's gran/hertz/history (Silbert, Grest) for dimension 2. Settings,
   pair_coeff, cutoffs, the history fix (fix neigh/history, 3 values per
   contact), restart data and single() are the base class's; compute() is
   the same force law with what is exactly zero in a 2d box left out:
   delz, vz, the x and y spins and the z shear slot, so the tangential
   displacement, forces and velocities are 2-vectors and the torque is one
   z component. The operations that remain keep the stock order, so forces
   agree with the stock kernel to the last bit except where a contact sits
   at the Coulomb limit to within rounding (the limit is tested on squared
   forces, with no square root unless the contact slides). Frozen-frozen
   pairs (both in the group of the first freeze-style fix) are skipped.
   The x and y components are computed together, as one 2-lane vector
   (silo_vec2.h), lane by lane the same operations in the same order as
   the scalar ones.
------------------------------------------------------------------------- */

#include "pair_gran_hertz_history_2d.h"
#include "silo_vec2.h"

#include "atom.h"
#include "domain.h"
#include "error.h"
#include "fix_neigh_history.h"
#include "force.h"
#include "neigh_list.h"
#include "update.h"

#include <cmath>
#include <limits>

using namespace LAMMPS_NS;

using namespace LAMMPS_NS::silo2d;

/* ---------------------------------------------------------------------- */
// Everything (settings, history fix, restart) as the stock style.

PairGranHertzHistory2d::PairGranHertzHistory2d(LAMMPS *lmp) : PairGranHertzHistory(lmp) {}

/* ---------------------------------------------------------------------- */
// Refuse a 3d box and out-of-plane motion, then the stock checks and setup.

void PairGranHertzHistory2d::init_style() {
  if (domain->dimension != 2)
    error->all(FLERR, "Pair style gran/hertz/history/2d needs a 2d box (dimension 2, this box "
                      "is 3d); use pair_style gran/hertz/history in 3d");
  PairGranHertzHistory::init_style();

  // the kernel leaves out z positions, velocities and in-plane spins: they must be zero
  int flag = 0;
  double **x = atom->x, **v = atom->v, **omega = atom->omega;
  for (int i = 0; i < atom->nlocal; i++)
    if (x[i][2] != 0.0 || v[i][2] != 0.0 || omega[i][0] != 0.0 || omega[i][1] != 0.0) flag = 1;
  int any = 0;
  MPI_Allreduce(&flag, &any, 1, MPI_INT, MPI_MAX, world);
  if (any)
    error->all(FLERR, "Pair style gran/hertz/history/2d: an atom has a non-zero z, vz, omegax or "
                      "omegay; the 2d kernel needs every atom in the plane z = 0 spinning about z");
}

/* ---------------------------------------------------------------------- */
// Dispatch to the kernel compiled for this energy/virial and newton setting.

void PairGranHertzHistory2d::compute(int eflag, int vflag) {
  // rigid-body masses need the base class's forward communication, whose call differs between
  // LAMMPS versions: such runs use the stock kernel
  if (fix_rigid) {
    PairGranHertzHistory::compute(eflag, vflag);
    return;
  }
  ev_init(eflag, vflag);
  // one kernel per (evflag, newton_pair, shear update: not in the setup's force computation)
  const int which = (evflag ? 4 : 0) + (force->newton_pair ? 2 : 0) + (update->setupflag ? 0 : 1);
  switch (which) {
  case 0:
    return eval<0, 0, 0>();
  case 1:
    return eval<0, 0, 1>();
  case 2:
    return eval<0, 1, 0>();
  case 3:
    return eval<0, 1, 1>();
  case 4:
    return eval<1, 0, 0>();
  case 5:
    return eval<1, 0, 1>();
  case 6:
    return eval<1, 1, 0>();
  default:
    return eval<1, 1, 1>();
  }
}

/* ---------------------------------------------------------------------- */
// The contact loop: the stock Hertz law with the z components left out.

template <int EVFLAG, int NEWTON_PAIR, int SHEARUPDATE> void PairGranHertzHistory2d::eval() {
  const int inum = list->inum;
  if (inum == 0) return; // no atoms here: the per-atom arrays may be unallocated

  // flat views of the N x 3 arrays (contiguous in LAMMPS): one load per component
  const double *const x = atom->x[0];
  const double *const v = atom->v[0];
  const double *const omega = atom->omega[0];
  double *const f = atom->f[0];
  double *const torque = atom->torque[0];
  const double *const radius = atom->radius;
  const double *const rmass = atom->rmass;
  const int *const mask = atom->mask;
  const int nlocal = atom->nlocal;
  const int frozenbit = freeze_group_bit;
  // the settings as locals: the stores into f, torque and the history could alias members, which
  // would otherwise be reloaded for every contact
  const double kn = this->kn, kt = this->kt, gamman = this->gamman, gammat = this->gammat;
  const double xmu = this->xmu, dt = this->dt;
  // limit_damping as a lower bound of the normal force: none, or 0 (a maximum, not two branches)
  const double ccel_min = limit_damping ? 0.0 : -std::numeric_limits<double>::infinity();

  const int *const ilist = list->ilist;
  const int *const numneigh = list->numneigh;
  int **const firstneigh = list->firstneigh;
  int **const firsttouch = fix_history->firstflag;
  double **const firstshear = fix_history->firstvalue;

  for (int ii = 0; ii < inum; ii++) {
    const int i = ilist[ii];
    const vec2 xi = load2(&x[3 * i]);
    const vec2 vi = load2(&v[3 * i]);
    const double wzi = omega[3 * i + 2];
    const double radi = radius[i], mi = rmass[i];
    const bool ifrozen = mask[i] & frozenbit;
    int *const touch = firsttouch[i];
    double *const allshear = firstshear[i];
    const int *const jlist = firstneigh[i];
    const int jnum = numneigh[i];
    // atom i's sums in registers: added in the stock order (no j of this loop is i)
    vec2 fi = load2(&f[3 * i]);
    double tzi = torque[3 * i + 2];

    for (int jj = 0; jj < jnum; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      const vec2 del = xi - load2(&x[3 * j]);
      const double rsq = dot(del, del);
      const double radj = radius[j];
      const double radsum = radi + radj;
      double *const shear = &allshear[3 * jj];
      const bool jfrozen = mask[j] & frozenbit;

      if (rsq >= radsum * radsum || (ifrozen && jfrozen)) {
        // not touching, or both grains frozen (no force either feels): no contact
        touch[jj] = 0;
        store2(shear, vec2{0.0, 0.0});
        shear[2] = 0.0;
        continue;
      }

      const double r = sqrt(rsq);
      const double rinv = 1.0 / r;
      const double rsqinv = 1.0 / rsq;

      // relative velocity, its normal projection and the tangential rest
      const vec2 vr = vi - load2(&v[3 * j]);
      const double vnnr = dot(vr, del);
      const vec2 vt = vr - del * vnnr * rsqinv;

      // relative spin (z only) and the tangential velocity at the contact point:
      // vt + (dely, -delx) wr3
      const double wr3 = (radi * wzi + radj * omega[3 * j + 2]) * rinv;
      const vec2 vtr = vt + vec2{del[1], -del[0]} * wr3;

      // effective mass; a frozen partner counts as infinitely heavy
      double meff;
      if (jfrozen)
        meff = mi;
      else if (ifrozen)
        meff = rmass[j];
      else
        meff = mi * rmass[j] / (mi + rmass[j]);

      // normal force = Hertzian contact + normal velocity damping
      const double overlap = radsum - r;
      const double damp = meff * gamman * vnnr * rsqinv;
      double ccel = kn * overlap * rinv - damp;
      const double polyhertz = sqrt(overlap * radi * radj / radsum);
      ccel *= polyhertz;
      if (ccel < ccel_min) ccel = ccel_min;

      // tangential displacement: accumulate, then rotate into the tangent plane
      touch[jj] = 1;
      vec2 s = load2(shear);
      if (SHEARUPDATE) s += vtr * dt;
      const vec2 s_unrotated = s; // for the stock |shear| != 0 test
      const double rsht = dot(s, del) * rsqinv;
      if (SHEARUPDATE) s -= del * rsht;

      // tangential force = shear + tangential velocity damping, at most mu times the normal one
      const double mgt = meff * gammat;
      vec2 fs = -polyhertz * (kt * s + mgt * vtr);
      const double fssq = dot(fs, fs);
      const double fn = xmu * fabs(ccel * r);
      if (fssq > fn * fn) {
        if (dot(s_unrotated, s_unrotated) != 0.0) {
          const double scale = fn / sqrt(fssq);
          const vec2 d = mgt * vtr / kt;
          s = scale * (s + d) - d;
          fs *= scale;
        } else {
          fs = vec2{0.0, 0.0};
        }
      }
      store2(shear, s);

      // forces and the z torque, rinv (delx fs_y - dely fs_x)
      const vec2 fij = del * ccel + fs;
      const vec2 cross = del * vec2{fs[1], fs[0]};
      const double tor3 = rinv * (cross[0] - cross[1]);
      fi += fij;
      tzi -= radi * tor3;
      if (NEWTON_PAIR || j < nlocal) {
        store2(&f[3 * j], load2(&f[3 * j]) - fij);
        torque[3 * j + 2] -= radj * tor3;
      }

      if (EVFLAG)
        ev_tally_xyz(i, j, nlocal, NEWTON_PAIR, 0.0, 0.0, fij[0], fij[1], 0.0, del[0], del[1], 0.0);
    }
    store2(&f[3 * i], fi);
    torque[3 * i + 2] = tzi;
  }
}
