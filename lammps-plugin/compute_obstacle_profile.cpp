/* ----------------------------------------------------------------------
   SiloCSD: compute obstacle/profile

   Bins the force on each grain of a fix obstacle structure (as that fix
   read it before clearing it) by the grain's arc length along the
   structure's outline, split into its components along the outward
   normal and the tangent at the grain, and counts the moving grains
   touching each bin.
------------------------------------------------------------------------- */

#include "compute_obstacle_profile.h"

#include "atom.h"
#include "error.h"
#include "fix_obstacle.h"
#include "group.h"
#include "memory.h"
#include "modify.h"
#include "update.h"

#include <algorithm>
#include <cmath>

using namespace LAMMPS_NS;

namespace {
// columns of the array
enum { S, X, Y, FN, FT, FX, FY, NCONTACT, NGRAINS, NCOLS };
// per-bin sums reduced over ranks, in this order
enum { SUM_FN, SUM_FT, SUM_FX, SUM_FY, SUM_NCONTACT, NSUMS };
// A grain within this fraction of a bin width of a bin edge lies on it (the 44 grains of an 8 d
// circle in 11 bins: every fourth one, up to round-off) and goes to the bin above the edge
// (growing s), so round-off never decides the bin.
constexpr double EDGE_TOL = 1.0e-6;
} // namespace

/* ---------------------------------------------------------------------- */
// Parse the obstacle fix's ID and the bin count.

ComputeObstacleProfile::ComputeObstacleProfile(LAMMPS *lmp, int narg, char **arg)
    : Compute(lmp, narg, arg), fix(nullptr), nbins(0), width(0.0) {
  if (narg != 5)
    error->all(FLERR,
               "compute obstacle/profile: expected 'compute ID group-ID obstacle/profile "
               "OBSTACLE-FIX-ID nbins', got {} arguments after the style",
               narg - 3);
  fixid = arg[3];
  nbins = utils::inumeric(FLERR, arg[4], false, lmp);
  if (nbins < 1) error->all(FLERR, "compute obstacle/profile: nbins must be >= 1, got {}", nbins);
  // more bins than grains would leave bins without a grain (and 1e8 bins would exhaust memory)
  const int ifix = modify->find_fix(fixid);
  if (ifix < 0)
    error->all(FLERR, "compute obstacle/profile: no fix with ID '{}' (define the obstacle first)",
               fixid);
  auto *obstacle = dynamic_cast<FixObstacle *>(modify->fix[ifix]);
  if (!obstacle)
    error->all(FLERR, "compute obstacle/profile: fix {} is a fix {}, not a fix obstacle", fixid,
               modify->fix[ifix]->style);
  const double nstructure = obstacle->compute_vector(4); // its grain count
  if (nbins > nstructure)
    error->all(FLERR,
               "compute obstacle/profile: nbins {} is more than the {} grains of fix {}; use at "
               "most one bin per grain",
               nbins, nstructure, fixid);

  array_flag = 1;
  size_array_rows = nbins;
  size_array_cols = NCOLS;
  extarray = 0; // sums over one structure: never normalised by the atom count
  memory->create(array, nbins, NCOLS, "obstacle/profile:array");
  tally.resize(static_cast<size_t>(nbins) * NSUMS);
  tally_all.resize(tally.size());
}

/* ---------------------------------------------------------------------- */

ComputeObstacleProfile::~ComputeObstacleProfile() {
  memory->destroy(array);
}

/* ---------------------------------------------------------------------- */
// Find the fix, ask it to keep each grain's force, and place the bins and grains on the outline.

void ComputeObstacleProfile::init() {
  const int ifix = modify->find_fix(fixid);
  if (ifix < 0) error->all(FLERR, "compute obstacle/profile: no fix with ID '{}'", fixid);
  fix = dynamic_cast<FixObstacle *>(modify->fix[ifix]);
  if (!fix)
    error->all(FLERR, "compute obstacle/profile: fix {} is a fix {}, not a fix obstacle", fixid,
               modify->fix[ifix]->style);
  const SiloShapes::Outline &outline = fix->centre_line();
  if (!(outline.length() > 0.0))
    error->all(FLERR, "compute obstacle/profile: the outline of fix {} ({}) has zero length", fixid,
               fix->shape_name());
  fix->keep_grain_forces();

  width = outline.length() / nbins;
  for (int b = 0; b < nbins; b++) {
    // closed outlines: bin 0 is centred on the start point; open ones start at it
    const double s = outline.closed() ? b * width : (b + 0.5) * width;
    const SiloShapes::Point p = outline.at(s);
    array[b][S] = s, array[b][X] = p.x, array[b][Y] = p.y;
  }
  // every rank holds the whole structure's grain list: the per-bin counts need no reduction
  grain_bin.clear();
  for (int b = 0; b < nbins; b++)
    array[b][NGRAINS] = 0.0;
  for (size_t k = 0; k < fix->grain_x().size(); k++) {
    grain_bin.push_back(bin(outline.locate({fix->grain_x()[k], fix->grain_y()[k]}).s));
    array[grain_bin.back()][NGRAINS] += 1.0;
  }
}

/* ---------------------------------------------------------------------- */
// The bin of arc length s.

int ComputeObstacleProfile::bin(double s) const {
  if (fix->centre_line().closed())
    return static_cast<int>(std::floor(s / width + 0.5 + EDGE_TOL)) % nbins;
  const int b = static_cast<int>(std::floor(s / width + EDGE_TOL));
  return b < 0 ? 0 : (b >= nbins ? nbins - 1 : b);
}

/* ---------------------------------------------------------------------- */
// Sum this step's force on the owned grains and the contacts of the owned moving grains per
// bin, then reduce once over ranks.

void ComputeObstacleProfile::compute_array() {
  invoked_array = update->ntimestep;
  const std::vector<int> &mine = fix->owned();
  const std::vector<double> &fgrain = fix->owned_forces();
  if (fgrain.size() != 2 * mine.size())
    error->all(FLERR,
               "compute obstacle/profile: fix {} has not read its grains' forces this run "
               "yet (invoke this compute during or after a run)",
               fixid);
  std::fill(tally.begin(), tally.end(), 0.0);

  double **x = atom->x;
  for (size_t k = 0; k < mine.size(); k++) {
    const int i = mine[k];
    const SiloShapes::Location loc = fix->centre_line().locate({x[i][0], x[i][1]});
    const double fx = fgrain[2 * k], fy = fgrain[2 * k + 1];
    double *t = &tally[static_cast<size_t>(bin(loc.s)) * NSUMS];
    t[SUM_FN] += fx * loc.normal.x + fy * loc.normal.y;
    t[SUM_FT] += fx * loc.tangent.x + fy * loc.tangent.y;
    t[SUM_FX] += fx;
    t[SUM_FY] += fy;
  }

  const int frozenbit = group->bitmask[group->find(SiloFrozenGroup::GROUP)];
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(atom->mask[i] & groupbit) || (atom->mask[i] & frozenbit)) continue;
    const int k = fix->touching(x[i][0], x[i][1], atom->radius[i]);
    if (k >= 0) tally[static_cast<size_t>(grain_bin[k]) * NSUMS + SUM_NCONTACT] += 1.0;
  }

  MPI_Allreduce(tally.data(), tally_all.data(), static_cast<int>(tally.size()), MPI_DOUBLE, MPI_SUM,
                world);
  for (int b = 0; b < nbins; b++) {
    const double *t = &tally_all[static_cast<size_t>(b) * NSUMS];
    array[b][FN] = t[SUM_FN];
    array[b][FT] = t[SUM_FT];
    array[b][FX] = t[SUM_FX];
    array[b][FY] = t[SUM_FY];
    array[b][NCONTACT] = t[SUM_NCONTACT];
  }
}
