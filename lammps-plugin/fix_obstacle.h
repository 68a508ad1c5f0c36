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

#include "shapes.h"

#include <string>
#include <vector>

namespace LAMMPS_NS {

class FixObstacle : public Fix {
  friend class ComputeObstacleProfile;
  friend class ComputeSiloExit;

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

  // name of the group holding the grains of every obstacle and floor
  static constexpr const char *FROZEN_GROUP = "silo_frozen";
  // ID of the fix freeze/silo that marks that group for the granular pair styles
  static constexpr const char *FREEZE_FIX = "silo_freeze";

 protected:
  std::string shape;              // shape name, for messages
  int type;                       // atom type of the grains
  double diameter, density;       // grain diameter (length) and density (mass/length^3)
  double xref, yref;              // reference point of the torque (length)
  int torque_given;               // 1 if the user set the reference point
  std::vector<double> gx, gy, gr; // centres and radii of all grains of this structure
  double bxlo, bxhi, bylo, byhi;  // bounding box of those grains' discs
  bigint ngrains;                 // number of grains it is made of

  std::vector<int> mine;       // local indices of this structure's grains owned here
  double fsum[3], fsum_all[3]; // Fx, Fy, torque z on the owned grains / on all grains
  int force_flag;              // 1 if fsum_all is reduced for this step
  bigint contact_step;         // step at which ncontact was last counted
  double ncontact;             // moving grains touching the structure

  SiloShapes::Outline outline; // centre line of the outline grains, for the load profile
  int keep_grain_forces;       // 1 once a compute asks for the force on each grain
  std::vector<double> fgrain;  // Fx, Fy of each grain in mine, as read in post_force

  void build();
  void adopt();
  void gather();
  void refresh_local();
  void count_contacts();
  int touching(double, double, double) const;
  void ensure_frozen_group();
};

} // namespace LAMMPS_NS

#endif
#endif
