// The options several subcommands share, each declared once here: number checks, the output
// format and file, figures, the per-run tables csd run writes, the series input of run and
// convergence, and the averaging span of profile and exit.
#pragma once

#include "csd/csdfit.h"
#include "csd/dump.h"
#include "csd/plot.h"
#include "csd/profile.h"
#include "csd/run.h"
#include "csd/series.h"
#include "csd/table.h"
#include "csd/window.h"

#include <CLI/CLI.hpp>

#include <fstream>
#include <initializer_list>
#include <ostream>
#include <string>
#include <vector>

namespace csdcli {

// CLI11 reads "nan" and "inf" into doubles and its ranges let NaN through: every floating-point
// option is checked by one of these instead.
extern const CLI::Validator kFinite, kPositive, kNonNegative;

// What a subcommand prints: its readable text, or what one of its format flags asks for.
enum class Format { text, json, csv, markdown };
struct FormatFlag {
  Format format; // json, csv or markdown: the flag --json, --csv or --markdown
  const char *help;
};
// The flags exclude each other: two formats at once are refused, not one of them picked.
void add_format_flags(CLI::App *app, Format &format, std::initializer_list<FormatFlag> flags);

// -o FILE, and the stream it names: stdout when path is empty, else `file` opened on it.
void add_output_option(CLI::App *app, std::string &path);
std::ostream &output(const std::string &path, std::ofstream &file);
// Throws ToolError, as the library's figures do, when path cannot be written.
std::ofstream open_for_writing(const std::string &path);

// Figures: a directory to write them into ("" = none) and whether to run gnuplot.
struct PlotArgs {
  std::string dir;
  bool no_gnuplot = false;
  csd::PlotOptions options() const;
};
// `name` DIR (--plot, or plot's --out) and --no-gnuplot.
void add_plot_options(CLI::App *app, PlotArgs &p, const std::string &name, const std::string &help);

// Per-run tables (csd run --csv/--json outputs) and which of their runs enter a C_SD fit.
struct RunTables {
  std::vector<std::string> files;
  double g = 1.0; // gravity in the input's units
  csd::FitSelection sel;
};
CLI::Option *add_run_files(CLI::App *app, std::vector<std::string> &files,
                           const std::string &help = "per-run CSV or JSON files");
// --g and --min-grains.
void add_fit_selection(CLI::App *app, RunTables &t);
// The files, --g and --min-grains.
CLI::Option *add_run_tables(CLI::App *app, RunTables &t);

// The series of run and convergence: how to read the files, find the window and name the scene.
struct InputOptions {
  std::vector<std::string> files;
  bool dump = false;
  csd::SeriesOptions series;
  csd::DumpSeriesOptions dump_series; // its dt is series.dt, the one --dt
  csd::WindowOptions window;
  std::size_t row = 0;
  // the scene as given; each one left out comes from the series' title (in.silo writes it)
  csd::RunMeta meta;
  CLI::Option *shape_opt = nullptr, *W_opt = nullptr, *L_opt = nullptr, *seed_opt = nullptr,
              *ngrains_opt = nullptr;
  CLI::Option *mass_per_grain_opt = nullptr; // given: the title's grain_mass is not used
  bool quiet = false;
};
void add_input_options(CLI::App *app, InputOptions &a);

// The output steps a profile or exit file is averaged over (--from, --to).
struct ProfileSpan {
  double from = 0, to = 1e300;
  csd::Profile average(const std::string &file) const;
};
void add_profile_span(CLI::App *app, ProfileSpan &s);

using csd::pm;

} // namespace csdcli
