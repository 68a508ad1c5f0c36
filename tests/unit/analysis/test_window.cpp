// Automatic steady window on synthetic discharges with a known start-up, clog and end of the
// linear load decrease.
#include "csd/errors.h"
#include "csd/run.h"
#include "csd/window.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace {

// Outflow rate ramps 0 -> q over [0, ramp], is steady after, stops at t_clog; the load
// decreases at rate k until t_flat, then stays; AR(1) noise of size noise on the force.
csd::Series discharge(double q, double ramp, double t_clog, double k, double t_flat, double noise,
                      unsigned seed, double t_end = 100, double dt = 0.05) {
  csd::Series s;
  s.source = "synthetic";
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g(0, noise);
  double u = 0;
  for (double t = 0; t <= t_end + 1e-9; t += dt) {
    const double tt = std::min(t, t_clog);
    const double n = tt < ramp ? 0.5 * q * tt * tt / ramp : q * (tt - 0.5 * ramp);
    u = 0.9 * u + g(rng);
    s.t.push_back(t);
    s.grains.push_back(std::floor(n));
    s.M.push_back(std::floor(n) * csd::kGrainMass);
    s.F.push_back(-k * std::min(t, t_flat) + u);
    s.lines.push_back(s.t.size());
  }
  return s;
}

} // namespace

TEST(Window, DropsStartupAndStopsAtClog) {
  const auto s = discharge(10, 5, 60, 2, 1e9, 0.5, 1);
  const auto w = csd::find_window(s, {}, 1900);
  // Bins hold >= 25 grains (2.5 time units at Q = 10): the start is found to within a bin.
  EXPECT_GT(w.tmin, 2.5);
  EXPECT_LT(w.tmin, 7.5);
  // 575 of 1900 grains out: 1325 left, more than 0.25 of them
  EXPECT_TRUE(w.clogged);
  EXPECT_EQ(w.end_reason.rfind("clog: no outflow for 5 after t = 60", 0), 0u) << w.end_reason;
  EXPECT_NE(w.end_reason.find(", 1325 grains left"), std::string::npos) << w.end_reason;
  // The last grain leaves just before t = 60.
  EXPECT_NEAR(w.tmax, 60, 0.2);
  const auto r = csd::analyse_span(s, w, {});
  EXPECT_NEAR(r.flow.slope, 10, 0.05); // floor() of the count: +-1 grain over 50 time units
}

// The same stall with few grains left is the silo running empty, not a clog; with the count
// unknown (a title without ngrains) it is neither.
TEST(Window, AStallWithFewGrainsLeftIsAnEmptySilo) {
  const auto s = discharge(10, 5, 60, 2, 1e9, 0.5, 1);
  const auto empty = csd::find_window(s, {}, 700); // 125 left, at most 175
  EXPECT_FALSE(empty.clogged);
  EXPECT_EQ(empty.end_reason.rfind("the silo ran empty: no outflow for 5 after t = 60", 0), 0u)
      << empty.end_reason;
  EXPECT_NE(empty.end_reason.find(", 125 grains left (at most 0.25 of 700)"), std::string::npos)
      << empty.end_reason;
  const auto unknown = csd::find_window(s, {}, 0);
  EXPECT_FALSE(unknown.clogged);
  EXPECT_NE(unknown.end_reason.find("the grain count is unknown"), std::string::npos)
      << unknown.end_reason;
  EXPECT_EQ(unknown.tmax, empty.tmax);
  csd::WindowOptions o;
  o.empty_frac = 0.1; // 125 left of 700 is more than 70: a clog
  EXPECT_TRUE(csd::find_window(s, o, 700).clogged);
}

TEST(Window, EndsWhereTheLoadStopsDecreasing) {
  const auto s = discharge(10, 2, 1e9, 2, 70, 0.5, 2);
  const auto w = csd::find_window(s, {}, 0);
  EXPECT_FALSE(w.clogged);
  EXPECT_NEAR(w.tmax, 70, 1.0);
  EXPECT_NE(w.end_reason.find("stops being linear"), std::string::npos);
  EXPECT_NE(w.end_reason.find("no surface height"), std::string::npos) << w.end_reason;
  const auto r = csd::analyse_span(s, w, {});
  EXPECT_NEAR(r.force.slope, -2, 3 * r.force.slope_err);
}

// With the free surface measured, the window ends where it comes down to surface_stop above the
// obstacle (here 40 - 0.5 t reaches 2 at t = 76), not where the noisy load bends (t = 60): the
// bend is named, as a diagnostic, with its time.
TEST(Window, MeasuredSurfaceEndsTheWindow) {
  auto s = discharge(10, 2, 1e9, 2, 60, 0.5, 2);
  for (double t : s.t)
    s.surface.push_back(40 - 0.5 * t);
  const auto w = csd::find_window(s, {}, 0);
  // the first sample at or below the stop height ends it: within one output interval (0.05; the
  // synthetic times accumulate round-off)
  EXPECT_NEAR(w.tmax, 76, 0.05 + 1e-9);
  EXPECT_NE(w.end_reason.find("free surface comes down to 2"), std::string::npos) << w.end_reason;
  EXPECT_NE(w.diagnostic.find("F(t) bends at t = 6"), std::string::npos) << w.diagnostic;
  csd::WindowOptions o;
  o.surface_stop = 10; // 40 - 0.5 t = 10 at t = 60
  EXPECT_NEAR(csd::find_window(s, o, 0).tmax, 60, 0.05 + 1e-9);
  // a straight load: no bend to report
  auto straight = discharge(10, 2, 1e9, 2, 1e9, 0.5, 3);
  straight.surface = s.surface;
  EXPECT_EQ(csd::find_window(straight, {}, 0).diagnostic, "");
}

// A load that stays level for 20 time units after the opening, then falls: the window still
// starts where the outflow is steady (the count), and the diagnostic names the load's start.
TEST(Window, LoadStartUpIsNamedNotCut) {
  auto s = discharge(10, 2, 1e9, 2, 1e9, 0.5, 5);
  for (std::size_t i = 0; i < s.t.size(); ++i) {
    s.F[i] = -2 * std::max(0.0, s.t[i] - 20) + (s.F[i] + 2 * s.t[i]); // same noise, level start
    s.surface.push_back(60 - 0.5 * s.t[i]);
  }
  const auto w = csd::find_window(s, {}, 0);
  EXPECT_LT(w.tmin, 5.0);
  EXPECT_NE(w.diagnostic.find("starts to fall linearly only at t = "), std::string::npos)
      << w.diagnostic;
  const double at = std::stod(w.diagnostic.substr(w.diagnostic.find("only at t = ") + 12));
  EXPECT_NEAR(at, 20, 2.0); // within the broken line's resolution on this noise
}

TEST(Window, StraightLoadIsNotCut) {
  const auto s = discharge(10, 2, 1e9, 2, 1e9, 0.5, 3);
  const auto w = csd::find_window(s, {}, 0);
  EXPECT_EQ(w.end, s.t.size());
  EXPECT_EQ(w.end_reason, "end of the data");
}

TEST(Window, UserWindowWins) {
  const auto s = discharge(10, 5, 60, 2, 1e9, 0.5, 4);
  csd::WindowOptions o;
  o.tmin = 20;
  o.tmax = 80; // beyond the clog: the user's choice is kept
  const auto w = csd::find_window(s, o, 0);
  EXPECT_NEAR(w.tmin, 20, 1e-9);
  EXPECT_NEAR(w.tmax, 80, 1e-9);
  EXPECT_FALSE(w.clogged);
}

TEST(Window, EmptyUserWindow) {
  const auto s = discharge(10, 5, 60, 2, 1e9, 0.5, 5);
  csd::WindowOptions o;
  o.tmin = 200;
  try {
    csd::find_window(s, o, 0);
    FAIL();
  } catch (const csd::AnalysisError &e) {
    EXPECT_NE(std::string(e.what()).find("fewer than the 3"), std::string::npos) << e.what();
  }
}

TEST(Window, ClogBeforeAnyWindowHasNoOutflow) {
  const auto s = discharge(10, 5, 10, 2, 1e9, 0.5, 6);
  csd::WindowOptions o;
  o.tmin = 30;
  try {
    csd::find_window(s, o, 0);
    FAIL();
  } catch (const csd::AnalysisError &e) {
    EXPECT_NE(std::string(e.what()).find("no grain flows out"), std::string::npos) << e.what();
  }
}

// Without an obstacle the window ends where the emptying silo's flow slows down: 12 grains per
// time unit until t = 100, then 1 until the last grain at t = 140.
TEST(Window, EndsWhereTheOutflowSlowsDown) {
  csd::Series s;
  s.source = "synthetic";
  s.has_force = false;
  std::mt19937_64 rng(3);
  std::poisson_distribution<int> fast(12 * 0.1), slow(1 * 0.1);
  double n = 0;
  for (int i = 0; i <= 1400; ++i) {
    const double t = 0.1 * i;
    if (i > 0) n += t <= 100 ? fast(rng) : slow(rng);
    s.t.push_back(t);
    s.grains.push_back(n);
    s.M.push_back(n * csd::kGrainMass);
    s.F.push_back(0);
    s.lines.push_back(s.t.size());
  }
  const auto w = csd::find_window(s, {}, 0);
  EXPECT_NEAR(w.tmax, 100, 2.0);
  EXPECT_NE(w.end_reason.find("outflow slows down"), std::string::npos) << w.end_reason;
  const auto r = csd::analyse_span(s, w, {});
  EXPECT_NEAR(r.flow.slope, 12, 3 * r.flow.slope_err);
  csd::WindowOptions off;
  off.detect_break = false;
  EXPECT_GT(csd::find_window(s, off, 0).tmax, 130) << "--no-break keeps the tail";
}
