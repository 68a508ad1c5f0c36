/* -*- c++ -*- ----------------------------------------------------------
   SiloCSD: compute obstacle/profile, the load of the moving grains along
   the outline of a fix obstacle structure, in bins of arc length.
------------------------------------------------------------------------- */

#ifdef COMPUTE_CLASS
// clang-format off
ComputeStyle(obstacle/profile,ComputeObstacleProfile);
// clang-format on
#else

#ifndef LMP_COMPUTE_OBSTACLE_PROFILE_H
#define LMP_COMPUTE_OBSTACLE_PROFILE_H

#include "compute.h"

#include <string>
#include <vector>

namespace LAMMPS_NS {

class ComputeObstacleProfile : public Compute {
 public:
  ComputeObstacleProfile(class LAMMPS *, int, char **);
  ~ComputeObstacleProfile() override;
  void init() override;
  void compute_array() override;

 protected:
  std::string fixid;             // ID of the fix obstacle whose load is binned
  class FixObstacle *fix;        // that fix, looked up in init()
  int nbins;                     // bins along the outline
  double width;                  // arc length of one bin
  std::vector<int> grain_bin;    // bin of each grain of the fix's structure (all ranks)
  std::vector<double> tally;     // per-rank sums: fn, ft, fx, fy, contacts of each bin
  std::vector<double> tally_all; // the same over all ranks

  int bin(double) const;
};

} // namespace LAMMPS_NS

#endif
#endif
