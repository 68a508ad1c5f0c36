// csd table: per-run and per-shape tables from per-run results.
#include "table.h"

#include "csd/collect.h"
#include "csd/table.h"

#include <ostream>

namespace csdcli {

CLI::App *add_table(CLI::App &app, TableOptions &opt) {
  auto *c = app.add_subcommand(
      "table", "Per-run table (shape, W, L, Q, dQ, dF/dt, d(dF/dt), r, window) and, with "
               "--shapes, the per-shape C_SD table (Table I)");
  add_run_tables(c, opt.runs);
  c->add_option("--format", opt.format, "markdown, csv or json")
      ->capture_default_str()
      ->check(CLI::IsMember({"markdown", "csv", "json"}));
  c->add_flag("--si", opt.si, "SI units for the per-run table");
  c->add_flag("--shapes", opt.shapes, "the per-shape C_SD table instead");
  c->add_option("--clogged-from", opt.clogged_from,
                "set each run's clogged from its scene's status in this scenes.tsv (collect.sh's; "
                "for tables written before csd told a clog from an empty silo)")
      ->check(CLI::ExistingFile);
  add_output_option(c, opt.out);
  return c;
}

int cmd_table(const TableOptions &opt) {
  auto rows = csd::read_all_runs(opt.runs.files);
  if (!opt.clogged_from.empty()) csd::clogged_from_scenes(rows, opt.clogged_from);
  std::ofstream file;
  std::ostream &os = output(opt.out, file);
  if (opt.shapes) {
    const auto fits = csd::fit_by_shape(rows, opt.runs.g, opt.runs.sel);
    if (opt.format == "csv")
      csd::write_shapes_csv(os, fits);
    else if (opt.format == "json")
      os << csd::shapes_json(fits).dump(2) << "\n";
    else
      csd::write_shapes_markdown(os, fits);
    return 0;
  }
  csd::Units u;
  u.si = opt.si;
  if (opt.format == "csv")
    csd::write_runs_csv(os, rows, u);
  else if (opt.format == "json")
    os << csd::runs_json(rows, u).dump(2) << "\n";
  else
    csd::write_runs_markdown(os, rows, u);
  return 0;
}

} // namespace csdcli
