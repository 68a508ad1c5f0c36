// csd fit: the subcommand's options and its body.
#pragma once

#include "options.h"

#include "csd/csdmodel.h"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <vector>

namespace csdcli {

// The error against run time (csd/budget.h).
struct BudgetOptions {
  std::optional<double> target;       // C_SD error asked for
  std::vector<std::string> walltimes; // tables of scene, wall_s
  int ranks = 1;
  std::string curve; // CSV of the measured error curve, "" = none
};

struct FitOptions {
  RunTables runs;
  Format format = Format::text;
  std::string out; // "" = stdout
  csd::CsdModelOptions model;
  BudgetOptions budget;
  // a csd packing --csv table whose packing sds widen the runs' errors; "" = none
  std::string packing;
};

// Registers `fit` on app, filling opt when parsed.
CLI::App *add_fit(CLI::App &app, FitOptions &opt);
// C_SD per shape as `csd fit --json` writes it: the fit, its model in L and W and, if asked, the
// budget for an error (writing opt.budget.curve when it names a file).
nlohmann::json fit_json(const FitOptions &opt);
// Runs it: C_SD per shape, its model in L and W and, if asked, the budget for an error.
int cmd_fit(const FitOptions &opt);

} // namespace csdcli
