/* -*- c++ -*- ----------------------------------------------------------
   SiloCSD: fix stability, the time-step and blow-up guard of a granular
   run: contact duration and damping limits at setup, largest overlap and
   speed during the run.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(stability,FixStability);
// clang-format on
#else

#ifndef LMP_FIX_STABILITY_H
#define LMP_FIX_STABILITY_H

#include "fix.h"

namespace LAMMPS_NS {

class FixStability : public Fix {
 public:
  FixStability(class LAMMPS *, int, char **);
  int setmask() override;
  void init() override;
  void setup(int) override;
  void end_of_step() override;
  double compute_vector(int) override;

 protected:
  double vimpact;      // impact speed used for the Hertz contact time (velocity), < 0: derive
  double max_overlap;  // largest overlap allowed during the run (fraction of the diameter)
  double max_speed;    // largest grain speed allowed (velocity), < 0: derive
  double warn_divisor; // warn when dt > t_c / warn_divisor
  double fail_divisor; // stop when dt > t_c / fail_divisor

  double tcontact;     // shortest contact duration of the run's contacts (time)
  double restitution;  // restitution coefficient of that contact
  double dt_max;       // recommended largest time step, t_c / warn_divisor (time)
  double dt_hard;      // refused above: t_c / fail_divisor or the damping limit (time)
  double overlap_seen; // largest overlap at the last check (fraction of the diameter)
  double speed_seen;   // largest speed at the last check (velocity)

  void check(bool setup_step);
};

} // namespace LAMMPS_NS

#endif
#endif
