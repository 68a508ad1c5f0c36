// Q_drift (csd/run.h): the change of the outflow rate from the window's start to its end,
// relative to Q, and the diagnostic that calls such a discharge not steady.
#include "csd/errors.h"
#include "csd/fit.h"
#include "csd/replicas.h"
#include "csd/run.h"

#include <gsl/gsl_cdf.h>
#include <gtest/gtest.h>

#include <cmath>

namespace {

// A count at a rate q0 + q1 t, exact (no noise), t = 0 .. 100 by 0.1, no load column.
csd::Series falling_rate(double q0, double q1) {
  csd::Series s;
  s.source = "drift";
  s.has_force = false;
  for (int i = 0; i <= 1000; ++i) {
    const double t = 0.1 * i;
    s.t.push_back(t);
    s.grains.push_back(q0 * t + 0.5 * q1 * t * t);
    s.M.push_back(s.grains.back() * s.mass_per_grain);
    s.lines.push_back(static_cast<std::size_t>(i) + 3);
  }
  return s;
}

csd::WindowOptions whole() {
  csd::WindowOptions o;
  o.tmin = 0;
  o.tmax = 100;
  return o;
}

} // namespace

// The rate falls from 10 to 8: Q is the rate at the window's middle, 9, and the drift
// -2 / 9 exactly (an exact quadratic count: each interval's rate is the rate at its midpoint).
TEST(Drift, ExactFallingRate) {
  const csd::RunResult r = csd::analyse_run(falling_rate(10, -0.02), whole(), {});
  EXPECT_NEAR(r.Q(), 9, 1e-9);
  EXPECT_NEAR(r.Q_drift, -2.0 / 9, 1e-9);
  EXPECT_LT(r.Q_drift_err, 1e-12); // round-off only: the rates lie on a line
  EXPECT_NE(r.window.diagnostic.find("changes by -22 +- 0 % from the window's start to its end"),
            std::string::npos)
      << r.window.diagnostic;
  EXPECT_NE(r.window.diagnostic.find("not steady"), std::string::npos);
  const csd::RunRow row = csd::to_row(r);
  EXPECT_EQ(row.Q_drift, r.Q_drift);
}

// A change below steady_drift (10 %) is no diagnostic; a constant rate has no drift at all.
TEST(Drift, SteadyEnoughIsNoDiagnostic) {
  const csd::RunResult small = csd::analyse_run(falling_rate(10, -0.008), whole(), {});
  EXPECT_NEAR(small.Q_drift, -0.8 / 9.6, 1e-9);
  EXPECT_EQ(small.window.diagnostic.find("not steady"), std::string::npos)
      << small.window.diagnostic;
  const csd::RunResult flat = csd::analyse_run(falling_rate(10, 0), whole(), {});
  EXPECT_NEAR(flat.Q_drift, 0, 1e-12);
  EXPECT_EQ(flat.window.diagnostic.find("not steady"), std::string::npos);
  EXPECT_EQ(small.rate_slow, 0); // a steady discharge's errors are the noise's alone
  EXPECT_EQ(flat.rate_slow, 0);
}

// Batch means of an exact quadratic count: the quarters of t = 0 .. 100 have the rates at their
// midpoints, 9.75, 9.25, 8.75 and 8.25 for q = 10 - 0.02 t; their sd is 0.5 sqrt(5/3), and the
// error of the mean is sd / 2 times Student's t(3) at 84.13 %.
TEST(Drift, BatchRateErrorOfAnExactCount) {
  const csd::Series s = falling_rate(10, -0.02);
  const double expected =
      0.5 * std::sqrt(5.0 / 3.0) / 2 * gsl_cdf_tdist_Pinv(0.8413447460685429, 3);
  EXPECT_NEAR(csd::batch_rate_err(s.t, s.grains, 0, s.t.size(), 4), expected, 1e-12);
  // halves at 9.5 and 8.5: sd / sqrt(2) = 0.5, and t(1) is Cauchy's tan(pi (p - 1/2))
  EXPECT_NEAR(csd::batch_rate_err(s.t, s.grains, 0, s.t.size(), 2),
              0.5 * std::tan(M_PI * (0.8413447460685429 - 0.5)), 1e-12);
  EXPECT_THROW(csd::batch_rate_err(s.t, s.grains, 0, 6, 4), csd::AnalysisError);
}

// A non-steady discharge: Q's error is the batch-means one (the larger), |dF/dt| carries the
// same relative slow error in quadrature with its noise, and C_SD's error has none of it. The
// load falls as 100 - 0.3 M(t) exactly, so C_SD = 0.3 (g = 1).
TEST(Drift, SlowErrorWidensTheRatesNotCsd) {
  csd::Series s = falling_rate(10, -0.02);
  s.has_force = true;
  for (double m : s.M)
    s.F.push_back(100 - 0.3 * m);
  const csd::RunResult r = csd::analyse_run(s, whole(), {});
  const double noise_q = csd::fit_count(s.t, s.grains, 0, s.t.size()).slope_err;
  const double noise_f = csd::fit_line(s.t, s.F, 0, s.t.size()).slope_err;
  const double eb = csd::batch_rate_err(s.t, s.grains, 0, s.t.size(), 4);
  ASSERT_GT(eb, noise_q); // else this series tests nothing
  EXPECT_NEAR(r.rate_slow, std::sqrt(eb * eb - noise_q * noise_q) / 9, 1e-12);
  EXPECT_NEAR(r.flow.slope_err, eb, 1e-12);
  EXPECT_NEAR(r.force.slope_err, std::hypot(noise_f, r.rate_slow * 0.3 * 9 * s.mass_per_grain),
              1e-12);
  EXPECT_NE(r.window.diagnostic.find("the errors of Q and dF/dt hold the rate's slow change"),
            std::string::npos)
      << r.window.diagnostic;
  const csd::RunRow row = csd::to_row(r);
  EXPECT_EQ(row.rate_slow, r.rate_slow);
  EXPECT_NEAR(row.dFdt_err_noise(), noise_f, 1e-12);
  EXPECT_NEAR(row.Q_mass_err_noise(), noise_q * s.mass_per_grain, 1e-12);
  // the load follows every grain out: the ratio is exact (fit_ratio), C_SD's error round-off
  EXPECT_NEAR(row.load_follow, 1.0, 1e-9);
  const csd::RunCsd c = csd::run_csd(row);
  EXPECT_NEAR(c.csd, 0.3, 1e-9);
  EXPECT_LT(c.err, 1e-9);
  // a row without csd_rel_err (an older table): the noise errors of both rates in quadrature
  csd::RunRow old = row;
  old.csd_rel_err = old.load_follow = std::nan("");
  const csd::RunCsd co = csd::run_csd(old);
  EXPECT_NEAR(co.csd, 0.3, 1e-9);
  EXPECT_NEAR(co.err, 0.3 * std::hypot(noise_f / (0.3 * 9 * s.mass_per_grain), noise_q / 9), 1e-9);
}
