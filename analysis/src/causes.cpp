// The verdict table: each variant's C_SD per shape and width, against the paper and the base.
#include "csd/causes.h"

#include "csd/errors.h"
#include "csd/shapes.h"
#include "csd/table.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <ostream>
#include <set>
#include <sstream>
#include <tuple>

namespace csd {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

using Scene = std::tuple<std::string, double, double, long>; // shape, W, L, seed (-1: any)

/* ---------------------------------------------------------------------- */
// The through-origin fit of one shape over `runs` (already of that shape); nullopt when no run
// is left to fit.
std::optional<ShapeFit> shape_fit(const std::vector<RunRow> &runs, const std::string &shape,
                                  double g, const FitSelection &sel) {
  // fit_by_shape refuses a set without a force series: no fit here, not an error
  if (std::none_of(runs.begin(), runs.end(), [](const RunRow &r) { return r.has_force; }))
    return std::nullopt;
  for (auto &f : fit_by_shape(runs, g, sel))
    if (f.shape == shape && !f.sources.empty()) return f;
  return std::nullopt;
}

/* ---------------------------------------------------------------------- */
// A run's scene, with its seed or without (seed -1).
Scene scene_of(const RunRow &r, bool with_seed) {
  return {r.meta.shape, r.meta.W, r.meta.L, with_seed ? static_cast<long>(r.meta.seed) : -1};
}

/* ---------------------------------------------------------------------- */
// The runs of `shape` at width W (every width when W is nullopt).
std::vector<RunRow> select(const std::vector<RunRow> &runs, const std::string &shape,
                           std::optional<double> W) {
  std::vector<RunRow> out;
  for (const auto &r : runs)
    if (r.meta.shape == shape && (!W || r.meta.W == *W)) out.push_back(r);
  return out;
}

/* ---------------------------------------------------------------------- */
// The runs of `base` that match those of `mine`: the same seeds of the same scenes when the base
// has a twin of every run (seeds = true), else the same scenes with any seed.
std::vector<RunRow> matching(const std::vector<RunRow> &base, const std::vector<RunRow> &mine,
                             bool &seeds) {
  std::set<Scene> have;
  for (const auto &r : base)
    have.insert(scene_of(r, true));
  seeds = std::all_of(mine.begin(), mine.end(),
                      [&](const RunRow &r) { return have.count(scene_of(r, true)) > 0; });
  std::set<Scene> want;
  for (const auto &r : mine)
    want.insert(scene_of(r, seeds));
  std::vector<RunRow> out;
  for (const auto &r : base)
    if (want.count(scene_of(r, seeds))) out.push_back(r);
  return out;
}

/* ---------------------------------------------------------------------- */
// A cell of the CSV: full precision, empty for NaN.
std::string cell(double v) {
  return std::isnan(v) ? "" : fmt::format("{:.8g}", v);
}

} // namespace

/* ---------------------------------------------------------------------- */
std::vector<CauseRow> cause_rows(const std::vector<VariantRuns> &variants, double g,
                                 const FitSelection &sel) {
  std::map<std::string, const VariantRuns *> by_name;
  std::vector<CauseRow> rows;
  for (const auto &v : variants) {
    if (by_name.count(v.name))
      throw InputError("two variants are named '" + v.name + "': give each its own name.");
    const VariantRuns *base = nullptr;
    if (!v.base.empty()) {
      const auto b = by_name.find(v.base);
      if (b == by_name.end())
        throw InputError("variant '" + v.name + "' is measured against '" + v.base +
                         "', which is not an earlier variant: name the base before it.");
      base = b->second;
    }
    by_name[v.name] = &v;
    for (const auto &shape : shapes().shapes) {
      if (shape.style == "none") continue; // no obstacle, no load
      std::set<double> widths;
      for (const auto &r : v.runs)
        if (r.meta.shape == shape.name) widths.insert(r.meta.W);
      std::vector<std::optional<double>> groups(widths.begin(), widths.end());
      if (widths.size() > 1) groups.push_back(std::nullopt);
      for (const auto &W : groups) {
        const auto mine = select(v.runs, shape.name, W);
        const auto fit = shape_fit(mine, shape.name, g, sel);
        if (!fit) continue;
        CauseRow row;
        row.shape = shape.name;
        row.variant = v.name;
        row.W = W;
        row.runs = fit->sources.size();
        row.csd = fit->origin.slope;
        row.csd_err = fit->origin.slope_err;
        row.sigma = kNaN;
        if (const auto p = paper_csd(shape.name); p && !std::isnan(p->simulation)) {
          row.paper = p->simulation;
          row.paper_err = p->simulation_err;
          row.sigma =
              (row.csd - p->simulation) /
              std::hypot(row.csd_err, std::isnan(p->simulation_err) ? 0.0 : p->simulation_err);
        }
        row.base = row.base_err = row.shift = row.shift_err = kNaN;
        if (base) {
          bool seeds = false;
          const auto twins = matching(select(base->runs, shape.name, W), mine, seeds);
          if (const auto b = shape_fit(twins, shape.name, g, sel)) {
            row.base_match = seeds ? "seeds" : "scenes";
            row.base = b->origin.slope;
            row.base_err = b->origin.slope_err;
            row.shift = row.csd - row.base;
            row.shift_err = std::hypot(row.csd_err, row.base_err);
          }
        }
        rows.push_back(row);
      }
    }
  }
  return rows;
}

/* ---------------------------------------------------------------------- */
void write_causes_csv(std::ostream &os, const std::vector<CauseRow> &rows) {
  os << "shape,variant,W,runs,csd,csd_err,paper,sigma,paper_err,base,base_err,base_match,shift,"
        "shift_err\n";
  for (const auto &r : rows)
    os << fmt::format("{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n", r.shape, r.variant,
                      r.W ? fmt::format("{:g}", *r.W) : "all", r.runs, cell(r.csd), cell(r.csd_err),
                      cell(r.paper.value_or(kNaN)), cell(r.sigma), cell(r.paper_err.value_or(kNaN)),
                      cell(r.base), cell(r.base_err), r.base_match, cell(r.shift),
                      cell(r.shift_err));
}

/* ---------------------------------------------------------------------- */
void write_causes_markdown(std::ostream &os, const std::vector<CauseRow> &rows) {
  os << "| shape | variant | W (d) | runs | C_SD | paper | sigma from paper | base, same runs "
        "| shift |\n|---|---|---|---|---|---|---|---|---|\n";
  for (const auto &r : rows)
    os << fmt::format(
        "| {} | {} | {} | {} | {:.3f} ± {:.3f} | {} | {} | {} | {} |\n", r.shape, r.variant,
        r.W ? fmt::format("{:g}", *r.W) : "all", r.runs, r.csd, r.csd_err,
        r.paper ? fmt::format("{:.3f} ± {:.3f}", *r.paper, r.paper_err.value_or(0)) : "-",
        std::isnan(r.sigma) ? "-" : fmt::format("{:+.1f}", r.sigma),
        std::isnan(r.base) ? "-"
                           : fmt::format("{:.3f} ± {:.3f} ({})", r.base, r.base_err, r.base_match),
        std::isnan(r.shift) ? "-" : fmt::format("{:+.3f} ± {:.3f}", r.shift, r.shift_err));
}

/* ---------------------------------------------------------------------- */
Renderers cause_renderers(const std::vector<CauseRow> &rows) {
  std::ostringstream table;
  write_causes_markdown(table, rows);
  auto value = [rows](const std::string &arg) {
    std::istringstream in(arg);
    std::string shape, variant, W, field, extra;
    if (!(in >> shape >> variant >> W >> field) || (in >> extra))
      throw InputError("@CAUSE " + arg + "@ needs four words: shape, variant, W (or all), field.");
    for (const auto &r : rows) {
      if (r.shape != shape || r.variant != variant ||
          (r.W ? fmt::format("{:g}", *r.W) : "all") != W)
        continue;
      if (field == "csd") return fmt::format("{:.3f} ± {:.3f}", r.csd, r.csd_err);
      if (field == "sigma" && !std::isnan(r.sigma)) return fmt::format("{:+.1f}", r.sigma);
      if (field == "shift" && !std::isnan(r.shift))
        return fmt::format("{:+.3f} ± {:.3f}", r.shift, r.shift_err);
      if (field == "gap" && r.paper) return fmt::format("{:+.3f}", *r.paper - r.csd);
      if (field == "runs") return std::to_string(r.runs);
      throw InputError("the causes row " + shape + " " + variant + " W = " + W + " has no " +
                       field +
                       " (csd, sigma, gap, shift or runs; sigma and gap need a paper value, "
                       "shift a base).");
    }
    throw InputError("the causes table has no row for " + shape + ", variant " + variant +
                     ", W = " + W + ": run that variant or correct the template.");
  };
  return {{"CAUSES", [t = table.str()](const std::string &) { return t; }}, {"CAUSE", value}};
}

} // namespace csd
