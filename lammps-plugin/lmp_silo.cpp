/* ----------------------------------------------------------------------
   SiloCSD: lmp_silo, LAMMPS with the SiloCSD styles registered at start,
   for LAMMPS builds without the PLUGIN package. Same command line as lmp.
------------------------------------------------------------------------- */

#include "exceptions.h"
#include "input.h"
#include "lammps.h"

#include "siloplugin.h"

#include <mpi.h>

using namespace LAMMPS_NS;

/* ---------------------------------------------------------------------- */
// As LAMMPS's main: errors end the run with status 1 (an error on one rank aborts them all).
// LAMMPS since 2 Aug 2023 always throws them; older builds without exceptions exit in error().

int main(int argc, char **argv) {
  MPI_Init(&argc, &argv);
  try {
    auto lammps = new LAMMPS(argc, argv, MPI_COMM_WORLD);
    silo_register_styles(lammps);
    lammps->input->file();
    delete lammps;
  } catch (LAMMPSAbortException &) {
    MPI_Abort(MPI_COMM_WORLD, 1); // lmp_silo's universe is MPI_COMM_WORLD
  } catch (LAMMPSException &) {
    MPI_Barrier(MPI_COMM_WORLD);
    MPI_Finalize();
    return 1;
  }
  MPI_Barrier(MPI_COMM_WORLD);
  MPI_Finalize();
  return 0;
}
