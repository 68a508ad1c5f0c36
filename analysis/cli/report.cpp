// csd report: one report of docs/ built from its template and the committed tables.
#include "report.h"

#include "csd/errors.h"

#include <filesystem>
#include <iostream>
#include <map>

namespace csdcli {

namespace {

// A report csd builds and where its figures go.
struct Report {
  ReportBuilder build;
  std::string figs; // relative to the docs directory
  bool own_figs;    // figs holds only what this report draws: emptied before each build
};

/* ---------------------------------------------------------------------- */
// The reports csd builds, by name.
const std::map<std::string, Report> &report_builders() {
  static const std::map<std::string, Report> b = {
      {"avalanches", {avalanches_report, "avalanches/figs", true}},
      {"beyond", {beyond_report, "beyond/figs", true}},
      // no figures: the directory holds the template only
      {"performance", {performance_report, "performance", false}},
      {"reproduction", {reproduction_report, "reproduction/figs", true}},
      // its figures sit beside the study's results in docs/stability/
      {"stability", {stability_report, "stability", false}}};
  return b;
}

} // namespace

/* ---------------------------------------------------------------------- */
CLI::App *add_report(CLI::App &app, ReportOptions &opt) {
  auto *c = app.add_subcommand(
      "report", "A report of docs/ (docs/NAME.md) from its template (docs/NAME/report.md.in): "
                "its tables (written into docs/results/), figures (docs/NAME/figs/) and the "
                "numbers in its prose, all from the committed results; no LAMMPS run");
  std::vector<std::string> names;
  for (const auto &[name, builder] : report_builders())
    names.push_back(name);
  c->add_option("name", opt.name, "the report")->required()->check(CLI::IsMember(names));
  c->add_option("--docs", opt.docs, "the docs directory")
      ->capture_default_str()
      ->check(CLI::ExistingDirectory);
  add_plot_options(c, opt.plot, "--figs",
                   "write the figures here (default: docs/NAME/figs, emptied first; docs/stability "
                   "for stability; a directory given here is not emptied)");
  return c;
}

/* ---------------------------------------------------------------------- */
int cmd_report(const ReportOptions &opt) {
  namespace fs = std::filesystem;
  const Report &report = report_builders().at(opt.name);
  ReportPaths p;
  p.name = opt.name;
  p.results = "results";
  PlotArgs plot = opt.plot;
  // --figs is relative to where csd was started, the rest to the docs directory
  const fs::path figs = plot.dir.empty() ? fs::path(opt.docs) / report.figs : fs::path(plot.dir);
  fs::create_directories(figs);
  plot.dir = fs::relative(figs, opt.docs).generic_string();
  fs::current_path(opt.docs);
  // only what this build draws; a directory given with --figs is the user's and keeps its files
  if (report.own_figs && opt.plot.dir.empty())
    for (const auto &f : fs::directory_iterator(plot.dir))
      if (f.is_regular_file()) fs::remove(f.path());
  p.figs = plot.dir;
  p.plot = plot.options();
  const std::string in = opt.name + "/report.md.in", out = opt.name + ".md";
  csd::render_template_file(in, out, report.build(p));
  std::cerr << "report: wrote " << (fs::path(opt.docs) / out).generic_string() << "\n";
  return 0;
}

} // namespace csdcli
