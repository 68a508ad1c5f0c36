// csd exit: velocity and packing across the exit.
#include "exit.h"

#include "csd/profile.h"

#include <iostream>

namespace csdcli {

CLI::App *add_exit(CLI::App &app, ExitOptions &opt) {
  auto *c = app.add_subcommand(
      "exit", "Velocity and packing across the exit (compute silo/exit, mode vector file), "
              "normalised by the centre values, against Janda et al. 2012: v/v0 = "
              "sqrt(1-(2x/W)^2), phi/phi0 = (1-(2x/W)^2)^(1/nu), nu fitted");
  c->add_option("file", opt.file, "fix ave/time file of compute silo/exit's array")->required();
  c->add_option("--xexit", opt.xexit, "exit centre")->capture_default_str()->check(kFinite);
  c->add_option("--W", opt.W, "exit width as given to the compute")
      ->capture_default_str()
      ->check(kPositive);
  add_profile_span(c, opt.span);
  add_format_flags(c, opt.format, {{Format::csv, "CSV instead of Markdown"}});
  add_plot_options(c, opt.plot, "--plot", "write the figure into this directory");
  return c;
}

int cmd_exit(const ExitOptions &opt) {
  const auto fitted = csd::fit_exit(opt.span.average(opt.file), opt.xexit, opt.W);
  csd::write_exit(std::cout, fitted, opt.format == Format::csv);
  if (!opt.plot.dir.empty()) csd::plot_exit(fitted, "exit", opt.plot.options());
  return 0;
}

} // namespace csdcli
