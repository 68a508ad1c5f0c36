// csd plot: the subcommand's options and its body.
#pragma once

#include "options.h"

#include <CLI/CLI.hpp>

namespace csdcli {

struct PlotCommandOptions {
  RunTables runs;
  PlotArgs plot{".", false}; // the output directory must exist
};

// Registers `plot` on app, filling opt when parsed.
CLI::App *add_plot(CLI::App &app, PlotCommandOptions &opt);
// Runs it: the figures of the paper from per-run results, their files on stdout.
int cmd_plot(const PlotCommandOptions &opt);

} // namespace csdcli
