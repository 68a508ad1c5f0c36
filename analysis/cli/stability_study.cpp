// csd stability-study: the stability study's table from its run directories.
#include "stability_study.h"

#include "options.h"

#include "csd/stability_study.h"

#include <fstream>
#include <iostream>

namespace csdcli {

CLI::App *add_stability_study(CLI::App &app, StabilityStudyOptions &opt) {
  auto *c = app.add_subcommand(
      "stability-study",
      "The stability study's table (docs/stability/results.csv): for each run directory of "
      "docs/stability/run.sh (scene.log, scene.series.txt of inputs/in.silo) its contact "
      "parameters, Q and dF/dt at output intervals 1, 2, 4 and 10 rows and over the first 30 "
      "time units, and its fill and discharge wall times; a directory without a series yet is "
      "left out");
  c->add_option("runs", opt.runs, "run directories")->required()->check(CLI::ExistingDirectory);
  add_output_option(c, opt.out);
  return c;
}

int cmd_stability_study(const StabilityStudyOptions &opt) {
  const std::string table = csd::stability_table(opt.runs, std::cerr);
  std::ofstream file;
  output(opt.out, file) << table;
  return 0;
}

} // namespace csdcli
