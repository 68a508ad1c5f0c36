// Q_drift (csd/run.h): the change of the outflow rate from the window's start to its end,
// relative to Q, and the diagnostic that calls such a discharge not steady.
#include "csd/run.h"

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
}
