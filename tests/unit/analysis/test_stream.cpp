// The streaming reader (csd/stream.h): exact up to max_rows, binned beyond, with bounded memory.
#include "csd/avetime.h"
#include "csd/errors.h"
#include "csd/run.h"
#include "csd/stream.h"

#include "helpers.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <stdexcept>
#include <string>

using csdtest::data;
using csdtest::expect_error;
using csdtest::TempFile;

namespace {

void expect_same_series(const csd::Series &a, const csd::Series &b) {
  EXPECT_EQ(a.t, b.t);
  EXPECT_EQ(a.grains, b.grains);
  EXPECT_EQ(a.M, b.M);
  EXPECT_EQ(a.F, b.F);
  EXPECT_EQ(a.surface, b.surface);
  EXPECT_EQ(a.lines, b.lines);
  EXPECT_EQ(a.force_sign, b.force_sign);
  EXPECT_EQ(a.has_force, b.has_force);
  EXPECT_EQ(a.mass_per_grain, b.mass_per_grain);
}

csd::Series old_path(const std::string &path, const csd::SeriesOptions &opt = {}) {
  return csd::make_series(csd::merge_blocks(csd::read_avetime(path)), opt, path);
}

const char *kHeader = "# Time-averaged data for fix series; SiloCSD scene shape=circle W=6 L=3\n"
                      "# TimeStep v_time f_out[1] f_out[2] f_obs[2] v_hsurf\n";

// A discharge of `rows` rows dt apart (time unit): Poisson outflow at q grains per time unit
// after a linear start-up over [0, ramp], an obstacle force column -(f0 - k t) + AR(1) noise
// (rho = phi per row, standard deviation sigma; force unit), and a free surface falling
// linearly from h0 to 0 at t_empty (d).
std::string discharge_file(std::size_t rows, double dt, unsigned seed) {
  const double q = 11, ramp = 3, k = 2.1, f0 = 400, phi = 0.95, sigma = 20, h0 = 37;
  const double t_empty = rows * dt * 0.9;
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g(0, 1);
  std::string out = kHeader;
  out.reserve(rows * 64);
  double count = 0, u = 0;
  char line[160];
  for (std::size_t i = 0; i < rows; ++i) {
    const double t = static_cast<double>(i) * dt;
    const double rate = q * std::min(1.0, t / ramp) * (t < t_empty ? 1.0 : 0.0);
    if (i > 0) count += std::poisson_distribution<long>(rate * dt)(rng);
    u = phi * u + sigma * std::sqrt(1 - phi * phi) * g(rng);
    const double h = std::max(0.0, h0 * (1 - t / t_empty));
    std::snprintf(line, sizeof line, "%zu %.10g %.0f %.10g %.10g %.10g\n", i, t, count,
                  count * csd::kGrainMass, -(f0 - k * t) + u, h);
    out += line;
  }
  return out;
}

} // namespace

// Below max_rows: what read_avetime + merge_blocks + make_series give, to the bit.
TEST(Stream, ShortFileIsReadAsBefore) {
  const auto s = csd::read_series(data("series.txt"), {});
  EXPECT_FALSE(s.binned);
  EXPECT_EQ(s.rows, 6001u);
  EXPECT_EQ(s.series.rows_per_point, 1u);
  expect_same_series(s.series, old_path(data("series.txt")));
  EXPECT_NE(s.title.find("Time-averaged data"), std::string::npos);
}

// max_rows = 0 sends every file through the row-by-row checks and the bins; below max_bins
// rows a bin is one row, so the series and the analysis must equal the exact ones: the
// streaming checks (repeats, t0, force sign) do what make_series does.
TEST(Stream, BinsOfOneRowAreTheRows) {
  csd::BinningOptions bin;
  bin.max_rows = 0;
  const auto s = csd::read_series(data("series.txt"), {}, 0, bin);
  EXPECT_TRUE(s.binned);
  EXPECT_EQ(s.series.rows_per_point, 1u);
  const auto exact = old_path(data("series.txt"));
  expect_same_series(s.series, exact);
  const auto a = csd::to_row(csd::analyse_run(s.series, {}, {}));
  const auto b = csd::to_row(csd::analyse_run(exact, {}, {}));
  EXPECT_EQ(a.Q, b.Q);
  EXPECT_EQ(a.Q_err, b.Q_err);
  EXPECT_EQ(a.dFdt, b.dFdt);
  EXPECT_EQ(a.dFdt_err, b.dFdt_err);
  EXPECT_EQ(a.n, b.n);
  // appended runs (a repeated junction step) and --t0 / --force-sign, through both paths
  TempFile tf(std::string(kHeader) + "0 0 0 0 -5 30\n10 1 2 1.04 -4 29\n20 2 3 1.57 -3.5 28\n" +
              kHeader + "20 2 3 1.57 -3.5 28\n30 3 5 2.61 -3 27\n40 4 8 4.18 -2 26\n");
  csd::SeriesOptions opt;
  opt.t0 = 1;
  opt.force_sign = 1;
  const auto m = csd::read_series(tf.path(), opt, 0, bin);
  expect_same_series(m.series, old_path(tf.path(), opt));
  EXPECT_EQ(m.series.t.size(), 4u);
}

// A vector-mode row through both paths.
TEST(Stream, VectorRowIsSelectedAsBefore) {
  csd::SeriesOptions opt;
  opt.dt = 1e-4;
  opt.count = "TimeStep"; // a column that never decreases
  opt.force = "c_fobs";
  csd::BinningOptions bin;
  bin.max_rows = 0;
  const auto s = csd::read_series(data("vector.txt"), opt, 2, bin);
  const std::string p = data("vector.txt");
  const auto exact =
      csd::make_series(csd::select_row(csd::merge_blocks(csd::read_avetime(p)), 2, p), opt, p);
  expect_same_series(s.series, exact);
  expect_error<csd::ParseError>([&] { csd::read_series(p, opt, 9, bin); },
                                {"no vector row number 9"});
}

// The binned reader keeps the checks: time going backwards is still an error at its line.
TEST(Stream, BinnedReaderKeepsTheChecks) {
  csd::BinningOptions bin;
  bin.max_rows = 2;
  TempFile back(std::string(kHeader) + "0 0 0 0 -5 30\n10 1 2 1.04 -4 29\n20 2 3 1.57 -3.5 28\n" +
                "30 3 5 2.61 -3 27\n25 2.5 5 2.61 -3 27\n");
  expect_error<csd::ParseError>([&] { csd::read_series(back.path(), {}, 0, bin); },
                                {":7:", "time goes backwards", "line 6"});
  TempFile down(std::string(kHeader) + "0 0 0 0 -5 30\n10 1 2 1.04 -4 29\n20 2 3 1.57 -3.5 28\n" +
                "30 3 1 2.61 -3 27\n");
  expect_error<csd::ParseError>([&] { csd::read_series(down.path(), {}, 0, bin); },
                                {":6:", "decreases"});
  TempFile few(std::string(kHeader) + "0 0 0 0 -5 30\n10 1 2 1.04 -4 29\n10 1 2 1.04 -4 29\n" +
               "10 1 2 1.04 -4 29\n");
  expect_error<csd::AnalysisError>([&] { csd::read_series(few.path(), {}, 0, bin); },
                                   {"only 2 output rows"});
}

TEST(Stream, BadBinningOptionsAreRefused) {
  csd::BinningOptions bin;
  bin.max_bins = 15;
  expect_error<std::invalid_argument>([&] { csd::check_binning(bin); },
                                      {"max_bins = 15", "even number of at least 16"});
  expect_error<std::invalid_argument>([&] { csd::SeriesBinner b(8); }, {"max_bins = 8"});
}

// Memory does not hold rows: a million rows end up in at most max_bins bins of 2^k rows each,
// whose means lie on the rows' line (an exact line stays exact).
TEST(Stream, BinCountStaysBounded) {
  const std::size_t max_bins = 1024, rows = 1000000;
  csd::SeriesBinner b(max_bins);
  std::size_t most = 0;
  for (std::size_t i = 0; i < rows; ++i) {
    const double t = 1e-3 * static_cast<double>(i);
    b.add(t, 11 * t, -2 * t, 37 - 0.2 * t, i + 3);
    most = std::max(most, b.bins());
  }
  EXPECT_LE(most, max_bins);
  EXPECT_GE(b.bins(), max_bins / 2);
  EXPECT_EQ(b.rows(), rows);
  EXPECT_EQ(b.rows_per_bin(), 1024u); // 2^k with rows / 2^k <= max_bins
  const auto s = b.series("line", csd::kGrainMass, -1, true, true);
  ASSERT_EQ(s.t.size(), b.bins());
  EXPECT_EQ(s.lines.front(), 3u);
  EXPECT_EQ(s.lines[1], 3u + 1024u);
  for (std::size_t k = 0; k < s.t.size(); ++k) {
    EXPECT_NEAR(s.grains[k], 11 * s.t[k], 1e-9 * (1 + s.grains[k]));
    EXPECT_NEAR(s.F[k], 2 * s.t[k], 1e-9 * (1 + s.F[k])); // F = force_sign * load
    EXPECT_NEAR(s.surface[k], 37 - 0.2 * s.t[k], 1e-9);
  }
  // a file of 250 000 rows read with the defaults: no more points than max_bins
  TempFile tf(discharge_file(250000, 1e-3, 3));
  const auto r = csd::read_series(tf.path(), {});
  EXPECT_TRUE(r.binned);
  EXPECT_EQ(r.rows, 250000u);
  EXPECT_LE(r.series.t.size(), csd::BinningOptions{}.max_bins);
  EXPECT_EQ(r.series.rows_per_point, 16u); // 250 000 / 16 <= 16384 bins
}

// A long synthetic discharge analysed binned gives the Q and dF/dt of the exact analysis.
// Tolerance: a tenth of their own standard errors. Binning replaces the rows of a bin by their
// mean (the OLS slope over bin means differs from the slope over the rows only through the rows'
// spread inside bins, 1/12500 of the series here) and moves each end of the window by less than
// a bin; both change the slopes by far less than their statistical error (seen: 0.0003 and
// 0.014 of it), and a tenth of it is a difference no use of Q or dF/dt can see.
TEST(Stream, LongSeriesBinnedMatchesExact) {
  TempFile tf(discharge_file(200000, 1e-3, 5));
  csd::BinningOptions exact_bins;
  exact_bins.max_rows = 1000000;
  const auto exact = csd::read_series(tf.path(), {}, 0, exact_bins);
  const auto binned = csd::read_series(tf.path(), {});
  ASSERT_FALSE(exact.binned);
  ASSERT_TRUE(binned.binned);
  const auto a = csd::to_row(csd::analyse_run(exact.series, {}, {}));
  const auto b = csd::to_row(csd::analyse_run(binned.series, {}, {}));
  EXPECT_NEAR(b.Q, a.Q, 0.1 * a.Q_err);
  EXPECT_NEAR(b.dFdt, a.dFdt, 0.1 * a.dFdt_err);
  EXPECT_NEAR(b.tmin, a.tmin, 0.01 * (a.tmax - a.tmin));
  EXPECT_NEAR(b.tmax, a.tmax, 0.01 * (a.tmax - a.tmin));
  // the errors within 10 % (the HAC estimate over bins is a block average of it; seen: 2 %)
  EXPECT_NEAR(b.Q_err, a.Q_err, 0.1 * a.Q_err);
  EXPECT_NEAR(b.dFdt_err, a.dFdt_err, 0.1 * a.dFdt_err);
  EXPECT_NE(b.diagnostic.find("read binned"), std::string::npos) << b.diagnostic;
  std::printf("exact:  Q = %.6f +- %.4f, dF/dt = %.6f +- %.4f, t = %.4f .. %.4f\n", a.Q, a.Q_err,
              a.dFdt, a.dFdt_err, a.tmin, a.tmax);
  std::printf("binned: Q = %.6f +- %.4f, dF/dt = %.6f +- %.4f, t = %.4f .. %.4f\n", b.Q, b.Q_err,
              b.dFdt, b.dFdt_err, b.tmin, b.tmax);
}
