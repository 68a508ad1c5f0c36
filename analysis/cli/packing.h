// csd packing: the subcommand's options and its body.
#pragma once

#include "options.h"

#include <CLI/CLI.hpp>

#include <string>

namespace csdcli {

struct PackingOptions {
  RunTables runs;
  std::size_t min_runs = 3;
  Format format = Format::text; // text: Markdown
  std::string out;              // "" = stdout
};

// Registers `packing` on app, filling opt when parsed.
CLI::App *add_packing(CLI::App &app, PackingOptions &opt);
// Runs it: one row per shape with replicas, then the row over all scenes.
int cmd_packing(const PackingOptions &opt);

} // namespace csdcli
