#include "csd/run.h"

#include "csd/errors.h"

#include <array>

namespace csd {

void check_shape(const std::string &shape) {
  static const std::array<const char *, 9> names = {
      "circle", "triangle", "itriangle", "bar6", "bar8", "bar10", "ellipse1", "ellipse2", "none"};
  for (const char *n : names)
    if (shape == n) return;
  throw InputError("Unknown shape '" + shape +
                   "'; use one of circle, triangle, itriangle, bar6, bar8, bar10, ellipse1, "
                   "ellipse2, none.");
}

RunRow to_row(const RunResult &r) {
  RunRow row;
  row.source = r.source;
  row.meta = r.meta;
  row.tmin = r.window.tmin;
  row.tmax = r.window.tmax;
  row.n = r.flow.n;
  row.mass_per_grain = r.mass_per_grain;
  row.Q = r.flow.slope;
  row.Q_err = r.flow.slope_err;
  row.Q_err_ols = r.flow.slope_err_ols;
  row.r_M = r.flow.r;
  row.has_force = r.has_force;
  if (r.has_force) {
    row.dFdt = r.force.slope;
    row.dFdt_err = r.force.slope_err;
    row.dFdt_err_ols = r.force.slope_err_ols;
    row.r_F = r.force.r;
    row.tau_F = r.force.tau_int;
  }
  row.reliable = r.flow.reliable && (!r.has_force || r.force.reliable);
  row.clogged = r.window.clogged;
  row.start_reason = r.window.start_reason;
  row.end_reason = r.window.end_reason;
  return row;
}

RunResult analyse_span(const Series &s, const Window &w, const RunMeta &meta) {
  RunResult r;
  r.source = s.source;
  r.meta = meta;
  r.window = w;
  r.mass_per_grain = s.mass_per_grain;
  r.has_force = s.has_force;
  r.flow = fit_count(s.t, s.grains, w.begin, w.end);
  if (s.has_force) r.force = fit_line(s.t, s.F, w.begin, w.end);
  return r;
}

RunResult analyse_run(const Series &s, const WindowOptions &wopt, const RunMeta &meta) {
  check_shape(meta.shape);
  return analyse_span(s, find_window(s, wopt), meta);
}

} // namespace csd
