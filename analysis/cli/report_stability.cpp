// csd report stability: docs/stability.md from the study's committed results
// (stability/results.csv, collision.csv, convergence/*.csv from docs/stability/collect.sh and
// run.sh) and from the reproduction's tables (results/runs*.csv, scenes*.tsv) for the budget.
#include "report.h"

#include "fit.h"

#include "csd/errors.h"
#include "csd/plot.h"
#include "csd/stability_study.h"
#include "csd/table.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace csdcli {

namespace {

using nlohmann::json;

// The C_SD error the budget is for.
constexpr double kTargetError = 0.01;

/* ---------------------------------------------------------------------- */
// The energy error of the undamped collision (collision.csv: kn, steps_per_contact,
// ke_rel_error) as a table of steps per contact against the two stiffnesses of the study.
std::string collision_table(const std::string &path) {
  const csd::CsvTable t = csd::read_csv(path);
  const std::size_t ckn = t.column("kn"), csteps = t.column("steps_per_contact"),
                    cerr = t.column("ke_rel_error");
  std::map<long, std::map<std::string, std::string>> err; // steps -> kn -> error, as written
  for (std::size_t r = 0; r < t.rows.size(); ++r)
    err[std::lround(t.number(r, csteps))][t.rows[r][ckn]] = t.rows[r][cerr];
  std::string out = "| steps per contact t_c/dt | kn = 2e5 | kn = 2e8 |\n|---|---|---|\n";
  for (auto &[steps, by_kn] : err)
    out += fmt::format("| {} | {} | {} |\n", steps, by_kn["2e5"], by_kn["2e8"]);
  return out;
}

/* ---------------------------------------------------------------------- */
// @COLLISION_ERR STEPS@: the energy error of the soft grains' collision (kn = 2e5) at STEPS steps
// per contact, as collision.csv writes it.
std::string collision_error(const std::string &path, const std::string &arg) {
  const csd::CsvTable t = csd::read_csv(path);
  const std::size_t ckn = t.column("kn"), csteps = t.column("steps_per_contact"),
                    cerr = t.column("ke_rel_error");
  for (std::size_t r = 0; r < t.rows.size(); ++r)
    if (t.rows[r][ckn] == "2e5" && t.rows[r][csteps] == arg) return t.rows[r][cerr];
  throw csd::InputError("@COLLISION_ERR " + arg + "@: " + path +
                        " has no collision at kn = 2e5 with " + arg + " steps per contact.");
}

/* ---------------------------------------------------------------------- */
// Every run of the study at its finest output interval (results.csv): its contact
// parameters, Q and dF/dt with their errors (naive OLS in brackets), the analysed window and the
// wall times.
std::string runs_table(const csd::CsvTable &t) {
  const auto c = [&](const char *name) { return t.column(name); };
  const std::size_t run = c("run"), window = c("window"), kn = c("kn"), gamma = c("gamma_n"),
                    e = c("restitution"), dt = c("dt"), tc = c("tc_over_dt"), tout = c("tout"),
                    Q = c("Q"), Qe = c("Q_err"), Qn = c("Q_err_naive"), F = c("dFdt"),
                    Fe = c("dFdt_err"), Fn = c("dFdt_err_naive"), cr = c("csd_ratio"),
                    cre = c("csd_ratio_err"), tmin = c("tmin"), tmax = c("tmax"),
                    tdis = c("discharge_time"), wfill = c("fill_wall_s"),
                    wdis = c("discharge_wall_s");
  std::string out =
      "| run | window | kn | gamma_n | e (v = 1) | dt | t_c/dt (v = 1) | Q (naive) | dF/dt "
      "(naive) | \\|dF/dt\\|/(g Q_mass) | analysed | discharge t | fill wall s | discharge "
      "wall s |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  const double finest = csd::finest_tout(t);
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    if (t.number(r, tout) != finest) continue;
    const auto n = [&](std::size_t col) { return t.number(r, col); };
    out += fmt::format("| {} | {} | {} | {:.4g} | {:.4f} | {:.3g} | {:.1f} | {:.3f} +- {:.3f} "
                       "({:.3f}) | {:.3f} +- {:.3f} ({:.3f}) | {:.3f} +- {:.3f} | {:.0f}-{:.0f} | "
                       "{:.0f} | {:.0f} | {:.0f} |\n",
                       t.rows[r][run], t.rows[r][window], t.rows[r][kn], n(gamma), n(e), n(dt),
                       n(tc), n(Q), n(Qe), n(Qn), n(F), n(Fe), n(Fn), n(cr), n(cre), n(tmin),
                       n(tmax), n(tdis), n(wfill), n(wdis));
  }
  return out;
}

/* ---------------------------------------------------------------------- */
// The reference run kn2e5 in its automatic window at each output interval (results.csv).
std::string tout_table(const csd::CsvTable &t) {
  const auto c = [&](const char *name) { return t.column(name); };
  const std::size_t run = c("run"), window = c("window"), tout = c("tout"), Q = c("Q"),
                    Qe = c("Q_err"), Qn = c("Q_err_naive"), F = c("dFdt"), Fe = c("dFdt_err"),
                    Fn = c("dFdt_err_naive"), cr = c("csd_ratio"), cre = c("csd_ratio_err");
  std::string out = "| output interval | Q | dF/dt | \\|dF/dt\\|/(g Q_mass) |\n|---|---|---|---|\n";
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    if (t.rows[r][run] != "kn2e5" || t.rows[r][window] != "auto") continue;
    const auto n = [&](std::size_t col) { return t.number(r, col); };
    out += fmt::format("| {} | {:.3f} +- {:.3f} (naive {:.3f}) | {:.3f} +- {:.3f} (naive {:.3f}) "
                       "| {:.3f} +- {:.3f} |\n",
                       t.rows[r][tout], n(Q), n(Qe), n(Qn), n(F), n(Fe), n(Fn), n(cr), n(cre));
  }
  return out;
}

/* ---------------------------------------------------------------------- */
// The relative error of dF/dt against the analysed span of each run (convergence/NAME.csv, by
// name; empty files are runs not analysed yet).
std::vector<csd::Curve> span_curves(const std::string &dir) {
  namespace fs = std::filesystem;
  std::vector<std::string> files;
  if (fs::is_directory(dir))
    for (const auto &f : fs::directory_iterator(dir))
      if (f.path().extension() == ".csv" && fs::file_size(f.path()) > 0)
        files.push_back(f.path().generic_string());
  std::sort(files.begin(), files.end());
  std::vector<csd::Curve> out;
  for (const auto &f : files) {
    const csd::CsvTable t = csd::read_csv(f);
    const std::size_t span = t.column("span"), F = t.column("dFdt"), Fe = t.column("dFdt_err");
    csd::Curve c;
    c.title = fs::path(f).stem().string();
    for (std::size_t r = 0; r < t.rows.size(); ++r) {
      c.x.push_back(t.number(r, span));
      c.y.push_back(std::fabs(t.number(r, Fe) / t.number(r, F)));
    }
    out.push_back(std::move(c));
  }
  return out;
}

/* ---------------------------------------------------------------------- */
// The measured error curve of each shape (`csd fit --error-curve` CSV: shape, core_hours,
// csd_err), in the file's order, titled "shape (label)".
std::vector<csd::Curve> core_curves(const std::string &path, const std::string &label) {
  const csd::CsvTable t = csd::read_csv(path);
  const std::size_t shape = t.column("shape"), ch = t.column("core_hours"),
                    err = t.column("csd_err");
  std::vector<csd::Curve> out;
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    const std::string title = t.rows[r][shape] + " (" + label + ")";
    if (out.empty() || out.back().title != title) out.push_back({title, {}, {}});
    out.back().x.push_back(t.number(r, ch));
    out.back().y.push_back(t.number(r, err));
  }
  return out;
}

/* ---------------------------------------------------------------------- */
// `csd fit RUNS --target-error 0.01 --walltimes SCENES --json --error-curve CURVE [--packing
// PACKING]`, the JSON also written to `out`.
json budget_json(const std::string &runs, const std::string &scenes, const std::string &curve,
                 const std::string &out, const std::string &packing = "") {
  FitOptions fo;
  fo.runs.files = {runs};
  // results without replicas have no packing table: the runs' own errors then
  if (!packing.empty() && std::filesystem::exists(packing)) fo.packing = packing;
  fo.budget.target = kTargetError;
  fo.budget.walltimes = {scenes};
  fo.budget.curve = curve;
  json j = fit_json(fo);
  open_for_writing(out) << j.dump(2) << "\n";
  return j;
}

/* ---------------------------------------------------------------------- */
// The budget for +-0.01 of every fitted shape of each stiffness (label, the budget's JSON).
std::string budget_table(const std::vector<std::pair<std::string, json>> &budgets) {
  std::string out = "| shape | grains | runs | C_SD | error | core-hours per run | runs for "
                    "+-0.01 | core-hours for +-0.01 |\n|---|---|---|---|---|---|---|---|\n";
  for (const auto &[label, j] : budgets)
    for (const auto &[shape, f] : j.items())
      if (f.contains("csd"))
        out += fmt::format("| {} | {} | {} | {:.3f} | {:.3f} | {:.3f} | {} | {:.2f} |\n", shape,
                           label, f.at("n").get<std::size_t>(), f.at("csd").get<double>(),
                           f.at("csd_err").get<double>(), f.at("core_hours_per_run").get<double>(),
                           f.at("runs_needed").get<std::size_t>(),
                           f.at("core_hours_needed").get<double>());
  return out;
}

} // namespace

/* ---------------------------------------------------------------------- */
csd::Renderers stability_report(const ReportPaths &p) {
  const std::string dir = p.name; // "stability": the study's results and its outputs
  const csd::CsvTable results = csd::read_csv(dir + "/results.csv");
  csd::plot_error_vs_span(span_curves(dir + "/convergence"), "error_vs_span", p.plot);
  // error against core time: the budget for +-0.01 and its measured curve, from the committed
  // reproduction tables (the default soft grains, and the paper's stiffness kn = 2e8)
  const std::string soft_curve = dir + "/error_vs_core.csv",
                    stiff_curve = dir + "/error_vs_core_kn2e8.csv";
  const std::vector<std::pair<std::string, json>> budgets = {
      // the packing sds were measured on replicas of the soft grains (docs/results/packing.csv)
      {"kn = 2e5", budget_json(p.results + "/runs.csv", p.results + "/scenes.tsv", soft_curve,
                               dir + "/budget.json", p.results + "/packing.csv")},
      {"kn = 2e8", budget_json(p.results + "/runs-kn2e8.csv", p.results + "/scenes-kn2e8.tsv",
                               stiff_curve, dir + "/budget_kn2e8.json")}};
  csd::plot_error_vs_core(core_curves(soft_curve, "kn = 2e5"), core_curves(stiff_curve, "kn = 2e8"),
                          kTargetError, "error_vs_core", p.plot);
  csd::Renderers r = csd::stability_renderers(results);
  r.insert({{"COLLISION",
             [f = dir + "/collision.csv"](const std::string &) { return collision_table(f); }},
            {"COLLISION_ERR",
             [f = dir + "/collision.csv"](const std::string &a) { return collision_error(f, a); }},
            {"RUNS", [t = runs_table(results)](const std::string &) { return t; }},
            {"TOUT", [t = tout_table(results)](const std::string &) { return t; }},
            {"BUDGET", [t = budget_table(budgets)](const std::string &) { return t; }}});
  return r;
}

} // namespace csdcli
