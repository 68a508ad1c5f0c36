// csd run: the subcommand's options and its body.
#pragma once

#include "options.h"

#include <CLI/CLI.hpp>

#include <string>

namespace csdcli {

struct RunOptions {
  InputOptions input;
  Format format = Format::text;
  bool si = false;
  PlotArgs plot;   // M(t), F(t) figures
  std::string out; // "" = stdout
};

// Registers `run` on app, filling opt when parsed.
CLI::App *add_run(CLI::App &app, RunOptions &opt);
// Runs it: Q and dF/dt of each file (of all dump files together, with --dump).
int cmd_run(const RunOptions &opt);

} // namespace csdcli
