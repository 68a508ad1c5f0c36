// csd report: the project's reports (docs/NAME.md) from their templates (docs/NAME/report.md.in)
// and the committed tables (docs/results/), with their figures (docs/NAME/figs/, or the report's
// own directory).
#pragma once

#include "options.h"

#include "csd/report.h"

#include <CLI/CLI.hpp>

#include <string>

namespace csdcli {

struct ReportOptions {
  std::string name;          // which report: a key of report_builders()
  std::string docs = "docs"; // the docs directory: templates, results/, and the reports
  PlotArgs plot;             // its dir is the report's figure directory unless given
};

// Where a report reads and writes, relative to the docs directory (the working directory while
// it is built, so that no path in a report depends on the checkout).
struct ReportPaths {
  std::string name;      // e.g. "avalanches"
  std::string results;   // "results"
  std::string figs;      // the report's figure directory, e.g. "NAME/figs" (or --figs)
  csd::PlotOptions plot; // figures into figs
};

// The placeholders of a report, filled from paths.results; building them may write tables into
// results/ and figures into figs.
using ReportBuilder = csd::Renderers (*)(const ReportPaths &paths);
csd::Renderers avalanches_report(const ReportPaths &paths);
csd::Renderers stability_report(const ReportPaths &paths);
csd::Renderers reproduction_report(const ReportPaths &paths);
csd::Renderers performance_report(const ReportPaths &paths);
csd::Renderers beyond_report(const ReportPaths &paths);

// Registers `report` on app, filling opt when parsed.
CLI::App *add_report(CLI::App &app, ReportOptions &opt);
// Runs it: docs/NAME.md from docs/NAME/report.md.in.
int cmd_report(const ReportOptions &opt);

} // namespace csdcli
