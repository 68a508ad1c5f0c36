#include "csd/window.h"

#include "csd/errors.h"
#include "csd/hinge.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace csd {

namespace {

std::string num(double v) {
  std::ostringstream o;
  o << v;
  return o.str();
}

std::size_t lower(const std::vector<double> &t, double v) {
  return static_cast<std::size_t>(std::lower_bound(t.begin(), t.end(), v) - t.begin());
}

// Index of the first sample of the steady flow in [b, e).
std::size_t startup_end(const Series &s, std::size_t b, std::size_t e, const WindowOptions &opt,
                        std::string &reason) {
  const double grains = s.grains[e - 1] - s.grains[b];
  const double span = s.t[e - 1] - s.t[b];
  // at most one bin per sample: more would be empty (only an absurd count asks for them)
  const auto nbins = static_cast<std::size_t>(
      std::min(grains / opt.min_grains_per_bin, static_cast<double>(e - b)));
  if (nbins < 4) {
    reason = "start of the data (too little outflow to detect a start-up transient)";
    return b;
  }
  const double width = span / static_cast<double>(nbins);
  std::vector<double> rate(nbins);
  std::vector<std::size_t> edge(nbins + 1);
  for (std::size_t k = 0; k <= nbins; ++k)
    edge[k] = std::min(e - 1, lower(s.t, s.t[b] + width * static_cast<double>(k)));
  for (std::size_t k = 0; k < nbins; ++k)
    rate[k] = (s.grains[edge[k + 1]] - s.grains[edge[k]]) / width;
  std::vector<double> sorted = rate;
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(nbins / 2),
                   sorted.end());
  const double median = sorted[nbins / 2];
  const double low = median - opt.startup_sigma * std::sqrt(median * width) / width;
  for (std::size_t k = 0; k + 1 < nbins; ++k)
    if (rate[k] >= low && rate[k + 1] >= low) {
      reason = k == 0 ? "start of the data (no start-up transient detected)"
                      : "end of the start-up transient (outflow rate reaches the steady rate)";
      return edge[k];
    }
  reason = "start of the data (no steady outflow rate found)";
  return b;
}

// One past the last sample before a clog (or the silo running empty), or e.
std::size_t clog_end(const Series &s, std::size_t b, std::size_t e, double clog_time,
                     double &since) {
  std::size_t last = e;
  for (std::size_t i = b + 1; i < e; ++i) {
    if (s.grains[i] > s.grains[i - 1]) {
      last = i;
    } else if (last != e && s.t[i] - s.t[last] >= clog_time) {
      since = s.t[last];
      return last + 1;
    }
  }
  return e;
}

std::size_t min_segment(std::size_t n, const WindowOptions &opt) {
  return std::max<std::size_t>(10, static_cast<std::size_t>(opt.min_tail_fraction * double(n)));
}

// Start of the linear decrease of F in the first half of [b, e), or b: the load may first
// rise or stay level while the flow sets in.
std::size_t force_start(const Series &s, std::size_t b, std::size_t e, const WindowOptions &opt) {
  const std::size_t n = e - b, seg = min_segment(n, opt);
  if (n < 4 * seg) return b;
  const Hinge h = hinge_fit(s.t, s.F, b, e, seg, n / 2);
  const double after = h.b + h.c;
  const bool accept =
      h.found && after < 0 && h.b > 0.5 * after && std::fabs(h.c) > opt.break_sigma * h.se_c;
  return accept ? b + h.j : b;
}

// End of the linear decrease of F in the second half of [b, e), or e; sigma is the bend's
// significance, c / se_c.
std::size_t force_end(const Series &s, std::size_t b, std::size_t e, const WindowOptions &opt,
                      double &sigma) {
  const std::size_t n = e - b, seg = min_segment(n, opt);
  if (n < 4 * seg) return e;
  const Hinge h = hinge_fit(s.t, s.F, b, e, n / 2, n - seg + 1);
  sigma = std::fabs(h.c) / h.se_c;
  const bool accept = h.found && h.b < 0 &&
                      std::fabs(h.b + h.c) < opt.break_ratio * std::fabs(h.b) &&
                      sigma > opt.break_sigma;
  return accept ? b + h.j : e;
}

// One past the last sample before the free surface comes down to surface_stop, or e.
std::size_t surface_end(const Series &s, std::size_t b, std::size_t e, double stop) {
  for (std::size_t i = b; i < e; ++i)
    if (s.surface[i] <= stop) return i + 1;
  return e;
}

// End of the steady outflow in the second half of [b, e), or e: as the silo empties the flow
// slows long before it stops (the last grains trickle off the side heaps), and a Q taken over
// that tail is not the steady flow rate (measured without obstacle at W = 6 d: 12.5 over
// t = 0-50, 11.8 over 50-100, 1.1 over 150-184; 10.2 over the whole discharge).
std::size_t flow_end(const Series &s, std::size_t b, std::size_t e, const WindowOptions &opt) {
  const std::size_t n = e - b, seg = min_segment(n, opt);
  if (n < 4 * seg) return e;
  const Hinge h = hinge_fit(s.t, s.grains, b, e, n / 2, n - seg + 1);
  const bool accept = h.found && h.b > 0 && h.b + h.c < opt.break_ratio * h.b &&
                      std::fabs(h.c) > opt.break_sigma * h.se_c;
  return accept ? b + h.j : e;
}

} // namespace

Window find_window(const Series &s, const WindowOptions &opt, long ngrains) {
  Window w;
  const std::size_t n = s.t.size();
  w.begin = opt.tmin ? lower(s.t, *opt.tmin) : 0;
  w.end = opt.tmax ? static_cast<std::size_t>(std::upper_bound(s.t.begin(), s.t.end(), *opt.tmax) -
                                              s.t.begin())
                   : n;
  w.start_reason = opt.tmin ? "--tmin" : "";
  w.end_reason = opt.tmax ? "--tmax" : "end of the data";
  if (w.end <= w.begin + 2)
    throw AnalysisError(s.source + ": the window [" + num(opt.tmin.value_or(s.t.front())) + ", " +
                        num(opt.tmax.value_or(s.t.back())) + "] holds " +
                        std::to_string(w.end > w.begin ? w.end - w.begin : 0) +
                        " points, fewer than the 3 a fit needs; widen --tmin/--tmax (the data "
                        "span t = " +
                        num(s.t.front()) + " to " + num(s.t.back()) + ").");
  if (!(s.grains[w.end - 1] > s.grains[w.begin]))
    throw AnalysisError(s.source + ": no grain flows out between t = " + num(s.t[w.begin]) +
                        " and t = " + num(s.t[w.end - 1]) +
                        "; the exit is closed or clogged from the start, or --count names the "
                        "wrong column. Check the run, or choose another window.");
  if (!opt.tmax) {
    double since = 0;
    const std::size_t e = clog_end(s, w.begin, w.end, opt.clog_time, since);
    if (e < w.end) {
      w.end = e;
      const std::string stall = "no outflow for " + num(opt.clog_time) + " after t = " + num(since);
      const double left = static_cast<double>(ngrains) - s.grains[e - 1];
      const double limit = opt.empty_frac * static_cast<double>(ngrains);
      w.clogged = ngrains > 0 && left > limit;
      if (ngrains <= 0)
        w.end_reason = "clog or empty silo (the grain count is unknown: the title has no "
                       "ngrains and --ngrains was not given): " +
                       stall;
      else if (w.clogged)
        w.end_reason = "clog: " + stall + ", " + num(left) + " grains left";
      else
        w.end_reason = "the silo ran empty: " + stall + ", " + num(left) +
                       " grains left (at most " + num(opt.empty_frac) + " of " +
                       std::to_string(ngrains) + ")";
    }
  }
  const bool measured = !s.surface.empty();
  const std::string old_rule = " (broken-line rule: the series has no surface height)";
  if (!opt.tmin) {
    w.begin = startup_end(s, w.begin, w.end, opt, w.start_reason);
    if (opt.detect_break && s.has_force && !measured) {
      const std::size_t b = force_start(s, w.begin, w.end, opt);
      if (b > w.begin) {
        w.begin = b;
        w.start_reason = "start of the linear decrease of F(t)" + old_rule;
      }
    }
  }
  if (!opt.tmax && measured && s.has_force) {
    const std::size_t es = surface_end(s, w.begin, w.end, opt.surface_stop);
    if (es < w.end) {
      w.end = es;
      w.end_reason = "the free surface comes down to " + num(opt.surface_stop) +
                     " above the obstacle's top (measured)";
    }
  }
  if (!opt.tmax && opt.detect_break) {
    double sigma = 0;
    const std::size_t ef = s.has_force ? force_end(s, w.begin, w.end, opt, sigma) : w.end;
    const std::size_t eq = flow_end(s, w.begin, w.end, opt);
    if (!measured && ef < w.end && ef <= eq) {
      w.end = ef;
      w.end_reason = "F(t) stops being linear" + old_rule;
    } else if (eq < w.end) {
      w.end = eq;
      w.end_reason = "the outflow slows down (the silo is emptying)";
    }
    if (measured && ef < w.end)
      w.diagnostic =
          "F(t) bends at t = " + num(s.t[ef]) + " (" + num(sigma) +
          " sigma, broken-line fit), before the window's end at t = " + num(s.t[w.end - 1]);
    // the load's own start-up, which the count does not show (seen: 17 time units at W = 6 d)
    const std::size_t fb =
        measured && s.has_force && !opt.tmin ? force_start(s, w.begin, w.end, opt) : w.begin;
    if (fb > w.begin)
      w.diagnostic += std::string(w.diagnostic.empty() ? "" : "; ") +
                      "F(t) starts to fall linearly only at t = " + num(s.t[fb]) +
                      " (broken-line fit; --tmin " + num(s.t[fb]) + " fits from there)";
  }
  if (w.end <= w.begin + 2)
    throw AnalysisError(s.source + ": the steady window found holds fewer than 3 points; "
                                   "set it by hand with --tmin/--tmax.");
  w.tmin = s.t[w.begin];
  w.tmax = s.t[w.end - 1];
  return w;
}

} // namespace csd
