/* -*- c++ -*- ----------------------------------------------------------
   SiloCSD: fix outflow, counts each grain once when it leaves through the
   exit plane, exactly under MPI and across restarts.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(outflow,FixOutflow);
// clang-format on
#else

#ifndef LMP_FIX_OUTFLOW_H
#define LMP_FIX_OUTFLOW_H

#include "fix.h"

namespace LAMMPS_NS {

class FixOutflow : public Fix {
 public:
  FixOutflow(class LAMMPS *, int, char **);
  ~FixOutflow() override;
  int setmask() override;
  void post_integrate() override;
  void pre_exchange() override;
  double compute_vector(int) override;
  void write_restart(FILE *) override;
  void restart(char *) override;

  double memory_usage() override;
  void grow_arrays(int) override;
  void copy_arrays(int, int, int) override;
  void set_arrays(int) override;
  int pack_exchange(int, double *) override;
  int unpack_exchange(int, double *) override;
  int pack_restart(int, double *) override;
  void unpack_restart(int, int) override;
  int size_restart(int) override;
  int maxsize_restart() override;

 protected:
  double yexit;    // height of the exit plane (length)
  int xrange_flag; // 1 if only crossings with x in [xlo, xhi] count
  double xlo, xhi; // the counted span of the exit plane (length)
  int delete_flag; // 1 if grains are removed below yexit - ddelete
  double ddelete;  // depth below the exit plane at which grains are removed (length)

  double *stepcounted; // per atom: the step at which it was counted, -1 if not yet

  // running totals, reduced over ranks only when output or a restart asks for them
  double total[3];     // grains counted, their mass (mass), grains deleted
  double pending[3];   // this rank's increments since the last reduction
  double present;      // grains counted but not yet deleted, at the last reduction
  bigint reduced_step; // step of the last reduction

  void reduce();
};

} // namespace LAMMPS_NS

#endif
#endif
