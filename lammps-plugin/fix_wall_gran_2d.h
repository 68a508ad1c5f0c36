/* -*- c++ -*- ----------------------------------------------------------
   SiloCSD: fix wall/gran/2d, LAMMPS's wall/gran hertz/history between two
   planes (xplane or yplane; same arguments) with a loop for dimension 2.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(wall/gran/2d,FixWallGran2d);
// clang-format on
#else

#ifndef LMP_FIX_WALL_GRAN_2D_H
#define LMP_FIX_WALL_GRAN_2D_H

#include "fix.h"

namespace LAMMPS_NS {

class FixWallGran2d : public Fix {
 public:
  FixWallGran2d(class LAMMPS *, int, char **);
  ~FixWallGran2d() override;
  int setmask() override;
  void init() override;
  void setup(int) override;
  void post_force(int) override;
  void reset_dt() override;
  void *extract(const char *, int &) override;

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
  int axis;                           // the walls' normal: 0 (xplane) or 1 (yplane)
  double lo, hi;                      // the walls' positions (length); -BIG / BIG: no wall
  double kn, kt, gamman, gammat, xmu; // as the stock style's, kn and kt in force/length^2
  int limit_damping;                  // 1: the normal force is never attractive
  double dt;                          // time step (time)
  double **history;                   // per atom: tangential displacement x, y (length)
};

} // namespace LAMMPS_NS

#endif
#endif
