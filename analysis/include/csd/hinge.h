// Broken-line least squares y = a + b (t - t_begin) + c max(0, t - t_j) with the best break t_j
// over a range of candidate samples: where a discharge's load or count changes slope.
#pragma once

#include <cmath>
#include <cstddef>
#include <vector>

namespace csd {

struct Hinge {
  bool found = false;
  std::size_t j = 0;      // break sample, as an offset from begin
  double a = 0;           // fitted y at t[begin], unit of y
  double b = 0;           // slope before the break, unit of y per unit of t
  double c = 0;           // change of slope at the break, unit of y per unit of t
  double se_c = INFINITY; // standard error of c, inflated by the residuals' tau_int
};

// Fits y[begin, end) against t[begin, end) (t increasing) for every break j in [jlo, jhi)
// (offsets from begin; jhi is clipped to the window) and returns the break of least squared
// residual. found is false when no candidate gives a hinge column independent of (1, t).
Hinge hinge_fit(const std::vector<double> &t, const std::vector<double> &y, std::size_t begin,
                std::size_t end, std::size_t jlo, std::size_t jhi);

} // namespace csd
