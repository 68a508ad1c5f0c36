// The broken-line fit behind the window's end (csd/hinge.h) on series whose level and times are
// far from zero, where the normal equations lose the squared residual.
#include "csd/hinge.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace {

// A count of 10^6 grains at times t0 + 0.05 k: 12 grains per time unit, 11.5 after the break at
// sample 1500 (t = t0 + 75), with a +-0.01 alternating ripple so that the residuals are not all
// zero. The exact break and slopes are known. The normal equations by Cramer's rule with the SSE
// as sum y^2 - p.v put the break at sample 1496-1499 and the SSE at 0 for each t0 here (the
// level of 10^6 is what cancels).
struct Count {
  std::vector<double> t, y;
  static constexpr std::size_t n = 2001, jb = 1500;
  static constexpr double before = 12, change = -0.5, level = 1e6;
  explicit Count(double t0) {
    for (std::size_t k = 0; k < n; ++k) {
      t.push_back(t0 + 0.05 * double(k));
      const double since = 0.05 * double(k);
      y.push_back(level + before * since + change * std::max(0.0, since - 0.05 * double(jb)) +
                  (k % 2 ? -0.01 : 0.01));
    }
  }
};

TEST(Hinge, FindsTheBreakOfAFarOffSeries) {
  for (const double t0 : {0.0, 1e5, 1e6}) {
    const Count s(t0);
    // the window's rule for the end: breaks in the second half, 10 % of the points after
    const auto h = csd::hinge_fit(s.t, s.y, 0, Count::n, Count::n / 2, Count::n - 200 + 1);
    ASSERT_TRUE(h.found) << "t0 = " << t0;
    EXPECT_EQ(h.j, Count::jb) << "t0 = " << t0;
    // the ripple alone moves b by 3e-7 and c by 2e-6
    EXPECT_NEAR(h.b, Count::before, 1e-5) << "t0 = " << t0;
    EXPECT_NEAR(h.c, Count::change, 1e-5) << "t0 = " << t0;
    EXPECT_NEAR(h.a, Count::level, 1e-3) << "t0 = " << t0;
    // residuals of +-0.01 (uncorrelated: tau_int = 1) give 4.8e-5; a lost SSE gives 0
    EXPECT_GT(h.se_c, 4e-5) << "t0 = " << t0;
    EXPECT_LT(h.se_c, 6e-5) << "t0 = " << t0;
  }
}

// A straight series: no hinge column explains anything, so the fitted change is zero.
TEST(Hinge, StraightSeriesHasNoBend) {
  Count s(1e6);
  for (std::size_t k = 0; k < Count::n; ++k)
    s.y[k] = Count::level + Count::before * 0.05 * double(k) + (k % 2 ? -0.01 : 0.01);
  const auto h = csd::hinge_fit(s.t, s.y, 0, Count::n, Count::n / 2, Count::n - 200 + 1);
  ASSERT_TRUE(h.found);
  EXPECT_NEAR(h.b, Count::before, 1e-5);
  EXPECT_NEAR(h.c, 0, 1e-4);
  EXPECT_LT(std::abs(h.c), 3 * h.se_c) << "no significant bend";
}

TEST(Hinge, TooFewPointsFindNothing) {
  const std::vector<double> t{0, 1, 2}, y{0, 1, 2};
  EXPECT_FALSE(csd::hinge_fit(t, y, 0, 3, 1, 2).found);
}

} // namespace
