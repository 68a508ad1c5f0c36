// C_SD from |dF/dt| = g C_SD Q over runs (paper eq. 1), per obstacle shape.
//
// Both |dF/dt| and Q carry errors (|dF/dt| 10-30 %, Q ~0.5 %), so the fit uses them both: the
// maximum-likelihood line through the origin for Gaussian errors in x and y minimises
//   S(C) = sum_i (y_i - C x_i)^2 / (sy_i^2 + C^2 sx_i^2)      (effective variance, exact ML)
// with x = g Q (Q as mass per time unit), y = |dF/dt|. Its standard error is sqrt(2 / S''(C)),
// scaled up by sqrt(S/(n-1)) when the scatter exceeds the errors (the runs' spread then also
// carries what the error bars miss, e.g. a weak W or L dependence). The free-intercept line
// (York et al. 2004, Am. J. Phys. 72, 367) is reported as a check: its intercept should be
// compatible with zero.
#pragma once

#include "csd/run.h"
#include "csd/thresholds.h"

#include <optional>
#include <string>
#include <vector>

namespace csd {

struct XYPoint {
  double x = 0, sx = 0, y = 0, sy = 0;
};

struct OriginFit {
  double slope = 0;
  double slope_err = 0;      // scaled by the Birge ratio when chi2/ndof > 1
  double slope_err_stat = 0; // from the error bars alone
  double chi2 = 0;
  std::size_t ndof = 0;
  std::vector<double> residuals; // y - C x
  std::vector<double> pulls;     // residual / sqrt(sy^2 + C^2 sx^2)
};

struct YorkFit {
  double intercept = 0, intercept_err = 0, slope = 0, slope_err = 0, chi2 = 0;
};

// Throws AnalysisError for no points, a point with both errors zero, or all x = 0.
OriginFit fit_through_origin(const std::vector<XYPoint> &p);
// Needs at least 3 points (2 parameters and a chi2).
YorkFit fit_york(const std::vector<XYPoint> &p);

// The C_SD fit of one shape's runs.
struct ShapeFit {
  std::string shape;
  std::vector<std::string> sources; // runs, in input order; residuals/pulls follow this order
  OriginFit origin;                 // slope = C_SD (dimensionless)
  std::optional<YorkFit> free;      // with 3 or more runs
  struct Excluded {
    std::string source, reason;
  };
  std::vector<Excluded> excluded; // runs of this shape left out of the fit, and why
};

// Which runs enter a C_SD fit. A run whose steady window discharged only a few grains (it
// clogged soon after the opening) has a window of a few time units, where the load is still
// settling from the opening and a slope "with an error" is mostly start-up: measured at W = 6 d,
// such windows gave |dF/dt| 5-10 times the steady value with small-looking errors. They are left
// out and listed, not silently weighted.
struct FitSelection {
  // Q (grains per time unit) * window length, at least (inputs/thresholds.tsv)
  double min_window_grains = thresholds().min_window_grains;
  // The grains a run's window discharged, Q (tmax - tmin): an estimate of the count.
  static double window_grains(const RunRow &r) { return r.Q * (r.tmax - r.tmin); }
  // Whether the run has too few of them to enter a fit.
  bool too_few_grains(const RunRow &r) const { return window_grains(r) < min_window_grains; }
};

// Groups runs by shape (runs without a force or with shape "none" are skipped; those of shape
// kUnknownShape are listed as left out), leaves out the
// runs `sel` refuses, and fits each group with runs left; x = g Q_mass, y = |dF/dt|, so with
// reduced units g = 1. A shape whose runs were all left out has no fit (origin.ndof = 0,
// sources empty) but keeps its excluded list.
std::vector<ShapeFit> fit_by_shape(const std::vector<RunRow> &runs, double g = 1.0,
                                   const FitSelection &sel = {});

// C_SD of one bar width (d) in a series of csd_vs_bar_width.
struct WidthPoint {
  double width = 0, csd = 0, err = 0; // d; dimensionless
};
struct WidthSeries {
  std::string title;              // "W = 6 d", "all W", "paper (simulation)"
  std::vector<WidthPoint> points; // by width
};

// C_SD of the bars (shapes bar<N>) against their width N d: one series per exit width W and one
// over all runs together when there are several W (each a fit_by_shape of those runs), then the
// paper's simulation values at those widths. Empty when fewer than two bar widths have a fit.
std::vector<WidthSeries> csd_vs_bar_width(const std::vector<RunRow> &runs, double g = 1.0,
                                          const FitSelection &sel = {});

} // namespace csd
