// csd replicas: the spread of replica runs against the errors csd run quotes.
#include "replicas.h"

#include "csd/errors.h"
#include "csd/replicas.h"
#include "csd/table.h"

#include <fstream>
#include <ostream>

namespace csdcli {

void add_replica_options(CLI::App *c, ReplicaOptions &opt, const char *csv_help) {
  add_run_tables(c, opt.runs)->check(CLI::ExistingFile);
  c->add_option("--min-runs", opt.min_runs, "scenes with fewer replicas are left out")
      ->capture_default_str()
      ->check(CLI::Range(std::size_t{2}, std::size_t{1000000}));
  add_format_flags(c, opt.format, {{Format::csv, csv_help}});
  add_output_option(c, opt.out);
}

CLI::App *add_replicas(CLI::App &app, ReplicaOptions &opt) {
  auto *c = app.add_subcommand(
      "replicas",
      "Replicas (runs of one shape, W and L with other seeds, from csd run --csv/--json): the "
      "spread of Q, dF/dt and the per-run C_SD against their quoted errors; pull_sd = 1 when "
      "the errors are right (csd/replicas.h)");
  add_replica_options(c, opt, "CSV (docs/results/replicas.csv) instead of Markdown");
  return c;
}

int cmd_replicas(const ReplicaOptions &opt) {
  const auto sets =
      csd::replica_sets(csd::read_all_runs(opt.runs.files), opt.runs.g, opt.runs.sel, opt.min_runs);
  if (sets.empty())
    throw csd::AnalysisError("No scene (shape, W, L) has " + std::to_string(opt.min_runs) +
                             " or more runs that enter a C_SD fit; run replicas (inputs/sweep "
                             "--replicas K) or lower --min-runs.");
  std::ofstream file;
  std::ostream &os = output(opt.out, file);
  if (opt.format == Format::csv)
    csd::write_replicas_csv(os, sets);
  else
    csd::write_replicas_markdown(os, sets);
  return 0;
}

} // namespace csdcli
