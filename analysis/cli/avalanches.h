// csd avalanches: the subcommand's options and its body.
#pragma once

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace csdcli {

struct AvalancheOptions {
  std::vector<std::string> files;
  bool keep_first = false; // avalanche 0 starts from the filled silo, not from an unclog
  long smin = -1;          // tail start, grains (-1: the median)
  bool json = false;
  bool csv = false;      // the scene table as CSV
  bool markdown = false; // the scene table and the findings, for a report
  std::string output;    // file for the output ("" = standard output)
  std::string plot;      // directory for the figures ("" = none)
  bool no_gnuplot = false;
};

// Registers `avalanches` on app, filling opt when parsed.
CLI::App *add_avalanches(CLI::App &app, AvalancheOptions &opt);
// Runs it: one row per file and one per scene (files of the same shape, W and L pooled).
int cmd_avalanches(const AvalancheOptions &opt);

} // namespace csdcli
