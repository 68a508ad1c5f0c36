/* -*- c++ -*- ----------------------------------------------------------
   SiloCSD: the jobs of fix obstacle, one class each. The fix parses its
   command and calls them: SiloFrozenGroup (the group, marker fix and
   neighbour exclusion shared by every obstacle), ObstacleBuilder (inserts
   or adopts the grains), ObstacleFreezer (holds them still, refuses fixes
   that would move them) and ObstacleReporter (force, torque and contacts,
   reduced once per step).
------------------------------------------------------------------------- */

#ifndef SILO_OBSTACLE_PARTS_H
#define SILO_OBSTACLE_PARTS_H

#include "pointers.h"

#include "silo/shapes.h"

#include <string>
#include <vector>

namespace LAMMPS_NS {

class Fix;

// Every grain of one structure, held by every rank (it never moves).
struct ObstacleGrains {
  std::vector<double> x, y, r;               // centres and radii
  double xlo = 0, xhi = 0, ylo = 0, yhi = 0; // bounding box of the discs
  bigint n = 0;                              // number of grains
};

// The group of every frozen grain, its freeze/silo marker (the granular pair styles then use the
// moving grain's mass for a contact with it) and the neighbour exclusion of frozen-frozen pairs.
class SiloFrozenGroup : protected Pointers {
 public:
  static constexpr const char *GROUP = "silo_frozen";  // the grains of every obstacle and floor
  static constexpr const char *MARKER = "silo_freeze"; // its fix freeze/silo
  explicit SiloFrozenGroup(LAMMPS *lmp) : Pointers(lmp) {}
  void ensure(const char *by);     // create what is missing, and say so in the log
  int bitmask() const;             // the group's bit
  void check_marker_first() const; // refuse a user's fix freeze (init)
};

// Inserts the planned grains into a fix's group (and the frozen group), or adopts the grains a
// restart brought back; then gathers them on every rank. Used once, when the fix is defined.
class ObstacleBuilder : protected Pointers {
 public:
  ObstacleBuilder(LAMMPS *, Fix *, const std::string &shape, int type, double diameter,
                  double density);
  void make(ObstacleGrains &grains, int frozenbit); // planned grains in, the group's out

 protected:
  Fix *fix;
  const std::string &shape;
  int type;
  double diameter, density;

  void build(ObstacleGrains &, int);
  void adopt(ObstacleGrains &, int);
  void gather(ObstacleGrains &);
};

// Keeps a structure's owned grains still every step, and refuses fixes that would move them.
class ObstacleFreezer : protected Pointers {
 public:
  ObstacleFreezer(LAMMPS *, Fix *);
  void refresh();                                        // after reneighbouring
  const std::vector<int> &owned() const { return mine; } // local indices of the grains
  void hold();                                           // zero force, velocity, spin, torque
  void check_fixes() const;                              // init: no fix may move them

 protected:
  Fix *fix;
  std::vector<int> mine; // local indices of the structure's grains owned here
};

// The force and torque on a structure, the moving grains touching it and, on request, the force
// on each of its grains: summed per rank each step, reduced in one call at the first output.
class ObstacleReporter : protected Pointers {
 public:
  ObstacleReporter(LAMMPS *, const ObstacleGrains &, const std::vector<int> &owned);
  void read(double xref, double yref);        // post_force, before the freezer clears them
  int touching(double, double, double) const; // see FixObstacle::touching
  double value(int n);                        // Fx, Fy, torque z, contacts over all ranks
  void keep_grain_forces() { keep_forces = 1; }
  const std::vector<double> &grain_forces() const { return fgrain; }

 protected:
  const ObstacleGrains &grains;
  const std::vector<int> &mine;
  // Fx, Fy, torque z on the owned grains and the owned moving grains touching the structure /
  // the same over all ranks, reduced in one call when an output first asks for them in a step
  double sums[4], sums_all[4];
  int reduced_flag;           // 1 if sums_all is reduced for this step
  int keep_forces;            // 1 once a compute asks for the force on each grain
  std::vector<double> fgrain; // Fx, Fy of each owned grain, as read in read()

  void reduce();
};

} // namespace LAMMPS_NS

#endif
