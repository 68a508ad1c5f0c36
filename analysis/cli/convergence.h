// csd convergence: the subcommand's options and its body.
#pragma once

#include "options.h"

#include <CLI/CLI.hpp>

#include <optional>
#include <string>
#include <vector>

namespace csdcli {

struct ConvergenceOptions {
  InputOptions input;
  std::vector<std::string> logs; // one log.lammps, or one per file
  std::optional<std::size_t> log_run;
  std::size_t steps = 10;
  double g = 1.0;
  Format format = Format::text;
  PlotArgs plot;   // errors against the span
  std::string out; // "" = stdout
};

// Registers `convergence` on app, filling opt when parsed.
CLI::App *add_convergence(CLI::App &app, ConvergenceOptions &opt);
// Runs it: Q, dF/dt (and C_SD over several files of one shape) as the span grows.
int cmd_convergence(const ConvergenceOptions &opt);

} // namespace csdcli
