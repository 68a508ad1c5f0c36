// csd replicas: the spread of replica runs against the errors csd run quotes.
#include "replicas.h"

#include "csd/errors.h"
#include "csd/replicas.h"
#include "csd/table.h"

#include <fmt/format.h>

#include <fstream>
#include <ostream>

namespace csdcli {

CLI::App *add_replicas(CLI::App &app, ReplicaOptions &opt) {
  auto *c = app.add_subcommand(
      "replicas",
      "Replicas (runs of one shape, W and L with other seeds, from csd run --csv/--json): the "
      "spread of Q, dF/dt and the per-run C_SD against their quoted errors; pull_sd = 1 when "
      "the errors are right (csd/replicas.h)");
  add_run_tables(c, opt.runs)->check(CLI::ExistingFile);
  c->add_option("--min-runs", opt.min_runs, "scenes with fewer replicas are not listed")
      ->capture_default_str()
      ->check(CLI::Range(std::size_t{2}, std::size_t{1000000}));
  add_format_flags(c, opt.format,
                   {{Format::csv, "CSV (docs/results/replicas.csv) instead of Markdown"}});
  add_output_option(c, opt.out);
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
  if (opt.format == Format::csv) {
    os << "shape,W,L,runs,csd_mean,csd_sd,err_median,pull_sd,pull_sd_err,excess_sd,q_mean,q_sd,"
          "q_err_median,q_pull_sd,q_excess_sd,dfdt_mean,dfdt_sd,dfdt_err_median,dfdt_pull_sd,"
          "dfdt_excess_sd\n";
    for (const auto &s : sets)
      os << fmt::format("{},{:.10g},{:.10g},{},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g},"
                        "{:.10g},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g},"
                        "{:.10g}\n",
                        s.shape, s.W, s.L, s.csd.n, s.csd.mean, s.csd.sd, s.csd.err_median,
                        s.csd.pull_sd, s.csd.pull_sd_err, s.csd.excess_sd, s.Q.mean, s.Q.sd,
                        s.Q.err_median, s.Q.pull_sd, s.Q.excess_sd, s.dFdt.mean, s.dFdt.sd,
                        s.dFdt.err_median, s.dFdt.pull_sd, s.dFdt.excess_sd);
    return 0;
  }
  os << "| shape | W | L | runs | C_SD mean | sd | median error | pull sd | spread beyond the "
        "errors | Q pull sd | dF/dt pull sd |\n|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto &s : sets)
    os << fmt::format("| {} | {:g} | {:g} | {} | {:.4f} | {:.4f} | {:.4f} | {:.2f} +- {:.2f} | "
                      "{:.4f} | {:.2f} +- {:.2f} | {:.2f} +- {:.2f} |\n",
                      s.shape, s.W, s.L, s.csd.n, s.csd.mean, s.csd.sd, s.csd.err_median,
                      s.csd.pull_sd, s.csd.pull_sd_err, s.csd.excess_sd, s.Q.pull_sd,
                      s.Q.pull_sd_err, s.dFdt.pull_sd, s.dFdt.pull_sd_err);
  const csd::PooledPulls p = csd::pooled_pulls(sets);
  os << fmt::format("\nPooled over the {} scenes ({} runs): pull sd {:.2f} +- {:.2f} for C_SD, "
                    "{:.2f} +- {:.2f} for Q, {:.2f} +- {:.2f} for dF/dt (1 when the errors are "
                    "right).\n",
                    p.sets, p.runs, p.csd, p.csd_err, p.Q, p.Q_err, p.dFdt, p.dFdt_err);
  return 0;
}

} // namespace csdcli
