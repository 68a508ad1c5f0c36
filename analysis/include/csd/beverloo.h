// The no-obstacle flow rate against the exit width: the 2d Beverloo law
//   Q_no = C (W - k d)^(3/2)                (Q_no in grains per sqrt(d/g), W in d)
// (Beverloo et al. 1961; in 2d the exponent is 3/2: Q ~ rho_2d sqrt(g) (W - k d)^(3/2)).
//
// Fit: weighted least squares in C and k with the errors of Q_no (Gauss-Newton on the normal
// equations with Eigen, started from the straight line Q^(2/3) = C^(2/3) (W - k)). The
// covariance is (J^T S^-1 J)^-1, scaled by chi2/ndof when the points scatter more than their
// errors (as for C_SD). With as many points as parameters (two widths) the curve passes through
// them and the errors come from the error bars alone.
#pragma once

#include "csd/run.h"

#include <cstddef>
#include <iosfwd>
#include <string>
#include <vector>

namespace csd {

struct BeverlooPoint {
  double W = 0;     // exit width, d
  double Q = 0;     // no-obstacle flow rate, grains per sqrt(d/g)
  double Q_err = 0; // its standard error, same unit
  std::size_t runs = 0;
};

struct BeverlooFit {
  double C = 0, C_err = 0; // grains per sqrt(d/g) per d^(3/2)
  double k = 0, k_err = 0; // dimensionless (in units of d)
  double corr = 0;         // correlation coefficient of C and k
  double chi2 = 0;
  std::size_t ndof = 0;
  std::vector<double> residuals; // Q - C (W - k)^(3/2), per point
};

// The shape-"none" runs grouped by W: inverse-variance weighted mean of Q per W. Throws
// AnalysisError when there are no such runs.
std::vector<BeverlooPoint> qno_points(const std::vector<RunRow> &runs);

// Throws AnalysisError for fewer than two distinct widths, a zero error, or no fit with
// W > k for every point.
BeverlooFit fit_beverloo(const std::vector<BeverlooPoint> &points);

// The fit and its points as `csd beverloo` prints them: one line for C and k, one per width.
void write_beverloo_text(std::ostream &os, const std::vector<BeverlooPoint> &points,
                         const BeverlooFit &fit);

} // namespace csd
