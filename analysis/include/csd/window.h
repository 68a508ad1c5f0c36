// The steady part of a discharge, found automatically (and overridable):
//  - start: the start-up transient is dropped. The outflow is binned (bins holding about
//    min_grains_per_bin grains each) and the window starts at the first of two consecutive
//    bins whose rate is within startup_sigma Poisson standard deviations of the median rate.
//  - end: the earlier of (a) a clog or an empty silo: the last outflow before clog_time passes
//    without any, and (b) the point where F(t) stops being linear because the pile's surface has
//    reached the obstacle: a broken-line fit F = a + b t + c max(0, t - t_b), accepted when the
//    slope after t_b has fallen below break_ratio of the slope before (in magnitude) and c is
//    break_sigma standard errors from zero (autocorrelation-inflated); and (c) the point where
//    the outflow slows to below break_ratio of its rate as the silo empties (the same fit on the
//    count), whichever of (b) and (c) comes first.
#pragma once

#include "csd/series.h"

#include <optional>
#include <string>

namespace csd {

struct WindowOptions {
  std::optional<double> tmin, tmax; // user's window (time unit of the input); skips detection
  double clog_time = 5.0;           // no outflow this long = clog (5 sqrt(d/g) in reduced units)
  double min_grains_per_bin = 25;   // start-up detection: Poisson error per bin ~ 20 %
  double startup_sigma = 3;
  bool detect_break = true;
  double break_ratio = 0.5;
  double break_sigma = 3;
  double min_tail_fraction = 0.1; // a break needs at least this fraction of points after it
};

struct Window {
  double tmin = 0, tmax = 0;      // time unit of the input
  std::size_t begin = 0, end = 0; // index range [begin, end) into the series
  std::string start_reason, end_reason;
  bool clogged = false;
};

// Throws AnalysisError when the window holds no outflow or fewer than 3 points.
Window find_window(const Series &s, const WindowOptions &opt);

} // namespace csd
