/* ----------------------------------------------------------------------
   SiloCSD: fix wall/gran/2d

   LAMMPS's fix wall/gran with the hertz/history contact model and flat
   walls (xplane or yplane, either side NULL) for dimension 2: the same
   arguments (kn kt gamma_n gamma_t xmu dampflag, limit_damping) and the
   same force law, with what is exactly zero in a 2d box left out (z
   components and in-plane spins); the tangential displacement is a
   2-vector per atom, kept across exchanges and in restart files. The
   operations that remain keep the stock order, so forces and torques are
   the stock style's (LAMMPS 29 Sep 2021) to the bit. The keywords wiggle,
   shear and contacts, other contact models and other wall shapes are the
   stock fix's.
------------------------------------------------------------------------- */

#include "fix_wall_gran_2d.h"
#include "silo_vec2.h"

#include "atom.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "memory.h"
#include "modify.h"
#include "update.h"

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using namespace FixConst;
using namespace LAMMPS_NS::silo2d;

namespace {
constexpr double BIG = 1.0e20; // the stock style's position of a NULL wall
constexpr int NHISTORY = 2;    // tangential displacement, x and y
} // namespace

/* ---------------------------------------------------------------------- */
// Parse the stock arguments: hertz/history kn kt gamma_n gamma_t xmu dampflag [limit_damping]
// xplane|yplane lo hi.

FixWallGran2d::FixWallGran2d(LAMMPS *lmp, int narg, char **arg)
    : Fix(lmp, narg, arg), limit_damping(0), dt(0.0), history(nullptr) {
  if (narg < 4) error->all(FLERR, "fix wall/gran/2d: missing the contact model (hertz/history)");
  if (strcmp(arg[3], "hertz/history") != 0)
    error->all(FLERR,
               "fix wall/gran/2d: contact model {} is not supported (only "
               "hertz/history); use fix wall/gran",
               arg[3]);
  if (narg < 13)
    error->all(FLERR, "fix wall/gran/2d: expected hertz/history kn kt gamma_n gamma_t xmu "
                      "dampflag [limit_damping] xplane|yplane lo hi");
  kn = utils::numeric(FLERR, arg[4], false, lmp);
  kt = strcmp(arg[5], "NULL") == 0 ? kn * 2.0 / 7.0 : utils::numeric(FLERR, arg[5], false, lmp);
  gamman = utils::numeric(FLERR, arg[6], false, lmp);
  gammat = strcmp(arg[7], "NULL") == 0 ? 0.5 * gamman : utils::numeric(FLERR, arg[7], false, lmp);
  xmu = utils::numeric(FLERR, arg[8], false, lmp);
  const int dampflag = utils::inumeric(FLERR, arg[9], false, lmp);
  if (dampflag == 0) gammat = 0.0;
  if (kn < 0.0 || kt < 0.0 || gamman < 0.0 || gammat < 0.0)
    error->all(FLERR, "fix wall/gran/2d: kn, kt, gamma_n and gamma_t must not be negative");
  if (xmu < 0.0 || xmu > 10000.0)
    error->all(FLERR, "fix wall/gran/2d: xmu {} is outside [0, 10000]", xmu);
  if (dampflag < 0 || dampflag > 1)
    error->all(FLERR, "fix wall/gran/2d: dampflag {} is neither 0 nor 1", dampflag);
  // Hertz: kn and kt from pressure units to force/distance^2, as the stock style
  kn /= force->nktv2p;
  kt /= force->nktv2p;

  int iarg = 10;
  if (strcmp(arg[iarg], "limit_damping") == 0) {
    limit_damping = 1;
    iarg++;
  }
  if (iarg + 3 > narg)
    error->all(FLERR, "fix wall/gran/2d: expected xplane|yplane lo hi after the coefficients");
  if (strcmp(arg[iarg], "xplane") == 0)
    axis = 0;
  else if (strcmp(arg[iarg], "yplane") == 0)
    axis = 1;
  else
    error->all(FLERR,
               "fix wall/gran/2d: wall style {} is not supported (xplane or yplane); use "
               "fix wall/gran",
               arg[iarg]);
  lo = strcmp(arg[iarg + 1], "NULL") == 0 ? -BIG : utils::numeric(FLERR, arg[iarg + 1], false, lmp);
  hi = strcmp(arg[iarg + 2], "NULL") == 0 ? BIG : utils::numeric(FLERR, arg[iarg + 2], false, lmp);
  if (lo >= hi) error->all(FLERR, "fix wall/gran/2d: lo {} is not below hi {}", lo, hi);
  if (domain->periodicity[axis])
    error->all(FLERR,
               "fix wall/gran/2d: the box is periodic along {}; a wall needs a fixed "
               "boundary there",
               axis == 0 ? "x" : "y");
  if (iarg + 3 < narg)
    error->all(FLERR, "fix wall/gran/2d: keyword {} is not supported; use fix wall/gran",
               arg[iarg + 3]);

  if (!atom->radius_flag || !atom->omega_flag || !atom->torque_flag || !atom->rmass_flag)
    error->all(FLERR, "fix wall/gran/2d: needs atom style sphere (radius, rmass, omega, torque)");
  create_attribute = 1;
  restart_peratom = 1;
  grow_arrays(atom->nmax);
  atom->add_callback(Atom::GROW);
  atom->add_callback(Atom::RESTART);
  for (int i = 0; i < atom->nlocal; i++)
    set_arrays(i);
}

/* ---------------------------------------------------------------------- */
// Unregister from Atom, free the history.

FixWallGran2d::~FixWallGran2d() {
  atom->delete_callback(id, Atom::GROW);
  atom->delete_callback(id, Atom::RESTART);
  memory->destroy(history);
}

/* ---------------------------------------------------------------------- */
// Forces after the pair style's.

int FixWallGran2d::setmask() {
  return POST_FORCE;
}

/* ---------------------------------------------------------------------- */
// Refuse a 3d box, rigid bodies and rRESPA; take the time step.

void FixWallGran2d::init() {
  if (domain->dimension != 2)
    error->all(FLERR, "fix wall/gran/2d needs a 2d box (dimension 2, this box is 3d); use fix "
                      "wall/gran in 3d");
  for (int i = 0; i < modify->nfix; i++)
    if (modify->fix[i]->rigid_flag)
      error->all(FLERR,
                 "fix wall/gran/2d: fix {} holds rigid bodies, whose masses this fix does "
                 "not read; use fix wall/gran",
                 modify->fix[i]->id);
  if (!utils::strmatch(update->integrate_style, "^verlet"))
    error->all(FLERR, "fix wall/gran/2d: run_style {} is not supported (verlet); use fix wall/gran",
               update->integrate_style);
  dt = update->dt;
}

/* ---------------------------------------------------------------------- */
// The setup's forces: as a step, without updating the history.

void FixWallGran2d::setup(int vflag) {
  post_force(vflag);
}

/* ---------------------------------------------------------------------- */
// The contact of each grain of the group with the nearer wall (stock hertz_history, 2d).

void FixWallGran2d::post_force(int /*vflag*/) {
  const int nlocal = atom->nlocal;
  if (nlocal == 0) return; // the per-atom arrays may be unallocated
  const bool update_history = !update->setupflag;
  const double *const x = atom->x[0];
  const double *const v = atom->v[0];
  const double *const omega = atom->omega[0];
  double *const f = atom->f[0];
  double *const torque = atom->torque[0];
  const double *const radius = atom->radius;
  const double *const rmass = atom->rmass;
  const int *const mask = atom->mask;
  double *const shear_all = history[0];
  const double wlo = lo, whi = hi;
  const int ax = axis;

  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    double *const shear = &shear_all[NHISTORY * i];
    // signed distance from the nearer wall, along the axis: del = (d, 0) or (0, d)
    const double del1 = x[3 * i + ax] - wlo, del2 = whi - x[3 * i + ax];
    const double d = del1 < del2 ? del1 : -del2;
    const double rsq = d * d;
    const double rad = radius[i];
    if (rsq > rad * rad) {
      store2(shear, vec2{0.0, 0.0});
      continue;
    }
    const vec2 del = ax == 0 ? vec2{d, 0.0} : vec2{0.0, d};

    const double r = sqrt(rsq);
    const double rinv = 1.0 / r;
    const double rsqinv = 1.0 / rsq;
    const double meff = rmass[i];

    // relative velocity (a wall at rest), its normal projection and the tangential rest
    const vec2 vr = load2(&v[3 * i]);
    const double vnnr = dot(vr, del);
    const vec2 vt = vr - del * vnnr / rsq;

    // the z spin, and the tangential velocity at the contact point: vt + (dely, -delx) wr3
    const double wr3 = rad * omega[3 * i + 2] * rinv;
    const vec2 vtr = vt + vec2{del[1], -del[0]} * wr3;

    // normal force = Hertzian contact + normal velocity damping (a flat wall)
    const double damp = meff * gamman * vnnr * rsqinv;
    double ccel = kn * (rad - r) * rinv - damp;
    const double polyhertz = sqrt((rad - r) * rad);
    ccel *= polyhertz;
    if (limit_damping && (ccel < 0.0)) ccel = 0.0;

    // tangential displacement: accumulate, then rotate into the tangent line
    vec2 s = load2(shear);
    if (update_history) s += vtr * dt;
    const double shrmagsq = dot(s, s); // the stock |shear|, compared with 0 only
    const double rsht = dot(s, del) * rsqinv;
    if (update_history) s -= rsht * del;

    // tangential force = shear + tangential velocity damping, at most mu times the normal one
    vec2 fs = -polyhertz * (kt * s + meff * gammat * vtr);
    const double fsmag = sqrt(dot(fs, fs));
    const double fn = xmu * fabs(ccel * r);
    if (fsmag > fn) {
      if (shrmagsq != 0.0) {
        const vec2 dv = meff * gammat * vtr / kt;
        s = (fn / fsmag) * (s + dv) - dv;
        fs *= fn / fsmag;
      } else {
        fs = vec2{0.0, 0.0};
      }
    }
    store2(shear, s);

    // force, and the z torque rinv (delx fs_y - dely fs_x)
    store2(&f[3 * i], load2(&f[3 * i]) + (del * ccel + fs));
    const vec2 cross = del * vec2{fs[1], fs[0]};
    torque[3 * i + 2] -= rad * (rinv * (cross[0] - cross[1]));
  }
}

/* ---------------------------------------------------------------------- */
// A new time step.

void FixWallGran2d::reset_dt() {
  dt = update->dt;
}

/* ---------------------------------------------------------------------- */
// The contact coefficients, as the force uses them (kn, kt: force/length^2; gamman, gammat:
// 1/(time length)), and xmu: scalars (dim 0), for fix stability and other readers.

void *FixWallGran2d::extract(const char *name, int &dim) {
  dim = 0;
  if (strcmp(name, "kn") == 0) return &kn;
  if (strcmp(name, "kt") == 0) return &kt;
  if (strcmp(name, "gamman") == 0) return &gamman;
  if (strcmp(name, "gammat") == 0) return &gammat;
  if (strcmp(name, "xmu") == 0) return &xmu;
  return nullptr;
}

/* ---------------------------------------------------------------------- */
// Bytes of the per-atom history.

double FixWallGran2d::memory_usage() {
  return static_cast<double>(atom->nmax) * NHISTORY * sizeof(double);
}

/* ---------------------------------------------------------------------- */
// Room for nmax atoms' history.

void FixWallGran2d::grow_arrays(int nmax) {
  memory->grow(history, nmax, NHISTORY, "wall/gran/2d:history");
}

/* ---------------------------------------------------------------------- */
// Atom i's history to slot j.

void FixWallGran2d::copy_arrays(int i, int j, int /*delflag*/) {
  for (int m = 0; m < NHISTORY; m++)
    history[j][m] = history[i][m];
}

/* ---------------------------------------------------------------------- */
// A new atom touches no wall.

void FixWallGran2d::set_arrays(int i) {
  for (int m = 0; m < NHISTORY; m++)
    history[i][m] = 0.0;
}

/* ---------------------------------------------------------------------- */
// Atom i's history, for the rank it moves to.

int FixWallGran2d::pack_exchange(int i, double *buf) {
  for (int m = 0; m < NHISTORY; m++)
    buf[m] = history[i][m];
  return NHISTORY;
}

/* ---------------------------------------------------------------------- */
// The history of an atom that arrived.

int FixWallGran2d::unpack_exchange(int nlocal, double *buf) {
  for (int m = 0; m < NHISTORY; m++)
    history[nlocal][m] = buf[m];
  return NHISTORY;
}

/* ---------------------------------------------------------------------- */
// Atom i's history for a restart file: the count first, as every fix's per-atom data.

int FixWallGran2d::pack_restart(int i, double *buf) {
  buf[0] = NHISTORY + 1;
  for (int m = 0; m < NHISTORY; m++)
    buf[m + 1] = history[i][m];
  return NHISTORY + 1;
}

/* ---------------------------------------------------------------------- */
// Atom nlocal's history from the nth fix's data of a restart file.

void FixWallGran2d::unpack_restart(int nlocal, int nth) {
  double **extra = atom->extra;
  int m = 0;
  for (int i = 0; i < nth; i++)
    m += static_cast<int>(extra[nlocal][m]);
  m++;
  for (int k = 0; k < NHISTORY; k++)
    history[nlocal][k] = extra[nlocal][m++];
}

/* ---------------------------------------------------------------------- */
// Restart values per atom, the count included.

int FixWallGran2d::maxsize_restart() {
  return NHISTORY + 1;
}

/* ---------------------------------------------------------------------- */
// Restart values of one atom, the count included.

int FixWallGran2d::size_restart(int /*nlocal*/) {
  return NHISTORY + 1;
}
