// The 2d Beverloo fit of Q_no(W): exact recovery, the error bars against the scatter of fits to
// noisy data, grouping the no-obstacle runs by W, and the refusals.
#include "csd/beverloo.h"
#include "csd/errors.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace {

double beverloo(double C, double k, double W) {
  return C * std::pow(W - k, 1.5);
}

} // namespace

TEST(Beverloo, ExactPointsAreRecoveredExactly) {
  const double C = 0.83, k = 1.37;
  std::vector<csd::BeverlooPoint> p;
  for (double W : {4.0, 6.0, 10.0})
    p.push_back({W, beverloo(C, k, W), 0.01 * beverloo(C, k, W), 1});
  const auto f = csd::fit_beverloo(p);
  EXPECT_NEAR(f.C, C, 1e-10);
  EXPECT_NEAR(f.k, k, 1e-10);
  EXPECT_NEAR(f.chi2, 0.0, 1e-16);
  EXPECT_EQ(f.ndof, 1u);
  EXPECT_GT(f.C_err, 0.0);
  EXPECT_GT(f.corr, 0.5) << "a larger k needs a larger C to keep Q: C and k are correlated";
}

// Five widths with 2 % errors: over 2000 noisy data sets the spread of the fitted C and k must
// match the errors from the error bars (the chi2/ndof scaling undone) within 10 % (the sampling
// error of a standard deviation over 2000 sets is 1.6 %; the rest is the model's nonlinearity).
TEST(Beverloo, ErrorsMatchTheScatterOfFits) {
  const double C = 0.83, k = 1.37;
  std::mt19937_64 rng(5);
  std::normal_distribution<double> g(0, 1);
  const int sets = 2000;
  double sc = 0, sc2 = 0, sk = 0, sk2 = 0, ec = 0, ek = 0;
  for (int s = 0; s < sets; ++s) {
    std::vector<csd::BeverlooPoint> p;
    for (double W : {4.0, 5.0, 6.0, 8.0, 10.0}) {
      const double q = beverloo(C, k, W), e = 0.02 * q;
      p.push_back({W, q + e * g(rng), e, 1});
    }
    const auto f = csd::fit_beverloo(p);
    sc += f.C, sc2 += f.C * f.C, sk += f.k, sk2 += f.k * f.k;
    // the errors from the error bars alone (undo the Birge scaling)
    const double unscale = f.chi2 > f.ndof ? std::sqrt(f.ndof / f.chi2) : 1.0;
    ec += f.C_err * unscale, ek += f.k_err * unscale;
  }
  const double sdC = std::sqrt(sc2 / sets - std::pow(sc / sets, 2));
  const double sdk = std::sqrt(sk2 / sets - std::pow(sk / sets, 2));
  EXPECT_NEAR(ec / sets / sdC, 1.0, 0.10);
  EXPECT_NEAR(ek / sets / sdk, 1.0, 0.10);
  EXPECT_NEAR(sc / sets, C, 3 * sdC / std::sqrt(sets) + 0.002);
}

TEST(Beverloo, NoObstacleRunsAreGroupedByWidth) {
  std::vector<csd::RunRow> runs(4);
  runs[0].meta = {"none", 6, 0, 1}, runs[0].Q = 10.0, runs[0].Q_err = 0.1;
  runs[1].meta = {"none", 6, 0, 2}, runs[1].Q = 11.0, runs[1].Q_err = 0.2;
  runs[2].meta = {"circle", 6, 3, 1}, runs[2].Q = 5.0, runs[2].Q_err = 0.1; // not Q_no
  runs[3].meta = {"none", 10, 0, 1}, runs[3].Q = 25.0, runs[3].Q_err = 0.5;
  const auto p = csd::qno_points(runs);
  ASSERT_EQ(p.size(), 2u);
  EXPECT_EQ(p[0].W, 6.0);
  EXPECT_EQ(p[0].runs, 2u);
  EXPECT_NEAR(p[0].Q, (10.0 / 0.01 + 11.0 / 0.04) / (1 / 0.01 + 1 / 0.04), 1e-12);
  EXPECT_NEAR(p[0].Q_err, 1.0 / std::sqrt(1 / 0.01 + 1 / 0.04), 1e-12);
  EXPECT_EQ(p[1].W, 10.0);
}

TEST(Beverloo, RefusesWhatItCannotFit) {
  std::vector<csd::BeverlooPoint> one = {{6, 10, 0.1, 1}, {6, 10.2, 0.1, 1}};
  try {
    csd::fit_beverloo(one);
    FAIL() << "one width was fitted";
  } catch (const csd::AnalysisError &e) {
    EXPECT_NE(std::string(e.what()).find("two exit widths at least; got 1"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(csd::fit_beverloo({{4, 10, 0.0, 1}, {6, 12, 0.1, 1}}), csd::AnalysisError);
  EXPECT_THROW(csd::fit_beverloo({{4, 12, 0.1, 1}, {6, 10, 0.1, 1}}), csd::AnalysisError);
  EXPECT_THROW(csd::qno_points({}), csd::AnalysisError);
}
