#include "csd/series.h"

#include "csd/errors.h"

#include <algorithm>
#include <cmath>

namespace csd {

namespace detail {

void time_backwards(const std::string &path, std::size_t line, double t, double prev,
                    std::size_t prev_line) {
  throw ParseError(path, line,
                   "time goes backwards (" + std::to_string(t) + " after " + std::to_string(prev) +
                       " at line " + std::to_string(prev_line) +
                       "); the file mixes runs that restart the clock: split it, or "
                       "reset_timestep consistently.");
}

void count_decreases(const std::string &path, const std::string &column, std::size_t line,
                     double count, std::size_t prev_line, double prev_count) {
  throw ParseError(path, line,
                   "the cumulative count (column " + column + ") decreases from " +
                       std::to_string(prev_count) + " at line " + std::to_string(prev_line) +
                       " to " + std::to_string(count) +
                       "; discharged grains are never given back: the file mixes runs, the "
                       "column is not a cumulative count (--count/--mass), or it is corrupt.");
}

void not_a_count(const std::string &path, std::size_t line, double grains, double t) {
  throw ParseError(path, line,
                   "the row gives " + std::to_string(grains) +
                       " grains at t = " + std::to_string(t) +
                       ", which is not a count of grains at a time; check --count/--mass, "
                       "--time and --dt.");
}

void too_few_points(const std::string &path, std::size_t points, double t0) {
  throw AnalysisError(path + ": only " + std::to_string(points) + " output rows at or after t0 = " +
                      std::to_string(t0) + "; a fit needs at least 3. Check --t0, or run longer.");
}

} // namespace detail

const std::vector<std::string> &time_column_names() {
  static const std::vector<std::string> names = {series_column("time"), "v_t", "time", "Time"};
  return names;
}

std::string time_column_text() {
  const auto &n = time_column_names();
  std::string out;
  for (std::size_t i = 0; i < n.size(); ++i)
    out += (i == 0 ? "" : i + 1 == n.size() ? " or " : ", ") + n[i];
  return out;
}

namespace {
std::size_t time_column(const Table &t, const SeriesOptions &opt, const std::string &path,
                        bool &from_steps) {
  from_steps = false;
  if (!opt.time.empty()) return t.find(opt.time, path);
  for (const auto &name : time_column_names()) {
    const std::size_t c = t.find_name(name);
    if (c < t.columns.size()) return c;
  }
  for (const char *name : {"TimeStep", "Step"}) {
    const std::size_t c = t.find_name(name);
    if (c < t.columns.size() && opt.dt) {
      from_steps = true;
      return c;
    }
  }
  throw ParseError(path, 0,
                   "no time column (" + time_column_text() +
                       ") found; name it with --time, or give --dt to use TimeStep times the "
                       "time step.");
}
} // namespace

SeriesColumns series_columns(const Table &table, const SeriesOptions &opt,
                             const std::string &path) {
  SeriesColumns c;
  bool from_steps = false;
  c.time = time_column(table, opt, path, from_steps);
  c.count = opt.mass.empty() ? table.find(opt.count, path) : table.find(opt.mass, path);
  c.has_force = opt.force != "none";
  c.force = c.has_force ? table.find(opt.force, path) : 0;
  c.surface = opt.surface == "none" ? table.columns.size() : table.find_name(opt.surface);
  c.has_surface = c.surface < table.columns.size();
  c.scale_t = from_steps ? *opt.dt : 1.0;
  c.per_grain = opt.mass.empty() ? 1.0 : 1.0 / opt.mass_per_grain;
  return c;
}

void check_mass_per_grain(const SeriesOptions &opt) {
  if (!(opt.mass_per_grain > 0))
    throw InputError("--mass-per-grain must be positive (pi/6 = 0.5235987755982988 in reduced "
                     "units).");
}

Series make_series(const Table &table, const SeriesOptions &opt, const std::string &path) {
  Series s;
  s.source = path;
  s.mass_per_grain = opt.mass_per_grain;
  check_mass_per_grain(opt);
  const SeriesColumns col = series_columns(table, opt, path);
  const std::size_t ct = col.time, cc = col.count, cf = col.force, ch = col.surface;
  s.has_force = col.has_force;
  const bool has_surface = col.has_surface;
  const double scale_t = col.scale_t;
  const double t0 = opt.t0 ? *opt.t0 : (table.rows() ? table.at(0, ct) * scale_t : 0.0);
  double prev = -INFINITY;
  std::size_t prev_row = 0;
  std::vector<double> raw_f, raw_c;
  for (std::size_t r = 0; r < table.rows(); ++r) {
    const double t = table.at(r, ct) * scale_t;
    if (t < prev) detail::time_backwards(path, table.lines[r], t, prev, table.lines[prev_row]);
    if (r > 0 && table.at(r, cc) < table.at(prev_row, cc))
      detail::count_decreases(path, table.columns[cc], table.lines[r], table.at(r, cc),
                              table.lines[prev_row], table.at(prev_row, cc));
    if (t == prev) { // the same output step written twice at a run boundary
      check_repeat(table, prev_row, table, r, path);
      continue;
    }
    prev = t;
    prev_row = r;
    if (t < t0) continue;
    s.t.push_back(t);
    raw_c.push_back(table.at(r, cc));
    raw_f.push_back(s.has_force ? table.at(r, cf) : 0.0);
    if (has_surface) s.surface.push_back(table.at(r, ch));
    s.lines.push_back(table.lines[r]);
  }
  if (s.t.size() < 3) detail::too_few_points(path, s.t.size(), t0);
  if (opt.force_sign != 0) {
    s.force_sign = opt.force_sign > 0 ? 1 : -1;
  } else {
    double mean = 0;
    for (double v : raw_f)
      mean += v;
    s.force_sign = mean < 0 ? -1 : 1;
  }
  const double per_grain = col.per_grain;
  s.grains.resize(s.t.size());
  s.M.resize(s.t.size());
  s.F.resize(s.t.size());
  for (std::size_t i = 0; i < s.t.size(); ++i) {
    s.grains[i] = (raw_c[i] - raw_c[0]) * per_grain;
    if (!(s.grains[i] <= kMaxCount) || !std::isfinite(s.t[i]))
      detail::not_a_count(path, s.lines[i], s.grains[i], s.t[i]);
    s.M[i] = s.grains[i] * opt.mass_per_grain;
    s.F[i] = s.force_sign * (raw_f[i] - raw_f[0]);
  }
  return s;
}

} // namespace csd
