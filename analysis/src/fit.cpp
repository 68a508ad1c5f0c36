#include "csd/fit.h"

#include "csd/errors.h"
#include "silo/gsl_guard.h"

#include <gsl/gsl_fft_halfcomplex.h>
#include <gsl/gsl_fft_real.h>
#include <gsl/gsl_fit.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace csd {

namespace {

// Unnormalised autocovariance sums c(k) = sum_i x_i x_{i+k} for k < n, by zero-padded FFT.
std::vector<double> lag_sums(const std::vector<double> &x) {
  const std::size_t n = x.size();
  std::size_t m = 1;
  while (m < 2 * n)
    m <<= 1;
  std::vector<double> buf(m, 0.0);
  std::copy(x.begin(), x.end(), buf.begin());
  const silo::GslStatusScope gsl;
  const char *advice = "the series is too long or not finite.";
  silo::check_gsl(gsl_fft_real_radix2_transform(buf.data(), 1, m), "The autocorrelation FFT",
                  advice);
  // Halfcomplex layout: buf[0] = re0, buf[k] = re_k, buf[m-k] = im_k, buf[m/2] = re_{m/2}.
  buf[0] = buf[0] * buf[0];
  buf[m / 2] = buf[m / 2] * buf[m / 2];
  for (std::size_t k = 1; k < m / 2; ++k) {
    buf[k] = buf[k] * buf[k] + buf[m - k] * buf[m - k];
    buf[m - k] = 0;
  }
  silo::check_gsl(gsl_fft_halfcomplex_radix2_inverse(buf.data(), 1, m), "The autocorrelation FFT",
                  advice);
  buf.resize(n);
  return buf;
}

} // namespace

std::vector<double> autocorrelation(const std::vector<double> &x) {
  if (x.empty()) return {};
  double mean = 0;
  for (double v : x)
    mean += v;
  mean /= static_cast<double>(x.size());
  std::vector<double> d(x.size());
  for (std::size_t i = 0; i < x.size(); ++i)
    d[i] = x[i] - mean;
  auto c = lag_sums(d);
  const double c0 = c[0];
  for (auto &v : c)
    v = c0 > 0 ? v / c0 : 0.0;
  return c;
}

AutocorrTime integrated_autocorr_time(const std::vector<double> &rho, double c) {
  AutocorrTime a;
  double tau = 1;
  std::size_t m = 1;
  for (; m < rho.size(); ++m) {
    tau += 2 * rho[m];
    if (static_cast<double>(m) >= c * tau) break;
  }
  a.tau = std::max(tau, 1.0);
  a.window = std::min(m, rho.empty() ? 0 : rho.size() - 1);
  return a;
}

namespace {

// The OLS part of both fits: slope, intercept, their naive errors, r and the residuals. The
// weights w_i = (t_i - tbar)/Sxx give the slope as sum_i w_i y_i.
struct Ols {
  LineFit f;
  std::vector<double> w, e; // slope weights (1 per unit of t^2), residuals (unit of y)
  double sxx = 0;
};

Ols ols(const std::vector<double> &t, const std::vector<double> &y, std::size_t begin,
        std::size_t end) {
  Ols o;
  LineFit &f = o.f;
  if (end > t.size() || end > y.size() || begin > end) throw AnalysisError("fit_line: bad range.");
  f.n = end - begin;
  if (f.n < 3)
    throw AnalysisError("Only " + std::to_string(f.n) +
                        " points in the fit window; a slope with an error needs at least 3. "
                        "Widen the window (--tmin/--tmax) or write output more often.");
  const double *tp = t.data() + begin;
  const double *yp = y.data() + begin;
  if (std::all_of(tp, tp + f.n, [&](double v) { return v == tp[0]; }))
    throw AnalysisError("All times in the fit window are equal; no slope can be fitted.");
  double c0, c1, cov00, cov01, cov11, sumsq;
  const silo::GslStatusScope gsl;
  silo::check_gsl(gsl_fit_linear(tp, 1, yp, 1, f.n, &c0, &c1, &cov00, &cov01, &cov11, &sumsq),
                  "The least-squares line", "check the window (--tmin/--tmax).");
  f.intercept = c0;
  f.slope = c1;
  f.slope_err_ols = std::sqrt(cov11);
  f.intercept_err_ols = std::sqrt(cov00);
  double tbar = 0, ybar = 0;
  for (std::size_t i = 0; i < f.n; ++i) {
    tbar += tp[i];
    ybar += yp[i];
  }
  tbar /= static_cast<double>(f.n);
  ybar /= static_cast<double>(f.n);
  double syy = 0, sxy = 0;
  o.w.resize(f.n);
  o.e.resize(f.n);
  for (std::size_t i = 0; i < f.n; ++i) {
    const double dx = tp[i] - tbar, dy = yp[i] - ybar;
    o.sxx += dx * dx;
    syy += dy * dy;
    sxy += dx * dy;
    o.w[i] = dx;
    o.e[i] = yp[i] - (c0 + c1 * tp[i]);
  }
  for (auto &v : o.w)
    v /= o.sxx;
  f.r = syy > 0 ? sxy / std::sqrt(o.sxx * syy) : 0.0;
  f.residual_rms = std::sqrt(sumsq / static_cast<double>(f.n));
  f.slope_err = f.slope_err_ols;
  return o;
}

// Sets tau_int, window, reliable and slope_err from v, the estimated variance of sum_j z_j over
// `summed` lags of nz terms: v is divided by the first-order bias of `fitted` absorbed
// parameters, and the error is never below the OLS one.
void set_error(LineFit &f, const AutocorrTime &at, double v, std::size_t summed, std::size_t nz,
               int fitted) {
  f.tau_int = at.tau;
  f.window = at.window;
  const double nd = static_cast<double>(nz);
  auto bias = [&](std::size_t lags) {
    return 1.0 - fitted * (2.0 * static_cast<double>(lags) + 1.0) / nd;
  };
  f.reliable = nd >= kMinCorrelationTimes * at.tau && bias(at.window) > 0.5;
  v /= std::max(bias(summed), 0.5);
  f.slope_err = std::max(std::sqrt(std::max(v, 0.0)), f.slope_err_ols);
}

// The variance of sum_j z_j for a stationary noise whose autocorrelation is that of eps (a
// line's residuals): the lag covariances of z summed up to Sokal's window.
void truncated_error(LineFit &f, const std::vector<double> &z, const std::vector<double> &eps,
                     int fitted) {
  const AutocorrTime at = integrated_autocorr_time(autocorrelation(eps));
  const auto cz = lag_sums(z);
  double v = cz[0];
  for (std::size_t k = 1; k <= at.window && k < cz.size(); ++k)
    v += 2 * cz[k];
  set_error(f, at, v, at.window, z.size(), fitted);
}

// The same for eps the increments of a count, which are anticorrelated (sub-Poisson outflow):
// that drives tau below 1 and Sokal's window to a lag or two, before the correlation has died
// out, so the window follows the range of |rho| instead (1 + 2 sum |rho(k)| in place of tau).
// The sum is then a small difference of large terms, and a truncated one swings below zero
// (seen: a 30-time-unit silo window gave -0.04 at lag 15 between +0.10 and +0.13 at lags 10 and
// 17). Bartlett weights keep it >= 0 and smooth; over four windows they still count the
// anticorrelation nearly in full (over one window the errors were 1.2-1.4x too large: 83 %
// coverage for the sub-Poisson test, 68 % over four).
void bartlett_error(LineFit &f, const std::vector<double> &z, const std::vector<double> &eps,
                    int fitted) {
  const auto rho = autocorrelation(eps);
  AutocorrTime at = integrated_autocorr_time(rho);
  std::vector<double> mag(rho.size());
  std::transform(rho.begin(), rho.end(), mag.begin(), [](double r) { return std::fabs(r); });
  at.window = integrated_autocorr_time(mag).window;
  const auto cz = lag_sums(z);
  const std::size_t summed = std::min(4 * at.window, cz.size() - 1);
  double v = cz[0];
  for (std::size_t k = 1; k <= summed; ++k)
    v += 2 * (1.0 - static_cast<double>(k) / static_cast<double>(summed + 1)) * cz[k];
  set_error(f, at, v, summed, z.size(), fitted);
}

} // namespace

LineFit fit_line(const std::vector<double> &t, const std::vector<double> &y, std::size_t begin,
                 std::size_t end) {
  Ols o = ols(t, y, begin, end);
  if (o.f.residual_rms <= 0) { // an exact line: nothing to correct
    o.f.slope_err = 0;
    return o.f;
  }
  std::vector<double> z(o.f.n);
  for (std::size_t i = 0; i < o.f.n; ++i)
    z[i] = o.w[i] * o.e[i];
  truncated_error(o.f, z, o.e, 2);
  return o.f;
}

LineFit fit_count(const std::vector<double> &t, const std::vector<double> &y, std::size_t begin,
                  std::size_t end) {
  Ols o = ols(t, y, begin, end);
  const std::size_t n = o.f.n;
  // increments eps_j = dy_j - b dt_j and their weights v_j = sum_{i >= j} w_i: b - Q = sum v_j
  // eps_j
  std::vector<double> eps(n - 1), z(n - 1);
  double tail = 0;
  for (std::size_t j = n - 1; j >= 1; --j) {
    tail += o.w[j];
    eps[j - 1] = (y[begin + j] - y[begin + j - 1]) - o.f.slope * (t[begin + j] - t[begin + j - 1]);
    z[j - 1] = tail * eps[j - 1];
  }
  bartlett_error(o.f, z, eps, 1);
  return o.f;
}

} // namespace csd
