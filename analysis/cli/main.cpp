// csd: from LAMMPS output (fix ave/time series, dump custom, log.lammps) to Q, dF/dt and C_SD.
// A thin layer over the csd library: option parsing, reading, printing.
#include "avalanches.h"
#include "replicas.h"

#include "csd/avetime.h"
#include "csd/beverloo.h"
#include "csd/budget.h"
#include "csd/convergence.h"
#include "csd/csdfit.h"
#include "csd/csdmodel.h"
#include "csd/dump.h"
#include "csd/errors.h"
#include "csd/log.h"
#include "csd/plot.h"
#include "csd/profile.h"
#include "csd/run.h"
#include "csd/stability.h"
#include "csd/stream.h"
#include "csd/table.h"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <optional>
#include <set>
#include <sstream>
#include <unistd.h>

namespace {

using nlohmann::json;

// CLI11 reads "nan" and "inf" into doubles and its ranges let NaN through: every floating-point
// option is checked by one of these instead.
CLI::Validator number_check(const std::string &what, bool (*ok)(double)) {
  return CLI::Validator(
      [what, ok](std::string &in) -> std::string {
        double v = 0;
        if (CLI::detail::lexical_cast(in, v) && std::isfinite(v) && ok(v)) return {};
        return "Value " + in + " is not " + what;
      },
      what);
}
const CLI::Validator kFinite = number_check("a finite number", [](double) { return true; });
const CLI::Validator kPositive =
    number_check("a finite number > 0", [](double v) { return v > 0; });
const CLI::Validator kNonNegative =
    number_check("a finite number >= 0", [](double v) { return v >= 0; });

// Options shared by `run` and `convergence`: how to read the files and find the window.
struct InputArgs {
  std::vector<std::string> files;
  bool dump = false;
  csd::SeriesOptions series;
  csd::WindowOptions window;
  std::optional<double> tmin, tmax, t0, dt;
  std::size_t row = 0;
  bool no_break = false;
  // dump input
  double exit_y = 0;
  std::vector<int> obstacle_types, grain_types;
  std::vector<long> obstacle_ids;
  // scene: the options as given; by default read from the series' title (in.silo writes it)
  csd::RunMeta meta;
  CLI::Option *shape_opt = nullptr, *W_opt = nullptr, *L_opt = nullptr, *seed_opt = nullptr;
  bool quiet = false;
};

void add_input_options(CLI::App *app, InputArgs &a) {
  app->add_option("files", a.files, "LAMMPS fix ave/time files (or dump files with --dump)")
      ->required();
  app->add_flag("--dump", a.dump, "the files are dump custom text files (also .gz)");
  app->add_option("--time", a.series.time,
                  "time column, header name or 1-based index (default: v_time, v_t, time or Time; "
                  "or TimeStep x --dt)");
  app->add_option("--count", a.series.count, "cumulative discharged-grain column (name or index)")
      ->capture_default_str();
  app->add_option("--mass", a.series.mass,
                  "cumulative discharged-mass column, used instead of --count");
  app->add_option("--force", a.series.force,
                  "obstacle force column (name or index), force unit of the input; 'none' for "
                  "flow rate only")
      ->capture_default_str();
  app->add_option("--force-sign", a.series.force_sign,
                  "load = sign x force column: 0 = automatic (load positive on average), 1, -1")
      ->capture_default_str()
      ->check(CLI::IsMember({-1, 0, 1}));
  app->add_option("--mass-per-grain", a.series.mass_per_grain,
                  "grain mass in rho d^3 (pi/6 for d = rho = 1)")
      ->capture_default_str()
      ->check(kPositive);
  app->add_option("--dt", a.dt,
                  "time per step, when time comes from TimeStep (dump: from its "
                  "timestep when it has no ITEM: TIME)")
      ->check(kPositive);
  app->add_option("--t0", a.t0, "exit-opening time (time unit of the input); default: first row")
      ->check(kFinite);
  app->add_option("--tmin", a.tmin, "window start (time unit of the input); default: automatic")
      ->check(kFinite);
  app->add_option("--tmax", a.tmax, "window end (time unit of the input); default: automatic")
      ->check(kFinite);
  app->add_option("--row", a.row, "vector-mode ave/time files: use this 1-based row");
  app->add_option("--clog-time", a.window.clog_time,
                  "no outflow for this long (time unit) ends the window as a clog")
      ->capture_default_str()
      ->check(kPositive);
  app->add_option("--surface", a.series.surface,
                  "free-surface height column (height above the obstacle's top), used when "
                  "present; 'none' ignores it")
      ->capture_default_str();
  app->add_option("--surface-stop", a.window.surface_stop,
                  "the window ends when the free surface is this high above the obstacle's "
                  "top (length unit)")
      ->capture_default_str()
      ->check(kFinite);
  app->add_flag("--no-break", a.no_break,
                "no broken-line fits: no start or end of the window from them, no diagnostic");
  app->add_option("--exit-y", a.exit_y, "dump: exit plane height (length unit)")
      ->capture_default_str()
      ->check(kFinite);
  app->add_option("--obstacle-type", a.obstacle_types, "dump: atom type(s) of the obstacle");
  app->add_option("--obstacle-ids", a.obstacle_ids, "dump: atom ids of the obstacle");
  app->add_option("--grain-type", a.grain_types,
                  "dump: flowing grain type(s); default: every non-obstacle type");
  a.shape_opt = app->add_option("--shape", a.meta.shape,
                                "obstacle: circle, triangle, itriangle, bar6, bar8, bar10, "
                                "ellipse1, ellipse2, none (default: the series' title, as "
                                "in.silo writes it, else unknown: left out of fits)");
  a.W_opt = app->add_option("--W", a.meta.W, "exit width (d; default: the title's, else 0)")
                ->check(kPositive);
  a.L_opt = app->add_option("--L", a.meta.L, "exit plane to obstacle bottom (d; default: title)")
                ->check(kNonNegative);
  a.seed_opt = app->add_option("--seed", a.meta.seed, "seed of the run (default: title)");
  app->add_flag("-q,--quiet", a.quiet, "no progress lines on stderr");
}

csd::Progress progress_for(const std::string &path, bool quiet) {
  if (quiet) return {};
  return [path](std::uint64_t done, std::uint64_t total) {
    constexpr std::uint64_t kLarge = std::uint64_t{64} << 20; // report only for long inputs
    if (total < kLarge) return;
    std::fprintf(stderr, "\rcsd: reading %s: %3.0f %% of %.0f MB", path.c_str(),
                 100.0 * static_cast<double>(std::min(done, total)) / static_cast<double>(total),
                 static_cast<double>(total) / 1e6);
    if (done >= total) std::fputc('\n', stderr);
  };
}

// The table a run is made of: one ave/time file, or all dump files together; `title` gets
// the ave/time file's title line.
csd::Table read_table(const InputArgs &a, const std::string &file, std::string &title) {
  if (a.dump) {
    csd::DumpSeriesOptions d;
    d.exit_y = a.exit_y;
    d.obstacle_types = a.obstacle_types;
    d.obstacle_ids = a.obstacle_ids;
    d.grain_types = a.grain_types;
    d.dt = a.dt;
    return csd::dump_series(a.files, d, progress_for(file, a.quiet));
  }
  const auto f = csd::read_avetime(file, progress_for(file, a.quiet));
  title = f.blocks.empty() ? std::string() : f.blocks.front().title;
  const csd::Table t = csd::merge_blocks(f);
  return a.row > 0 ? csd::select_row(t, a.row, file) : t;
}

// The scene of one file: the title's, with each option the user gave in its place (a warning
// when they differ: the option wins, as asked, but a mislabelled run is easy to make).
csd::RunMeta scene_of(const InputArgs &a, const std::string &file, const std::string &title) {
  // the title's fields, the options' values (defaults) for those it lacks; given options win
  const csd::RunMeta in_title = csd::meta_from_title(title, a.meta);
  csd::RunMeta m = in_title;
  auto take = [&](CLI::Option *opt, const char *name, auto &field, auto given, auto titled) {
    if (!opt->count()) return;
    field = given;
    if (given != titled)
      std::cerr << "csd: warning: " << file << ": --" << name << " " << given
                << " differs from the file's title (" << name << "=" << titled << "); using --"
                << name << "\n";
  };
  take(a.shape_opt, "shape", m.shape, a.meta.shape, in_title.shape);
  take(a.W_opt, "W", m.W, a.meta.W, in_title.W);
  take(a.L_opt, "L", m.L, a.meta.L, in_title.L);
  take(a.seed_opt, "seed", m.seed, a.meta.seed, in_title.seed);
  if (m.shape == csd::kUnknownShape)
    std::cerr << "csd: warning: " << file
              << ": no shape: the series' title names none (no 'shape=') and --shape was not "
                 "given; the run is labelled '"
              << csd::kUnknownShape
              << "', which csd fit, beverloo and plot leave out: give --shape (none for a run "
                 "without obstacle).\n";
  return m;
}

// One input file: its table, the series made from it and its scene.
struct Loaded {
  csd::Table table;
  csd::Series series;
  csd::RunMeta meta;
};

Loaded load(InputArgs &a, const std::string &file) {
  csd::SeriesOptions so = a.series;
  so.dt = a.dt;
  so.t0 = a.t0;
  if (a.dump) {
    so.time = "time";
    so.count = "count";
    so.mass.clear();
    if (so.force == "f_obs[2]") so.force = "fy";
  }
  std::string title;
  Loaded l;
  l.table = read_table(a, file, title);
  l.meta = scene_of(a, file, title);
  l.series = csd::make_series(l.table, so, file);
  return l;
}

// Time per step: --dt, else from an ave/time file's TimeStep and time columns (nullopt if
// neither tells it).
std::optional<double> time_step(const InputArgs &a, const csd::Table &t, const std::string &file) {
  if (a.dt || a.dump) return a.dt;
  const std::size_t cs = t.find_name("TimeStep");
  std::size_t ct = t.columns.size();
  for (const char *n : {"v_time", "v_t", "time", "Time"})
    if (ct == t.columns.size()) ct = t.find_name(n);
  if (!a.series.time.empty()) ct = t.find(a.series.time, file);
  if (cs < t.columns.size() && ct < t.columns.size() && t.rows() >= 2 &&
      t.at(t.rows() - 1, cs) > t.at(0, cs))
    return (t.at(t.rows() - 1, ct) - t.at(0, ct)) / (t.at(t.rows() - 1, cs) - t.at(0, cs));
  return std::nullopt;
}

void finish_window_options(InputArgs &a) {
  a.window.tmin = a.tmin;
  a.window.tmax = a.tmax;
  a.window.detect_break = !a.no_break;
  csd::check_shape(a.meta.shape);
}

// Output destination: stdout or -o FILE.
struct Out {
  std::string path;
  std::ofstream file;
  std::ostream &get() {
    if (path.empty()) return std::cout;
    file.open(path);
    if (!file) throw csd::ToolError("Cannot write " + path + "; check the directory.");
    return file;
  }
};

std::string g(double v, int p = 5) {
  std::ostringstream o;
  o << std::setprecision(p) << v;
  return o.str();
}

void print_run_text(std::ostream &os, const csd::RunRow &r, const csd::Units &u) {
  const double tt = u.time();
  os << r.source << " (" << r.meta.shape << ", W = " << r.meta.W << ", L = " << r.meta.L << ")\n"
     << "  window     t = " << g(r.tmin * tt) << " .. " << g(r.tmax * tt) << " " << u.time_unit()
     << ", " << r.n << " points\n"
     << "             start: " << r.start_reason << "\n             end:   " << r.end_reason << "\n"
     << "  Q          " << g(r.Q / tt, 6) << " +- " << g(r.Q_err / tt, 2) << " " << u.flow_unit()
     << "  (naive OLS +- " << g(r.Q_err_ols / tt, 2) << ", r = " << g(r.r_M, 4) << ")\n"
     << "             " << g(r.Q_mass() * u.mass() / tt, 6) << " +- "
     << g(r.Q_mass_err() * u.mass() / tt, 2) << " " << u.mass_flow_unit() << "\n";
  if (r.has_force)
    os << "  dF/dt      " << g(r.dFdt * u.force() / tt) << " +- "
       << g(r.dFdt_err * u.force() / tt, 2) << " " << u.force_rate_unit() << "  (naive OLS +- "
       << g(r.dFdt_err_ols * u.force() / tt, 2) << ", r = " << g(r.r_F, 3)
       << ", tau = " << g(r.tau_F, 3) << " samples)\n";
  if (!r.diagnostic.empty()) os << "  note: " << r.diagnostic << "\n";
  if (!r.reliable)
    os << "  warning: the window spans fewer than " << csd::kMinCorrelationTimes
       << " correlation times; the errors are themselves uncertain: run longer.\n";
}

int cmd_run(InputArgs &a, bool as_json, bool as_csv, bool as_md, bool si,
            const std::string &plot_dir, bool no_gnuplot, const std::string &out) {
  finish_window_options(a);
  csd::Units u;
  u.si = si;
  std::vector<csd::RunRow> rows;
  // dump input: all files are one series
  const std::vector<std::string> inputs =
      a.dump ? std::vector<std::string>{a.files.front()} : a.files;
  for (const auto &file : inputs) {
    Loaded in;
    if (a.dump) {
      in = load(a, file);
    } else { // streaming: memory independent of the file's length (csd/stream.h)
      csd::SeriesOptions so = a.series;
      so.dt = a.dt;
      so.t0 = a.t0;
      auto st = csd::read_series(file, so, a.row, {}, progress_for(file, a.quiet));
      in.meta = scene_of(a, file, st.title);
      in.series = std::move(st.series);
    }
    const csd::Series &s = in.series;
    const csd::RunResult r = csd::analyse_run(s, a.window, in.meta);
    rows.push_back(csd::to_row(r));
    if (!plot_dir.empty()) {
      csd::PlotOptions po;
      po.outdir = plot_dir;
      po.run = !no_gnuplot;
      std::string stem = file.substr(file.find_last_of('/') + 1);
      for (char &c : stem)
        if (c == '.') c = '_';
      for (const auto &f : csd::plot_series(s, r, stem + "_series", po))
        if (!a.quiet) std::cerr << "csd: wrote " << f << "\n";
    }
  }
  Out o{out, {}};
  std::ostream &os = o.get();
  if (as_json) {
    if (rows.size() == 1) {
      os << csd::run_json(rows.front(), u).dump(2) << "\n";
    } else {
      json j;
      j["runs"] = json::array();
      for (const auto &r : rows)
        j["runs"].push_back(csd::run_json(r, u));
      os << j.dump(2) << "\n";
    }
  } else if (as_csv) {
    csd::write_runs_csv(os, rows, u);
  } else if (as_md) {
    csd::write_runs_markdown(os, rows, u);
  } else {
    for (const auto &r : rows)
      print_run_text(os, r, u);
  }
  return 0;
}

std::vector<csd::RunRow> read_all_runs(const std::vector<std::string> &files) {
  std::vector<csd::RunRow> rows;
  for (const auto &f : files)
    for (auto &r : csd::read_runs(f))
      rows.push_back(std::move(r));
  return rows;
}

std::string pm(double v, double e) {
  return g(v, 4) + " +- " + g(e, 2);
}

// csd fit's error-against-run-time options (csd/budget.h)
struct BudgetArgs {
  std::optional<double> target;       // C_SD error asked for
  std::vector<std::string> walltimes; // tables of scene, wall_s
  int ranks = 1;
  std::string curve; // CSV of the measured error curve, "" = none
};

// Per shape: the budget for the target error, and the error curve's rows.
void fit_budgets(const std::vector<csd::RunRow> &rows, const std::vector<csd::ShapeFit> &fits,
                 double gacc, const BudgetArgs &b, json *j, std::ostream *text) {
  std::map<std::string, double> cs;
  for (const auto &f : b.walltimes)
    for (const auto &[scene, s] : csd::read_core_seconds(f, b.ranks))
      cs[scene] = s;
  std::ofstream curve;
  if (!b.curve.empty()) {
    curve.open(b.curve);
    if (!curve) throw csd::InputError("Cannot write " + b.curve + "; check the directory exists.");
    curve << "shape,runs,core_hours,csd_err,csd_err_sd\n";
  }
  for (const auto &f : fits) {
    if (f.sources.empty()) continue;
    if (b.target) {
      const csd::Budget bud = csd::budget(f, cs, *b.target);
      if (j) {
        (*j)[f.shape]["runs_needed"] = bud.runs_needed;
        (*j)[f.shape]["core_hours_needed"] = bud.core_hours_needed;
        (*j)[f.shape]["core_hours_per_run"] = bud.core_hours_per_run;
      }
      if (text)
        *text << f.shape << ": +- " << g(bud.target, 3) << " needs " << bud.runs_needed << " runs ("
              << g(bud.core_hours_needed, 3) << " core-hours, " << g(bud.core_hours_more, 3)
              << " beyond the " << bud.runs << " at hand; " << g(bud.core_hours_per_run, 3)
              << " per run from " << bud.timed << " timed runs)\n";
    }
    if (curve.is_open()) {
      const std::set<std::string> used(f.sources.begin(), f.sources.end());
      std::vector<csd::RunRow> mine;
      for (const auto &r : rows)
        if (r.meta.shape == f.shape && used.count(r.source)) mine.push_back(r);
      for (const auto &p : csd::error_curve(mine, cs, gacc))
        curve << f.shape << "," << p.runs << "," << p.core_hours << "," << p.csd_err << ","
              << p.csd_err_sd << "\n";
    }
  }
}

// Per shape: C_SD as a function of L and W (csd/csdmodel.h), into the JSON or the text.
void fit_models(const std::vector<csd::RunRow> &rows, const std::vector<csd::ShapeFit> &fits,
                double gacc, const csd::CsdModelOptions &mo, json *j, std::ostream *text) {
  for (const auto &f : fits) {
    if (f.sources.size() < 2) continue;
    const csd::CsdModel m = csd::fit_csd_model(rows, f, gacc, mo);
    if (j) {
      json &s = (*j)[f.shape];
      s["chi2_ndof"] = f.origin.ndof ? f.origin.chi2 / double(f.origin.ndof) : 0.0;
      s["model"] = m.model;
      s["chi2_ndof_model"] = m.chi2_ndof;
      s["csd_ref"] = m.csd_ref;
      s["csd_ref_err"] = m.csd_ref_err;
      s["csd_syst"] = m.csd_syst;
      s["L_ref"] = m.L_ref;
      s["W_ref"] = m.W_ref;
      s["csd_slope_L"] = m.slope_L;
      s["csd_slope_L_err"] = m.slope_L_err;
      s["models_tried"] = m.tried;
    }
    if (text) {
      *text << f.shape << ": model " << m.model << " (chi2/ndof " << g(m.chi2_ndof, 3)
            << "): C_SD = " << pm(m.csd_ref, m.csd_ref_err) << " at L = " << m.L_ref
            << ", W = " << m.W_ref;
      if (m.slope_L != 0) *text << ", dC_SD/dL = " << pm(m.slope_L, m.slope_L_err) << " per d";
      *text << "; systematic (vs through-origin) " << g(m.csd_syst, 2) << "\n";
    }
  }
}

int cmd_fit(const std::vector<std::string> &files, double gacc, const csd::FitSelection &sel,
            bool as_json, bool as_csv, bool as_md, const std::string &out, const BudgetArgs &b,
            const csd::CsdModelOptions &mo) {
  const auto rows = read_all_runs(files);
  const auto fits = csd::fit_by_shape(rows, gacc, sel);
  if ((b.target || !b.curve.empty()) && b.walltimes.empty())
    throw csd::InputError("--target-error and --error-curve need --walltimes (a table of scene "
                          "and wall_s, e.g. inputs/sweep's sweep/scenes.tsv).");
  Out o{out, {}};
  std::ostream &os = o.get();
  if (as_json) {
    json j = csd::shapes_json(fits);
    fit_models(rows, fits, gacc, mo, &j, nullptr);
    fit_budgets(rows, fits, gacc, b, &j, nullptr);
    os << j.dump(2) << "\n";
    return 0;
  }
  fit_models(rows, fits, gacc, mo, nullptr, as_csv || as_md ? nullptr : &os);
  fit_budgets(rows, fits, gacc, b, nullptr, as_csv || as_md ? nullptr : &os);
  if (as_csv) {
    csd::write_shapes_csv(os, fits);
  } else if (as_md) {
    csd::write_shapes_markdown(os, fits);
  } else {
    for (const auto &f : fits) {
      for (const auto &e : f.excluded)
        os << f.shape << ": left out " << e.source << ": " << e.reason << "\n";
      if (f.sources.empty()) {
        os << f.shape << ": no C_SD, every run was left out (--min-grains)\n";
        continue;
      }
      os << f.shape << ": C_SD = " << pm(f.origin.slope, f.origin.slope_err) << " from "
         << f.sources.size() << " runs (chi2/ndof = " << g(f.origin.chi2, 3) << "/" << f.origin.ndof
         << ", error from the error bars alone +- " << g(f.origin.slope_err_stat, 2) << ")\n";
      if (f.free)
        os << "  free-intercept check: slope " << pm(f.free->slope, f.free->slope_err)
           << ", intercept " << pm(f.free->intercept, f.free->intercept_err) << "\n";
      for (std::size_t i = 0; i < f.sources.size(); ++i)
        os << "  " << f.sources[i] << ": residual " << g(f.origin.residuals[i], 3) << ", pull "
           << g(f.origin.pulls[i], 3) << "\n";
    }
  }
  return 0;
}

int cmd_beverloo(const std::vector<std::string> &files, bool as_json, const std::string &plot_dir,
                 bool no_gnuplot, const std::string &out) {
  const auto pts = csd::qno_points(read_all_runs(files));
  const auto f = csd::fit_beverloo(pts);
  Out o{out, {}};
  std::ostream &os = o.get();
  if (as_json) {
    json j = {{"C", f.C},       {"C_err", f.C_err}, {"k", f.k},       {"k_err", f.k_err},
              {"corr", f.corr}, {"chi2", f.chi2},   {"ndof", f.ndof}, {"points", json::array()}};
    for (std::size_t i = 0; i < pts.size(); ++i)
      j["points"].push_back({{"W", pts[i].W},
                             {"Q_no", pts[i].Q},
                             {"Q_no_err", pts[i].Q_err},
                             {"runs", pts[i].runs},
                             {"residual", f.residuals[i]}});
    os << j.dump(2) << "\n";
  } else {
    os << "Q_no = C (W - k d)^(3/2): C = " << pm(f.C, f.C_err)
       << " grains/sqrt(d/g)/d^(3/2), k = " << pm(f.k, f.k_err) << " (correlation " << g(f.corr, 2)
       << "; chi2/ndof = " << g(f.chi2, 3) << "/" << f.ndof << ")\n";
    for (std::size_t i = 0; i < pts.size(); ++i)
      os << "  W = " << pts[i].W << ": Q_no = " << pm(pts[i].Q, pts[i].Q_err) << " (" << pts[i].runs
         << " runs), residual " << g(f.residuals[i], 3) << "\n";
  }
  if (!plot_dir.empty()) {
    csd::PlotOptions po;
    po.outdir = plot_dir;
    po.run = !no_gnuplot;
    for (const auto &file : csd::plot_beverloo(pts, f, "beverloo", po))
      std::cerr << file << "\n";
  }
  return 0;
}

int cmd_convergence(InputArgs &a, const std::vector<std::string> &logs, std::size_t steps,
                    std::optional<std::size_t> log_run, bool as_json, bool as_csv,
                    const std::string &plot_dir, bool no_gnuplot, double gacc,
                    const std::string &out) {
  finish_window_options(a);
  if (!logs.empty() && logs.size() != 1 && logs.size() != a.files.size())
    throw csd::InputError("Give one --log for all files or one per file (" +
                          std::to_string(a.files.size()) + ").");
  std::vector<std::vector<csd::SpanPoint>> all;
  std::set<std::string> shapes; // of the files, from their titles or --shape
  for (std::size_t i = 0; i < a.files.size(); ++i) {
    const auto &file = a.files[i];
    const Loaded in = load(a, file);
    const csd::Window w = csd::find_window(in.series, a.window);
    std::optional<double> wpt;
    if (!logs.empty()) {
      const auto log = csd::read_log(logs.size() == 1 ? logs[0] : logs[i]);
      const std::optional<double> dt = time_step(a, in.table, file);
      if (!dt)
        throw csd::InputError("Cannot tell the time step for the wall-time rate; give --dt.");
      wpt = csd::wall_per_time(log, *dt, log_run);
    }
    all.push_back(csd::convergence(in.series, w, in.meta, steps, wpt));
    shapes.insert(in.meta.shape);
  }
  // Over several runs of one shape: C_SD at each span fraction.
  std::vector<json> csd_rows;
  if (a.files.size() > 1 && shapes.size() == 1 && *shapes.begin() != "none" &&
      *shapes.begin() != csd::kUnknownShape) {
    for (std::size_t k = 0; k < all.front().size(); ++k) {
      std::vector<csd::RunRow> rows;
      for (const auto &pts : all)
        if (k < pts.size()) rows.push_back(pts[k].run);
      // every span of the same steady windows: no run is left out here
      const auto fits = csd::fit_by_shape(rows, gacc, csd::FitSelection{0.0});
      csd_rows.push_back({{"fraction", double(k + 1) / double(all.front().size())},
                          {"csd", fits.front().origin.slope},
                          {"csd_err", fits.front().origin.slope_err}});
    }
  }
  Out o{out, {}};
  std::ostream &os = o.get();
  if (as_json) {
    json j;
    j["runs"] = json::array();
    for (std::size_t i = 0; i < all.size(); ++i) {
      json pts = json::array();
      for (const auto &p : all[i])
        pts.push_back(
            {{"span", p.span},
             {"wall_seconds", std::isnan(p.wall_seconds) ? json(nullptr) : json(p.wall_seconds)},
             {"Q", p.run.Q},
             {"Q_err", p.run.Q_err},
             {"dFdt", p.run.dFdt},
             {"dFdt_err", p.run.dFdt_err},
             {"dFdt_err_ols", p.run.dFdt_err_ols},
             {"n", p.run.n}});
      j["runs"].push_back({{"source", a.files[i]}, {"points", pts}});
    }
    if (!csd_rows.empty()) j["csd"] = csd_rows;
    os << j.dump(2) << "\n";
  } else {
    const char sep = as_csv ? ',' : ' ';
    for (std::size_t i = 0; i < all.size(); ++i) {
      os << (as_csv ? "" : "# ") << "source" << sep << "span" << sep << "wall_seconds" << sep << "Q"
         << sep << "Q_err" << sep << "dFdt" << sep << "dFdt_err" << sep << "dFdt_err_ols" << sep
         << "rel_err_dFdt\n";
      for (const auto &p : all[i])
        os << a.files[i] << sep << g(p.span) << sep << g(p.wall_seconds) << sep << g(p.run.Q) << sep
           << g(p.run.Q_err, 3) << sep << g(p.run.dFdt) << sep << g(p.run.dFdt_err, 3) << sep
           << g(p.run.dFdt_err_ols, 3) << sep << g(p.run.dFdt_err / std::fabs(p.run.dFdt), 3)
           << "\n";
    }
    for (const auto &c : csd_rows)
      os << "C_SD at " << g(c["fraction"].get<double>(), 3)
         << " of the window: " << pm(c["csd"].get<double>(), c["csd_err"].get<double>()) << "\n";
  }
  if (!plot_dir.empty()) {
    csd::PlotOptions po;
    po.outdir = plot_dir;
    po.run = !no_gnuplot;
    for (std::size_t i = 0; i < all.size(); ++i)
      for (const auto &f :
           csd::plot_convergence(all[i], "convergence_" + std::to_string(i + 1), po))
        if (!a.quiet) std::cerr << "csd: wrote " << f << "\n";
  }
  return 0;
}

int cmd_stability(csd::ContactInput in, const std::string &model, const std::string &partner,
                  std::optional<double> dt, bool as_json) {
  if (model == "hooke")
    in.model = csd::ContactModel::Hooke;
  else if (model == "hertz")
    in.model = csd::ContactModel::Hertz;
  else
    throw csd::InputError("--model must be hooke or hertz, not '" + model + "'.");
  if (partner == "grain")
    in.partner = csd::Partner::Grain;
  else if (partner == "frozen")
    in.partner = csd::Partner::FrozenGrain;
  else if (partner == "wall")
    in.partner = csd::Partner::Wall;
  else
    throw csd::InputError("--partner must be grain, frozen or wall, not '" + partner + "'.");
  const csd::ContactResult r = csd::contact(in);
  const std::string verdict = dt ? csd::classify_dt(r, *dt) : "";
  if (as_json) {
    json j = {{"model", model},
              {"partner", partner},
              {"meff", r.meff},
              {"reff", r.reff},
              {"contact_time", r.contact_time},
              {"contact_time_undamped", r.contact_time_undamped},
              {"restitution", r.restitution},
              {"delta_max", r.delta_max},
              {"dt_max", r.dt_max},
              {"dt_damping", r.dt_damping},
              {"dt_hard", r.dt_hard},
              {"warn_divisor", in.warn_divisor},
              {"fail_divisor", in.fail_divisor}};
    if (in.model == csd::ContactModel::Hooke) j["omega0"] = r.omega0;
    if (dt) {
      j["dt"] = *dt;
      j["steps_per_contact"] = r.contact_time / *dt;
      j["verdict"] = verdict;
    }
    std::cout << j.dump(2) << "\n";
  } else {
    std::cout << model << " contact, partner " << partner << ": meff = " << g(r.meff)
              << ", R_eff = " << g(r.reff) << "\n"
              << "  contact time " << g(r.contact_time) << " (undamped "
              << g(r.contact_time_undamped) << "), restitution e = " << g(r.restitution, 4)
              << ", max overlap " << g(r.delta_max, 3) << "\n"
              << "  dt_max = t_c/" << in.warn_divisor << " = " << g(r.dt_max, 4)
              << " (recommended), hard limit t_c/" << in.fail_divisor << " = " << g(r.dt_hard, 4)
              << "\n  damping limit 2/(gamma_n sqrt(R_eff delta_max)) = " << g(r.dt_damping, 4)
              << "\n";
    if (dt)
      std::cout << "  dt = " << *dt << ": " << g(r.contact_time / *dt, 3)
                << " steps per contact -> " << verdict << "\n";
  }
  return dt && verdict == "fail" ? 3 : 0;
}

} // namespace

int main(int argc, char **argv) {
  CLI::App app{"csd: LAMMPS silo output -> discharge rate Q, obstacle load rate dF/dt, and the "
               "dimensionless C_SD of |dF/dt| = g C_SD Q.\n"
               "Units are those of the input (reduced: d = rho = g = 1, time sqrt(d/g), force "
               "rho d^3 g, grain mass pi/6). Typical path:\n"
               "  csd run series.txt --shape circle --W 6 --L 3 --csv > run1.csv\n"
               "  csd fit run*.csv --markdown     csd plot run*.csv --out figs\n"
               "See docs/analysis.md."};
  app.require_subcommand(1);

  InputArgs run_args;
  bool run_json = false, run_csv = false, run_md = false, run_si = false, run_nognu = false;
  std::string run_plot, run_out;
  auto *run = app.add_subcommand(
      "run", "Q and dF/dt of single runs, with autocorrelation-corrected errors. Q in grains "
             "(and mass) per time unit, dF/dt in force per time unit (negative while the load "
             "decreases; F = load minus its value at t0)");
  add_input_options(run, run_args);
  run->add_flag("--json", run_json, "JSON output (keys Q, Q_err, dFdt, dFdt_err, tmin, tmax, ...)");
  run->add_flag("--csv", run_csv, "CSV per-run table (input of csd fit / table / plot)");
  run->add_flag("--markdown", run_md, "Markdown per-run table");
  run->add_flag("--si", run_si, "SI units (d = 6.35 mm, rho = 7950 kg/m^3, g = 9.8 m/s^2)");
  run->add_option("--plot", run_plot, "write M(t)/F(t) figures (paper Fig. 2) into this directory");
  run->add_flag("--no-gnuplot", run_nognu,
                "write the plot data and scripts but do not run gnuplot");
  run->add_option("-o,--output", run_out, "write to this file instead of stdout");

  std::vector<std::string> fit_files;
  double fit_g = 1.0;
  bool fit_json = false, fit_csv = false, fit_md = false;
  std::string fit_out;
  auto *fit = app.add_subcommand(
      "fit", "C_SD per shape from per-run results (csd run --csv/--json outputs): through-origin "
             "fit of |dF/dt| = g C_SD Q with the errors of both, free-intercept check, residuals");
  fit->add_option("runs", fit_files, "per-run CSV or JSON files")->required();
  fit->add_option("--g", fit_g, "gravity in the input's units (1 in reduced units)")
      ->capture_default_str()
      ->check(kPositive);
  csd::FitSelection sel;
  const std::string min_grains_help =
      "leave out of the C_SD fit the runs whose steady window discharged fewer grains (runs "
      "that clogged soon after the opening); 0 keeps every run";
  fit->add_option("--min-grains", sel.min_window_grains, min_grains_help)
      ->capture_default_str()
      ->check(kNonNegative);
  fit->add_flag("--json", fit_json, "JSON: {shape: {csd, csd_err, ...}}");
  fit->add_flag("--csv", fit_csv, "CSV per-shape table");
  fit->add_flag("--markdown", fit_md, "Markdown laid out like the paper's Table I");
  fit->add_option("-o,--output", fit_out, "write to this file instead of stdout");
  csd::CsdModelOptions fit_model;
  fit->add_option("--L-ref", fit_model.L_ref, "reference L of the C_SD model (d)")
      ->capture_default_str()
      ->check(kNonNegative);
  fit->add_option("--W-ref", fit_model.W_ref, "reference exit width of the C_SD model (d)")
      ->capture_default_str()
      ->check(kPositive);
  BudgetArgs fit_budget;
  fit->add_option("--target-error", fit_budget.target,
                  "how many runs and core-hours reach this C_SD error, per shape (needs "
                  "--walltimes; JSON keys runs_needed, core_hours_needed)")
      ->check(kPositive);
  fit->add_option("--walltimes", fit_budget.walltimes,
                  "tables of scene and wall_s (inputs/sweep's sweep/scenes.tsv, "
                  "docs/results/scenes*.tsv)")
      ->check(CLI::ExistingFile);
  fit->add_option("--ranks", fit_budget.ranks, "MPI ranks every scene ran on")
      ->capture_default_str()
      ->check(CLI::Range(1, 1000000));
  fit->add_option("--error-curve", fit_budget.curve,
                  "write the measured curve (C_SD error of k of the runs against their core "
                  "time, k = 2..n, 200 draws) to this CSV");

  std::vector<std::string> table_files;
  std::string table_format = "markdown", table_out;
  bool table_si = false, table_shapes = false;
  double table_g = 1.0;
  auto *table = app.add_subcommand(
      "table", "Per-run table (shape, W, L, Q, dQ, dF/dt, d(dF/dt), r, window) and, with "
               "--shapes, the per-shape C_SD table (Table I)");
  table->add_option("runs", table_files, "per-run CSV or JSON files")->required();
  table->add_option("--format", table_format, "markdown, csv or json")->capture_default_str();
  table->add_flag("--si", table_si, "SI units for the per-run table");
  table->add_flag("--shapes", table_shapes, "the per-shape C_SD table instead");
  table->add_option("--g", table_g, "gravity in the input's units")
      ->capture_default_str()
      ->check(kPositive);
  table->add_option("--min-grains", sel.min_window_grains, min_grains_help)
      ->capture_default_str()
      ->check(kNonNegative);
  table->add_option("-o,--output", table_out, "write to this file instead of stdout");

  std::vector<std::string> plot_files;
  std::string plot_dir = ".";
  double plot_g = 1.0;
  bool plot_nognu = false;
  auto *plot = app.add_subcommand(
      "plot", "Figures from per-run results: Q and |dF/dt| vs L per W with Q_no (Figs. 3, 5), "
              "|dF/dt| vs Q with C_SD lines (Figs. 4, 6), C_SD vs bar width; PNG + SVG via "
              "gnuplot");
  plot->add_option("runs", plot_files, "per-run CSV or JSON files")->required();
  plot->add_option("--out", plot_dir, "output directory (must exist)")->capture_default_str();
  plot->add_option("--g", plot_g, "gravity in the input's units")
      ->capture_default_str()
      ->check(kPositive);
  plot->add_option("--min-grains", sel.min_window_grains, min_grains_help)
      ->capture_default_str()
      ->check(kNonNegative);
  plot->add_flag("--no-gnuplot", plot_nognu, "write data and scripts only");

  std::vector<std::string> bev_files;
  std::string bev_plot, bev_out;
  bool bev_json = false, bev_nognu = false;
  auto *bev = app.add_subcommand(
      "beverloo", "Q_no against W from the no-obstacle runs (shape none): fit of the 2d Beverloo "
                  "law Q_no = C (W - k d)^(3/2), Q_no in grains per sqrt(d/g), W in d");
  bev->add_option("runs", bev_files, "per-run CSV or JSON files (runs of shape none are used)")
      ->required();
  bev->add_flag("--json", bev_json, "JSON: C, C_err, k, k_err, corr, chi2, ndof, points");
  bev->add_option("--plot", bev_plot, "write the figure (Q_no vs W with the fit) here");
  bev->add_flag("--no-gnuplot", bev_nognu, "write data and scripts only");
  bev->add_option("-o,--output", bev_out, "write to this file instead of stdout");

  InputArgs conv_args;
  std::vector<std::string> conv_logs;
  std::size_t conv_steps = 10;
  std::optional<std::size_t> conv_log_run;
  bool conv_json = false, conv_csv = false, conv_nognu = false;
  std::string conv_plot, conv_out;
  double conv_g = 1.0;
  auto *conv = app.add_subcommand(
      "convergence", "Error against run time: Q, dF/dt (and C_SD over several files) and their "
                     "errors as the analysed span grows, with wall time from log.lammps");
  add_input_options(conv, conv_args);
  conv->add_option("--log", conv_logs, "log.lammps of the run (one, or one per file)");
  conv->add_option("--log-run", conv_log_run,
                   "0-based index of the log's run that is the discharge (default: the last)");
  conv->add_option("--steps", conv_steps, "number of spans")
      ->capture_default_str()
      ->check(CLI::Range(std::size_t{1}, csd::kMaxSpans));
  conv->add_flag("--json", conv_json, "JSON output");
  conv->add_flag("--csv", conv_csv, "CSV output");
  conv->add_option("--plot", conv_plot, "write the error-vs-span figure into this directory");
  conv->add_flag("--no-gnuplot", conv_nognu, "write data and scripts only");
  conv->add_option("--g", conv_g, "gravity in the input's units")
      ->capture_default_str()
      ->check(kPositive);
  conv->add_option("-o,--output", conv_out, "write to this file instead of stdout");

  csd::ContactInput st;
  std::string st_model = "hertz", st_partner = "grain";
  std::optional<double> st_dt;
  bool st_json = false;
  auto *stab = app.add_subcommand(
      "stability", "Contact duration, restitution and time-step limits of LAMMPS gran/hooke and "
                   "gran/hertz/history contacts, without running LAMMPS (input's units). Exit "
                   "status 3 when --dt exceeds the hard limit");
  stab->add_option("--model", st_model, "hooke or hertz")->capture_default_str();
  stab->add_option("--kn", st.kn, "normal stiffness kn")->required()->check(kPositive);
  stab->add_option("--gamma-n", st.gamma_n, "normal damping gamma_n (1/time)")
      ->required()
      ->check(kNonNegative);
  stab->add_option("--dt", st_dt, "time step to check")->check(kPositive);
  stab->add_option("--v", st.v, "normal impact speed (Hertz; sqrt(g d) in reduced units)")
      ->capture_default_str()
      ->check(kPositive);
  stab->add_option("--mass", st.mass, "grain mass (pi/6)")->capture_default_str()->check(kPositive);
  stab->add_option("--radius", st.radius, "grain radius (1/2)")
      ->capture_default_str()
      ->check(kPositive);
  stab->add_option("--partner", st_partner, "grain, frozen (frozen grain) or wall")
      ->capture_default_str();
  stab->add_option("--warn-divisor", st.warn_divisor, "dt_max = t_c / this")
      ->capture_default_str()
      ->check(kPositive);
  stab->add_option("--fail-divisor", st.fail_divisor, "hard limit = t_c / this")
      ->capture_default_str()
      ->check(kPositive);
  stab->add_flag("--json", st_json, "JSON output (contact_time, dt_max, ...)");

  std::vector<std::string> prof_files, prof_labels;
  double prof_from = 0, prof_to = 1e300, ex_xexit = 17, ex_W = 6;
  bool prof_csv = false, prof_nognu = false;
  std::string prof_plot, ex_file;
  auto *prof = app.add_subcommand(
      "profile", "Time-averaged load along obstacle outlines (compute obstacle/profile, fix "
                 "ave/time mode vector files), one per shape: table and figure");
  prof->add_option("files", prof_files, "fix ave/time files of compute obstacle/profile")
      ->required();
  prof->add_option("--label", prof_labels, "one label per file (default: the file names)");
  auto *ex = app.add_subcommand(
      "exit", "Velocity and packing across the exit (compute silo/exit, mode vector file), "
              "normalised by the centre values, against Janda et al. 2012: v/v0 = "
              "sqrt(1-(2x/W)^2), phi/phi0 = (1-(2x/W)^2)^(1/nu), nu fitted");
  ex->add_option("file", ex_file, "fix ave/time file of compute silo/exit's array")->required();
  ex->add_option("--xexit", ex_xexit, "exit centre")->capture_default_str()->check(kFinite);
  ex->add_option("--W", ex_W, "exit width as given to the compute")
      ->capture_default_str()
      ->check(kPositive);
  for (auto *c : {prof, ex}) {
    c->add_option("--from", prof_from, "first output step averaged")->check(kFinite);
    c->add_option("--to", prof_to, "last output step averaged")->check(kFinite);
    c->add_flag("--csv", prof_csv, "CSV instead of Markdown");
    c->add_option("--plot", prof_plot, "write the figure into this directory");
    c->add_flag("--no-gnuplot", prof_nognu, "write data and scripts only");
  }

  csdcli::AvalancheOptions aval_opt;
  auto *aval = csdcli::add_avalanches(app, aval_opt);
  csdcli::ReplicaOptions rep_opt;
  auto *reps = csdcli::add_replicas(app, rep_opt);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError &e) {
    // --help is not an error; every bad argument exits with 2, as the library's InputError
    return app.exit(e) == 0 ? 0 : 2;
  }
  try {
    if (*aval) return csdcli::cmd_avalanches(aval_opt);
    if (*reps) return csdcli::cmd_replicas(rep_opt);
    if (*run)
      return cmd_run(run_args, run_json, run_csv, run_md, run_si, run_plot, run_nognu, run_out);
    if (*prof || *ex) {
      csd::PlotOptions po;
      po.outdir = prof_plot, po.run = !prof_nognu;
      auto average = [&](const std::string &f) {
        return csd::average_profile(csd::merge_blocks(csd::read_avetime(f)), prof_from, prof_to, f);
      };
      if (*ex) {
        const auto fitted = csd::fit_exit(average(ex_file), ex_xexit, ex_W);
        csd::write_exit(std::cout, fitted, prof_csv);
        if (!prof_plot.empty()) csd::plot_exit(fitted, "exit", po);
        return 0;
      }
      std::vector<csd::Profile> ps;
      for (const auto &f : prof_files)
        ps.push_back(average(f));
      if (prof_labels.empty()) prof_labels = prof_files;
      if (prof_labels.size() != ps.size()) throw csd::InputError("give one --label per file");
      csd::write_profiles(std::cout, prof_labels, ps, prof_csv);
      if (!prof_plot.empty()) csd::plot_profiles(prof_labels, ps, "profile", po);
      return 0;
    }
    if (*bev) return cmd_beverloo(bev_files, bev_json, bev_plot, bev_nognu, bev_out);
    if (*fit)
      return cmd_fit(fit_files, fit_g, sel, fit_json, fit_csv, fit_md, fit_out, fit_budget,
                     fit_model);
    if (*table) {
      const auto rows = read_all_runs(table_files);
      Out o{table_out, {}};
      std::ostream &os = o.get();
      csd::Units u;
      u.si = table_si;
      if (table_format != "markdown" && table_format != "csv" && table_format != "json")
        throw csd::InputError("--format must be markdown, csv or json.");
      if (table_shapes) {
        const auto fits = csd::fit_by_shape(rows, table_g, sel);
        if (table_format == "csv")
          csd::write_shapes_csv(os, fits);
        else if (table_format == "json")
          os << csd::shapes_json(fits).dump(2) << "\n";
        else
          csd::write_shapes_markdown(os, fits);
      } else if (table_format == "csv") {
        csd::write_runs_csv(os, rows, u);
      } else if (table_format == "json") {
        json j;
        j["runs"] = json::array();
        for (const auto &r : rows)
          j["runs"].push_back(csd::run_json(r, u));
        os << j.dump(2) << "\n";
      } else {
        csd::write_runs_markdown(os, rows, u);
      }
      return 0;
    }
    if (*plot) {
      const auto rows = read_all_runs(plot_files);
      csd::PlotOptions po;
      po.outdir = plot_dir;
      po.run = !plot_nognu;
      std::vector<std::string> files = csd::plot_vs_L(rows, "q_dfdt_vs_L", po, sel);
      if (files.empty())
        std::cerr << "csd plot: no Q and |dF/dt| against L: every run with an obstacle has fewer "
                     "than "
                  << sel.min_window_grains
                  << " grains in its window (left out, as by the C_SD fit); run longer scenes or "
                     "lower --min-grains.\n";
      for (auto &f :
           csd::plot_csd(rows, csd::fit_by_shape(rows, plot_g, sel), plot_g, "dfdt_vs_Q", po))
        files.push_back(f);
      {
        const auto fits = csd::fit_by_shape(rows, plot_g, sel);
        for (auto &f : csd::plot_csd_vs_L(rows, fits, plot_g, "csd_vs_L", po))
          files.push_back(f);
      }
      for (auto &f : csd::plot_vs_width(rows, plot_g, "csd_vs_width", po, sel))
        files.push_back(f);
      for (const auto &f : files)
        std::cout << f << "\n";
      return 0;
    }
    if (*conv)
      return cmd_convergence(conv_args, conv_logs, conv_steps, conv_log_run, conv_json, conv_csv,
                             conv_plot, conv_nognu, conv_g, conv_out);
    if (*stab) return cmd_stability(st, st_model, st_partner, st_dt, st_json);
  } catch (const csd::InputError &e) {
    std::cerr << "csd: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception &e) {
    std::cerr << "csd: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
