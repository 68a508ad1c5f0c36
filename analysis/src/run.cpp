#include "csd/run.h"

#include "csd/errors.h"
#include "csd/shapes.h"

#include <charconv>
#include <cmath>
#include <sstream>
#include <vector>

namespace csd {

void check_shape(const std::string &shape) {
  const ShapeTable &t = shapes();
  if (shape == kUnknownShape || t.find(shape)) return;
  throw InputError("Unknown shape " + quote_text(shape) + "; use one of " + shape_names(t) + ".");
}

std::optional<double> bar_width(const std::string &shape) {
  if (shape.size() < 4 || shape.compare(0, 3, "bar") != 0) return std::nullopt;
  const std::string n = shape.substr(3);
  if (n.find_first_not_of("0123456789") != std::string::npos) return std::nullopt;
  double w = 0;
  std::from_chars(n.data(), n.data() + n.size(), w); // digits only: a number (or out of range)
  return w;
}

namespace {

// The key=value fields after "SiloCSD scene" in a series title (in.silo's scene line), each with
// its whole token for messages; nullopt when the title has no scene.
struct SceneField {
  std::string tok, key, value;
};
std::optional<std::vector<SceneField>> scene_fields(const std::string &title) {
  const auto at = title.find("SiloCSD scene");
  if (at == std::string::npos) return std::nullopt;
  std::vector<SceneField> out;
  std::istringstream in(title.substr(at));
  std::string tok;
  while (in >> tok) {
    const auto eq = tok.find('=');
    if (eq != std::string::npos) out.push_back({tok, tok.substr(0, eq), tok.substr(eq + 1)});
  }
  return out;
}

} // namespace

RunMeta meta_from_title(const std::string &title, RunMeta m) {
  const auto fields = scene_fields(title);
  if (!fields) return m;
  for (const auto &f : *fields) {
    const auto &key = f.key;
    const auto &value = f.value;
    // f, not a structured binding: a lambda may not capture those before C++20 (clang refuses).
    const auto bad = [&](const char *what) {
      return InputError("The scene field " + quote_text(f.tok) + " in the title " +
                        quote_text(title, 200) + " is not " + what + "; give --" + f.key +
                        " instead.");
    };
    double x = 0;
    const bool number = key != "shape" &&
                        std::from_chars(value.data(), value.data() + value.size(), x).ptr ==
                            value.data() + value.size() &&
                        !value.empty() && std::isfinite(x);
    if (key == "shape") m.shape = value;
    if (key == "W" || key == "L") {
      if (!number || x < 0) throw bad("a length >= 0");
      (key == "W" ? m.W : m.L) = x;
    }
    if (key == "seed") {
      if (!number || x != std::floor(x) || std::fabs(x) > 9e18) throw bad("an integer");
      m.seed = static_cast<long>(x);
    }
    if (key == "box_w" || key == "grain_d") {
      if (!number || x <= 0) throw bad("a length > 0");
      (key == "box_w" ? m.box_w : m.grain_d) = x;
    }
    if (key == "dispersity") {
      if (!number || x < 0 || x >= 2) throw bad("a number from 0 to below 2");
      m.dispersity = x;
    }
    if (key == "ngrains") {
      if (!number || x != std::floor(x) || x < 1 || x > 9e18) throw bad("an integer >= 1");
      m.ngrains = static_cast<long>(x);
    }
  }
  try {
    check_shape(m.shape);
  } catch (const InputError &e) {
    throw InputError(std::string(e.what()) + " (from the title " + quote_text(title, 200) + ")");
  }
  return m;
}

void grains_from_title(const std::string &title, SeriesOptions &opt, bool mass_given,
                       bool per_grain_given) {
  const auto fields = scene_fields(title);
  if (!fields) return;
  for (const auto &[tok, key, value] : *fields) {
    if (key != "grain_mass" && key != "dispersity") continue;
    double x = 0;
    const auto end = value.data() + value.size();
    if (value.empty() || std::from_chars(value.data(), end, x).ptr != end || !std::isfinite(x) ||
        x < 0 || (key == "grain_mass" && x == 0))
      throw InputError("The scene field " + quote_text(tok) + " in the title " +
                       quote_text(title, 200) + " is not " +
                       (key == "grain_mass" ? "a positive mass" : "a number >= 0") +
                       (key == "grain_mass" ? "; give --mass-per-grain instead." : "."));
    if (key == "grain_mass" && !per_grain_given && std::fabs(x / kGrainMass - 1) > 1e-12)
      opt.mass_per_grain = x;
    if (key == "dispersity" && x > 0 && !mass_given) opt.mass = series_column("mass");
  }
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
    if (r.load_per_grain.ratio != 0) {
      row.csd_rel_err = std::fabs(r.load_per_grain.ratio_err / r.load_per_grain.ratio);
      row.load_follow = r.load_per_grain.follow;
    }
  }
  row.Q_drift = r.Q_drift;
  row.Q_drift_err = r.Q_drift_err;
  row.rate_slow = r.rate_slow;
  row.reliable = r.flow.reliable && (!r.has_force || r.force.reliable);
  row.clogged = r.window.clogged;
  row.start_reason = r.window.start_reason;
  row.end_reason = r.window.end_reason;
  row.diagnostic = r.window.diagnostic;
  return row;
}

namespace {

// The change of the outflow rate over [w.begin, w.end) relative to Q: a line through the rate of
// each output interval (the count's increment over its time step, at its midpoint), its slope
// times the span over Q, with fit_line's error for a correlated noise. The paper's regime has
// a constant rate; at low obstacles the flow slows all through the discharge (bar10 at
// W = 6 d, L = 7.9 d: -38 % on average), and the replicas' spread of Q follows.
void rate_drift(const Series &s, const Window &w, RunResult &r) {
  if (w.end < w.begin + 4 || !(r.flow.slope > 0)) return;
  std::vector<double> tm, rate;
  for (std::size_t i = w.begin; i + 1 < w.end; ++i) {
    tm.push_back(0.5 * (s.t[i] + s.t[i + 1]));
    rate.push_back((s.grains[i + 1] - s.grains[i]) / (s.t[i + 1] - s.t[i]));
  }
  const LineFit f = fit_line(tm, rate, 0, tm.size());
  const double scale = (s.t[w.end - 1] - s.t[w.begin]) / r.flow.slope;
  r.Q_drift = f.slope * scale;
  r.Q_drift_err = f.slope_err * scale;
}

} // namespace

RunResult analyse_span(const Series &s, const Window &w, const RunMeta &meta) {
  RunResult r;
  r.source = s.source;
  r.meta = meta;
  r.window = w;
  r.mass_per_grain = s.mass_per_grain;
  r.has_force = s.has_force;
  if (s.rows_per_point > 1)
    r.window.diagnostic += std::string(r.window.diagnostic.empty() ? "" : "; ") +
                           "a long file, read binned: each point is the mean of " +
                           std::to_string(s.rows_per_point) +
                           " rows, and n and tau_F count these points (docs/analysis.md, "
                           "\"Large files\")";
  r.flow = fit_count(s.t, s.grains, w.begin, w.end);
  if (s.has_force) {
    r.force = fit_line(s.t, s.F, w.begin, w.end);
    if (r.flow.slope != 0) r.load_per_grain = fit_ratio(s.t, s.F, s.grains, w.begin, w.end);
  }
  rate_drift(s, w, r);
  // Values near the double range overflow in the sums: a clear error, never inf or NaN results.
  for (const LineFit *f : {&r.flow, &r.force})
    if (!std::isfinite(f->slope) || !std::isfinite(f->slope_err) || !std::isfinite(f->intercept))
      throw AnalysisError(s.source + ": the fit over t = " + std::to_string(w.tmin) + " .. " +
                          std::to_string(w.tmax) +
                          " gives non-finite numbers; the values in the file are too large "
                          "(or the times too close) for a line fit: check the columns.");
  return r;
}

// Batches of a non-steady window for the rate's slow error: four quarters, the resolution at
// which the slowing of the low obstacles' flow shows (bar10 at W = 6 d, L = 7.9 d: quarter
// rates 8.7 / 8.8 / 7.5 / 6.5), with 3 degrees of freedom for Student's t.
constexpr std::size_t kSlowBatches = 4;

// A discharge that is not steady gives each run its own history of the rate, so that the
// replicas' Q scatter by more than the noise about the window's mean rate (Q pull sd 2.6 for
// bar10 at W = 6 d, L = 7.9 d). The batch-means error of the mean rate holds that slow change;
// its excess over fit_count's error, relative to Q, is rate_slow, and |dF/dt|, which follows Q
// (|dF/dt| = g C_SD Q), carries the same relative error.
void add_slow_error(const Series &s, RunResult &r) {
  const Window &w = r.window;
  if (w.end < w.begin + 2 * kSlowBatches + 1) return;
  const double eb = batch_rate_err(s.t, s.grains, w.begin, w.end, kSlowBatches);
  const double e = r.flow.slope_err, q = r.flow.slope;
  r.rate_slow = std::sqrt(std::max(eb * eb - e * e, 0.0)) / q;
  r.flow.slope_err = std::hypot(e, r.rate_slow * q);
  if (r.has_force) r.force.slope_err = std::hypot(r.force.slope_err, r.rate_slow * r.force.slope);
}

RunResult analyse_run(const Series &s, const WindowOptions &wopt, const RunMeta &meta) {
  check_shape(meta.shape);
  RunResult r = analyse_span(s, find_window(s, wopt, meta.ngrains), meta);
  if (std::fabs(r.Q_drift) > wopt.steady_drift &&
      std::fabs(r.Q_drift) > wopt.break_sigma * r.Q_drift_err) {
    add_slow_error(s, r);
    auto pct = [](double x) { return std::to_string(static_cast<int>(std::lround(100 * x))); };
    r.window.diagnostic +=
        std::string(r.window.diagnostic.empty() ? "" : "; ") + "the outflow rate changes by " +
        pct(r.Q_drift) + " +- " + pct(r.Q_drift_err) +
        " % from the window's start to its end (more than the steady " + pct(wopt.steady_drift) +
        " %): the discharge is not steady, Q is the window's mean rate, and "
        "the errors of Q and dF/dt hold the rate's slow change (" +
        pct(r.rate_slow) +
        " %, from the rates of the window's quarters; "
        "C_SD's error does not)";
  }
  return r;
}

} // namespace csd
