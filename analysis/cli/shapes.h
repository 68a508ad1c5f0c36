// csd shapes: the subcommand's options and its body.
#pragma once

#include <CLI/CLI.hpp>

#include <string>

namespace csdcli {

struct ShapesOptions {
  std::string format = "list"; // list: the names; lammps: in.silo's shape table
  std::string in_silo;         // an in.silo whose shape table and thresholds are replaced
  std::string out;             // "" = stdout
};

// Registers `shapes` on app, filling opt when parsed.
CLI::App *add_shapes(CLI::App &app, ShapesOptions &opt);
// Runs it: the shapes of csd::shapes() as names or as in.silo's table, or an in.silo brought up
// to date.
int cmd_shapes(const ShapesOptions &opt);

} // namespace csdcli
