#include "csd/fit.h"

#include "csd/errors.h"

#include <gsl/gsl_errno.h>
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
  gsl_fft_real_radix2_transform(buf.data(), 1, m);
  // Halfcomplex layout: buf[0] = re0, buf[k] = re_k, buf[m-k] = im_k, buf[m/2] = re_{m/2}.
  buf[0] = buf[0] * buf[0];
  buf[m / 2] = buf[m / 2] * buf[m / 2];
  for (std::size_t k = 1; k < m / 2; ++k) {
    buf[k] = buf[k] * buf[k] + buf[m - k] * buf[m - k];
    buf[m - k] = 0;
  }
  gsl_fft_halfcomplex_radix2_inverse(buf.data(), 1, m);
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

LineFit fit_line(const std::vector<double> &t, const std::vector<double> &y, std::size_t begin,
                 std::size_t end) {
  LineFit f;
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
  gsl_fit_linear(tp, 1, yp, 1, f.n, &c0, &c1, &cov00, &cov01, &cov11, &sumsq);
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
  double sxx = 0, syy = 0, sxy = 0;
  std::vector<double> e(f.n), z(f.n);
  for (std::size_t i = 0; i < f.n; ++i) {
    const double dx = tp[i] - tbar, dy = yp[i] - ybar;
    sxx += dx * dx;
    syy += dy * dy;
    sxy += dx * dy;
    e[i] = yp[i] - (c0 + c1 * tp[i]);
    z[i] = dx * e[i];
  }
  f.r = syy > 0 ? sxy / std::sqrt(sxx * syy) : 0.0;
  f.residual_rms = std::sqrt(sumsq / static_cast<double>(f.n));
  if (sumsq <= 0) { // an exact line: nothing to correct
    f.slope_err = 0;
    return f;
  }
  const auto at = integrated_autocorr_time(autocorrelation(e));
  f.tau_int = at.tau;
  f.window = at.window;
  const auto cz = lag_sums(z);
  double v = cz[0];
  for (std::size_t k = 1; k <= at.window && k < cz.size(); ++k)
    v += 2 * cz[k];
  const double nd = static_cast<double>(f.n);
  const double bias = 1.0 - 2.0 * (2.0 * static_cast<double>(at.window) + 1.0) / nd;
  f.reliable = nd >= kMinCorrelationTimes * at.tau && bias > 0.5;
  v = v / (sxx * sxx) / std::max(bias, 0.5);
  f.slope_err = std::max(std::sqrt(std::max(v, 0.0)), f.slope_err_ols);
  return f;
}

} // namespace csd
