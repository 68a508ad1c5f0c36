/* -*- c++ -*- ----------------------------------------------------------
   SiloCSD: pair_style gran/hertz/history/2d, LAMMPS's gran/hertz/history
   (same arguments, force law, history and restart data) with a contact
   kernel for dimension 2: in-plane vectors, one z torque.
------------------------------------------------------------------------- */

#ifdef PAIR_CLASS
// clang-format off
PairStyle(gran/hertz/history/2d,PairGranHertzHistory2d);
// clang-format on
#else

#ifndef LMP_PAIR_GRAN_HERTZ_HISTORY_2D_H
#define LMP_PAIR_GRAN_HERTZ_HISTORY_2D_H

#include "pair_gran_hertz_history.h"

namespace LAMMPS_NS {

class PairGranHertzHistory2d : public PairGranHertzHistory {
 public:
  PairGranHertzHistory2d(class LAMMPS *);
  void compute(int, int) override;
  void init_style() override;

 protected:
  template <int EVFLAG, int NEWTON_PAIR, int SHEARUPDATE> void eval();
};

} // namespace LAMMPS_NS

#endif
#endif
