/* -*- c++ -*- ----------------------------------------------------------
   SiloCSD: in-plane vectors for the 2d kernels (pair gran/hertz/history/2d,
   fix nve/sphere/2d). The N x 3 per-atom arrays hold x and y side by side,
   so one load, one operation or one store does both components (SSE2 on
   any x86-64, the GCC/Clang vector extension), each lane rounded as the
   scalar operation would be. The contact loop is limited by how many
   instructions of the contacts in flight the processor holds while one
   contact waits for its square roots and divisions; doing x and y at once
   halves most of them.
------------------------------------------------------------------------- */

#ifndef SILO_VEC2_H
#define SILO_VEC2_H

#include <cstring>

namespace LAMMPS_NS {
namespace silo2d {

typedef double vec2 __attribute__((vector_size(16)));

inline vec2 load2(const double *p) {
  vec2 a;
  std::memcpy(&a, p, sizeof(a));
  return a;
}

inline void store2(double *p, const vec2 a) {
  std::memcpy(p, &a, sizeof(a));
}

// a_x b_x + a_y b_y, added in that order
inline double dot(const vec2 a, const vec2 b) {
  const vec2 ab = a * b;
  return ab[0] + ab[1];
}

} // namespace silo2d
} // namespace LAMMPS_NS

#endif
