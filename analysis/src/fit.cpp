#include "csd/fit.h"

#include "csd/errors.h"
#include "silo/gsl_guard.h"

#include <gsl/gsl_cdf.h>
#include <gsl/gsl_fft_halfcomplex.h>
#include <gsl/gsl_fft_real.h>
#include <gsl/gsl_fit.h>
#include <gsl/gsl_statistics_double.h>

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

// Phi(1): +-1 standard deviation of a normal variable holds 68.3 %.
constexpr double kOneSigmaQuantile = 0.8413447460685429;

// fit_ratio keeps the share of the load that follows the count only where its partial slope is
// significant: shrunk as 1 - kShrink var / b^2 (kShrink = 1 is James-Stein; 4 keeps a slope
// from 2 sigma, so that a share lost in the noise of a steady count is not taken for a response).
constexpr double kShrink = 4.0;

// The lag window shared by both estimators: Sokal's rule on |rho| (1 + 2 sum |rho(k)| in place
// of tau), which does not stop at the first negative lobe of an oscillating or anticorrelated
// noise, times four, with Bartlett weights (see bartlett_sum). tau keeps Sokal's rule on rho.
struct LagWindow {
  AutocorrTime at;        // tau from rho, window from |rho|
  std::size_t summed = 0; // lags summed: four windows, at most n - 1
};

LagWindow lag_window(const std::vector<double> &eps, std::size_t nlags) {
  const auto rho = autocorrelation(eps);
  LagWindow lw;
  lw.at = integrated_autocorr_time(rho);
  std::vector<double> mag(rho.size());
  std::transform(rho.begin(), rho.end(), mag.begin(), [](double r) { return std::fabs(r); });
  lw.at.window = integrated_autocorr_time(mag).window;
  lw.summed = std::min(4 * lw.at.window, nlags - 1);
  return lw;
}

// sum over |k| <= m of K(k) c(|k|), Bartlett's kernel K(k) = 1 - |k|/(m+1): >= 0 for any series,
// where a truncated sum of a small difference of large terms swings below zero (seen: a
// 30-time-unit silo window gave -0.04 at lag 15 between +0.10 and +0.13 at lags 10 and 17).
double bartlett_sum(const std::vector<double> &c, std::size_t m) {
  double v = c[0];
  for (std::size_t k = 1; k <= m; ++k)
    v += 2 * (1.0 - static_cast<double>(k) / static_cast<double>(m + 1)) * c[k];
  return v;
}

// Sets tau_int, window and slope_err from v, the estimated variance of sum_j z_j, divided by
// its first-order bias `bias` (the share of the noise's power that the fitted parameters leave
// in the residuals' lag sums); reliable needs kMinCorrelationTimes correlation times and a bias
// `window_bias` at one window above 1/2. The error is never below the OLS one.
void set_error(LineFit &f, const LagWindow &lw, double v, std::size_t nz, double bias,
               double window_bias) {
  f.tau_int = lw.at.tau;
  f.window = lw.at.window;
  f.reliable = static_cast<double>(nz) >= kMinCorrelationTimes * lw.at.tau && window_bias > 0.5;
  v /= std::max(bias, 0.5);
  f.slope_err = std::max(std::sqrt(std::max(v, 0.0)), f.slope_err_ols);
}

// The slope error of a line through a stationary noise (fit_line): z_i = w_i e_i summed as
// above. The load's noise holds a slow part that a fitted line absorbs from its residuals more
// than the usual 1 - 2(2M+1)/N says, so the bias is the exact first-order one of this kernel:
// 1 - B / sum w^2 with B = sum_ij K(i-j) w_i w_j H_ij, H = 1/n + dx_i dx_j / Sxx the hat matrix
// (about 1 - 2.8(2M+1)/N for evenly spaced times). And the estimate is itself noisy (relative
// variance 4M/(3N) for Bartlett), so the error is widened by Student's t with Satterthwaite's
// nu = 3N/(2M) degrees of freedom: +-slope_err is a 68.3 % interval. On the synthetic
// discharges of test_coverage.cpp this covers 65 % where Sokal's window on rho with the usual
// bias covered 61 % (docs/analysis.md).
// e are the residuals, o.e or (fit_ratio) another series' residuals on the same times.
void line_error(LineFit &f, const Ols &o, const std::vector<double> &e) {
  const std::size_t n = o.f.n;
  std::vector<double> z(n), w2(n);
  for (std::size_t i = 0; i < n; ++i) {
    z[i] = o.w[i] * e[i];
    w2[i] = o.w[i] * o.w[i];
  }
  const LagWindow lw = lag_window(e, n);
  const std::size_t m = lw.summed;
  const auto cw = lag_sums(o.w), cw2 = lag_sums(w2);
  const double absorbed =
      bartlett_sum(cw, m) / static_cast<double>(n) + o.sxx * bartlett_sum(cw2, m);
  const double bias = 1.0 - absorbed / cw[0];
  set_error(f, lw, bartlett_sum(lag_sums(z), m), n, bias, bias);
  const double nu =
      3.0 * static_cast<double>(n) / (2.0 * static_cast<double>(std::max<std::size_t>(m, 1)));
  f.slope_err *= gsl_cdf_tdist_Pinv(kOneSigmaQuantile, nu);
}

// The same for eps the increments of a count (fit_count), which are anticorrelated
// (sub-Poisson outflow): over four windows the Bartlett weights still count the anticorrelation
// nearly in full (over one window the errors were 1.2-1.4x too large: 83 % coverage for the
// sub-Poisson test, 68 % over four). One fitted parameter: bias 1 - (2M+1)/N.
void count_error(LineFit &f, const std::vector<double> &z, const std::vector<double> &eps) {
  const LagWindow lw = lag_window(eps, z.size());
  auto bias = [&](std::size_t lags) {
    return 1.0 - (2.0 * static_cast<double>(lags) + 1.0) / static_cast<double>(z.size());
  };
  set_error(f, lw, bartlett_sum(lag_sums(z), lw.summed), z.size(), bias(lw.summed),
            bias(lw.at.window));
}

} // namespace

LineFit fit_line(const std::vector<double> &t, const std::vector<double> &y, std::size_t begin,
                 std::size_t end) {
  Ols o = ols(t, y, begin, end);
  if (o.f.residual_rms <= 0) { // an exact line: nothing to correct
    o.f.slope_err = 0;
    return o.f;
  }
  line_error(o.f, o, o.e);
  return o.f;
}

namespace {
// fit_count's error on the OLS fit o of y[begin, end).
void count_fit(Ols &o, const std::vector<double> &t, const std::vector<double> &y,
               std::size_t begin) {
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
  count_error(o.f, z, eps);
}
} // namespace

LineFit fit_count(const std::vector<double> &t, const std::vector<double> &y, std::size_t begin,
                  std::size_t end) {
  Ols o = ols(t, y, begin, end);
  count_fit(o, t, y, begin);
  return o.f;
}

RatioFit fit_ratio(const std::vector<double> &t, const std::vector<double> &y,
                   const std::vector<double> &c, std::size_t begin, std::size_t end) {
  Ols oy = ols(t, y, begin, end), oc = ols(t, c, begin, end);
  count_fit(oc, t, c, begin);
  const double bc = oc.f.slope;
  if (!(std::fabs(bc) > 0))
    throw AnalysisError(
        "The count does not change over the fit window; the load's rate per "
        "grain out (C_SD) needs grains to leave. Check the window (--tmin/--tmax).");
  RatioFit r;
  r.ratio = oy.f.slope / bc;
  // the partial slope of the load's residuals on the count's (both orthogonal to 1 and t)
  double es = 0, ss = 0;
  for (std::size_t i = 0; i < oy.f.n; ++i) {
    es += oy.e[i] * oc.e[i];
    ss += oc.e[i] * oc.e[i];
  }
  const double bs = ss > 0 ? es / ss : 0.0;
  r.follow = r.ratio != 0 ? bs / r.ratio : 0.0;
  // b_s's own noise (the load's noise along the count's few slow deviations): the HAC sum of
  // its terms s_i u_i / Sss, u = e - b_s s
  double var_bs = 0;
  if (ss > 0) {
    std::vector<double> u(oy.f.n), z(oy.f.n);
    for (std::size_t i = 0; i < u.size(); ++i) {
      u[i] = oy.e[i] - bs * oc.e[i];
      z[i] = oc.e[i] / ss * u[i];
    }
    var_bs = bartlett_sum(lag_sums(z), lag_window(u, u.size()).summed);
  }
  // the share followed: shrunk by its significance, then between none and all of the deviations
  // (a partial slope outside that range is the noise of a few slow deviations, not a response)
  const double shrink = bs != 0 ? std::max(0.0, 1 - kShrink * var_bs / (bs * bs)) : 0.0;
  const double f = std::clamp(shrink * r.follow, 0.0, 1.0);
  // the load's part: fit_line's error of what the load does besides following the count
  std::vector<double> d(oy.f.n);
  double dd = 0;
  for (std::size_t i = 0; i < d.size(); ++i) {
    d[i] = oy.e[i] - f * r.ratio * oc.e[i];
    dd += d[i] * d[i];
  }
  LineFit fd = oy.f;
  fd.slope_err = 0;
  if (dd > 0) {
    fd.slope_err_ols = std::sqrt(dd / (static_cast<double>(d.size()) - 2) / oy.sxx);
    line_error(fd, oy, d);
  }
  // the count's part: its error for the share not followed
  const double share = (1 - f) * r.ratio * oc.f.slope_err;
  r.ratio_err = std::hypot(fd.slope_err, share) / std::fabs(bc);
  if (!std::isfinite(r.ratio) || !std::isfinite(r.ratio_err))
    throw AnalysisError("The load-per-grain ratio over the fit window is not finite; the values "
                        "in the file are too large for a line fit: check the columns.");
  return r;
}

double batch_rate_err(const std::vector<double> &t, const std::vector<double> &y, std::size_t begin,
                      std::size_t end, std::size_t batches) {
  if (end > t.size() || end > y.size() || begin > end)
    throw AnalysisError("batch_rate_err: bad range.");
  const std::size_t span = end - begin - (end > begin ? 1 : 0); // intervals in the window
  if (batches < 2 || span < 2 * batches)
    throw AnalysisError("Batch means need at least 2 batches of 2 intervals each; the window has " +
                        std::to_string(span) + " intervals for " + std::to_string(batches) +
                        " batches.");
  std::vector<double> rate(batches);
  for (std::size_t k = 0; k < batches; ++k) {
    const std::size_t a = begin + k * span / batches, b = begin + (k + 1) * span / batches;
    rate[k] = (y[b] - y[a]) / (t[b] - t[a]);
  }
  const double sd = gsl_stats_sd(rate.data(), 1, batches);
  return sd / std::sqrt(static_cast<double>(batches)) *
         gsl_cdf_tdist_Pinv(kOneSigmaQuantile, static_cast<double>(batches - 1));
}

} // namespace csd
