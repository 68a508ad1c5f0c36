/* -*- c++ -*- ----------------------------------------------------------
   SiloCSD: fix obstacle, a rigid immobile structure built of frozen grains
   that reports the force the moving grains exert on it.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(obstacle,FixObstacle);
// clang-format on
#else

#ifndef LMP_FIX_OBSTACLE_H
#define LMP_FIX_OBSTACLE_H

#include "fix.h"

#include "obstacle_parts.h"
#include "silo/shapes.h"

#include <string>
#include <vector>

namespace LAMMPS_NS {

class FixObstacle : public Fix {
 public:
  FixObstacle(class LAMMPS *, int, char **);
  void post_constructor() override;
  int setmask() override;
  void init() override;
  void setup(int) override;
  void pre_neighbor() override;
  void post_force(int) override;
  double compute_vector(int) override;
  void write_restart(FILE *) override;
  void restart(char *) override;

  // What compute obstacle/profile and compute silo/exit read of the structure (valid after
  // post_constructor; every rank holds the whole structure's grain list).
  struct Bounds {
    double xlo, xhi, ylo, yhi; // bounding box of the grains' discs (length)
  };
  const std::string &shape_name() const { return shape; }
  const SiloShapes::Outline &centre_line() const { return outline; }
  Bounds bounds() const { return {grains.xlo, grains.xhi, grains.ylo, grains.yhi}; }
  const std::vector<double> &grain_x() const { return grains.x; } // centres of all its grains
  const std::vector<double> &grain_y() const { return grains.y; }
  // The structure's grain that a disc (centre, radius) overlaps most deeply, or -1.
  int touching(double x, double y, double r) const { return reporter.touching(x, y, r); }
  // From now on, keep each owned grain's force of every step (owned_forces()).
  void keep_grain_forces() { reporter.keep_grain_forces(); }
  // Local indices of the structure's grains owned by this rank, and their Fx, Fy (interleaved,
  // as read in post_force before they are zeroed; empty until keep_grain_forces()).
  const std::vector<int> &owned() const { return freezer.owned(); }
  const std::vector<double> &owned_forces() const { return reporter.grain_forces(); }

 protected:
  std::string shape;           // shape name, for messages
  int type;                    // atom type of the grains
  double diameter, density;    // grain diameter (length) and density (mass/length^3)
  double xref, yref;           // reference point of the torque (length)
  int torque_given;            // 1 if the user set the reference point
  SiloShapes::Outline outline; // centre line of the outline grains, for the load profile
  ObstacleGrains grains;       // planned, then (post_constructor) the grains of the group
  SiloFrozenGroup frozen;      // the group, marker fix and exclusion shared by every obstacle
  ObstacleFreezer freezer;     // holds the owned grains still
  ObstacleReporter reporter;   // force, torque, contacts (after freezer: it reads its list)
};

} // namespace LAMMPS_NS

#endif
#endif
