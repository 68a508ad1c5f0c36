/* ----------------------------------------------------------------------
   SiloCSD: fix obstacle

   Builds an obstacle (or the silo floor) out of grains when defined, keeps
   them frozen and reports the force and torque the moving grains exert on
   them. Frozen grains of every obstacle form one group (silo_frozen), which
   is excluded from its own neighbour list and marked for the granular pair
   styles by a fix freeze/silo, so contacts use the moving grain's mass as
   the effective mass.
------------------------------------------------------------------------- */

#include "fix_obstacle.h"

#include "atom.h"
#include "atom_vec.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "group.h"
#include "math_const.h"
#include "modify.h"
#include "neighbor.h"
#include "update.h"

#include "shapes.h"
#include "silo_compat.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>

using namespace LAMMPS_NS;
using namespace FixConst;
using MathConst::MY_PI;

namespace {
// Two grains closer than (sum of radii) * (1 - OVERLAP_TOL) overlap; touching is allowed.
constexpr double OVERLAP_TOL = 1.0e-9;
} // namespace

/* ---------------------------------------------------------------------- */
// Parse the shape and keywords and compute the grain centres.

FixObstacle::FixObstacle(LAMMPS *lmp, int narg, char **arg)
    : Fix(lmp, narg, arg), type(0), diameter(1.0), density(1.0), xref(0.0), yref(0.0),
      torque_given(0), bxlo(0.0), bxhi(0.0), bylo(0.0), byhi(0.0), ngrains(0), force_flag(0),
      contact_step(-1), ncontact(0.0), keep_grain_forces(0) {
  if (narg < 4)
    error->all(FLERR, "fix obstacle: missing shape (use circle, ellipse, triangle, "
                      "itriangle, bar, polygon or floor)");
  if (domain->dimension != 2) error->all(FLERR, "fix obstacle: requires dimension 2");
  if (!SiloCompat::sphere_atoms(atom))
    error->all(FLERR, "fix obstacle: requires atom_style sphere (radius, rmass, omega, torque)");

  vector_flag = 1;
  size_vector = 5;
  global_freq = 1;
  extvector = 0; // a total force and torque: never normalised by the atom count
  restart_global = 1;
  fsum[0] = fsum[1] = fsum[2] = 0.0;
  fsum_all[0] = fsum_all[1] = fsum_all[2] = 0.0;

  shape = arg[3];
  int nshape = 0; // number of positional shape arguments after the shape name
  if (shape == "circle" || shape == "triangle" || shape == "itriangle" || shape == "bar")
    nshape = 3;
  else if (shape == "ellipse")
    nshape = 4;
  else if (shape == "floor")
    nshape = 2;
  else if (shape == "polygon") {
    if (narg < 5) error->all(FLERR, "fix obstacle: polygon needs the vertex count N");
    const int nv = utils::inumeric(FLERR, arg[4], false, lmp);
    if (nv < 3) error->all(FLERR, "fix obstacle: polygon needs N >= 3 vertices, got {}", nv);
    // compared with the arguments given before 1 + 2 N is formed, which could overflow
    if (nv > (narg - 5) / 2)
      error->all(FLERR, "fix obstacle: polygon {} needs 2 N = {} vertex coordinates, got {}", nv,
                 2.0 * nv, narg - 5);
    nshape = 1 + 2 * nv;
  } else
    error->all(FLERR,
               "fix obstacle: unknown shape '{}' (use circle, ellipse, triangle, itriangle, bar, "
               "polygon or floor)",
               shape);
  if (narg < 4 + nshape)
    error->all(FLERR, "fix obstacle: shape {} needs {} arguments, got {}", shape, nshape, narg - 4);

  static const std::map<std::string, const char *> usage = {
      {"circle", "xc ylow width"},   {"ellipse", "xc ylow width height"},
      {"triangle", "xc ylow width"}, {"itriangle", "xc ylow width"},
      {"bar", "xc ylow width"},      {"polygon", "N x1 y1 ... xN yN"},
      {"floor", "ycentre W"}};
  std::vector<double> p;
  for (int i = 0; i < nshape; i++) {
    if (!utils::is_double(arg[4 + i]))
      error->all(FLERR, "fix obstacle: shape {} needs {} numbers ({}); argument {} is '{}'", shape,
                 nshape, usage.at(shape), i + 1, arg[4 + i]);
    p.push_back(utils::numeric(FLERR, arg[4 + i], false, lmp));
  }

  SiloShapes::Options opt;
  double thickness = -1.0, xexit = 0.5 * (domain->boxlo[0] + domain->boxhi[0]);
  int iarg = 4 + nshape;
  while (iarg < narg) {
    const std::string kw = arg[iarg];
    const int nval = (kw == "torque") ? 2 : 1;
    if (iarg + nval >= narg)
      error->all(FLERR, "fix obstacle: keyword {} needs {} value(s)", kw, nval);
    if (kw == "type") {
      type = utils::inumeric(FLERR, arg[iarg + 1], false, lmp);
      if (type < 1 || type > atom->ntypes)
        error->all(FLERR, "fix obstacle: type {} is not between 1 and {}", type, atom->ntypes);
    } else if (kw == "diameter") {
      opt.diameter = diameter = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
    } else if (kw == "density") {
      density = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(density > 0.0)) error->all(FLERR, "fix obstacle: density must be positive");
    } else if (kw == "spacing") {
      opt.spacing = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
    } else if (kw == "fill") {
      const std::string v = arg[iarg + 1];
      if (v != "yes" && v != "no") error->all(FLERR, "fix obstacle: fill must be yes or no");
      opt.fill = (v == "yes");
    } else if (kw == "thickness") {
      if (shape != "bar") error->all(FLERR, "fix obstacle: keyword thickness is for shape bar");
      thickness = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(thickness > 0.0))
        error->all(FLERR,
                   "fix obstacle: thickness must be positive (at least one diameter), got {}",
                   arg[iarg + 1]);
    } else if (kw == "xexit") {
      if (shape != "floor") error->all(FLERR, "fix obstacle: keyword xexit is for shape floor");
      xexit = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
    } else if (kw == "torque") {
      xref = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      yref = utils::numeric(FLERR, arg[iarg + 2], false, lmp);
      torque_given = 1;
    } else
      error->all(FLERR, "fix obstacle: unknown keyword '{}'", kw);
    iarg += 1 + nval;
  }
  if (type == 0) error->all(FLERR, "fix obstacle: missing required keyword 'type'");
  if (thickness < 0.0) thickness = opt.diameter;

  SiloShapes::Grains g;
  try {
    if (shape == "circle")
      g = SiloShapes::ellipse(p[0], p[1], p[2], p[2], opt);
    else if (shape == "ellipse")
      g = SiloShapes::ellipse(p[0], p[1], p[2], p[3], opt);
    else if (shape == "triangle" || shape == "itriangle")
      g = SiloShapes::triangle(p[0], p[1], p[2], shape == "itriangle", opt);
    else if (shape == "bar")
      g = SiloShapes::bar(p[0], p[1], p[2], thickness, opt);
    else if (shape == "polygon") {
      std::vector<SiloShapes::Point> v;
      for (int i = 1; i + 1 < nshape; i += 2)
        v.push_back({p[i], p[i + 1]});
      g = SiloShapes::polygon(v, opt);
    } else
      g = SiloShapes::floor(domain->boxlo[0], domain->boxhi[0], p[0], p[1], xexit, opt.diameter);
  } catch (SiloShapes::GeometryError &e) {
    error->all(FLERR, "fix obstacle: {}: {}", shape, e.what());
  }
  if (!torque_given) xref = g.centre.x, yref = g.centre.y;
  outline = g.outline;
  for (const auto &c : g.centres) {
    gx.push_back(c.x);
    gy.push_back(c.y);
    gr.push_back(0.5 * opt.diameter);
  }
}

/* ---------------------------------------------------------------------- */
// Create the frozen group and its marker, then build the grains or adopt a restart's.

void FixObstacle::post_constructor() {
  for (int i = 0; i < modify->nfix; i++) {
    const Fix *other = modify->fix[i];
    if (other != this && other->igroup == igroup && utils::strmatch(other->style, "^obstacle$"))
      error->all(FLERR,
                 "fix obstacle {}: group {} already holds the grains of fix obstacle {}; give "
                 "each obstacle a group of its own (group NAME empty)",
                 id, group->names[igroup], other->id);
  }
  ensure_frozen_group();
  if (group->count(igroup) > 0)
    adopt();
  else
    build();
  gather();
}

/* ---------------------------------------------------------------------- */

int FixObstacle::setmask() {
  int mask = 0;
  mask |= PRE_NEIGHBOR;
  mask |= POST_FORCE;
  return mask;
}

/* ---------------------------------------------------------------------- */
// One group, one marker fix and one neighbour exclusion serve every obstacle of the run.

void FixObstacle::ensure_frozen_group() {
  if (group->find(FROZEN_GROUP) < 0) group->assign(std::string(FROZEN_GROUP) + " empty");
  if (modify->find_fix(FREEZE_FIX) < 0) {
    modify->add_fix(fmt::format("{} {} freeze/silo", FREEZE_FIX, FROZEN_GROUP));
    neighbor->modify_params(fmt::format("exclude group {} {}", FROZEN_GROUP, FROZEN_GROUP));
  }
}

/* ---------------------------------------------------------------------- */
// Insert the grains, refusing shapes that leave the box or overlap existing atoms.

void FixObstacle::build() {
  if (gx.empty()) {
    if (comm->me == 0)
      error->warning(FLERR, "fix obstacle {}: the {} has no grains (exit as wide as the box)", id,
                     shape);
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
  const int frozenbit = group->bitmask[group->find(FROZEN_GROUP)];
  const double mass = density * MY_PI * diameter * diameter * diameter / 6.0;
  const double *sublo = domain->sublo, *subhi = domain->subhi;
  for (size_t k = 0; k < gx.size(); k++) {
    double coord[3] = {gx[k], gy[k], 0.0};
    if (coord[0] < sublo[0] || coord[0] >= subhi[0] || coord[1] < sublo[1] ||
        coord[1] >= subhi[1] || coord[2] < sublo[2] || coord[2] >= subhi[2])
      continue;
    atom->avec->create_atom(type, coord);
    const int n = atom->nlocal - 1;
    atom->mask[n] |= groupbit | frozenbit;
    atom->radius[n] = r;
    atom->rmass[n] = mass;
    modify->create_attribute(n); // per-atom fixes and variables defined earlier set theirs
  }

  bigint nblocal = atom->nlocal;
  MPI_Allreduce(&nblocal, &atom->natoms, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  ngrains = atom->natoms - natoms_before;
  if (ngrains != static_cast<bigint>(gx.size()))
    error->all(FLERR,
               "fix obstacle: placed {} of the {}'s {} grains; some centres fell outside every "
               "processor's subdomain",
               ngrains, shape, gx.size());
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
                   id, shape, ngrains, type, exlo, exhi, eylo, eyhi);
}

/* ---------------------------------------------------------------------- */
// The group already has grains (after read_restart, or read from a data file): use them.

void FixObstacle::adopt() {
  // only grains of this fix's type, as many as its shape has: never a group of moving grains
  int nother = 0, nother_all = 0;
  for (int i = 0; i < atom->nlocal; i++)
    if ((atom->mask[i] & groupbit) && atom->type[i] != type) nother++;
  MPI_Allreduce(&nother, &nother_all, 1, MPI_INT, MPI_SUM, world);
  ngrains = group->count(igroup);
  if (nother_all > 0)
    error->all(
        FLERR,
        "fix obstacle {}: group {} holds {} atom(s) not of type {}; an obstacle is built into "
        "an empty group (group {} empty) or adopts the grains of its restart",
        id, group->names[igroup], nother_all, type, group->names[igroup]);
  if (ngrains != static_cast<bigint>(gx.size()))
    error->all(
        FLERR,
        "fix obstacle {}: group {} holds {} atom(s) but this {} has {} grains; an obstacle is "
        "built into an empty group (group {} empty) or adopts the grains of its restart",
        id, group->names[igroup], ngrains, shape, gx.size(), group->names[igroup]);
  const int frozenbit = group->bitmask[group->find(FROZEN_GROUP)];
  for (int i = 0; i < atom->nlocal; i++)
    if (atom->mask[i] & groupbit) atom->mask[i] |= frozenbit;
  if (comm->me == 0)
    utils::logmesg(lmp, "fix obstacle {}: group {} already holds {} grains; building none\n", id,
                   group->names[igroup], ngrains);
}

/* ---------------------------------------------------------------------- */
// Every rank keeps every grain of the structure (it never moves), for the contact count.

void FixObstacle::gather() {
  std::vector<double> mine3;
  for (int i = 0; i < atom->nlocal; i++)
    if (atom->mask[i] & groupbit) {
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
  gx.clear(), gy.clear(), gr.clear();
  for (size_t k = 0; k + 2 < all.size(); k += 3) {
    gx.push_back(all[k]);
    gy.push_back(all[k + 1]);
    gr.push_back(all[k + 2]);
  }
  bxlo = bylo = 1.0e300;
  bxhi = byhi = -1.0e300;
  for (size_t k = 0; k < gx.size(); k++) {
    bxlo = std::min(bxlo, gx[k] - gr[k]), bxhi = std::max(bxhi, gx[k] + gr[k]);
    bylo = std::min(bylo, gy[k] - gr[k]), byhi = std::max(byhi, gy[k] + gr[k]);
  }
}

/* ---------------------------------------------------------------------- */
// Refuse set-ups that would move the grains or give them the wrong effective mass.

void FixObstacle::init() {
  const int ifreeze = SiloCompat::find_fix_by_style(modify, "^freeze");
  if (ifreeze < 0 || strcmp(modify->fix[ifreeze]->id, FREEZE_FIX) != 0)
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

  refresh_local();
  int me_index = modify->find_fix(id);
  for (int i = 0; i < modify->nfix; i++) {
    Fix *other = modify->fix[i];
    if (other == this) continue;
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
                 other->id, other->style, nall, id, FROZEN_GROUP);
    if (comm->me == 0)
      error->warning(FLERR,
                     "fix obstacle {}: fix {} ({}) adds forces to its grains before it reads "
                     "them, so they are part of the reported force; define it after the "
                     "obstacles or apply it to the moving grains only",
                     id, other->id, other->style);
  }
}

/* ---------------------------------------------------------------------- */
// Local atoms move between slots when LAMMPS reneighbours; so does the list of ours.

void FixObstacle::refresh_local() {
  mine.clear();
  for (int i = 0; i < atom->nlocal; i++)
    if (atom->mask[i] & groupbit) mine.push_back(i);
}

/* ---------------------------------------------------------------------- */

void FixObstacle::pre_neighbor() {
  refresh_local();
}

/* ---------------------------------------------------------------------- */
// Clear the forces of the setup step, as every step.

void FixObstacle::setup(int vflag) {
  refresh_local();
  post_force(vflag);
}

/* ---------------------------------------------------------------------- */
// Record the force and torque on the grains, then hold them still.

void FixObstacle::post_force(int /*vflag*/) {
  double **x = atom->x, **v = atom->v, **f = atom->f;
  double **omega = atom->omega, **torque = atom->torque;
  fsum[0] = fsum[1] = fsum[2] = 0.0;
  force_flag = 0;
  if (keep_grain_forces) fgrain.clear();
  for (int i : mine) {
    if (keep_grain_forces) {
      fgrain.push_back(f[i][0]);
      fgrain.push_back(f[i][1]);
    }
    fsum[0] += f[i][0];
    fsum[1] += f[i][1];
    fsum[2] += (x[i][0] - xref) * f[i][1] - (x[i][1] - yref) * f[i][0] + torque[i][2];
    for (int k = 0; k < 3; k++)
      f[i][k] = v[i][k] = omega[i][k] = torque[i][k] = 0.0;
  }
}

/* ---------------------------------------------------------------------- */
// The structure's grain that a disc overlaps most deeply, or -1 if it touches none.

int FixObstacle::touching(double xi, double yi, double ri) const {
  if (xi < bxlo - ri || xi > bxhi + ri || yi < bylo - ri || yi > byhi + ri) return -1;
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
// Count, once per step and only when asked, the moving grains in contact.

void FixObstacle::count_contacts() {
  const int frozenbit = group->bitmask[group->find(FROZEN_GROUP)];
  int n = 0;
  for (int i = 0; i < atom->nlocal; i++)
    if (!(atom->mask[i] & frozenbit) &&
        touching(atom->x[i][0], atom->x[i][1], atom->radius[i]) >= 0)
      n++;
  double nd = n;
  MPI_Allreduce(&nd, &ncontact, 1, MPI_DOUBLE, MPI_SUM, world);
  contact_step = update->ntimestep;
}

/* ----------------------------------------------------------------------
   [0] Fx, [1] Fy, [2] torque z about (xref, yref), [3] moving grains in
   contact, [4] grains of the structure
------------------------------------------------------------------------- */

double FixObstacle::compute_vector(int n) {
  if (n <= 2) {
    if (force_flag == 0) {
      MPI_Allreduce(fsum, fsum_all, 3, MPI_DOUBLE, MPI_SUM, world);
      force_flag = 1;
    }
    return fsum_all[n];
  }
  if (n == 3) {
    if (contact_step != update->ntimestep) count_contacts();
    return ncontact;
  }
  return static_cast<double>(ngrains);
}

/* ---------------------------------------------------------------------- */
// Global state: how many grains the structure has, so a restart can check its group.

void FixObstacle::write_restart(FILE *fp) {
  if (comm->me == 0) {
    double list[3] = {static_cast<double>(ngrains), xref, yref};
    int size = sizeof(list);
    fwrite(&size, sizeof(int), 1, fp);
    fwrite(list, sizeof(double), 3, fp);
  }
}

/* ---------------------------------------------------------------------- */
// After read_restart: the grains came back with the atoms; check they are all there.

void FixObstacle::restart(char *buf) {
  auto list = reinterpret_cast<double *>(buf);
  const auto nstored = static_cast<bigint>(list[0]);
  if (nstored != ngrains)
    error->all(FLERR,
               "fix obstacle {}: the restart file's obstacle has {} grains but group {} holds {}",
               id, nstored, group->names[igroup], ngrains);
  if (!torque_given) xref = list[1], yref = list[2];
}
