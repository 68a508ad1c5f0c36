// The steady part of a discharge, found automatically (and overridable), from the physics of
// the discharge rather than from the noise of the load:
//  - start: the start-up transient of the outflow is dropped, from the count alone. The outflow
//    is binned (bins holding about min_grains_per_bin grains each) and the window starts at the
//    first of two consecutive bins whose rate is within startup_sigma Poisson standard
//    deviations of the median rate.
//  - end: the earliest of (a) a clog or an empty silo: the last outflow before clog_time passes
//    without any (a clog when more than empty_frac of the run's grains are still in the silo,
//    else the silo ran empty; neither when the grain count is unknown); (b) the free surface of the
//    pile, measured at the obstacle's centre line (Series::surface), coming down to surface_stop
//    above the obstacle's top, where the paper's linear decrease of the load ends; (c) the outflow
//    slowing to below break_ratio of its rate as the silo empties: a broken-line fit of the count,
//    y = a + b t + c max(0, t - t_b), accepted when c is break_sigma standard errors from zero
//    (autocorrelation-inflated).
//  - The same broken-line fit of F(t) is a diagnostic only (Window::diagnostic names the time
//    and the significance of a bend inside the window). A series without the surface height
//    (written before in.silo measured it) falls back to it as the rule for the start of the
//    load's decrease and the end (b), and its start_reason/end_reason say so.
#pragma once

#include "csd/series.h"
#include "csd/thresholds.h"

#include <optional>
#include <string>

namespace csd {

struct WindowOptions {
  std::optional<double> tmin, tmax; // user's window (time unit of the input); skips detection
  // no outflow this long ends the window (time unit; inputs/thresholds.tsv: sqrt(d/g))
  double clog_time = thresholds().clog_time;
  // a stall with more than this fraction of the grains left is a clog, else the silo ran empty
  double empty_frac = thresholds().empty_frac;
  // an outflow rate changing by more than this fraction of Q over the window (and by
  // break_sigma standard errors) is not steady: analyse_run says so in the diagnostic
  double steady_drift = thresholds().steady_drift;
  double min_grains_per_bin = 25; // start-up detection: Poisson error per bin ~ 20 %
  double startup_sigma = 3;
  bool detect_break = true;
  double break_ratio = 0.5;
  double break_sigma = 3;
  double min_tail_fraction = 0.1; // a break needs at least this fraction of points after it
  // (b) above: the window ends when the free surface is this high above the obstacle's top
  // (length unit, d): about two grain layers, where the surface reaches the obstacle
  double surface_stop = 2.0;
};

struct Window {
  double tmin = 0, tmax = 0;      // time unit of the input
  std::size_t begin = 0, end = 0; // index range [begin, end) into the series
  std::string start_reason, end_reason;
  std::string diagnostic; // a bend of F(t) inside the window (time, significance), or empty
  bool clogged = false;   // the outflow stopped with more than empty_frac of the grains left
};

// ngrains: the grains in the silo at the opening (RunMeta::ngrains), 0 = unknown. Throws
// AnalysisError when the window holds no outflow or fewer than 3 points.
Window find_window(const Series &s, const WindowOptions &opt, long ngrains);

} // namespace csd
