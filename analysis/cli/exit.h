// csd exit: the subcommand's options and its body.
#pragma once

#include "options.h"

#include <CLI/CLI.hpp>

#include <string>

namespace csdcli {

struct ExitOptions {
  std::string file;
  double xexit = 17, W = 6; // as given to compute silo/exit
  ProfileSpan span;
  Format format = Format::text; // text: Markdown
  PlotArgs plot;
};

// Registers `exit` on app, filling opt when parsed.
CLI::App *add_exit(CLI::App &app, ExitOptions &opt);
// Runs it: velocity and packing across the exit against Janda et al. 2012.
int cmd_exit(const ExitOptions &opt);

} // namespace csdcli
