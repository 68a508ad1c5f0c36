// csd avalanches: the subcommand's options and its body.
#pragma once

#include "options.h"

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace csdcli {

struct AvalancheOptions {
  std::vector<std::string> files;
  bool keep_first = false;      // avalanche 0 starts from the filled silo, not from an unclog
  long smin = -1;               // tail start, grains (-1: the median)
  Format format = Format::text; // text: the file and scene tables; csv, markdown: the scenes
  std::string output;           // -o FILE ("" = standard output)
  PlotArgs plot;                // survival, <s> against L
};

// Registers `avalanches` on app, filling opt when parsed.
CLI::App *add_avalanches(CLI::App &app, AvalancheOptions &opt);
// Runs it: one row per file and one per scene (files of the same shape, W and L pooled).
int cmd_avalanches(const AvalancheOptions &opt);

} // namespace csdcli
