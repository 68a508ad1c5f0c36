/* ----------------------------------------------------------------------
   SiloCSD: lmp_silo, LAMMPS with the SiloCSD styles registered at start,
   for LAMMPS builds without the PLUGIN package. Same command line as lmp.
------------------------------------------------------------------------- */

#include "input.h"
#include "lammps.h"

#include "siloplugin.h"

#include <mpi.h>

using namespace LAMMPS_NS;

int main(int argc, char **argv) {
  MPI_Init(&argc, &argv);
  auto lammps = new LAMMPS(argc, argv, MPI_COMM_WORLD);
  silo_register_styles(lammps);
  lammps->input->file();
  delete lammps;
  MPI_Barrier(MPI_COMM_WORLD);
  MPI_Finalize();
  return 0;
}
