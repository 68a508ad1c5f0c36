// C_SD fits: through the origin with errors in both variables, and the free-intercept check.
#include "csd/csdfit.h"
#include "csd/errors.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

TEST(CsdFit, ExactDataGiveExactSlope) {
  std::vector<csd::XYPoint> p;
  for (double x : {5.0, 8.0, 12.0, 20.0})
    p.push_back({x, 0.01 * x, 0.353 * x, 0.05});
  const auto f = csd::fit_through_origin(p);
  EXPECT_NEAR(f.slope, 0.353, 1e-10);
  EXPECT_NEAR(f.chi2, 0, 1e-16);
  for (double r : f.residuals)
    EXPECT_NEAR(r, 0, 1e-10);
  const auto y = csd::fit_york(p);
  EXPECT_NEAR(y.slope, 0.353, 1e-9);
  EXPECT_NEAR(y.intercept, 0, 1e-9);
}

// With only y errors the ML slope is the weighted mean sum(w x y)/sum(w x^2) and its error
// 1/sqrt(sum w x^2): an analytic check of the minimiser and of the curvature error.
TEST(CsdFit, YErrorsOnlyMatchWeightedLeastSquares) {
  const std::vector<csd::XYPoint> p = {{1, 0, 0.4, 0.1}, {2, 0, 0.7, 0.1}, {3, 0, 1.1, 0.2}};
  double sxy = 0, sxx = 0;
  for (const auto &q : p) {
    sxy += q.x * q.y / (q.sy * q.sy);
    sxx += q.x * q.x / (q.sy * q.sy);
  }
  const auto f = csd::fit_through_origin(p);
  EXPECT_NEAR(f.slope, sxy / sxx, 1e-12);
  EXPECT_NEAR(f.slope_err_stat, 1 / std::sqrt(sxx), 1e-6);
}

// Synthetic runs with known C_SD = 0.32 and errors in both Q (1 %) and |dF/dt| (15 %): over 500
// sets of 12 runs the pulls (C - 0.32)/sigma must have mean 0 +- 0.15 and spread 1 +- 0.1 (the
// scatter of those moments over 500 sets is 0.045 and 0.03; the errors-in-variables ML slope
// also has a known small-sample bias, ~0.1 sigma here with 10 % x errors), and the 1-sigma
// interval must cover the truth in 68 % +- 6 %. Our Q errors are ~1 %; the 10 % case checks
// that the x errors are really used.
TEST(CsdFit, KnownCsdIsRecoveredWithHonestErrors) {
  for (double relx : {0.01, 0.10}) {
    std::mt19937_64 rng(relx > 0.05 ? 7 : 8);
    std::normal_distribution<double> g(0, 1);
    std::uniform_real_distribution<double> uq(3, 30);
    const double C = 0.32;
    const int sets = 500;
    double sum = 0, sum2 = 0;
    int covered = 0;
    for (int s = 0; s < sets; ++s) {
      std::vector<csd::XYPoint> p;
      for (int i = 0; i < 12; ++i) {
        const double x = uq(rng), y = C * x;
        const double sx = relx * x, sy = 0.15 * y;
        p.push_back({x + sx * g(rng), sx, y + sy * g(rng), sy});
      }
      const auto f = csd::fit_through_origin(p);
      const double pull = (f.slope - C) / f.slope_err_stat;
      sum += pull;
      sum2 += pull * pull;
      covered += std::fabs(f.slope - C) < f.slope_err_stat;
    }
    const double mean = sum / sets, sd = std::sqrt(sum2 / sets - mean * mean);
    EXPECT_NEAR(mean, 0, 0.15) << "x errors " << relx;
    EXPECT_NEAR(sd, 1, 0.1) << "x errors " << relx;
    EXPECT_NEAR(double(covered) / sets, 0.683, 0.06) << "x errors " << relx;
  }
}

TEST(CsdFit, ScatterBeyondErrorsInflatesError) {
  // Points far off the line for their error bars: chi2/ndof >> 1 scales the error up.
  const std::vector<csd::XYPoint> p = {{1, 0, 0.5, 0.01}, {2, 0, 0.4, 0.01}, {3, 0, 1.4, 0.01}};
  const auto f = csd::fit_through_origin(p);
  EXPECT_GT(f.chi2 / static_cast<double>(f.ndof), 10);
  EXPECT_NEAR(f.slope_err, f.slope_err_stat * std::sqrt(f.chi2 / f.ndof), 1e-12);
}

TEST(CsdFit, FreeInterceptFindsAKnownLine) {
  std::vector<csd::XYPoint> p;
  for (double x : {1.0, 2.0, 4.0, 7.0})
    p.push_back({x, 0.1, 0.5 + 0.25 * x, 0.1});
  const auto y = csd::fit_york(p);
  EXPECT_NEAR(y.slope, 0.25, 1e-9);
  EXPECT_NEAR(y.intercept, 0.5, 1e-9);
  EXPECT_GT(y.slope_err, 0);
}

TEST(CsdFit, Errors) {
  EXPECT_THROW(csd::fit_through_origin({}), csd::AnalysisError);
  try {
    csd::fit_through_origin({{1, 0, 1, 0}});
    FAIL();
  } catch (const csd::AnalysisError &e) {
    EXPECT_NE(std::string(e.what()).find("standard errors"), std::string::npos);
  }
  try {
    csd::fit_york({{1, 0.1, 1, 0.1}, {2, 0.1, 2, 0.1}});
    FAIL();
  } catch (const csd::AnalysisError &e) {
    EXPECT_NE(std::string(e.what()).find("at least 3"), std::string::npos);
  }
}

TEST(CsdFit, GroupsRunsByShape) {
  std::vector<csd::RunRow> rows;
  auto add = [&](const char *shape, double Q, double dfdt) {
    csd::RunRow r;
    r.meta.shape = shape;
    r.Q = Q;
    r.Q_err = 0.01 * Q;
    r.dFdt = -dfdt;
    r.dFdt_err = 0.1 * dfdt;
    r.source = shape;
    r.tmin = 0, r.tmax = 100; // 800-2000 grains in the window: none left out
    rows.push_back(r);
  };
  add("circle", 10, 0.36 * 10 * csd::kGrainMass);
  add("none", 12, 0);
  add("triangle", 8, 0.28 * 8 * csd::kGrainMass);
  add("circle", 20, 0.36 * 20 * csd::kGrainMass);
  const auto fits = csd::fit_by_shape(rows);
  ASSERT_EQ(fits.size(), 2u);
  EXPECT_EQ(fits[0].shape, "circle");
  EXPECT_EQ(fits[0].sources.size(), 2u);
  EXPECT_NEAR(fits[0].origin.slope, 0.36, 1e-9);
  EXPECT_NEAR(fits[1].origin.slope, 0.28, 1e-9);
  // g enters as |dF/dt| = g C Q: with g = 2 the same data mean half the C_SD.
  EXPECT_NEAR(csd::fit_by_shape(rows, 2.0)[0].origin.slope, 0.18, 1e-9);
}
