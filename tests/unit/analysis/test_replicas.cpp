// Replica spreads: the pull of a replica about the plain mean, with the mean's own error taken
// out, and the grouping of runs into scenes.
#include "csd/replicas.h"

#include "helpers.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <sstream>
#include <stdexcept>

using csdtest::expect_error;

// Three replicas 1, 2, 3 with errors 1: residuals -1, 0, 1, each of variance 1 - 1/3 about the
// mean, so the pulls' mean square is (1.5 + 0 + 1.5) / 3 = 1 exactly.
TEST(Spread, EqualErrorsExact) {
  const auto s = csd::spread({1, 2, 3}, {1, 1, 1});
  EXPECT_EQ(s.n, 3u);
  EXPECT_DOUBLE_EQ(s.mean, 2);
  EXPECT_DOUBLE_EQ(s.sd, 1);
  EXPECT_DOUBLE_EQ(s.err_median, 1);
  EXPECT_DOUBLE_EQ(s.pull_sd, 1);
  EXPECT_DOUBLE_EQ(s.pull_sd_err, 1 / std::sqrt(6.0));
  EXPECT_DOUBLE_EQ(s.excess_sd, 0); // sd^2 = 1 = mean error^2: nothing beyond the errors
  EXPECT_DOUBLE_EQ(csd::spread({1, 2, 3}, {0.6, 0.6, 0.6}).excess_sd, 0.8); // 1 - 0.36 = 0.64
  // errors twice too large: pulls half as wide
  EXPECT_DOUBLE_EQ(csd::spread({1, 2, 3}, {2, 2, 2}).pull_sd, 0.5);
  EXPECT_DOUBLE_EQ(csd::spread({1, 2, 3, 4}, {1, 3, 2, 5}).err_median, 2.5);
}

// Gaussian replicas with unequal errors that are right: the mean of pull_sd^2 over many sets is
// 1. 20000 sets of 5; the tolerance is 4 standard errors of that mean (estimated from the sets).
TEST(Spread, RightErrorsGivePullOne) {
  const std::vector<double> err{0.5, 1, 1, 2, 3};
  std::mt19937_64 rng(7);
  std::normal_distribution<double> g(0, 1);
  const int sets = 20000;
  double m = 0, m2 = 0;
  for (int k = 0; k < sets; ++k) {
    std::vector<double> x;
    for (double e : err)
      x.push_back(10 + e * g(rng));
    const double p2 = std::pow(csd::spread(x, err).pull_sd, 2);
    m += p2 / sets;
    m2 += p2 * p2 / sets;
  }
  const double se = std::sqrt((m2 - m * m) / sets);
  EXPECT_NEAR(m, 1.0, 4 * se) << "se " << se;
}

TEST(Spread, BadInputsAreRefused) {
  expect_error<std::invalid_argument>([] { csd::spread({1}, {1}); }, {"at least 2 replicas"});
  expect_error<std::invalid_argument>([] { csd::spread({1, 2}, {1}); }, {"differ in number"});
  expect_error<std::invalid_argument>(
      [] {
        csd::spread({1, 2}, {1, 0});
      },
      {"Replica 2", "positive and finite"});
}

// Per-run C_SD = |dF/dt| / (g Q_mass), relative errors added in quadrature.
TEST(Replicas, RunCsdAndGrouping) {
  auto row = [](const std::string &shape, double L, double dfdt, double tmax) {
    csd::RunRow r;
    r.source = shape + std::to_string(L) + "_" + std::to_string(dfdt);
    r.meta = {shape, 6, L, 1};
    r.Q = 10, r.Q_err = 0.3, r.dFdt = dfdt, r.dFdt_err = 0.4, r.tmin = 0, r.tmax = tmax;
    return r;
  };
  const auto c = csd::run_csd(row("circle", 8, -2, 100));
  const double q = 10 * csd::kGrainMass;
  EXPECT_DOUBLE_EQ(c.csd, 2 / q);
  EXPECT_DOUBLE_EQ(c.err, 2 / q * std::hypot(0.2, 0.03));
  std::vector<csd::RunRow> runs{row("circle", 8, -2, 100),   row("circle", 8, -2.2, 100),
                                row("circle", 8, -1.8, 100), row("circle", 8, -9, 5),
                                row("triangle", 8, -2, 100), row("triangle", 8, -2, 100),
                                row("none", 8, 0, 100)};
  runs.back().has_force = false;
  // the 5-time-unit run (50 grains) is left out as by the C_SD fit; the triangle has 2 runs
  const auto sets = csd::replica_sets(runs);
  ASSERT_EQ(sets.size(), 1u);
  EXPECT_EQ(sets[0].shape, "circle");
  EXPECT_EQ(sets[0].sources.size(), 3u);
  EXPECT_DOUBLE_EQ(sets[0].dFdt.mean, -2);
  EXPECT_DOUBLE_EQ(sets[0].csd.mean, (2 + 2.2 + 1.8) / 3 / q);
  EXPECT_EQ(csd::replica_sets(runs, 1.0, {}, 2).size(), 2u);
  // Q_drift unknown in one replica: unknown for the set; known in all: their mean, sd/sqrt(n)
  EXPECT_TRUE(std::isnan(sets[0].Q_drift));
  runs[0].Q_drift = -0.1, runs[1].Q_drift = -0.2, runs[2].Q_drift = -0.3;
  const auto drifting = csd::replica_sets(runs);
  EXPECT_DOUBLE_EQ(drifting[0].Q_drift, -0.2);
  EXPECT_DOUBLE_EQ(drifting[0].Q_drift_err, 0.1 / std::sqrt(3.0));
  std::ostringstream md;
  csd::write_replicas_markdown(md, drifting);
  EXPECT_NE(md.str().find("| -0.20 +- 0.06 |"), std::string::npos) << md.str();
}

// Pooled pulls weight each set's pull_sd^2 by its runs: a set of 3 runs with pull_sd 1 (the
// exact case above) and one of 4 runs with pull_sd p give sqrt((3 * 1 + 4 p^2) / 7).
TEST(Replicas, PooledPulls) {
  csd::ReplicaSet a, b;
  a.Q = a.dFdt = a.csd = csd::spread({1, 2, 3}, {1, 1, 1});
  b.Q = b.dFdt = b.csd = csd::spread({1, 2, 3, 4}, {0.5, 0.5, 0.5, 0.5});
  b.Q = csd::spread({1, 2, 3, 4}, {5, 5, 5, 5});
  const double pb = b.csd.pull_sd, pq = b.Q.pull_sd;
  const auto p = csd::pooled_pulls({a, b});
  EXPECT_EQ(p.sets, 2u);
  EXPECT_EQ(p.runs, 7u);
  EXPECT_DOUBLE_EQ(p.csd, std::sqrt((3 + 4 * pb * pb) / 7));
  EXPECT_DOUBLE_EQ(p.dFdt, p.csd);
  EXPECT_DOUBLE_EQ(p.Q, std::sqrt((3 + 4 * pq * pq) / 7));
  EXPECT_DOUBLE_EQ(p.csd_err, p.csd / std::sqrt(14.0));
  EXPECT_GT(pb, 1.5); // errors too small: the pooled pull is above 1
  expect_error<std::invalid_argument>([] { csd::pooled_pulls({}); }, {"at least one"});
}

// The C_SD pulls pooled by the runs' reliable flag: values 1, 2, 3 with errors 1 (mean 2) have
// the residuals -1, 0, 1 and each the variance 1 (1 - 2/3) + 3/9 = 2/3, so the pulls are
// -sqrt(3/2), 0, sqrt(3/2); the unreliable runs (1st and 3rd) pool to sqrt(3/2), the reliable
// one to 0.
TEST(Replicas, PullsByReliability) {
  csd::ReplicaSet a;
  a.csd = csd::spread({1, 2, 3}, {1, 1, 1});
  ASSERT_EQ(a.csd.pulls.size(), 3u);
  EXPECT_DOUBLE_EQ(a.csd.pulls[0], -std::sqrt(1.5));
  a.reliable = {false, true, false};
  const auto p = csd::pulls_by_reliability({a});
  EXPECT_EQ(p.unreliable_runs, 2u);
  EXPECT_EQ(p.reliable_runs, 1u);
  EXPECT_DOUBLE_EQ(p.unreliable, std::sqrt(1.5));
  EXPECT_DOUBLE_EQ(p.unreliable_err, std::sqrt(1.5) / 2);
  EXPECT_DOUBLE_EQ(p.reliable, 0);
}

// The chance of a pull sd in a range with right errors, against chi-square quantiles: the pull
// sd^2 (n - 1) is chi-square with n - 1 degrees of freedom, whose median at 9 dof is 8.3428.
TEST(Replicas, PullSdChanceIsChiSquare) {
  EXPECT_NEAR(csd::pull_sd_chance(10, 0, std::sqrt(8.342832692 / 9)), 0.5, 1e-8);
  EXPECT_NEAR(csd::pull_sd_chance(10, 0, 1e6), 1.0, 1e-12);
  // 2 replicas: 1 dof, P(|z| < 1) = 0.6827
  EXPECT_NEAR(csd::pull_sd_chance(2, 0, 1), 0.682689492, 1e-8);
  EXPECT_LT(csd::pull_sd_chance(10, 0.8, 1.25), csd::pull_sd_chance(30, 0.8, 1.25));
  EXPECT_THROW(csd::pull_sd_chance(1, 0.8, 1.25), std::invalid_argument);
  EXPECT_THROW(csd::pull_sd_chance(10, 1.25, 0.8), std::invalid_argument);
}
