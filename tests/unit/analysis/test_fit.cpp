// Straight-line fits: exact recovery, white noise, the coverage of the autocorrelation-
// corrected error for AR(1) noise (the case the force series is in), and for cumulative counts
// (the discharged grains: Poisson, sub-Poisson and bursty increments).
#include "csd/errors.h"
#include "csd/fit.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

namespace {

std::vector<double> ramp(std::size_t n, double dt) {
  std::vector<double> t(n);
  for (std::size_t i = 0; i < n; ++i)
    t[i] = static_cast<double>(i) * dt;
  return t;
}

// Stationary AR(1) noise u_i = phi u_{i-1} + eps_i, unit innovations.
std::vector<double> ar1(std::size_t n, double phi, std::mt19937_64 &rng) {
  std::normal_distribution<double> g(0, 1);
  std::vector<double> u(n);
  u[0] = g(rng) / std::sqrt(1 - phi * phi);
  for (std::size_t i = 1; i < n; ++i)
    u[i] = phi * u[i - 1] + g(rng);
  return u;
}

TEST(Fit, ExactLineIsRecoveredExactly) {
  const auto t = ramp(50, 0.1);
  std::vector<double> y(t.size());
  for (std::size_t i = 0; i < t.size(); ++i)
    y[i] = 3.0 - 2.5 * t[i];
  const auto f = csd::fit_line(t, y);
  EXPECT_NEAR(f.slope, -2.5, 1e-12);
  EXPECT_NEAR(f.intercept, 3.0, 1e-12);
  EXPECT_NEAR(f.r, -1.0, 1e-12);
  EXPECT_LT(f.slope_err, 1e-12);
}

TEST(Fit, SubrangeUsesOnlyItsPoints) {
  const auto t = ramp(100, 1.0);
  std::vector<double> y(t.size());
  for (std::size_t i = 0; i < t.size(); ++i)
    y[i] = i < 50 ? 1.0 * t[i] : 50.0 + 4.0 * (t[i] - 50);
  EXPECT_NEAR(csd::fit_line(t, y, 50, 100).slope, 4.0, 1e-12);
  EXPECT_NEAR(csd::fit_line(t, y, 0, 50).slope, 1.0, 1e-12);
}

// White noise: the corrected error must agree with the naive one (both are right), and the
// slope lies within 4 sigma (a 6e-5 chance of failing for a correct fit).
TEST(Fit, WhiteNoiseErrorsMatchNaive) {
  std::mt19937_64 rng(11);
  std::normal_distribution<double> g(0, 0.5);
  const auto t = ramp(4000, 0.01);
  std::vector<double> y(t.size());
  for (std::size_t i = 0; i < t.size(); ++i)
    y[i] = 1.0 + 0.7 * t[i] + g(rng);
  const auto f = csd::fit_line(t, y);
  EXPECT_NEAR(f.slope, 0.7, 4 * f.slope_err);
  // The HAC window over white noise is ~5 lags: the estimate scatters ~10 % around the truth.
  EXPECT_NEAR(f.slope_err / f.slope_err_ols, 1.0, 0.2);
  EXPECT_LT(f.tau_int, 1.3);
}

TEST(Fit, TooFewPointsSaysSo) {
  const std::vector<double> t = {0, 1}, y = {0, 1};
  try {
    csd::fit_line(t, y);
    FAIL() << "no exception";
  } catch (const csd::AnalysisError &e) {
    EXPECT_NE(std::string(e.what()).find("needs at least 3"), std::string::npos) << e.what();
  }
}

TEST(Fit, AutocorrelationOfAr1) {
  std::mt19937_64 rng(5);
  const double phi = 0.9;
  const auto u = ar1(200000, phi, rng);
  const auto rho = csd::autocorrelation(u);
  // 200000 samples, tau ~ 19: the standard error of rho(1) is ~0.002.
  EXPECT_NEAR(rho[1], phi, 0.01);
  EXPECT_NEAR(rho[5], std::pow(phi, 5), 0.02);
  const auto at = csd::integrated_autocorr_time(rho);
  EXPECT_NEAR(at.tau, (1 + phi) / (1 - phi), 0.1 * (1 + phi) / (1 - phi));
}

struct CoverageCase {
  double phi;
  std::size_t n;
};

class Ar1Coverage : public ::testing::TestWithParam<CoverageCase> {};

// Over 1000 seeds the 1-sigma interval must cover the true slope in 68.3 % +- 5 % of them. The
// binomial scatter of the coverage over 1000 seeds is 1.5 %, so +- 5 % leaves room for the
// estimator's own small-sample bias (runs with ~100 correlation times). The naive OLS error
// must cover far less (it ignores the correlation): below 40 %.
TEST_P(Ar1Coverage, OneSigmaCoversTrueSlope) {
  const auto [phi, n] = GetParam();
  const double slope = -0.5;
  const auto t = ramp(n, 0.1);
  std::mt19937_64 rng(static_cast<unsigned long>(phi * 1000) + n);
  const int seeds = 1000;
  int covered = 0, covered_ols = 0;
  for (int s = 0; s < seeds; ++s) {
    const auto u = ar1(n, phi, rng);
    std::vector<double> y(n);
    for (std::size_t i = 0; i < n; ++i)
      y[i] = 2.0 + slope * t[i] + u[i];
    const auto f = csd::fit_line(t, y);
    covered += std::fabs(f.slope - slope) < f.slope_err;
    covered_ols += std::fabs(f.slope - slope) < f.slope_err_ols;
  }
  const double cov = double(covered) / seeds, cov_ols = double(covered_ols) / seeds;
  EXPECT_NEAR(cov, 0.683, 0.05) << "phi " << phi << " n " << n;
  EXPECT_LT(cov_ols, 0.40) << "phi " << phi;
}

// N / tau = 105, 128, 100: the regime of a 50-150 time-unit window sampled every 0.05-0.2.
INSTANTIATE_TEST_SUITE_P(Phi, Ar1Coverage,
                         ::testing::Values(CoverageCase{0.9, 2000}, CoverageCase{0.95, 5000},
                                           CoverageCase{0.99, 20000}),
                         [](const ::testing::TestParamInfo<CoverageCase> &i) {
                           return "phi" + std::to_string(int(std::lround(i.param.phi * 100))) +
                                  "_n" + std::to_string(i.param.n);
                         });

// A cumulative count at mean rate `rate` sampled every dt: increments of a Poisson process, of
// a sub-Poisson one (a Poisson draw minus 0.3 of each of the two before, plus their mean:
// rho(1), rho(2) = -0.18, -0.25 and a long-time Fano factor 0.16, close to the silo's measured
// -0.27, -0.26 and 0.11-0.15 at W = 6 d), or of a bursty one (AR(1) with phi 0.8 about the
// mean). Returns the count at each sample.
enum class Increments { Poisson, SubPoisson, Bursty };

std::vector<double> count_series(std::size_t n, double rate, double dt, Increments kind,
                                 std::mt19937_64 &rng) {
  std::poisson_distribution<int> pois(rate * dt);
  std::normal_distribution<double> g(0, std::sqrt(rate * dt));
  std::vector<double> m(n);
  double c = 0, prev = pois(rng), prev2 = pois(rng), u = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double draw = pois(rng);
    if (kind == Increments::Poisson) c += draw;
    if (kind == Increments::SubPoisson) c += draw - 0.3 * (prev + prev2) + 0.6 * rate * dt;
    if (kind == Increments::Bursty) c += rate * dt + (u = 0.8 * u + g(rng));
    prev2 = prev, prev = draw;
    m[i] = c;
  }
  return m;
}

class CountCoverage : public ::testing::TestWithParam<Increments> {};

// A window of 150 time units sampled every 0.1 at 10 grains per time unit (the paper's scene).
// Over 1000 seeds the count fit's 1-sigma interval must cover the true rate in 68.3 % +- 5 %
// (binomial scatter 1.5 %). fit_line's error, which treats the count's residuals as a
// stationary noise, must cover far less (below 40 %): it is several times too small.
TEST_P(CountCoverage, OneSigmaCoversTrueRate) {
  const std::size_t n = 1500;
  const double rate = 10.0;
  const auto t = ramp(n, 0.1);
  std::mt19937_64 rng(11 + static_cast<unsigned long>(GetParam()));
  const int seeds = 1000;
  int covered = 0, covered_line = 0, reliable = 0;
  for (int s = 0; s < seeds; ++s) {
    const auto m = count_series(n, rate, 0.1, GetParam(), rng);
    const auto f = csd::fit_count(t, m, 0, n);
    const auto fl = csd::fit_line(t, m);
    EXPECT_EQ(f.slope, fl.slope); // the same OLS slope, another error
    covered += std::fabs(f.slope - rate) < f.slope_err;
    covered_line += std::fabs(fl.slope - rate) < fl.slope_err;
    reliable += f.reliable;
  }
  EXPECT_NEAR(double(covered) / seeds, 0.683, 0.05) << double(covered_line) / seeds;
  EXPECT_LT(double(covered_line) / seeds, 0.40) << double(covered) / seeds;
  EXPECT_EQ(reliable, seeds) << "short-correlated increments: the error is reliable";
}

std::string increments_name(const ::testing::TestParamInfo<Increments> &i) {
  static const char *const names[] = {"Poisson", "SubPoisson", "Bursty"};
  return names[static_cast<int>(i.param)];
}

INSTANTIATE_TEST_SUITE_P(Kinds, CountCoverage,
                         ::testing::Values(Increments::Poisson, Increments::SubPoisson,
                                           Increments::Bursty),
                         increments_name);

TEST(Fit, EvenCountIsAnExactLine) {
  const auto t = ramp(50, 0.1);
  std::vector<double> m(50);
  for (std::size_t i = 0; i < m.size(); ++i)
    m[i] = 3.0 * static_cast<double>(i); // 30 grains per time unit, no scatter
  const auto f = csd::fit_count(t, m, 0, m.size());
  EXPECT_NEAR(f.slope, 30.0, 1e-12);
  EXPECT_LT(f.slope_err, 1e-12); // round-off only
}

} // namespace

// A load F = 30 - k x + noise over a Poisson count at 10 grains per time unit, or slowing from
// 12 to 6 grains per time unit over the window (as the flow past a low obstacle does), with x the
// mean flow's count (the load follows the time only) or the count itself (the load follows every
// grain out); the noise AR(1) with phi 0.9 and innovations of sd 8, which make the load's slope
// error about the count's times k: the harder case, where neither error is negligible (in the
// silo's runs the count's is the smaller). 400 time units sampled every 0.1: ~200 correlation
// times, where fit_line's own error holds its 68 % (Ar1Coverage).
enum class Load { FollowsMeanFlow, FollowsCount, SlowingFollowsCount };
const char *const load_names[] = {"FollowsMeanFlow", "FollowsCount", "SlowingFollowsCount"};

class RatioCoverage : public ::testing::TestWithParam<Load> {};

// Over 1000 seeds fit_ratio's 1-sigma interval must cover the true ratio -k in 68.3 % +- 5 %
// (binomial scatter 1.5 %, and the slope errors' own small-sample bias), except where the load
// follows a steady count: there the share that follows is measured on the count's few slow
// deviations and mostly shrunk away (kept from 2 sigma), so the error leans to the independent
// one's, and the coverage must lie from 63.3 % to 88 % (measured: 86 %). The two slope errors
// combined in quadrature, as if independent, cover the ratio in far more of the seeds where the
// load follows the count (above 95 %), and for the slowing flow's curvature in nearly all (above 99
// %).
TEST_P(RatioCoverage, OneSigmaCoversTrueRatio) {
  const std::size_t n = 4000;
  const double dt = 0.1, k = 0.2;
  const auto t = ramp(n, dt);
  std::mt19937_64 rng(29 + static_cast<unsigned long>(GetParam()));
  const int seeds = 1000;
  int covered = 0, covered_quad = 0;
  std::vector<double> follow;
  for (int s = 0; s < seeds; ++s) {
    std::vector<double> m(n), y(n);
    double c = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const double rate =
          GetParam() == Load::SlowingFollowsCount ? 12.0 - 6.0 * double(i) / double(n) : 10.0;
      c += std::poisson_distribution<int>(rate * dt)(rng);
      m[i] = c;
    }
    const auto u = ar1(n, 0.9, rng);
    for (std::size_t i = 0; i < n; ++i) {
      const double x = GetParam() == Load::FollowsMeanFlow ? 10.0 * t[i] : m[i];
      y[i] = 30.0 - k * x + 8.0 * u[i];
    }
    const auto r = csd::fit_ratio(t, y, m, 0, n);
    const auto fy = csd::fit_line(t, y), fm = csd::fit_count(t, m, 0, n);
    EXPECT_NEAR(r.ratio, fy.slope / fm.slope, 1e-12 * std::fabs(r.ratio));
    const double quad =
        std::fabs(r.ratio) * std::hypot(fy.slope_err / fy.slope, fm.slope_err / fm.slope);
    covered += std::fabs(r.ratio + k) < r.ratio_err;
    covered_quad += std::fabs(r.ratio + k) < quad;
    follow.push_back(r.follow);
  }
  const double cov = double(covered) / seeds, cov_quad = double(covered_quad) / seeds;
  std::printf("[coverage] ratio, %s: fit_ratio %d of %d, quadrature %d\n",
              load_names[static_cast<int>(GetParam())], covered, seeds, covered_quad);
  if (GetParam() == Load::FollowsCount) {
    EXPECT_GT(cov, 0.633) << "quadrature " << cov_quad;
    EXPECT_LT(cov, 0.88) << "quadrature " << cov_quad;
  } else {
    EXPECT_NEAR(cov, 0.683, 0.05) << "quadrature " << cov_quad;
  }
  // the measured share that follows: its mean within 3 standard errors of the truth
  double mean = 0, var = 0;
  for (double f : follow)
    mean += f / seeds;
  for (double f : follow)
    var += (f - mean) * (f - mean) / (seeds - 1);
  const double truth = GetParam() == Load::FollowsMeanFlow ? 0.0 : 1.0;
  EXPECT_NEAR(mean, truth, 3 * std::sqrt(var / seeds));
  if (GetParam() != Load::FollowsMeanFlow) {
    EXPECT_GT(cov_quad, GetParam() == Load::SlowingFollowsCount ? 0.99 : 0.95) << cov;
  }
}

std::string load_name(const ::testing::TestParamInfo<Load> &i) {
  return load_names[static_cast<int>(i.param)];
}

INSTANTIATE_TEST_SUITE_P(Kinds, RatioCoverage,
                         ::testing::Values(Load::FollowsMeanFlow, Load::FollowsCount,
                                           Load::SlowingFollowsCount),
                         load_name);

TEST(Fit, RatioOfAConstantCountSaysSo) {
  const auto t = ramp(50, 0.1);
  const std::vector<double> m(50, 7.0), y(t);
  try {
    csd::fit_ratio(t, y, m, 0, t.size());
    FAIL() << "a count that does not change must be refused";
  } catch (const csd::AnalysisError &e) {
    EXPECT_NE(std::string(e.what()).find("count does not change"), std::string::npos) << e.what();
  }
}
