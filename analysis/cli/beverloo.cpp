// csd beverloo: Q_no against W from the no-obstacle runs.
#include "beverloo.h"

#include "csd/beverloo.h"
#include "csd/plot.h"
#include "csd/table.h"

#include <nlohmann/json.hpp>

#include <iostream>

namespace csdcli {

CLI::App *add_beverloo(CLI::App &app, BeverlooOptions &opt) {
  auto *c = app.add_subcommand(
      "beverloo", "Q_no against W from the no-obstacle runs (shape none): fit of the 2d Beverloo "
                  "law Q_no = C (W - k d)^(3/2), Q_no in grains per sqrt(d/g), W in d");
  add_run_files(c, opt.files, "per-run CSV or JSON files (runs of shape none are used)");
  add_format_flags(c, opt.format,
                   {{Format::json, "JSON: C, C_err, k, k_err, corr, chi2, ndof, points"}});
  add_plot_options(c, opt.plot, "--plot", "write the figure (Q_no vs W with the fit) here");
  add_output_option(c, opt.out);
  return c;
}

int cmd_beverloo(const BeverlooOptions &opt) {
  const auto pts = csd::qno_points(csd::read_all_runs(opt.files));
  const auto f = csd::fit_beverloo(pts);
  std::ofstream file;
  std::ostream &os = output(opt.out, file);
  if (opt.format == Format::json) {
    nlohmann::json j = {{"C", f.C},       {"C_err", f.C_err},
                        {"k", f.k},       {"k_err", f.k_err},
                        {"corr", f.corr}, {"chi2", f.chi2},
                        {"ndof", f.ndof}, {"points", nlohmann::json::array()}};
    for (std::size_t i = 0; i < pts.size(); ++i)
      j["points"].push_back({{"W", pts[i].W},
                             {"Q_no", pts[i].Q},
                             {"Q_no_err", pts[i].Q_err},
                             {"runs", pts[i].runs},
                             {"residual", f.residuals[i]}});
    os << j.dump(2) << "\n";
  } else {
    csd::write_beverloo_text(os, pts, f);
  }
  if (!opt.plot.dir.empty())
    for (const auto &name : csd::plot_beverloo(pts, f, "beverloo", opt.plot.options()))
      std::cerr << name << "\n";
  return 0;
}

} // namespace csdcli
