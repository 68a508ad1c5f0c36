// csd beyond: the subcommand's options and its body.
#pragma once

#include "options.h"

#include <CLI/CLI.hpp>

#include <string>

namespace csdcli {

struct BeyondOptions {
  RunTables runs;
  Format format = Format::text; // text: Markdown
  std::string out;              // "" = stdout
};

// Registers `beyond` on app, filling opt when parsed.
CLI::App *add_beyond(CLI::App &app, BeyondOptions &opt);
// Runs it: C_SD per scene size, shape, W and L (csd/beyond.h).
int cmd_beyond(const BeyondOptions &opt);

} // namespace csdcli
