// csd fit: C_SD per shape from per-run results.
#include "fit.h"

#include "csd/budget.h"
#include "csd/packing.h"
#include "csd/table.h"

#include <fmt/ostream.h>
#include <nlohmann/json.hpp>

#include <map>
#include <set>

namespace csdcli {

namespace {

using nlohmann::json;

// Per shape: the budget for the target error, and the error curve's rows.
void fit_budgets(const std::vector<csd::RunRow> &rows, const std::vector<csd::ShapeFit> &fits,
                 double gacc, const BudgetOptions &b, json *j, std::ostream *text) {
  std::map<std::string, double> cs;
  for (const auto &f : b.walltimes)
    for (const auto &[scene, s] : csd::read_core_seconds(f, b.ranks))
      cs[scene] = s;
  std::ofstream curve;
  if (!b.curve.empty()) {
    curve = open_for_writing(b.curve);
    curve << "shape,runs,core_hours,csd_err,csd_err_sd\n";
  }
  for (const auto &f : fits) {
    if (f.sources.empty()) continue;
    if (b.target) {
      const csd::Budget bud = csd::budget(f, cs, *b.target);
      if (j) {
        (*j)[f.shape]["runs_needed"] = bud.runs_needed;
        (*j)[f.shape]["core_hours_needed"] = bud.core_hours_needed;
        (*j)[f.shape]["core_hours_per_run"] = bud.core_hours_per_run;
      }
      if (text)
        fmt::print(*text,
                   "{}: +- {:.3g} needs {} runs ({:.3g} core-hours, {:.3g} beyond the {} at hand; "
                   "{:.3g} per run from {} timed runs)\n",
                   f.shape, bud.target, bud.runs_needed, bud.core_hours_needed, bud.core_hours_more,
                   bud.runs, bud.core_hours_per_run, bud.timed);
    }
    if (curve.is_open()) {
      const std::set<std::string> used(f.sources.begin(), f.sources.end());
      std::vector<csd::RunRow> mine;
      for (const auto &r : rows)
        if (r.meta.shape == f.shape && used.count(r.source)) mine.push_back(r);
      for (const auto &p : csd::error_curve(mine, cs, gacc))
        curve << f.shape << "," << p.runs << "," << p.core_hours << "," << p.csd_err << ","
              << p.csd_err_sd << "\n";
    }
  }
}

// Per shape: C_SD as a function of L and W (csd/csdmodel.h), into the JSON or the text.
void fit_models(const std::vector<csd::RunRow> &rows, const std::vector<csd::ShapeFit> &fits,
                double gacc, const csd::CsdModelOptions &mo, json *j, std::ostream *text) {
  for (const auto &f : fits) {
    if (f.sources.size() < 2) continue;
    const csd::CsdModel m = csd::fit_csd_model(rows, f, gacc, mo);
    if (j) {
      json &s = (*j)[f.shape];
      s["chi2_ndof"] = f.origin.ndof ? f.origin.chi2 / double(f.origin.ndof) : 0.0;
      s["model"] = m.model;
      s["chi2_ndof_model"] = m.chi2_ndof;
      s["csd_ref"] = m.csd_ref;
      s["csd_ref_err"] = m.csd_ref_err;
      s["csd_syst"] = m.csd_syst;
      s["L_ref"] = m.L_ref;
      s["W_ref"] = m.W_ref;
      s["csd_slope_L"] = m.slope_L;
      s["csd_slope_L_err"] = m.slope_L_err;
      s["models_tried"] = m.tried;
    }
    if (text) {
      fmt::print(*text, "{}: model {} (chi2/ndof {:.3g}): C_SD = {} at L = {:g}, W = {:g}", f.shape,
                 m.model, m.chi2_ndof, pm(m.csd_ref, m.csd_ref_err), m.L_ref, m.W_ref);
      if (m.slope_L != 0) fmt::print(*text, ", dC_SD/dL = {} per d", pm(m.slope_L, m.slope_L_err));
      fmt::print(*text, "; systematic (vs through-origin) {:.2g}\n", m.csd_syst);
    }
  }
}

// The runs of opt, their errors widened by the packing table when one is given.
std::vector<csd::RunRow> fit_rows(const FitOptions &opt) {
  const auto rows = csd::read_all_runs(opt.runs.files);
  return opt.packing.empty() ? rows : csd::with_packing(rows, csd::read_packing_csv(opt.packing));
}

void print_fits_text(std::ostream &os, const std::vector<csd::ShapeFit> &fits) {
  for (const auto &f : fits) {
    csd::write_left_out(os, f);
    if (f.sources.empty()) continue;
    fmt::print(os,
               "{}: C_SD = {} from {} runs (chi2/ndof = {:.3g}/{}, error from the error bars "
               "alone +- {:.2g})\n",
               f.shape, pm(f.origin.slope, f.origin.slope_err), f.sources.size(), f.origin.chi2,
               f.origin.ndof, f.origin.slope_err_stat);
    if (f.free)
      fmt::print(os, "  free-intercept check: slope {}, intercept {}\n",
                 pm(f.free->slope, f.free->slope_err),
                 pm(f.free->intercept, f.free->intercept_err));
    for (std::size_t i = 0; i < f.sources.size(); ++i)
      fmt::print(os, "  {}: residual {:.3g}, pull {:.3g}\n", f.sources[i], f.origin.residuals[i],
                 f.origin.pulls[i]);
  }
}

} // namespace

CLI::App *add_fit(CLI::App &app, FitOptions &opt) {
  auto *c = app.add_subcommand(
      "fit", "C_SD per shape from per-run results (csd run --csv/--json outputs): through-origin "
             "fit of |dF/dt| = g C_SD Q with the errors of both, free-intercept check, residuals");
  add_run_tables(c, opt.runs);
  add_format_flags(c, opt.format,
                   {{Format::json, "JSON: {shape: {csd, csd_err, ...}}"},
                    {Format::csv, "CSV per-shape table"},
                    {Format::markdown, "Markdown laid out like the paper's Table I"}});
  add_output_option(c, opt.out);
  c->add_option("--L-ref", opt.model.L_ref, "reference L of the C_SD model (d)")
      ->capture_default_str()
      ->check(kNonNegative);
  c->add_option("--W-ref", opt.model.W_ref, "reference exit width of the C_SD model (d)")
      ->capture_default_str()
      ->check(kPositive);
  BudgetOptions &b = opt.budget;
  auto *target = c->add_option("--target-error", b.target,
                               "how many runs and core-hours reach this C_SD error, per shape "
                               "(needs --walltimes; JSON keys runs_needed, core_hours_needed)")
                     ->check(kPositive);
  auto *walltimes = c->add_option("--walltimes", b.walltimes,
                                  "tables of scene and wall_s (inputs/sweep's sweep/scenes.tsv, "
                                  "docs/results/scenes*.tsv)")
                        ->check(CLI::ExistingFile);
  c->add_option("--ranks", b.ranks, "MPI ranks every scene ran on")
      ->capture_default_str()
      ->check(CLI::Range(1, 1000000));
  auto *curve = c->add_option("--error-curve", b.curve,
                              "write the measured curve (C_SD error of k of the runs against "
                              "their core time, k = 2..n, 200 draws) to this CSV");
  c->add_option("--packing", opt.packing,
                "add the packing sds of this table (csd packing --csv, "
                "docs/results/packing.csv) to each run's Q and dF/dt errors, in quadrature")
      ->check(CLI::ExistingFile);
  target->needs(walltimes);
  curve->needs(walltimes);
  return c;
}

json fit_json(const FitOptions &opt) {
  const auto rows = fit_rows(opt);
  const auto fits = csd::fit_by_shape(rows, opt.runs.g, opt.runs.sel);
  json j = csd::shapes_json(fits);
  fit_models(rows, fits, opt.runs.g, opt.model, &j, nullptr);
  fit_budgets(rows, fits, opt.runs.g, opt.budget, &j, nullptr);
  return j;
}

int cmd_fit(const FitOptions &opt) {
  std::ofstream file;
  std::ostream &os = output(opt.out, file);
  if (opt.format == Format::json) {
    os << fit_json(opt).dump(2) << "\n";
    return 0;
  }
  const auto rows = fit_rows(opt);
  const double gacc = opt.runs.g;
  const auto fits = csd::fit_by_shape(rows, gacc, opt.runs.sel);
  // the model and the budget are text only: the CSV and Markdown tables stay tables
  std::ostream *text = opt.format == Format::text ? &os : nullptr;
  fit_models(rows, fits, gacc, opt.model, nullptr, text);
  fit_budgets(rows, fits, gacc, opt.budget, nullptr, text);
  if (opt.format == Format::csv)
    csd::write_shapes_csv(os, fits);
  else if (opt.format == Format::markdown)
    csd::write_shapes_markdown(os, fits);
  else
    print_fits_text(os, fits);
  return 0;
}

} // namespace csdcli
