// csd causes: the subcommand's options and its body.
#pragma once

#include "options.h"

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace csdcli {

struct CausesOptions {
  std::vector<std::string> variants; // NAME=FILE or NAME=FILE:BASE, the default first
  RunTables runs;                    // --g, --min-grains (the variants name the files)
  Format format = Format::text;      // text: Markdown
  std::string out;                   // "" = stdout
};

// Registers `causes` on app, filling opt when parsed.
CLI::App *add_causes(CLI::App &app, CausesOptions &opt);
// Runs it: docs/results/causes.csv (--csv) or its Markdown table.
int cmd_causes(const CausesOptions &opt);

} // namespace csdcli
