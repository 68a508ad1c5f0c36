/* ----------------------------------------------------------------------
   SiloCSD: fix obstacle

   Parses the command and hands each job to its own class
   (obstacle_parts.h): the grains are built when the fix is defined
   (ObstacleBuilder), kept frozen (ObstacleFreezer), and the force and
   torque the moving grains exert on them reported (ObstacleReporter).
   Frozen grains of every obstacle form one group (silo_frozen), which is
   excluded from its own neighbour list and marked for the granular pair
   styles by a fix freeze/silo (SiloFrozenGroup, which says so in the log),
   so contacts use the moving grain's mass as the effective mass.
------------------------------------------------------------------------- */

#include "fix_obstacle.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "group.h"
#include "modify.h"

#include "silo/shapes.h"
#include "silo_compat.h"

#include <map>

using namespace LAMMPS_NS;
using namespace FixConst;

/* ---------------------------------------------------------------------- */
// Parse the shape and keywords and compute the grain centres.

FixObstacle::FixObstacle(LAMMPS *lmp, int narg, char **arg)
    : Fix(lmp, narg, arg), type(0), diameter(1.0), density(1.0), xref(0.0), yref(0.0),
      torque_given(0), frozen(lmp), freezer(lmp, this), reporter(lmp, grains, freezer.owned()) {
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
    grains.x.push_back(c.x);
    grains.y.push_back(c.y);
    grains.r.push_back(0.5 * opt.diameter);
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
  frozen.ensure(id);
  ObstacleBuilder(lmp, this, shape, type, diameter, density).make(grains, frozen.bitmask());
}

/* ---------------------------------------------------------------------- */

int FixObstacle::setmask() {
  int mask = 0;
  mask |= PRE_NEIGHBOR;
  mask |= POST_FORCE;
  return mask;
}

/* ---------------------------------------------------------------------- */
// Refuse set-ups that would move the grains or give them the wrong effective mass.

void FixObstacle::init() {
  frozen.check_marker_first();
  freezer.refresh();
  freezer.check_fixes();
}

/* ---------------------------------------------------------------------- */

void FixObstacle::pre_neighbor() {
  freezer.refresh();
}

/* ---------------------------------------------------------------------- */
// Clear the forces of the setup step, as every step.

void FixObstacle::setup(int vflag) {
  freezer.refresh();
  post_force(vflag);
}

/* ---------------------------------------------------------------------- */
// Record the force and torque on the grains, then hold them still.

void FixObstacle::post_force(int /*vflag*/) {
  reporter.read(xref, yref);
  freezer.hold();
}

/* ----------------------------------------------------------------------
   [0] Fx, [1] Fy, [2] torque z about (xref, yref), [3] moving grains in
   contact, [4] grains of the structure
------------------------------------------------------------------------- */

double FixObstacle::compute_vector(int n) {
  if (n == 4) return static_cast<double>(grains.n);
  return reporter.value(n);
}

/* ---------------------------------------------------------------------- */
// Global state: how many grains the structure has, so a restart can check its group.

void FixObstacle::write_restart(FILE *fp) {
  if (comm->me == 0) {
    double list[3] = {static_cast<double>(grains.n), xref, yref};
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
  if (nstored != grains.n)
    error->all(FLERR,
               "fix obstacle {}: the restart file's obstacle has {} grains but group {} holds {}",
               id, nstored, group->names[igroup], grains.n);
  if (!torque_given) xref = list[1], yref = list[2];
}
