// csd plot: figures from per-run results.
#include "plot.h"

#include "csd/plot.h"
#include "csd/table.h"

#include <iostream>

namespace csdcli {

CLI::App *add_plot(CLI::App &app, PlotCommandOptions &opt) {
  auto *c = app.add_subcommand(
      "plot", "Figures from per-run results: Q and |dF/dt| vs L per W with Q_no (Figs. 3, 5), "
              "|dF/dt| vs Q with C_SD lines (Figs. 4, 6), C_SD vs bar width; PNG + SVG via "
              "gnuplot");
  add_run_tables(c, opt.runs);
  add_plot_options(c, opt.plot, "--out", "output directory (must exist)");
  return c;
}

int cmd_plot(const PlotCommandOptions &opt) {
  const auto rows = csd::read_all_runs(opt.runs.files);
  const double gacc = opt.runs.g;
  const csd::FitSelection &sel = opt.runs.sel;
  const csd::PlotOptions po = opt.plot.options();
  std::vector<std::string> files = csd::plot_vs_L(rows, "q_dfdt_vs_L", po, sel);
  if (files.empty())
    std::cerr << "csd plot: no Q and |dF/dt| against L: every run with an obstacle has fewer than "
              << sel.min_window_grains
              << " grains in its window (left out, as by the C_SD fit); run longer scenes or "
                 "lower --min-grains.\n";
  const auto fits = csd::fit_by_shape(rows, gacc, sel);
  for (auto &f : csd::plot_csd(rows, fits, gacc, "dfdt_vs_Q", po))
    files.push_back(f);
  for (auto &f : csd::plot_csd_vs_L(rows, fits, gacc, "csd_vs_L", po))
    files.push_back(f);
  for (auto &f : csd::plot_vs_width(rows, gacc, "csd_vs_width", po, sel))
    files.push_back(f);
  for (const auto &f : files)
    std::cout << f << "\n";
  return 0;
}

} // namespace csdcli
