/* -*- c++ -*- ----------------------------------------------------------
   SiloCSD: command contact_time

   contact_time name kn K [keyword value ...]: the duration of one granular
   contact (core/contact.h, the formulas of fix stability and csd
   stability) stored in the internal-style variable `name`, so that an input
   can derive its time step before the box exists.
------------------------------------------------------------------------- */

#ifndef SILO_CONTACT_TIME_H
#define SILO_CONTACT_TIME_H

#include "command.h"

namespace LAMMPS_NS {

class ContactTime : public Command {
 public:
  ContactTime(class LAMMPS *lmp) : Command(lmp) {}
  void command(int narg, char **arg) override;
};

} // namespace LAMMPS_NS

#endif
