// Straight-line least squares y = a + b t (GSL) with a slope error that is honest for
// autocorrelated residuals.
//
// Why this estimator: the OLS slope is b = sum_i w_i y_i with w_i = (t_i - tbar)/Sxx, so its
// variance is sum_ij w_i w_j Cov(e_i, e_j). We estimate that sum directly from the residuals
// (a heteroscedasticity-and-autocorrelation-consistent, "HAC", estimator): the lag-k
// autocovariances of z_i = (t_i - tbar) e_i, summed with Bartlett weights up to four windows M
// of Sokal's self-consistent rule applied to |rho| of the residuals (a window from rho itself
// stops at the first negative lobe of the load's oscillation and misses its slow part). It is
// the slope's analogue of block averaging but needs no block length by hand and wastes no data
// at block edges. Residuals come from a fit that absorbed two parameters, so the lag sums are
// biased low; they are divided by the kernel's exact first-order factor 1 - B/sum w^2 (B the
// kernel-weighted sum of w_i w_j H_ij, H the hat matrix), and the error is widened by Student's
// t with nu = 3N/(2M) for the estimate's own noise, so that +-slope_err holds 68.3 %. The
// reported error is never below the naive OLS error. Tested: for AR(1) noise with phi = 0.9 ...
// 0.99 its 1-sigma interval covers the true slope in ~68 % of the seeds
// (tests/unit/analysis/test_fit.cpp), the naive error in 5-20 %; and on synthetic discharges
// with the real load's noise (test_coverage.cpp) in 66 %, where Sokal's window on rho with the
// usual bias covered 61 %.
#pragma once

#include <cstddef>
#include <vector>

namespace csd {

struct LineFit {
  std::size_t n = 0;
  double intercept = 0;     // a, unit of y
  double slope = 0;         // b, unit of y per unit of t
  double slope_err = 0;     // autocorrelation-corrected 1-sigma error of b (see above)
  double slope_err_ols = 0; // naive OLS standard error of b (assumes independent residuals)
  double intercept_err_ols = 0;
  double r = 0;            // Pearson correlation coefficient of (t, y), as in the paper
  double tau_int = 1;      // integrated autocorrelation time of the residuals, in samples
  std::size_t window = 0;  // HAC window M, in samples
  double residual_rms = 0; // unit of y
  bool reliable = true;    // false when N < kMinCorrelationTimes * tau_int
};

// Fewer independent stretches than this and the error estimate itself is unreliable.
constexpr double kMinCorrelationTimes = 20;

// Fits y[begin, end) against t[begin, end). Throws AnalysisError for fewer than 3 points or
// a constant t.
LineFit fit_line(const std::vector<double> &t, const std::vector<double> &y, std::size_t begin,
                 std::size_t end);
inline LineFit fit_line(const std::vector<double> &t, const std::vector<double> &y) {
  return fit_line(t, y, 0, t.size());
}

// The same OLS slope of a cumulative series y (a count or a discharged mass: a random walk with
// drift, whose residuals about any line are correlated over the whole window, so fit_line's
// error would be several times too small). Its error comes from the increments instead: with
// eps_j = dy_j - b dt_j, b - Q = sum_j v_j eps_j exactly, v_j = sum_{i >= j} w_i, and the
// variance of that sum is estimated by the same HAC sum over the increments' short correlation
// (one fitted parameter). tau_int and reliable refer to the increments. Tested: for a Poisson
// count and for sub-Poisson (anticorrelated) increments the 1-sigma interval covers the true
// rate in ~68 % of the seeds, where fit_line's error covers ~17 %.
LineFit fit_count(const std::vector<double> &t, const std::vector<double> &y, std::size_t begin,
                  std::size_t end);

// The ratio b_y / b_c of the OLS slopes of a series y (the load) and of a cumulative series c
// (the count) against t, over [begin, end): C_SD's |dF/dt| / Q up to g and the grain mass. Its
// error is not that of two independent slopes where the load follows the mass that leaves: then
// the ratio cancels what the two share (in a discharge that slows, the same curvature in both,
// which inflates fit_line's error of the load; bar10 at W = 6 d, L = 7.9 d). So y's residuals e
// about their line are regressed on c's residuals s about its line; the partial slope b_s, as a
// share `follow` = b_s / ratio of the ratio, is kept where it is significant (shrunk by its
// own HAC variance, kShrink in fit.cpp) and clamped to [0, 1] (none to all of the deviations
// followed). The load's part of the error is fit_line's HAC error of e - follow ratio s (what the
// load does besides following the count), the count's is fit_count's error times the share not
// followed, (1 - follow) ratio; the two in quadrature over b_c. With follow 0 this is the
// quadrature of the two slopes' errors; with follow 1 the count's noise cancels. Tested on
// synthetic loads that follow the mean flow, a steady count or a slowing count
// (tests/unit/analysis/test_fit.cpp, RatioCoverage): the 1-sigma interval covers the true ratio
// in 64 %, 86 % (the steady count's share mostly shrunk away: conservative) and 66 %, where the
// independent errors cover 65 %, 99.8 % and 100 %.
struct RatioFit {
  double ratio = 0;     // b_y / b_c, unit of y per unit of c
  double ratio_err = 0; // 1-sigma error of ratio, same unit
  double follow = 0;    // b_s / ratio (dimensionless, unshrunk): 1 when y follows c's deviations
};

// Throws AnalysisError as fit_line does, and for a count whose slope is 0.
RatioFit fit_ratio(const std::vector<double> &t, const std::vector<double> &y,
                   const std::vector<double> &c, std::size_t begin, std::size_t end);

// The error of the mean rate of a cumulative series y over [begin, end) from batch means: the
// window cut into `batches` consecutive pieces of (nearly) equal length, the rate of each
// (its increment over its span), and the spread of those rates over sqrt(batches), widened by
// Student's t with batches - 1 degrees of freedom to a 68.3 % interval (unit of y per unit of
// t). It assumes nothing about the noise below a batch's length, so it holds a slow change of
// the rate that fit_count's short-lag sum does not. Throws AnalysisError for fewer than 2
// batches or fewer than 2 points per batch.
double batch_rate_err(const std::vector<double> &t, const std::vector<double> &y, std::size_t begin,
                      std::size_t end, std::size_t batches);

// Normalised autocorrelation rho(k), k = 0..n-1, of x minus its mean (FFT, O(n log n)).
std::vector<double> autocorrelation(const std::vector<double> &x);

// Sokal's integrated autocorrelation time tau = 1 + 2 sum_{k=1}^{M} rho(k), with the window M
// the smallest lag with M >= c tau. Returns tau (>= 1) and M.
struct AutocorrTime {
  double tau = 1;
  std::size_t window = 0;
};
AutocorrTime integrated_autocorr_time(const std::vector<double> &rho, double c = 5.0);

} // namespace csd
