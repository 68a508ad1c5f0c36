// csd table: the subcommand's options and its body.
#pragma once

#include "options.h"

#include <CLI/CLI.hpp>

#include <string>

namespace csdcli {

struct TableOptions {
  RunTables runs;
  std::string format = "markdown"; // markdown, csv or json
  bool si = false;
  bool shapes = false;      // the per-shape C_SD table instead of the per-run one
  std::string out;          // "" = stdout
  std::string clogged_from; // a scenes.tsv whose statuses set the rows' clogged ("" = keep)
};

// Registers `table` on app, filling opt when parsed.
CLI::App *add_table(CLI::App &app, TableOptions &opt);
// Runs it: the per-run or the per-shape table.
int cmd_table(const TableOptions &opt);

} // namespace csdcli
