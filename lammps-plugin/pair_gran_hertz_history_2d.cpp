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
------------------------------------------------------------------------- */

#include "pair_gran_hertz_history_2d.h"

#include "atom.h"
#include "domain.h"
#include "error.h"
#include "fix_neigh_history.h"
#include "force.h"
#include "neigh_list.h"
#include "update.h"

#include <cmath>

using namespace LAMMPS_NS;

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
  if (evflag) {
    if (force->newton_pair)
      eval<1, 1>();
    else
      eval<1, 0>();
  } else {
    if (force->newton_pair)
      eval<0, 1>();
    else
      eval<0, 0>();
  }
}

/* ---------------------------------------------------------------------- */
// The contact loop: the stock Hertz law with the z components left out.

template <int EVFLAG, int NEWTON_PAIR> void PairGranHertzHistory2d::eval() {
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
  const bool shearupdate = !update->setupflag;
  // the settings as locals: the stores into f, torque and the history could alias members, which
  // would otherwise be reloaded for every contact
  const double kn = this->kn, kt = this->kt, gamman = this->gamman, gammat = this->gammat;
  const double xmu = this->xmu, dt = this->dt;
  const bool limit_damping = this->limit_damping;

  const int *const ilist = list->ilist;
  const int *const numneigh = list->numneigh;
  int **const firstneigh = list->firstneigh;
  int **const firsttouch = fix_history->firstflag;
  double **const firstshear = fix_history->firstvalue;

  for (int ii = 0; ii < inum; ii++) {
    const int i = ilist[ii];
    const double xtmp = x[3 * i], ytmp = x[3 * i + 1];
    const double vxi = v[3 * i], vyi = v[3 * i + 1], wzi = omega[3 * i + 2];
    const double radi = radius[i], mi = rmass[i];
    const bool ifrozen = mask[i] & frozenbit;
    int *const touch = firsttouch[i];
    double *const allshear = firstshear[i];
    const int *const jlist = firstneigh[i];
    const int jnum = numneigh[i];
    // atom i's sums in registers: added in the stock order (no j of this loop is i)
    double fxi = f[3 * i], fyi = f[3 * i + 1], tzi = torque[3 * i + 2];

    for (int jj = 0; jj < jnum; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      const double delx = xtmp - x[3 * j];
      const double dely = ytmp - x[3 * j + 1];
      const double rsq = delx * delx + dely * dely;
      const double radj = radius[j];
      const double radsum = radi + radj;
      double *const shear = &allshear[3 * jj];
      const bool jfrozen = mask[j] & frozenbit;

      if (rsq >= radsum * radsum || (ifrozen && jfrozen)) {
        // not touching, or both grains frozen (no force either feels): no contact
        touch[jj] = 0;
        shear[0] = 0.0;
        shear[1] = 0.0;
        shear[2] = 0.0;
        continue;
      }

      const double r = sqrt(rsq);
      const double rinv = 1.0 / r;
      const double rsqinv = 1.0 / rsq;

      // relative velocity, its normal projection and the tangential rest
      const double vr1 = vxi - v[3 * j];
      const double vr2 = vyi - v[3 * j + 1];
      const double vnnr = vr1 * delx + vr2 * dely;
      const double vt1 = vr1 - delx * vnnr * rsqinv;
      const double vt2 = vr2 - dely * vnnr * rsqinv;

      // relative spin (z only) and the tangential velocity at the contact point
      const double wr3 = (radi * wzi + radj * omega[3 * j + 2]) * rinv;
      const double vtr1 = vt1 + dely * wr3;
      const double vtr2 = vt2 - delx * wr3;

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
      if (limit_damping && (ccel < 0.0)) ccel = 0.0;

      // tangential displacement: accumulate, then rotate into the tangent plane
      touch[jj] = 1;
      double s1 = shear[0], s2 = shear[1];
      if (shearupdate) {
        s1 += vtr1 * dt;
        s2 += vtr2 * dt;
      }
      const bool sheared = s1 * s1 + s2 * s2 != 0.0; // the stock |shear| != 0 (before rotation)
      const double rsht = (s1 * delx + s2 * dely) * rsqinv;
      if (shearupdate) {
        s1 -= rsht * delx;
        s2 -= rsht * dely;
      }

      // tangential force = shear + tangential velocity damping, at most mu times the normal one
      const double mgt = meff * gammat;
      double fs1 = -polyhertz * (kt * s1 + mgt * vtr1);
      double fs2 = -polyhertz * (kt * s2 + mgt * vtr2);
      const double fssq = fs1 * fs1 + fs2 * fs2;
      const double fn = xmu * fabs(ccel * r);
      if (fssq > fn * fn) {
        if (sheared) {
          const double scale = fn / sqrt(fssq);
          const double d1 = mgt * vtr1 / kt, d2 = mgt * vtr2 / kt;
          s1 = scale * (s1 + d1) - d1;
          s2 = scale * (s2 + d2) - d2;
          fs1 *= scale;
          fs2 *= scale;
        } else {
          fs1 = fs2 = 0.0;
        }
      }
      shear[0] = s1;
      shear[1] = s2;

      // forces and the z torque
      const double fx = delx * ccel + fs1;
      const double fy = dely * ccel + fs2;
      const double tor3 = rinv * (delx * fs2 - dely * fs1);
      fxi += fx;
      fyi += fy;
      tzi -= radi * tor3;
      if (NEWTON_PAIR || j < nlocal) {
        f[3 * j] -= fx;
        f[3 * j + 1] -= fy;
        torque[3 * j + 2] -= radj * tor3;
      }

      if (EVFLAG) ev_tally_xyz(i, j, nlocal, NEWTON_PAIR, 0.0, 0.0, fx, fy, 0.0, delx, dely, 0.0);
    }
    f[3 * i] = fxi;
    f[3 * i + 1] = fyi;
    torque[3 * i + 2] = tzi;
  }
}
