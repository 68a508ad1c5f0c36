// csd beverloo: the subcommand's options and its body.
#pragma once

#include "options.h"

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace csdcli {

struct BeverlooOptions {
  std::vector<std::string> files;
  Format format = Format::text;
  PlotArgs plot;   // Q_no against W with the fit
  std::string out; // "" = stdout
};

// Registers `beverloo` on app, filling opt when parsed.
CLI::App *add_beverloo(CLI::App &app, BeverlooOptions &opt);
// Runs it: the 2d Beverloo law fitted to Q_no against W.
int cmd_beverloo(const BeverlooOptions &opt);

} // namespace csdcli
