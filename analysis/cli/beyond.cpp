// csd beyond: C_SD of the scenes of other sizes beside the paper's scene.
#include "beyond.h"

#include "csd/beyond.h"
#include "csd/table.h"

#include <fstream>
#include <ostream>

namespace csdcli {

CLI::App *add_beyond(CLI::App &app, BeyondOptions &opt) {
  auto *c = app.add_subcommand(
      "beyond", "C_SD of scenes of other silo widths, grain sizes and size distributions (from "
                "csd run --csv/--json; the size from each series' title) beside the paper's "
                "scene: one fit per size, shape, W and L, and one over all L (csd/beyond.h)");
  add_run_tables(c, opt.runs)->check(CLI::ExistingFile);
  add_format_flags(c, opt.format,
                   {{Format::csv, "CSV (docs/results/beyond.csv) instead of Markdown"}});
  add_output_option(c, opt.out);
  return c;
}

int cmd_beyond(const BeyondOptions &opt) {
  const auto rows = csd::beyond_table(csd::read_all_runs(opt.runs.files), opt.runs.g, opt.runs.sel);
  std::ofstream file;
  std::ostream &os = output(opt.out, file);
  if (opt.format == Format::csv)
    csd::write_beyond_csv(os, rows);
  else
    csd::write_beyond_markdown(os, rows);
  return 0;
}

} // namespace csdcli
