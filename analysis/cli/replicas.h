// csd replicas: the subcommand's options and its body.
#pragma once

#include "options.h"

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace csdcli {

struct ReplicaOptions {
  RunTables runs;
  std::size_t min_runs = 3;
  Format format = Format::text; // text: Markdown
  std::string out;              // "" = stdout
};

// The inputs and outputs of `replicas` and `packing` on c: the run tables, --min-runs, the
// format flags (csv_help for --csv) and -o.
void add_replica_options(CLI::App *c, ReplicaOptions &opt, const char *csv_help);

// Registers `replicas` on app, filling opt when parsed.
CLI::App *add_replicas(CLI::App &app, ReplicaOptions &opt);
// Runs it: one row per scene (shape, W, L) with at least min_runs runs.
int cmd_replicas(const ReplicaOptions &opt);

} // namespace csdcli
