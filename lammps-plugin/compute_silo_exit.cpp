/* ----------------------------------------------------------------------
   SiloCSD: compute silo/exit

   Measures, on the moving grains of the group, the packing fraction
   (exact area of each disc inside each cell) and the area-weighted mean
   vertical velocity in nbins cells across the exit in a band above the
   exit plane, the packing fraction in a box around the exit, the height
   of the free surface on the exit's centre line and the number of grains
   above an obstacle's top inside a column.
------------------------------------------------------------------------- */

#include "compute_silo_exit.h"

#include "atom.h"
#include "domain.h"
#include "error.h"
#include "fix_obstacle.h"
#include "group.h"
#include "memory.h"
#include "modify.h"
#include "update.h"

#include "silo/shapes.h"

#include <algorithm>
#include <cmath>

using namespace LAMMPS_NS;

namespace {
// columns of the array
enum { X, PHI, VY, NGRAINS, NCOLS };
// per-cell sums (area, area * vy, grains), then the box area and the loading-band count
enum { CELL_AREA, CELL_AVY, CELL_N, NCELL };
} // namespace

/* ---------------------------------------------------------------------- */
// Parse the exit and the keywords.

ComputeSiloExit::ComputeSiloExit(LAMMPS *lmp, int narg, char **arg)
    : Compute(lmp, narg, arg), nbins(10), band(1.0), boxw(-1.0), boxh(-1.0), colw(-1.0),
      colxlo(0.0), colxhi(0.0), coly(0.0), frozenbit(0), tally_step(-1) {
  if (narg < 6)
    error->all(FLERR, "compute silo/exit: expected 'compute ID group-ID silo/exit xexit yexit W "
                      "keyword value ...'");
  if (domain->dimension != 2)
    error->all(FLERR, "compute silo/exit: requires dimension 2 (the exit is a line in the plane)");
  xexit = utils::numeric(FLERR, arg[3], false, lmp);
  yexit = utils::numeric(FLERR, arg[4], false, lmp);
  wexit = utils::numeric(FLERR, arg[5], false, lmp);
  if (!(wexit > 0.0)) error->all(FLERR, "compute silo/exit: exit width W must be positive");

  int iarg = 6;
  while (iarg < narg) {
    const std::string kw = arg[iarg];
    const int nval = (kw == "box" || kw == "loading") ? 2 : 1;
    if (iarg + nval >= narg)
      error->all(FLERR, "compute silo/exit: keyword {} needs {} value(s)", kw, nval);
    if (kw == "bins") {
      nbins = utils::inumeric(FLERR, arg[iarg + 1], false, lmp);
      if (nbins < 1) error->all(FLERR, "compute silo/exit: bins must be >= 1, got {}", nbins);
    } else if (kw == "band") {
      band = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(band > 0.0)) error->all(FLERR, "compute silo/exit: band height must be positive");
    } else if (kw == "box") {
      boxw = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      boxh = utils::numeric(FLERR, arg[iarg + 2], false, lmp);
      if (!(boxw > 0.0) || !(boxh > 0.0))
        error->all(FLERR, "compute silo/exit: box width and height must be positive");
    } else if (kw == "loading") {
      obsid = arg[iarg + 1];
      colw = utils::numeric(FLERR, arg[iarg + 2], false, lmp);
      if (!(colw > 0.0) && colw != -1.0)
        error->all(FLERR, "compute silo/exit: loading column width must be positive (or -1: the "
                          "obstacle's width)");
    } else
      error->all(FLERR, "compute silo/exit: unknown keyword '{}'", kw);
    iarg += 1 + nval;
  }
  if (boxw < 0.0) boxw = wexit, boxh = wexit;

  vector_flag = 1;
  size_vector = 3;
  array_flag = 1;
  size_array_rows = nbins;
  size_array_cols = NCOLS;
  extvector = extarray = 0; // fractions, a height and a count: never normalised by atom count
  memory->create(vector, size_vector, "silo/exit:vector");
  memory->create(array, nbins, NCOLS, "silo/exit:array");
  sums.resize(static_cast<size_t>(nbins) * NCELL + 2);
  sums_all.resize(sums.size());
  for (int b = 0; b < nbins; b++)
    array[b][X] = xexit + wexit * ((b + 0.5) / nbins - 0.5);
}

/* ---------------------------------------------------------------------- */

ComputeSiloExit::~ComputeSiloExit() {
  memory->destroy(vector);
  memory->destroy(array);
}

/* ---------------------------------------------------------------------- */
// Frozen grains are never counted; the loading column sits over the obstacle's envelope.

void ComputeSiloExit::init() {
  const int ifrozen = group->find(SiloFrozenGroup::GROUP);
  frozenbit = ifrozen >= 0 ? group->bitmask[ifrozen] : 0;
  if (obsid.empty()) return;
  const int ifix = modify->find_fix(obsid);
  if (ifix < 0) error->all(FLERR, "compute silo/exit: loading: no fix with ID '{}'", obsid);
  auto obs = dynamic_cast<FixObstacle *>(modify->fix[ifix]);
  if (!obs)
    error->all(FLERR, "compute silo/exit: loading: fix {} is a fix {}, not a fix obstacle", obsid,
               modify->fix[ifix]->style);
  const FixObstacle::Bounds box = obs->bounds();
  const double xc = 0.5 * (box.xlo + box.xhi);
  const double w = colw > 0.0 ? colw : box.xhi - box.xlo;
  colxlo = xc - 0.5 * w, colxhi = xc + 0.5 * w, coly = box.yhi;
}

/* ---------------------------------------------------------------------- */
// Everything at once, once per step: one sum and one maximum over ranks.

void ComputeSiloExit::tally() {
  if (tally_step == update->ntimestep) return;
  tally_step = update->ntimestep;
  std::fill(sums.begin(), sums.end(), 0.0);
  double *box_area = &sums[static_cast<size_t>(nbins) * NCELL], *nloading = box_area + 1;
  double surface = yexit; // top of the pile on the centre line (the exit plane if none there)

  double **x = atom->x, **v = atom->v;
  double *radius = atom->radius;
  const double cw = wexit / nbins, xlo = xexit - 0.5 * wexit, ytop = yexit + band;
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(atom->mask[i] & groupbit) || (atom->mask[i] & frozenbit)) continue;
    const SiloShapes::Point p{x[i][0], x[i][1]};
    const double r = radius[i];
    if (p.y + r > yexit && p.y - r < ytop && p.x + r > xlo && p.x - r < xlo + wexit) {
      const int blo = std::max(0, static_cast<int>(std::floor((p.x - r - xlo) / cw)));
      const int bhi = std::min(nbins - 1, static_cast<int>(std::floor((p.x + r - xlo) / cw)));
      for (int b = blo; b <= bhi; b++) {
        const double a =
            SiloShapes::disc_rectangle_area(p, r, xlo + b * cw, xlo + (b + 1) * cw, yexit, ytop);
        if (a <= 0.0) continue;
        double *cell = &sums[static_cast<size_t>(b) * NCELL];
        cell[CELL_AREA] += a;
        cell[CELL_AVY] += a * v[i][1];
        cell[CELL_N] += 1.0;
      }
    }
    *box_area += SiloShapes::disc_rectangle_area(p, r, xexit - 0.5 * boxw, xexit + 0.5 * boxw,
                                                 yexit, yexit + boxh);
    const double dx = p.x - xexit;
    if (std::fabs(dx) < r) surface = std::max(surface, p.y + std::sqrt(r * r - dx * dx));
    if (!obsid.empty() && p.y > coly && p.x > colxlo && p.x < colxhi) *nloading += 1.0;
  }

  MPI_Allreduce(sums.data(), sums_all.data(), static_cast<int>(sums.size()), MPI_DOUBLE, MPI_SUM,
                world);
  MPI_Allreduce(&surface, &vector[1], 1, MPI_DOUBLE, MPI_MAX, world);
  const double cell_area = cw * band;
  for (int b = 0; b < nbins; b++) {
    const double *cell = &sums_all[static_cast<size_t>(b) * NCELL];
    array[b][PHI] = cell[CELL_AREA] / cell_area;
    array[b][VY] = cell[CELL_AREA] > 0.0 ? cell[CELL_AVY] / cell[CELL_AREA] : 0.0;
    array[b][NGRAINS] = cell[CELL_N];
  }
  vector[0] = sums_all[static_cast<size_t>(nbins) * NCELL] / (boxw * boxh);
  vector[2] = sums_all[static_cast<size_t>(nbins) * NCELL + 1];
}

/* ----------------------------------------------------------------------
   [0] packing fraction in the box, [1] free-surface height on the centre
   line, [2] grains above the obstacle's top inside the column
------------------------------------------------------------------------- */

void ComputeSiloExit::compute_vector() {
  invoked_vector = update->ntimestep;
  tally();
}

/* ----------------------------------------------------------------------
   one row per cell across the exit: centre x, packing fraction,
   area-weighted mean vy, grains overlapping the cell
------------------------------------------------------------------------- */

void ComputeSiloExit::compute_array() {
  invoked_array = update->ntimestep;
  tally();
}
