// csd profile: the subcommand's options and its body.
#pragma once

#include "options.h"

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace csdcli {

struct ProfileOptions {
  std::vector<std::string> files, labels;
  ProfileSpan span;
  Format format = Format::text; // text: Markdown
  PlotArgs plot;
};

// Registers `profile` on app, filling opt when parsed.
CLI::App *add_profile(CLI::App &app, ProfileOptions &opt);
// Runs it: the time-averaged load along each file's obstacle outline.
int cmd_profile(const ProfileOptions &opt);

} // namespace csdcli
