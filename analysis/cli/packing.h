// csd packing: the subcommand's registration and its body (its options are `replicas`').
#pragma once

#include "replicas.h"

#include <CLI/CLI.hpp>

namespace csdcli {

// Registers `packing` on app, filling opt when parsed.
CLI::App *add_packing(CLI::App &app, ReplicaOptions &opt);
// Runs it: one row per shape with replicas, then the row over all scenes.
int cmd_packing(const ReplicaOptions &opt);

} // namespace csdcli
