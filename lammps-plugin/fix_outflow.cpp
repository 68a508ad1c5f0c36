/* ----------------------------------------------------------------------
   SiloCSD: fix outflow

   A grain of the group is counted once, right after the position update
   of the step at which its centre is first below the exit plane (so any
   output of that step sees it, whatever the order of the fixes). The flag travels with
   the grain (exchange, restart), so a grain is counted exactly once on any
   number of ranks and across write_restart/read_restart. Totals are
   summed locally and reduced over ranks only when read.
------------------------------------------------------------------------- */

#include "fix_outflow.h"

#include "atom.h"
#include "atom_vec.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "memory.h"
#include "update.h"

#include <cstring>

using namespace LAMMPS_NS;
using namespace FixConst;

/* ---------------------------------------------------------------------- */
// Parse yexit and keywords; register the per-atom flag.

FixOutflow::FixOutflow(LAMMPS *lmp, int narg, char **arg)
    : Fix(lmp, narg, arg), xrange_flag(0), xlo(0.0), xhi(0.0), delete_flag(0), ddelete(0.0),
      stepcounted(nullptr), present(0.0), reduced_step(-1) {
  if (narg < 4) error->all(FLERR, "fix outflow: missing yexit (height of the exit plane)");
  yexit = utils::numeric(FLERR, arg[3], false, lmp);
  int iarg = 4;
  while (iarg < narg) {
    const std::string kw = arg[iarg];
    if (kw == "delete") {
      if (iarg + 1 >= narg) error->all(FLERR, "fix outflow: keyword delete needs a depth dy");
      ddelete = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (ddelete < 0.0) error->all(FLERR, "fix outflow: delete depth dy must not be negative");
      delete_flag = 1;
      // removing atoms in pre_exchange moves others' slots: the pair's contact-history fix must
      // come first, and LAMMPS checks that order for fixes that say so
      pre_exchange_migrate = 1;
      iarg += 2;
    } else if (kw == "xrange") {
      if (iarg + 2 >= narg) error->all(FLERR, "fix outflow: keyword xrange needs x1 x2");
      xlo = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      xhi = utils::numeric(FLERR, arg[iarg + 2], false, lmp);
      if (!(xhi > xlo)) error->all(FLERR, "fix outflow: xrange needs x1 < x2");
      xrange_flag = 1;
      iarg += 3;
    } else
      error->all(FLERR, "fix outflow: unknown keyword '{}'", kw);
  }

  const double ylo = domain->boxlo[1], yhi = domain->boxhi[1];
  if (!(yexit > ylo && yexit < yhi))
    error->all(FLERR, "fix outflow: exit plane yexit = {} is outside the box (y from {} to {})",
               yexit, ylo, yhi);
  if (delete_flag && !(yexit - ddelete > ylo))
    error->all(
        FLERR,
        "fix outflow: the deletion plane yexit - dy = {} is not above the box bottom y = {}; "
        "grains would leave the box before they are deleted (lower dy or extend the box)",
        yexit - ddelete, ylo);

  vector_flag = 1;
  size_vector = 4;
  global_freq = 1;
  extvector = 0; // totals: never normalised by the atom count
  peratom_flag = 1;
  size_peratom_cols = 0;
  peratom_freq = 1;
  restart_global = 1;
  restart_peratom = 1;
  maxexchange = 1;
  create_attribute = 1; // set_arrays() for grains created later (fix pour)
  total[0] = total[1] = total[2] = 0.0;
  pending[0] = pending[1] = pending[2] = 0.0;

  grow_arrays(atom->nmax);
  atom->add_callback(Atom::GROW);
  atom->add_callback(Atom::RESTART);
  for (int i = 0; i < atom->nlocal; i++)
    stepcounted[i] = -1.0;
  vector_atom = stepcounted;
}

/* ---------------------------------------------------------------------- */

FixOutflow::~FixOutflow() {
  atom->delete_callback(id, Atom::GROW);
  atom->delete_callback(id, Atom::RESTART);
  memory->destroy(stepcounted);
}

/* ---------------------------------------------------------------------- */

int FixOutflow::setmask() {
  int mask = 0;
  mask |= POST_INTEGRATE;
  if (delete_flag) mask |= PRE_EXCHANGE;
  return mask;
}

/* ---------------------------------------------------------------------- */
// Count the grains whose centre went below the exit plane in this step.

void FixOutflow::post_integrate() {
  double **x = atom->x;
  double *rmass = atom->rmass, *mass = atom->mass;
  int *mask = atom->mask, *type = atom->type;
  const int nlocal = atom->nlocal;
  const double step = static_cast<double>(update->ntimestep);
  for (int i = 0; i < nlocal; i++) {
    // most grains are above the plane: test that first, it is the one array read they need
    if (x[i][1] >= yexit || !(mask[i] & groupbit) || stepcounted[i] >= 0.0) continue;
    if (xrange_flag && (x[i][0] < xlo || x[i][0] > xhi)) continue;
    stepcounted[i] = step;
    pending[0] += 1.0;
    pending[1] += rmass ? rmass[i] : mass[type[i]];
  }
}

/* ---------------------------------------------------------------------- */
// On reneighbouring steps (the only time atoms may be removed), drop grains far enough below.

void FixOutflow::pre_exchange() {
  double **x = atom->x;
  int *mask = atom->mask;
  const double ydel = yexit - ddelete;
  int i = 0, ndel = 0;
  while (i < atom->nlocal) {
    if ((mask[i] & groupbit) && x[i][1] < ydel) {
      atom->avec->copy(atom->nlocal - 1, i, 1);
      atom->nlocal--;
      ndel++;
    } else
      i++;
  }
  bigint nd = ndel, ndall = 0;
  MPI_Allreduce(&nd, &ndall, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  if (ndall == 0) return;
  pending[2] += ndel;
  atom->natoms -= ndall;
  if (atom->map_style != Atom::MAP_NONE) {
    atom->nghost = 0;
    atom->map_init();
    atom->map_set();
  }
}

/* ---------------------------------------------------------------------- */
// Fold every rank's increments into the global totals, and count the grains counted but still
// in the box, in one reduction (collective).

void FixOutflow::reduce() {
  int *mask = atom->mask;
  double local[4] = {pending[0], pending[1], pending[2], 0.0}, sum[4];
  for (int i = 0; i < atom->nlocal; i++)
    if ((mask[i] & groupbit) && stepcounted[i] >= 0.0) local[3] += 1.0;
  MPI_Allreduce(local, sum, 4, MPI_DOUBLE, MPI_SUM, world);
  for (int k = 0; k < 3; k++) {
    total[k] += sum[k];
    pending[k] = 0.0;
  }
  present = sum[3];
  reduced_step = update->ntimestep;
}

/* ----------------------------------------------------------------------
   [0] grains counted, [1] their mass, [2] grains deleted, [3] grains counted, not yet deleted
------------------------------------------------------------------------- */

double FixOutflow::compute_vector(int n) {
  if (reduced_step != update->ntimestep) reduce();
  return n == 3 ? present : total[n];
}

/* ---------------------------------------------------------------------- */
// Global state: the totals (every rank calls this, so the reduction is safe here).

void FixOutflow::write_restart(FILE *fp) {
  reduce();
  if (comm->me == 0) {
    double list[4] = {total[0], total[1], total[2], yexit};
    int size = sizeof(list);
    fwrite(&size, sizeof(int), 1, fp);
    fwrite(list, sizeof(double), 4, fp);
  }
}

/* ---------------------------------------------------------------------- */
// Carry the totals on from the restart file.

void FixOutflow::restart(char *buf) {
  auto list = reinterpret_cast<double *>(buf);
  total[0] = list[0], total[1] = list[1], total[2] = list[2];
  if (list[3] != yexit && comm->me == 0)
    error->warning(FLERR, "fix outflow {}: yexit {} differs from the restart file's {}", id, yexit,
                   list[3]);
}

/* ---------------------------------------------------------------------- */

double FixOutflow::memory_usage() {
  return static_cast<double>(atom->nmax) * sizeof(double);
}

/* ---------------------------------------------------------------------- */

void FixOutflow::grow_arrays(int nmax) {
  memory->grow(stepcounted, nmax, "outflow:stepcounted");
  vector_atom = stepcounted;
}

/* ---------------------------------------------------------------------- */

void FixOutflow::copy_arrays(int i, int j, int /*delflag*/) {
  stepcounted[j] = stepcounted[i];
}

/* ---------------------------------------------------------------------- */
// A new grain (fix pour, create_atoms) has not been counted.

void FixOutflow::set_arrays(int i) {
  stepcounted[i] = -1.0;
}

/* ---------------------------------------------------------------------- */

int FixOutflow::pack_exchange(int i, double *buf) {
  buf[0] = stepcounted[i];
  return 1;
}

/* ---------------------------------------------------------------------- */

int FixOutflow::unpack_exchange(int nlocal, double *buf) {
  stepcounted[nlocal] = buf[0];
  return 1;
}

/* ---------------------------------------------------------------------- */

int FixOutflow::pack_restart(int i, double *buf) {
  buf[0] = 2; // LAMMPS convention: the first value is the count, itself included
  buf[1] = stepcounted[i];
  return 2;
}

/* ---------------------------------------------------------------------- */

void FixOutflow::unpack_restart(int nlocal, int nth) {
  double **extra = atom->extra;
  int m = 0;
  for (int k = 0; k < nth; k++)
    m += static_cast<int>(extra[nlocal][m]);
  stepcounted[nlocal] = extra[nlocal][m + 1];
}

/* ---------------------------------------------------------------------- */

int FixOutflow::size_restart(int /*nlocal*/) {
  return 2;
}

/* ---------------------------------------------------------------------- */

int FixOutflow::maxsize_restart() {
  return 2;
}
