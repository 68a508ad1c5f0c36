// csd stability-study: docs/stability/results.csv from the study's run directories; the
// subcommand's options and its body.
#pragma once

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace csdcli {

struct StabilityStudyOptions {
  std::vector<std::string> runs; // run directories (scene.log, scene.series.txt)
  std::string out;               // "" = stdout
};

// Registers `stability-study` on app, filling opt when parsed.
CLI::App *add_stability_study(CLI::App &app, StabilityStudyOptions &opt);
// Runs it: the study's table (csd/stability_study.h).
int cmd_stability_study(const StabilityStudyOptions &opt);

} // namespace csdcli
