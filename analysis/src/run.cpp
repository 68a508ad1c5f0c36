#include "csd/run.h"

#include "csd/errors.h"

#include <array>
#include <sstream>
#include <stdexcept>

namespace csd {

void check_shape(const std::string &shape) {
  // the paper's shapes, none, and those the scenes add beyond the paper
  static const std::array<const char *, 13> names = {
      "circle",   "triangle", "itriangle", "bar6",  "bar8",   "bar10",  "ellipse1",
      "ellipse2", "none",     "bar4",      "bar12", "square", "diamond"};
  for (const char *n : names)
    if (shape == n) return;
  throw InputError("Unknown shape '" + shape +
                   "'; use one of circle, triangle, itriangle, bar6, bar8, bar10, ellipse1, "
                   "ellipse2, none (the paper's) or bar4, bar12, square, diamond.");
}

std::optional<double> bar_width(const std::string &shape) {
  if (shape.size() < 4 || shape.compare(0, 3, "bar") != 0) return std::nullopt;
  const std::string n = shape.substr(3);
  if (n.find_first_not_of("0123456789") != std::string::npos) return std::nullopt;
  return std::stod(n);
}

RunMeta meta_from_title(const std::string &title, RunMeta m) {
  const auto at = title.find("SiloCSD scene");
  if (at == std::string::npos) return m;
  std::istringstream in(title.substr(at));
  std::string tok;
  while (in >> tok) {
    const auto eq = tok.find('=');
    if (eq == std::string::npos) continue;
    const std::string key = tok.substr(0, eq), value = tok.substr(eq + 1);
    try {
      if (key == "shape") m.shape = value;
      if (key == "W") m.W = std::stod(value);
      if (key == "L") m.L = std::stod(value);
      if (key == "seed") m.seed = std::stol(value);
    } catch (const std::logic_error &) {
      throw InputError("The scene field " + tok + " in the title '" + title +
                       "' is not a number; give --" + key + " instead.");
    }
  }
  check_shape(m.shape);
  return m;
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
