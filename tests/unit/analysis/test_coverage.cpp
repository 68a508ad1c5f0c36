// Issue 14: does `csd run`'s 1-sigma error cover the truth in 68.3 % of discharges, with the
// automatic window (csd/window.h) and with the window set by hand to the true steady span?
// Synthetic discharges with a known Q and dF/dt (synthetic_discharge.h: start-ups, Poisson
// outflow, correlated load noise, the surface rule's end, the load's bend and the slowing
// outflow after it) go through the whole of csd::analyse_run with the default WindowOptions.
//
// Tolerance: with N independent series the measured coverage scatters binomially about the
// true one with sd sqrt(0.683 * 0.317 / N) = 0.0147 for N = 1000; a coverage within 3 of those
// (0.683 +- 0.044) is accepted, so a correct error fails this test in ~0.3 % of seed sets, and an
// error 15 % too small (coverage ~0.61) fails it. The seeds are fixed (14000 + i, chosen before
// the run, for issue 14), so the test is repeatable. Each test prints its measured coverages.
#include "synthetic_discharge.h"

#include "csd/run.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

namespace {

constexpr int kSeries = 1000;
constexpr double kTarget = 0.683; // P(|x| <= 1 sigma) for a Gaussian
const double kTolerance = 3 * std::sqrt(kTarget * (1 - kTarget) / kSeries);

struct Coverage {
  int n = 0, Q = 0, dFdt = 0, drift = 0; // drift: Q_drift's error covers 0 (a steady flow)
  double tmin = 0, tmax = 0;             // mean window, time units
  double q() const { return double(Q) / n; }
  double f() const { return double(dFdt) / n; }
};

// Runs kSeries discharges of spec through analyse_run with the default (automatic) window and
// with the window set to the true steady span [t_steady, t_end].
std::pair<Coverage, Coverage> measure(const csdtest::DischargeSpec &spec) {
  Coverage a, h;
  csd::WindowOptions hand;
  hand.tmin = spec.t_steady;
  hand.tmax = spec.t_end();
  for (int i = 0; i < kSeries; ++i) {
    std::mt19937_64 rng(14000 + i);
    const csd::Series s = csdtest::synthetic_discharge(spec, rng);
    for (auto [c, opt] : {std::pair{&a, csd::WindowOptions{}}, std::pair{&h, hand}}) {
      const csd::RunResult r = csd::analyse_run(s, opt, {});
      ++c->n;
      c->Q += std::fabs(r.Q() - spec.Q) <= r.Q_err();
      c->dFdt += std::fabs(r.force.slope - spec.dFdt) <= r.force.slope_err;
      c->drift += std::fabs(r.Q_drift) <= r.Q_drift_err;
      c->tmin += r.window.tmin / kSeries;
      c->tmax += r.window.tmax / kSeries;
    }
  }
  return {a, h};
}

void report(const char *what, const Coverage &a, const Coverage &h) {
  const std::string msg = std::string(what) + ": N = " + std::to_string(kSeries) +
                          ", automatic window (mean t = " + std::to_string(a.tmin) + " .. " +
                          std::to_string(a.tmax) + "): Q covered in " + std::to_string(a.Q) +
                          ", dF/dt in " + std::to_string(a.dFdt) + "; hand window: Q " +
                          std::to_string(h.Q) + ", dF/dt " + std::to_string(h.dFdt);
  std::printf("[coverage] %s\n", msg.c_str());
  ::testing::Test::RecordProperty("coverage", msg);
}

// The noise the real series have (see synthetic_discharge.h), measured once per process.
const csdtest::DischargeSpec kRealistic{};
const std::pair<Coverage, Coverage> &realistic() {
  static const auto r = measure(kRealistic);
  return r;
}

// The same discharge with only a short-correlated load noise: AR(1), phi = 0.65 per 0.1 (a
// correlation time of 0.23 time units), sd 70 like the real residuals.
csdtest::DischargeSpec short_correlated() {
  csdtest::DischargeSpec p;
  p.sd_fast = 70;
  p.sd_osc = 0;
  p.sd_slow = 0;
  return p;
}

} // namespace

// The window rule: the count's start-up is over at t = 3 and the load's by t ~ 6 (its
// overshoot is 0.3 % of the load there), the surface reaches 2 d at t_end = 116.7. The automatic
// window may start in the start-up (bins of 25 grains, 2.5 time units: the first bin of the ramp
// passes the 3-sigma test about half the time), which costs nothing (the start-up's net load
// deviation is ~+6 force x time units, a bias of ~0.003 on dF/dt); its end must be the surface's.
TEST(Coverage, AutomaticWindowIsTheSteadySpan) {
  const auto &[a, h] = realistic();
  report("window", a, h);
  EXPECT_LT(a.tmin, 3.0);
  // the measured surface scatters by 0.12 d (0.4 time units at 0.3 d per time unit)
  EXPECT_NEAR(a.tmax, kRealistic.t_end(), 0.5);
}

// Q: Poisson outflow of 10 grains per time unit; the count's error (fit_count) must cover the
// true rate with both windows.
TEST(Coverage, FlowRate) {
  const auto &[a, h] = realistic();
  report("Q, realistic noise", a, h);
  EXPECT_NEAR(a.q(), kTarget, kTolerance) << "automatic window: " << a.q();
  EXPECT_NEAR(h.q(), kTarget, kTolerance) << "hand window: " << h.q();
}

// Q_drift, the change of the outflow rate over the window, is 0 over the steady span of a
// Poisson outflow at a constant rate; its error must cover 0 there (the automatic window may
// start in the ramp, where the rate does change).
TEST(Coverage, FlowDriftOfASteadyFlow) {
  const auto &[a, h] = realistic();
  const double c = double(h.drift) / h.n;
  std::printf("[coverage] Q_drift, hand window: 0 covered in %d of %d\n", h.drift, h.n);
  EXPECT_NEAR(c, kTarget, kTolerance) << "hand window: " << c;
}

// dF/dt with a short-correlated load noise: the automatic window and the slope error are right.
TEST(Coverage, LoadSlopeShortCorrelatedNoise) {
  const auto [a, h] = measure(short_correlated());
  report("dF/dt, short-correlated noise", a, h);
  EXPECT_NEAR(a.f(), kTarget, kTolerance) << "automatic window: " << a.f();
  EXPECT_NEAR(h.f(), kTarget, kTolerance) << "hand window: " << h.f();
}

// dF/dt with the real series' noise: a fast part, a damped oscillation of period 2 time units
// and a slow part (sd 10, correlation time 5 time units: 2 % of the variance, but 37 % of the
// long-run variance that sets the slope's error). The case that decided fit_line's estimator:
// Sokal's window on rho stops at the oscillation's first negative lobe (~14 samples) and missed
// the slow part (606 and 571 of 1000 covered, automatic and hand window); fit_line now sums over
// four of Sokal's windows on |rho| with Bartlett weights, the kernel's exact first-order bias and
// a Student-t factor (measured 2026-12-16: 664 and 653).
TEST(Coverage, LoadSlopeRealisticNoise) {
  const auto &[a, h] = realistic();
  report("dF/dt, realistic noise", a, h);
  EXPECT_NEAR(a.f(), kTarget, kTolerance) << "automatic window: " << a.f();
  EXPECT_NEAR(h.f(), kTarget, kTolerance) << "hand window: " << h.f();
}
