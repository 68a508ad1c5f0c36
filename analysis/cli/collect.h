// csd scenes and csd merge: collect.sh's steps (docs/reproduction/collect.sh), the subcommands'
// options and their bodies.
#pragma once

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace csdcli {

struct ScenesOptions {
  std::vector<std::string> runs; // inputs/sweep --runs directories
  std::string out;               // "" = stdout
};

struct MergeOptions {
  std::string old_table, new_table; // the committed table (rewritten) and the rows to merge in
  bool tsv = false;                 // tab-separated, else comma-separated
};

// Registers `scenes` on app, filling opt when parsed.
CLI::App *add_scenes(CLI::App &app, ScenesOptions &opt);
// Runs it: the status table of the finished scenes (csd/collect.h).
int cmd_scenes(const ScenesOptions &opt);

// Registers `merge` on app, filling opt when parsed.
CLI::App *add_merge(CLI::App &app, MergeOptions &opt);
// Runs it: the new table's rows merged into the committed table, in place.
int cmd_merge(const MergeOptions &opt);

} // namespace csdcli
