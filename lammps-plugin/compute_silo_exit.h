/* -*- c++ -*- ----------------------------------------------------------
   SiloCSD: compute silo/exit, the state of the flow at a silo's exit:
   packing fraction and velocity across it, packing in a box around it,
   free-surface height and the grains over an obstacle.
------------------------------------------------------------------------- */

#ifdef COMPUTE_CLASS
// clang-format off
ComputeStyle(silo/exit,ComputeSiloExit);
// clang-format on
#else

#ifndef LMP_COMPUTE_SILO_EXIT_H
#define LMP_COMPUTE_SILO_EXIT_H

#include "compute.h"

#include <string>
#include <vector>

namespace LAMMPS_NS {

class ComputeSiloExit : public Compute {
 public:
  ComputeSiloExit(class LAMMPS *, int, char **);
  ~ComputeSiloExit() override;
  void init() override;
  void compute_vector() override;
  void compute_array() override;

 protected:
  double xexit, yexit, wexit;  // exit centre, exit plane and clear width (length)
  int nbins;                   // cells across the exit
  double band;                 // height of the cells above the exit plane (length)
  double boxw, boxh;           // box around the exit: width, height above the exit plane
  std::string obsid;           // fix obstacle whose loading band is counted ("" = none)
  double colw;                 // width of that column (length; < 0: the obstacle's width)
  double colxlo, colxhi, coly; // the column: x range and the obstacle's top (length)
  int frozenbit;               // mask bit of the frozen grains (0 if there are none)
  bigint tally_step;           // step of the last tally
  std::vector<double> sums, sums_all;

  void tally();
};

} // namespace LAMMPS_NS

#endif
#endif
