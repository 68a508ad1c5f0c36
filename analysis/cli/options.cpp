// The shared options of options.h.
#include "options.h"

#include "csd/avetime.h"
#include "csd/errors.h"
#include "csd/series.h"
#include "csd/shapes.h"

#include <cmath>
#include <iostream>

namespace csdcli {

namespace {

CLI::Validator number_check(const std::string &what, bool (*ok)(double)) {
  return CLI::Validator(
      [what, ok](std::string &in) -> std::string {
        double v = 0;
        if (CLI::detail::lexical_cast(in, v) && std::isfinite(v) && ok(v)) return {};
        return "Value " + in + " is not " + what;
      },
      what);
}

const char *flag_name(Format f) {
  static const char *const names[] = {"", "--json", "--csv", "--markdown"}; // as Format
  return names[static_cast<int>(f)];
}

} // namespace

const CLI::Validator kFinite = number_check("a finite number", [](double) { return true; });
const CLI::Validator kPositive =
    number_check("a finite number > 0", [](double v) { return v > 0; });
const CLI::Validator kNonNegative =
    number_check("a finite number >= 0", [](double v) { return v >= 0; });

void add_format_flags(CLI::App *app, Format &format, std::initializer_list<FormatFlag> flags) {
  std::vector<CLI::Option *> added;
  for (const FormatFlag &f : flags) {
    auto *o = app->add_flag_callback(
        flag_name(f.format), [&format, to = f.format] { format = to; }, f.help);
    for (auto *other : added)
      o->excludes(other); // both ways
    added.push_back(o);
  }
}

void add_output_option(CLI::App *app, std::string &path) {
  app->add_option("-o,--output", path, "write to this file instead of stdout");
}

std::ofstream open_for_writing(const std::string &path) {
  std::ofstream f(path);
  if (!f)
    throw csd::ToolError("Cannot write " + path + "; check that the output directory exists.");
  return f;
}

std::ostream &output(const std::string &path, std::ofstream &file) {
  if (path.empty()) return std::cout;
  file = open_for_writing(path);
  return file;
}

csd::PlotOptions PlotArgs::options() const {
  csd::PlotOptions po;
  po.outdir = dir;
  po.run = !no_gnuplot;
  return po;
}

void add_plot_options(CLI::App *app, PlotArgs &p, const std::string &name,
                      const std::string &help) {
  app->add_option(name, p.dir, help)->capture_default_str();
  app->add_flag("--no-gnuplot", p.no_gnuplot, "write the figures' data and scripts only");
}

CLI::Option *add_run_files(CLI::App *app, std::vector<std::string> &files,
                           const std::string &help) {
  return app->add_option("runs", files, help)->required();
}

void add_fit_selection(CLI::App *app, RunTables &t) {
  app->add_option("--g", t.g, "gravity in the input's units (1 in reduced units)")
      ->capture_default_str()
      ->check(kPositive);
  app->add_option("--min-grains", t.sel.min_window_grains,
                  "leave out of the C_SD fit the runs whose steady window discharged fewer "
                  "grains (runs that clogged soon after the opening); 0 keeps every run")
      ->capture_default_str()
      ->check(kNonNegative);
}

CLI::Option *add_run_tables(CLI::App *app, RunTables &t) {
  auto *files = add_run_files(app, t.files);
  add_fit_selection(app, t);
  return files;
}

void add_input_options(CLI::App *app, InputOptions &a) {
  app->add_option("files", a.files, "LAMMPS fix ave/time files (or dump files with --dump)")
      ->required();
  app->add_flag("--dump", a.dump, "the files are dump custom text files (also .gz)");
  app->add_option("--time", a.series.time,
                  "time column, header name or 1-based index (default: " + csd::time_column_text() +
                      "; or TimeStep x --dt)");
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
  a.mass_per_grain_opt =
      app->add_option("--mass-per-grain", a.series.mass_per_grain,
                      "grain mass in rho d^3 (pi/6 for d = rho = 1; default: the series' "
                      "title's grain_mass)")
          ->capture_default_str()
          ->check(kPositive);
  app->add_option("--dt", a.series.dt,
                  "time per step, when time comes from TimeStep (dump: from its "
                  "timestep when it has no ITEM: TIME)")
      ->check(kPositive);
  app->add_option("--t0", a.series.t0,
                  "exit-opening time (time unit of the input); default: first row")
      ->check(kFinite);
  app->add_option("--tmin", a.window.tmin,
                  "window start (time unit of the input); default: automatic")
      ->check(kFinite);
  app->add_option("--tmax", a.window.tmax,
                  "window end (time unit of the input); default: automatic")
      ->check(kFinite);
  app->add_option("--row", a.row, "vector-mode ave/time files: use this 1-based row");
  app->add_option("--clog-time", a.window.clog_time,
                  "no outflow for this long (time unit) ends the window: a clog or an empty "
                  "silo (inputs/thresholds.tsv)")
      ->capture_default_str()
      ->check(kPositive);
  app->add_option("--empty-frac", a.window.empty_frac,
                  "an outflow stopped with more than this fraction of --ngrains left is a clog, "
                  "else the silo ran empty (inputs/thresholds.tsv)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1.0));
  app->add_option("--surface", a.series.surface,
                  "free-surface height column (height above the obstacle's top), used when "
                  "present; 'none' ignores it")
      ->capture_default_str();
  app->add_option("--surface-stop", a.window.surface_stop,
                  "the window ends when the free surface is this high above the obstacle's "
                  "top (length unit)")
      ->capture_default_str()
      ->check(kFinite);
  app->add_flag_callback(
      "--no-break", [&a] { a.window.detect_break = false; },
      "no broken-line fits: no start or end of the window from them, no diagnostic");
  app->add_option("--exit-y", a.dump_series.exit_y, "dump: exit plane height (length unit)")
      ->capture_default_str()
      ->check(kFinite);
  app->add_option("--obstacle-type", a.dump_series.obstacle_types,
                  "dump: atom type(s) of the obstacle");
  app->add_option("--obstacle-ids", a.dump_series.obstacle_ids, "dump: atom ids of the obstacle");
  app->add_option("--grain-type", a.dump_series.grain_types,
                  "dump: flowing grain type(s); default: every non-obstacle type");
  // the library's own check, before any file is read
  const CLI::Validator known_shape(
      [](std::string &in) -> std::string {
        try {
          csd::check_shape(in);
          return {};
        } catch (const csd::InputError &e) {
          return e.what();
        }
      },
      "");
  a.shape_opt = app->add_option("--shape", a.meta.shape,
                                "obstacle: " + csd::shape_names(csd::shapes()) +
                                    " (default: the series' title, as in.silo writes it, else "
                                    "unknown: left out of fits; the shapes of $SILO_SHAPES if "
                                    "set, else of inputs/shapes.tsv)")
                    ->check(known_shape);
  a.W_opt = app->add_option("--W", a.meta.W, "exit width (d; default: the title's, else 0)")
                ->check(kPositive);
  a.L_opt = app->add_option("--L", a.meta.L, "exit plane to obstacle bottom (d; default: title)")
                ->check(kNonNegative);
  a.seed_opt = app->add_option("--seed", a.meta.seed, "seed of the run (default: title)");
  a.ngrains_opt = app->add_option("--ngrains", a.meta.ngrains,
                                  "grains poured into the silo: a stall with more than "
                                  "empty_frac of them left is a clog (default: title, else "
                                  "unknown: no run is taken as clogged)")
                      ->check(kPositive);
  app->add_flag("-q,--quiet", a.quiet, "no progress lines on stderr");
}

csd::Profile ProfileSpan::average(const std::string &file) const {
  return csd::average_profile(csd::merge_blocks(csd::read_avetime(file)), from, to, file);
}

void add_profile_span(CLI::App *app, ProfileSpan &s) {
  app->add_option("--from", s.from, "first output step averaged")->check(kFinite);
  app->add_option("--to", s.to, "last output step averaged")->check(kFinite);
}

} // namespace csdcli
