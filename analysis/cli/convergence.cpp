// csd convergence: the error against run time.
#include "convergence.h"

#include "input.h"

#include "csd/convergence.h"
#include "csd/errors.h"
#include "csd/log.h"
#include "csd/plot.h"

#include <fmt/ostream.h>
#include <fmt/ranges.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <iostream>
#include <set>

namespace csdcli {

namespace {

using nlohmann::json;

// Over several runs of one shape: C_SD at each span fraction.
std::vector<json> csd_by_span(const std::vector<std::vector<csd::SpanPoint>> &all,
                              const std::set<std::string> &shapes, double gacc) {
  std::vector<json> rows;
  if (all.size() < 2 || shapes.size() != 1 || *shapes.begin() == "none" ||
      *shapes.begin() == csd::kUnknownShape)
    return rows;
  for (std::size_t k = 0; k < all.front().size(); ++k) {
    std::vector<csd::RunRow> runs;
    for (const auto &pts : all)
      if (k < pts.size()) runs.push_back(pts[k].run);
    // every span of the same steady windows: no run is left out here
    const auto fits = csd::fit_by_shape(runs, gacc, csd::FitSelection{0.0});
    rows.push_back({{"fraction", double(k + 1) / double(all.front().size())},
                    {"csd", fits.front().origin.slope},
                    {"csd_err", fits.front().origin.slope_err}});
  }
  return rows;
}

} // namespace

CLI::App *add_convergence(CLI::App &app, ConvergenceOptions &opt) {
  auto *c = app.add_subcommand(
      "convergence", "Error against run time: Q, dF/dt (and C_SD over several files) and their "
                     "errors as the analysed span grows, with wall time from log.lammps");
  add_input_options(c, opt.input);
  c->add_option("--log", opt.logs, "log.lammps of the run (one, or one per file)");
  c->add_option("--log-run", opt.log_run,
                "0-based index of the log's run that is the discharge (default: the last "
                "with steps)");
  c->add_option("--steps", opt.steps, "number of spans")
      ->capture_default_str()
      ->check(CLI::Range(std::size_t{1}, csd::kMaxSpans));
  add_format_flags(c, opt.format, {{Format::json, "JSON output"}, {Format::csv, "CSV output"}});
  add_plot_options(c, opt.plot, "--plot", "write the error-vs-span figure into this directory");
  c->add_option("--g", opt.g, "gravity in the input's units")
      ->capture_default_str()
      ->check(kPositive);
  add_output_option(c, opt.out);
  return c;
}

int cmd_convergence(const ConvergenceOptions &opt) {
  const InputOptions &a = opt.input;
  const auto &logs = opt.logs;
  if (!logs.empty() && logs.size() != 1 && logs.size() != a.files.size())
    throw csd::InputError("Give one --log for all files or one per file (" +
                          std::to_string(a.files.size()) + ").");
  std::vector<std::vector<csd::SpanPoint>> all;
  std::set<std::string> shapes; // of the files, from their titles or --shape
  for (std::size_t i = 0; i < a.files.size(); ++i) {
    const auto &file = a.files[i];
    const Loaded in = load(a, file);
    const csd::Window w = csd::find_window(in.series, a.window, in.meta.ngrains);
    std::optional<double> wpt;
    if (!logs.empty()) {
      const auto log = csd::read_log(logs.size() == 1 ? logs[0] : logs[i]);
      const std::optional<double> dt = time_step(a, in.table, file);
      if (!dt)
        throw csd::InputError("Cannot tell the time step for the wall-time rate; give --dt.");
      wpt = csd::wall_per_time(log, *dt, opt.log_run);
    }
    all.push_back(csd::convergence(in.series, w, in.meta, opt.steps, wpt));
    shapes.insert(in.meta.shape);
  }
  const std::vector<json> csd_rows = csd_by_span(all, shapes, opt.g);
  std::ofstream file;
  std::ostream &os = output(opt.out, file);
  if (opt.format == Format::json) {
    json j;
    j["runs"] = json::array();
    for (std::size_t i = 0; i < all.size(); ++i) {
      json pts = json::array();
      for (const auto &p : all[i])
        pts.push_back(
            {{"span", p.span},
             {"wall_seconds", std::isnan(p.wall_seconds) ? json(nullptr) : json(p.wall_seconds)},
             {"Q", p.run.Q},
             {"Q_err", p.run.Q_err},
             {"dFdt", p.run.dFdt},
             {"dFdt_err", p.run.dFdt_err},
             {"dFdt_err_ols", p.run.dFdt_err_ols},
             {"n", p.run.n}});
      j["runs"].push_back({{"source", a.files[i]}, {"points", pts}});
    }
    if (!csd_rows.empty()) j["csd"] = csd_rows;
    os << j.dump(2) << "\n";
  } else {
    const bool csv = opt.format == Format::csv;
    const std::string sep = csv ? "," : " ";
    auto g = [](double v, int digits) { return fmt::format("{:.{}g}", v, digits); };
    const std::vector<std::string> head = {"source",   "span",         "wall_seconds",
                                           "Q",        "Q_err",        "dFdt",
                                           "dFdt_err", "dFdt_err_ols", "rel_err_dFdt"};
    for (std::size_t i = 0; i < all.size(); ++i) {
      fmt::print(os, "{}{}\n", csv ? "" : "# ", fmt::join(head, sep));
      for (const auto &p : all[i]) {
        const std::vector<std::string> row = {a.files[i],
                                              g(p.span, 5),
                                              g(p.wall_seconds, 5),
                                              g(p.run.Q, 5),
                                              g(p.run.Q_err, 3),
                                              g(p.run.dFdt, 5),
                                              g(p.run.dFdt_err, 3),
                                              g(p.run.dFdt_err_ols, 3),
                                              g(p.run.dFdt_err / std::fabs(p.run.dFdt), 3)};
        fmt::print(os, "{}\n", fmt::join(row, sep));
      }
    }
    for (const auto &c : csd_rows)
      fmt::print(os, "C_SD at {:.3g} of the window: {}\n", c["fraction"].get<double>(),
                 pm(c["csd"].get<double>(), c["csd_err"].get<double>()));
  }
  if (!opt.plot.dir.empty())
    for (std::size_t i = 0; i < all.size(); ++i)
      for (const auto &f : csd::plot_convergence(all[i], "convergence_" + std::to_string(i + 1),
                                                 opt.plot.options()))
        if (!a.quiet) std::cerr << "csd: wrote " << f << "\n";
  return 0;
}

} // namespace csdcli
