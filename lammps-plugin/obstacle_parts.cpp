/* ----------------------------------------------------------------------
   SiloCSD: the jobs of fix obstacle (see obstacle_parts.h).
------------------------------------------------------------------------- */

#include "obstacle_parts.h"

#include "atom.h"
#include "atom_vec.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix.h"
#include "group.h"
#include "math_const.h"
#include "modify.h"
#include "neighbor.h"

#include "silo_compat.h"

#include <algorithm>
#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using namespace FixConst;
using MathConst::MY_PI;

namespace {
// Two grains closer than (sum of radii) * (1 - OVERLAP_TOL) overlap; touching is allowed.
constexpr double OVERLAP_TOL = 1.0e-9;
} // namespace

/* ---------------------------------------------------------------------- */
// Create the group, the marker and the neighbour exclusion if missing, and say what was added
// (by: the ID of the fix obstacle that needed them).

void SiloFrozenGroup::ensure(const char *by) {
  if (group->find(GROUP) < 0) group->assign(std::string(GROUP) + " empty");
  if (modify->find_fix(MARKER) < 0) {
    modify->add_fix(fmt::format("{} {} freeze/silo", MARKER, GROUP));
    neighbor->modify_params(fmt::format("exclude group {} {}", GROUP, GROUP));
    // said, so that a user who sees the extra fix or a missing pair in a neighbour list knows why
    if (comm->me == 0)
      utils::logmesg(lmp,
                     "fix obstacle {}: added fix {} {} freeze/silo and neigh_modify exclude "
                     "group {} {} (shared by every fix obstacle)\n",
                     by, MARKER, GROUP, GROUP, GROUP);
  }
}

/* ---------------------------------------------------------------------- */
// The group's bit (ensure() first).

int SiloFrozenGroup::bitmask() const {
  return group->bitmask[group->find(GROUP)];
}

/* ---------------------------------------------------------------------- */
// Refuse a fix freeze before or after the marker: the granular pair styles honour only the first
// freeze-style fix, so either its grains or the obstacles' would get the wrong effective mass.

void SiloFrozenGroup::check_marker_first() const {
  const int ifreeze = SiloCompat::find_fix_by_style(modify, "^freeze");
  if (ifreeze < 0 || strcmp(modify->fix[ifreeze]->id, MARKER) != 0)
    error->all(FLERR,
               "fix obstacle: fix {} ({}) comes before the obstacles' freeze marker; granular pair "
               "styles honour only the first fix freeze, so contacts with obstacle grains would "
               "use the wrong effective mass. Remove it, or build those grains with fix obstacle "
               "(shape polygon or bar)",
               modify->fix[ifreeze]->id, modify->fix[ifreeze]->style);
  for (int i = ifreeze + 1; i < modify->nfix; i++)
    if (strcmp(modify->fix[i]->style, "freeze") == 0)
      error->all(FLERR,
                 "fix obstacle: fix {} is a fix freeze; granular pair styles honour only the first "
                 "freeze-style fix (the obstacles' marker), so its grains would get the wrong "
                 "effective mass. Build them with fix obstacle instead",
                 modify->fix[i]->id);
}

/* ---------------------------------------------------------------------- */
// The grains of fix's group: a shape (for messages), their type, diameter and density.

ObstacleBuilder::ObstacleBuilder(LAMMPS *lmp, Fix *fix, const std::string &shape, int type,
                                 double diameter, double density)
    : Pointers(lmp), fix(fix), shape(shape), type(type), diameter(diameter), density(density) {}

/* ---------------------------------------------------------------------- */
// Build the planned grains, or adopt those the group already holds (after read_restart, or
// read from a data file); then every rank holds every grain, in grains.

void ObstacleBuilder::make(ObstacleGrains &grains, int frozenbit) {
  if (group->count(fix->igroup) > 0)
    adopt(grains, frozenbit);
  else
    build(grains, frozenbit);
  gather(grains);
}

/* ---------------------------------------------------------------------- */
// Insert the grains, refusing shapes that leave the box or overlap existing atoms.

void ObstacleBuilder::build(ObstacleGrains &grains, int frozenbit) {
  const std::vector<double> &gx = grains.x, &gy = grains.y;
  if (gx.empty()) {
    if (comm->me == 0)
      error->warning(FLERR, "fix obstacle {}: the {} has no grains (exit as wide as the box)",
                     fix->id, shape);
    return;
  }
  const double r = 0.5 * diameter, tol = OVERLAP_TOL * diameter;
  double exlo = gx[0], exhi = gx[0], eylo = gy[0], eyhi = gy[0];
  for (size_t k = 0; k < gx.size(); k++) {
    exlo = std::min(exlo, gx[k] - r), exhi = std::max(exhi, gx[k] + r);
    eylo = std::min(eylo, gy[k] - r), eyhi = std::max(eyhi, gy[k] + r);
  }
  const double *lo = domain->boxlo, *hi = domain->boxhi;
  if (exlo < lo[0] - tol || exhi > hi[0] + tol)
    error->all(FLERR,
               "fix obstacle: the {}'s grains span x = [{}, {}], outside the box [{}, {}] or "
               "through a side wall at its edge",
               shape, exlo, exhi, lo[0], hi[0]);
  if (eylo < lo[1] - tol || eyhi > hi[1] + tol)
    error->all(FLERR, "fix obstacle: the {}'s grains span y = [{}, {}], outside the box [{}, {}]",
               shape, eylo, eyhi, lo[1], hi[1]);

  // overlap with existing atoms: each rank checks the atoms it owns
  double **x = atom->x;
  double *radius = atom->radius;
  int noverlap = 0;
  double where[2] = {0.0, 0.0};
  for (int i = 0; i < atom->nlocal; i++) {
    if (x[i][0] + radius[i] < exlo || x[i][0] - radius[i] > exhi || x[i][1] + radius[i] < eylo ||
        x[i][1] - radius[i] > eyhi)
      continue;
    for (size_t k = 0; k < gx.size(); k++) {
      const double dx = x[i][0] - gx[k], dy = x[i][1] - gy[k], rsum = radius[i] + r;
      if (dx * dx + dy * dy < rsum * rsum * (1.0 - OVERLAP_TOL)) {
        if (noverlap == 0) where[0] = x[i][0], where[1] = x[i][1];
        noverlap++;
        break;
      }
    }
  }
  // report the overlap seen by the lowest rank that saw one, on every rank
  int noverlap_all = 0, reporter = noverlap ? comm->me : comm->nprocs, first = 0;
  MPI_Allreduce(&noverlap, &noverlap_all, 1, MPI_INT, MPI_SUM, world);
  MPI_Allreduce(&reporter, &first, 1, MPI_INT, MPI_MIN, world);
  if (noverlap_all > 0) {
    MPI_Bcast(where, 2, MPI_DOUBLE, first, world);
    error->all(FLERR,
               "fix obstacle: {} existing atom(s) overlap the {}'s grains (one at x = {}, y = {}); "
               "define obstacles before filling the silo, or move the shape",
               noverlap_all, shape, where[0], where[1]);
  }

  const bigint natoms_before = atom->natoms;
  const double mass = density * MY_PI * diameter * diameter * diameter / 6.0;
  const double *sublo = domain->sublo, *subhi = domain->subhi;
  for (size_t k = 0; k < gx.size(); k++) {
    double coord[3] = {gx[k], gy[k], 0.0};
    if (coord[0] < sublo[0] || coord[0] >= subhi[0] || coord[1] < sublo[1] ||
        coord[1] >= subhi[1] || coord[2] < sublo[2] || coord[2] >= subhi[2])
      continue;
    atom->avec->create_atom(type, coord);
    const int n = atom->nlocal - 1;
    atom->mask[n] |= fix->groupbit | frozenbit;
    atom->radius[n] = r;
    atom->rmass[n] = mass;
    modify->create_attribute(n); // per-atom fixes and variables defined earlier set theirs
  }

  bigint nblocal = atom->nlocal;
  MPI_Allreduce(&nblocal, &atom->natoms, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  grains.n = atom->natoms - natoms_before;
  if (grains.n != static_cast<bigint>(gx.size()))
    error->all(FLERR,
               "fix obstacle: placed {} of the {}'s {} grains; some centres fell outside every "
               "processor's subdomain",
               grains.n, shape, gx.size());
  if (atom->tag_enable) atom->tag_extend();
  atom->nghost = 0;
  if (atom->map_style != Atom::MAP_NONE) {
    atom->map_init();
    atom->map_set();
  }
  if (comm->me == 0)
    utils::logmesg(lmp,
                   "fix obstacle {}: built a {} of {} grains of type {}, x = [{:.6g}, {:.6g}], "
                   "y = [{:.6g}, {:.6g}]\n",
                   fix->id, shape, grains.n, type, exlo, exhi, eylo, eyhi);
}

/* ---------------------------------------------------------------------- */
// The group already has grains (after read_restart, or read from a data file): use them.

void ObstacleBuilder::adopt(ObstacleGrains &grains, int frozenbit) {
  // only grains of this fix's type, as many as its shape has: never a group of moving grains
  int nother = 0, nother_all = 0;
  for (int i = 0; i < atom->nlocal; i++)
    if ((atom->mask[i] & fix->groupbit) && atom->type[i] != type) nother++;
  MPI_Allreduce(&nother, &nother_all, 1, MPI_INT, MPI_SUM, world);
  grains.n = group->count(fix->igroup);
  if (nother_all > 0)
    error->all(
        FLERR,
        "fix obstacle {}: group {} holds {} atom(s) not of type {}; an obstacle is built into "
        "an empty group (group {} empty) or adopts the grains of its restart",
        fix->id, group->names[fix->igroup], nother_all, type, group->names[fix->igroup]);
  if (grains.n != static_cast<bigint>(grains.x.size()))
    error->all(
        FLERR,
        "fix obstacle {}: group {} holds {} atom(s) but this {} has {} grains; an obstacle is "
        "built into an empty group (group {} empty) or adopts the grains of its restart",
        fix->id, group->names[fix->igroup], grains.n, shape, grains.x.size(),
        group->names[fix->igroup]);
  for (int i = 0; i < atom->nlocal; i++)
    if (atom->mask[i] & fix->groupbit) atom->mask[i] |= frozenbit;
  if (comm->me == 0)
    utils::logmesg(lmp, "fix obstacle {}: group {} already holds {} grains; building none\n",
                   fix->id, group->names[fix->igroup], grains.n);
}

/* ---------------------------------------------------------------------- */
// Every rank keeps every grain of the structure (it never moves), for the contact count.

void ObstacleBuilder::gather(ObstacleGrains &grains) {
  std::vector<double> mine3;
  for (int i = 0; i < atom->nlocal; i++)
    if (atom->mask[i] & fix->groupbit) {
      mine3.push_back(atom->x[i][0]);
      mine3.push_back(atom->x[i][1]);
      mine3.push_back(atom->radius[i]);
    }
  int n = static_cast<int>(mine3.size());
  std::vector<int> counts(comm->nprocs), displs(comm->nprocs, 0);
  MPI_Allgather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, world);
  for (int p = 1; p < comm->nprocs; p++)
    displs[p] = displs[p - 1] + counts[p - 1];
  std::vector<double> all(displs.back() + counts.back());
  MPI_Allgatherv(mine3.data(), n, MPI_DOUBLE, all.data(), counts.data(), displs.data(), MPI_DOUBLE,
                 world);
  std::vector<double> &gx = grains.x, &gy = grains.y, &gr = grains.r;
  gx.clear(), gy.clear(), gr.clear();
  for (size_t k = 0; k + 2 < all.size(); k += 3) {
    gx.push_back(all[k]);
    gy.push_back(all[k + 1]);
    gr.push_back(all[k + 2]);
  }
  grains.xlo = grains.ylo = 1.0e300;
  grains.xhi = grains.yhi = -1.0e300;
  for (size_t k = 0; k < gx.size(); k++) {
    grains.xlo = std::min(grains.xlo, gx[k] - gr[k]),
    grains.xhi = std::max(grains.xhi, gx[k] + gr[k]);
    grains.ylo = std::min(grains.ylo, gy[k] - gr[k]),
    grains.yhi = std::max(grains.yhi, gy[k] + gr[k]);
  }
}

/* ---------------------------------------------------------------------- */
// The grains of fix's group.

ObstacleFreezer::ObstacleFreezer(LAMMPS *lmp, Fix *fix) : Pointers(lmp), fix(fix) {}

/* ---------------------------------------------------------------------- */
// Local atoms move between slots when LAMMPS reneighbours; so does the list of ours.

void ObstacleFreezer::refresh() {
  mine.clear();
  for (int i = 0; i < atom->nlocal; i++)
    if (atom->mask[i] & fix->groupbit) mine.push_back(i);
}

/* ---------------------------------------------------------------------- */
// Hold the owned grains still: no force, velocity, spin or torque.

void ObstacleFreezer::hold() {
  double **v = atom->v, **f = atom->f, **omega = atom->omega, **torque = atom->torque;
  for (int i : mine)
    for (int k = 0; k < 3; k++)
      f[i][k] = v[i][k] = omega[i][k] = torque[i][k] = 0.0;
}

/* ---------------------------------------------------------------------- */
// Refuse fixes that would move the grains; warn of earlier fixes adding forces to them.

void ObstacleFreezer::check_fixes() const {
  const int me_index = modify->find_fix(fix->id);
  for (int i = 0; i < modify->nfix; i++) {
    Fix *other = modify->fix[i];
    if (other == fix) continue;
    const bool integrates = other->time_integrate;
    const bool earlier_force = (i < me_index) && (modify->fmask[i] & POST_FORCE) &&
                               !utils::strmatch(other->style, "^obstacle");
    if (!integrates && !earlier_force) continue;
    int n = 0, nall = 0;
    for (int k : mine)
      if (atom->mask[k] & other->groupbit) n++;
    MPI_Allreduce(&n, &nall, 1, MPI_INT, MPI_SUM, world);
    if (nall == 0) continue;
    if (integrates)
      error->all(FLERR,
                 "fix obstacle: fix {} ({}) integrates {} grains of obstacle {}; apply it to the "
                 "moving grains only (e.g. a group that excludes group {})",
                 other->id, other->style, nall, fix->id, SiloFrozenGroup::GROUP);
    if (comm->me == 0)
      error->warning(FLERR,
                     "fix obstacle {}: fix {} ({}) adds forces to its grains before it reads "
                     "them, so they are part of the reported force; define it after the "
                     "obstacles or apply it to the moving grains only",
                     fix->id, other->id, other->style);
  }
}

/* ---------------------------------------------------------------------- */
// The structure's grains (every rank holds them all) and the local indices of those owned here.

ObstacleReporter::ObstacleReporter(LAMMPS *lmp, const ObstacleGrains &grains,
                                   const std::vector<int> &owned)
    : Pointers(lmp), grains(grains), mine(owned), reduced_flag(0), keep_forces(0) {
  std::fill(sums, sums + 4, 0.0);
  std::fill(sums_all, sums_all + 4, 0.0);
}

/* ---------------------------------------------------------------------- */
// Sum this step's force and torque (about xref, yref) on the owned grains, before they are
// cleared.

void ObstacleReporter::read(double xref, double yref) {
  double **x = atom->x, **f = atom->f, **torque = atom->torque;
  sums[0] = sums[1] = sums[2] = 0.0;
  reduced_flag = 0;
  if (keep_forces) fgrain.clear();
  for (int i : mine) {
    if (keep_forces) {
      fgrain.push_back(f[i][0]);
      fgrain.push_back(f[i][1]);
    }
    sums[0] += f[i][0];
    sums[1] += f[i][1];
    sums[2] += (x[i][0] - xref) * f[i][1] - (x[i][1] - yref) * f[i][0] + torque[i][2];
  }
}

/* ---------------------------------------------------------------------- */
// The structure's grain that a disc overlaps most deeply, or -1 if it touches none.

int ObstacleReporter::touching(double xi, double yi, double ri) const {
  if (xi < grains.xlo - ri || xi > grains.xhi + ri || yi < grains.ylo - ri || yi > grains.yhi + ri)
    return -1;
  const std::vector<double> &gx = grains.x, &gy = grains.y, &gr = grains.r;
  int best = -1;
  double deepest = 0.0;
  for (size_t k = 0; k < gx.size(); k++) {
    const double dx = xi - gx[k], dy = yi - gy[k], rsum = ri + gr[k], d2 = dx * dx + dy * dy;
    if (d2 >= rsum * rsum) continue;
    const double depth = rsum - sqrt(d2);
    if (best < 0 || depth > deepest) best = static_cast<int>(k), deepest = depth;
  }
  return best;
}

/* ---------------------------------------------------------------------- */
// Count the owned moving grains in contact and reduce them with the force and torque: one
// MPI_Allreduce per step, at the first output that asks.

void ObstacleReporter::reduce() {
  const int frozenbit = group->bitmask[group->find(SiloFrozenGroup::GROUP)];
  int n = 0;
  for (int i = 0; i < atom->nlocal; i++)
    if (!(atom->mask[i] & frozenbit) &&
        touching(atom->x[i][0], atom->x[i][1], atom->radius[i]) >= 0)
      n++;
  sums[3] = n;
  MPI_Allreduce(sums, sums_all, 4, MPI_DOUBLE, MPI_SUM, world);
  reduced_flag = 1;
}

/* ---------------------------------------------------------------------- */
// [0] Fx, [1] Fy, [2] torque z, [3] moving grains in contact, over all ranks.

double ObstacleReporter::value(int n) {
  if (!reduced_flag) reduce();
  return sums_all[n];
}
