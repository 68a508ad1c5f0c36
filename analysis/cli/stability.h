// csd stability: the subcommand's options and its body.
#pragma once

#include "options.h"

#include "silo/contact.h"

#include <CLI/CLI.hpp>

#include <optional>
#include <string>

namespace csdcli {

struct StabilityOptions {
  silo::ContactInput contact; // model and partner: from the two names below
  std::string model = "hertz", partner = "grain";
  std::optional<double> dt; // the time step to check
  Format format = Format::text;
};

// Registers `stability` on app, filling opt when parsed.
CLI::App *add_stability(CLI::App &app, StabilityOptions &opt);
// Runs it: the contact's time scales; 3 when --dt exceeds the hard limit.
int cmd_stability(const StabilityOptions &opt);

} // namespace csdcli
