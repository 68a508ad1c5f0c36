// csd: from LAMMPS output (fix ave/time series, dump custom, log.lammps) to Q, dF/dt and C_SD.
// A thin layer over the csd library: each subcommand's options and body are in its own file.
#include "avalanches.h"
#include "beverloo.h"
#include "beyond.h"
#include "causes.h"
#include "collect.h"
#include "convergence.h"
#include "exit.h"
#include "fit.h"
#include "packing.h"
#include "plot.h"
#include "profile.h"
#include "replicas.h"
#include "report.h"
#include "run.h"
#include "shapes.h"
#include "stability.h"
#include "stability_study.h"
#include "table.h"

#include "csd/errors.h"

#include <CLI/CLI.hpp>

#include <functional>
#include <iostream>
#include <memory>
#include <utility>
#include <vector>

namespace {

// A subcommand and its body, which runs on the options its parse filled in.
using Command = std::pair<CLI::App *, std::function<int()>>;

template <class Options>
Command add(CLI::App &app, CLI::App *(*add_cmd)(CLI::App &, Options &),
            int (*cmd)(const Options &)) {
  auto opt = std::make_shared<Options>();
  return {add_cmd(app, *opt), [cmd, opt] { return cmd(*opt); }};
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
  try { // registering reads the shapes (--shape's help), which a bad $SILO_SHAPES fails
    // registered in this order (a braced list is evaluated left to right): the order of --help
    const std::vector<Command> commands = {
        add(app, csdcli::add_run, csdcli::cmd_run),
        add(app, csdcli::add_fit, csdcli::cmd_fit),
        add(app, csdcli::add_table, csdcli::cmd_table),
        add(app, csdcli::add_plot, csdcli::cmd_plot),
        add(app, csdcli::add_beverloo, csdcli::cmd_beverloo),
        add(app, csdcli::add_convergence, csdcli::cmd_convergence),
        add(app, csdcli::add_stability, csdcli::cmd_stability),
        add(app, csdcli::add_stability_study, csdcli::cmd_stability_study),
        add(app, csdcli::add_profile, csdcli::cmd_profile),
        add(app, csdcli::add_exit, csdcli::cmd_exit),
        add(app, csdcli::add_avalanches, csdcli::cmd_avalanches),
        add(app, csdcli::add_replicas, csdcli::cmd_replicas),
        add(app, csdcli::add_packing, csdcli::cmd_packing),
        add(app, csdcli::add_beyond, csdcli::cmd_beyond),
        add(app, csdcli::add_causes, csdcli::cmd_causes),
        add(app, csdcli::add_shapes, csdcli::cmd_shapes),
        add(app, csdcli::add_report, csdcli::cmd_report),
        add(app, csdcli::add_scenes, csdcli::cmd_scenes),
        add(app, csdcli::add_merge, csdcli::cmd_merge)};
    try {
      app.parse(argc, argv);
    } catch (const CLI::ParseError &e) {
      // --help is not an error; every bad argument exits with 2, as the library's InputError
      return app.exit(e) == 0 ? 0 : 2;
    }
    for (const auto &[sub, body] : commands)
      if (*sub) return body();
  } catch (const csd::InputError &e) {
    std::cerr << "csd: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception &e) {
    std::cerr << "csd: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
