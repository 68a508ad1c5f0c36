// csd run: Q and dF/dt of single runs.
#include "run.h"

#include "input.h"

#include "csd/plot.h"
#include "csd/table.h"

#include <fmt/ostream.h>

#include <cmath>
#include <iostream>

namespace csdcli {

namespace {

void print_run_text(std::ostream &os, const csd::RunRow &r, const csd::Units &u) {
  const double tt = u.time();
  fmt::print(os, "{} ({}, W = {:g}, L = {:g})\n", r.source, r.meta.shape, r.meta.W, r.meta.L);
  fmt::print(os, "  window     t = {:.5g} .. {:.5g} {}, {} points\n", r.tmin * tt, r.tmax * tt,
             u.time_unit(), r.n);
  fmt::print(os, "             start: {}\n             end:   {}\n", r.start_reason, r.end_reason);
  fmt::print(os, "  Q          {:.6g} +- {:.2g} {}  (naive OLS +- {:.2g}, r = {:.4g})\n", r.Q / tt,
             r.Q_err / tt, u.flow_unit(), r.Q_err_ols / tt, r.r_M);
  fmt::print(os, "             {:.6g} +- {:.2g} {}\n", r.Q_mass() * u.mass() / tt,
             r.Q_mass_err() * u.mass() / tt, u.mass_flow_unit());
  if (r.has_force)
    fmt::print(os,
               "  dF/dt      {:.5g} +- {:.2g} {}  (naive OLS +- {:.2g}, r = {:.3g}, tau = {:.3g} "
               "samples)\n",
               r.dFdt * u.force() / tt, r.dFdt_err * u.force() / tt, u.force_rate_unit(),
               r.dFdt_err_ols * u.force() / tt, r.r_F, r.tau_F);
  if (std::isfinite(r.Q_drift))
    fmt::print(os, "  Q drift    {:+.3f} +- {:.3f}  (the rate's change over the window, of Q)\n",
               r.Q_drift, r.Q_drift_err);
  if (!r.diagnostic.empty()) fmt::print(os, "  note: {}\n", r.diagnostic);
  if (!r.reliable)
    fmt::print(os,
               "  warning: the window spans fewer than {:g} correlation times; the errors are "
               "themselves uncertain: run longer.\n",
               csd::kMinCorrelationTimes);
}

} // namespace

CLI::App *add_run(CLI::App &app, RunOptions &opt) {
  auto *c = app.add_subcommand(
      "run", "Q and dF/dt of single runs, with autocorrelation-corrected errors. Q in grains "
             "(and mass) per time unit, dF/dt in force per time unit (negative while the load "
             "decreases; F = load minus its value at t0)");
  add_input_options(c, opt.input);
  add_format_flags(c, opt.format,
                   {{Format::json, "JSON output (keys Q, Q_err, dFdt, dFdt_err, tmin, tmax, ...)"},
                    {Format::csv, "CSV per-run table (input of csd fit / table / plot)"},
                    {Format::markdown, "Markdown per-run table"}});
  c->add_flag("--si", opt.si, "SI units (d = 6.35 mm, rho = 7950 kg/m^3, g = 9.8 m/s^2)");
  add_plot_options(c, opt.plot, "--plot",
                   "write M(t)/F(t) figures (paper Fig. 2) into this directory");
  add_output_option(c, opt.out);
  return c;
}

int cmd_run(const RunOptions &opt) {
  const InputOptions &a = opt.input;
  csd::Units u;
  u.si = opt.si;
  std::vector<csd::RunRow> rows;
  // dump input: all files are one series
  const std::vector<std::string> inputs =
      a.dump ? std::vector<std::string>{a.files.front()} : a.files;
  for (const auto &file : inputs) {
    const Loaded in = load_series(a, file);
    const csd::RunResult r = csd::analyse_run(in.series, a.window, in.meta);
    rows.push_back(csd::to_row(r));
    if (!opt.plot.dir.empty()) {
      std::string stem = file.substr(file.find_last_of('/') + 1);
      for (char &c : stem)
        if (c == '.') c = '_';
      for (const auto &f : csd::plot_series(in.series, r, stem + "_series", opt.plot.options()))
        if (!a.quiet) std::cerr << "csd: wrote " << f << "\n";
    }
  }
  std::ofstream file;
  std::ostream &os = output(opt.out, file);
  switch (opt.format) {
  case Format::json:
    os << (rows.size() == 1 ? csd::run_json(rows.front(), u) : csd::runs_json(rows, u)).dump(2)
       << "\n";
    break;
  case Format::csv:
    csd::write_runs_csv(os, rows, u);
    break;
  case Format::markdown:
    csd::write_runs_markdown(os, rows, u);
    break;
  case Format::text:
    for (const auto &r : rows)
      print_run_text(os, r, u);
  }
  return 0;
}

} // namespace csdcli
