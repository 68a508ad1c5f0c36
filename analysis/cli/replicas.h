// csd replicas: the subcommand's options and its body.
#pragma once

#include "csd/csdfit.h"

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace csdcli {

struct ReplicaOptions {
  std::vector<std::string> files;
  double g = 1.0;
  csd::FitSelection sel;
  std::size_t min_runs = 3;
  bool csv = false;
  std::string out; // "" = stdout
};

// Registers `replicas` on app, filling opt when parsed.
CLI::App *add_replicas(CLI::App &app, ReplicaOptions &opt);
// Runs it: one row per scene (shape, W, L) with at least min_runs runs.
int cmd_replicas(const ReplicaOptions &opt);

} // namespace csdcli
