#include "csd/beyond.h"

#include "csd/errors.h"

#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <tuple>

namespace csd {

/* ---------------------------------------------------------------------- */
// What differs from the paper's scene.
std::string study_of(const RunMeta &m) {
  std::string s;
  auto add = [&s](bool differs, const char *name) {
    if (differs) s += (s.empty() ? "" : "+") + std::string(name);
  };
  add(m.box_w != kSiloWidth, "width");
  add(m.grain_d != 1, "grain size");
  add(m.dispersity != 0, "dispersity");
  return s.empty() ? "reference" : s;
}

namespace {

using SizeKey = std::tuple<double, double, double, double>; // box_w, grain_d, dispersity, W

// The fits of one group's runs by shape, as rows at L (NaN: all L).
void add_fits(std::vector<BeyondRow> &out, const std::vector<RunRow> &runs, const SizeKey &k,
              double L, double g, const FitSelection &sel) {
  for (const ShapeFit &f : fit_by_shape(runs, g, sel)) {
    if (f.sources.empty()) continue;
    BeyondRow r;
    r.study = study_of(runs.front().meta);
    r.shape = f.shape;
    std::tie(r.box_w, r.grain_d, r.dispersity, r.W) = k;
    r.L = L;
    r.runs = f.sources.size();
    r.csd = f.origin.slope;
    r.csd_err = f.origin.slope_err;
    out.push_back(r);
  }
}

} // namespace

/* ---------------------------------------------------------------------- */
// Groups by size and W, then by L; the fits by shape within each.
std::vector<BeyondRow> beyond_table(const std::vector<RunRow> &runs, double g,
                                    const FitSelection &sel) {
  std::map<SizeKey, std::map<double, std::vector<RunRow>>> groups;
  for (const auto &r : runs)
    groups[{r.meta.box_w, r.meta.grain_d, r.meta.dispersity, r.meta.W}][r.meta.L].push_back(r);
  std::vector<BeyondRow> out;
  for (const auto &[key, byL] : groups) {
    std::vector<RunRow> all;
    for (const auto &[L, rs] : byL) {
      add_fits(out, rs, key, L, g, sel);
      all.insert(all.end(), rs.begin(), rs.end());
    }
    if (byL.size() > 1) add_fits(out, all, key, std::nan(""), g, sel);
  }
  if (out.empty())
    throw AnalysisError("No run enters a C_SD fit (each needs a load column, an obstacle and " +
                        fmt::format("{:g}", sel.min_window_grains) +
                        " grains in its window); give the runs of a study.");
  // the reference first; NaN (all L) after every L
  auto rank = [](const BeyondRow &r) {
    return std::make_tuple(r.study != "reference", r.study, r.shape, r.box_w, r.grain_d,
                           r.dispersity, r.W, std::isnan(r.L), std::isnan(r.L) ? 0.0 : r.L);
  };
  std::stable_sort(out.begin(), out.end(),
                   [&](const BeyondRow &a, const BeyondRow &b) { return rank(a) < rank(b); });
  return out;
}

namespace {
std::string L_cell(double L) {
  return std::isnan(L) ? "all" : fmt::format("{:g}", L);
}
} // namespace

/* ---------------------------------------------------------------------- */
void write_beyond_csv(std::ostream &os, const std::vector<BeyondRow> &rows) {
  os << "study,shape,box_w,grain_d,dispersity,W,L,runs,csd,csd_err\n";
  for (const auto &r : rows)
    os << fmt::format("{},{},{:g},{:g},{:g},{:g},{},{},{:.10g},{:.10g}\n", r.study, r.shape,
                      r.box_w, r.grain_d, r.dispersity, r.W, L_cell(r.L), r.runs, r.csd, r.csd_err);
}

/* ---------------------------------------------------------------------- */
// The reference at r's L, or the weighted mean of the differences at each of r's L.
std::optional<Shift> shift_from_reference(const std::vector<BeyondRow> &rows, const BeyondRow &r) {
  if (r.study == "reference") return std::nullopt;
  auto at = [&](const BeyondRow &s) -> std::optional<Shift> {
    for (const auto &o : rows)
      if (o.study == "reference" && o.shape == s.shape && o.W == s.W && o.L == s.L)
        return Shift{s.csd - o.csd, std::hypot(s.csd_err, o.csd_err)};
    return std::nullopt;
  };
  if (!std::isnan(r.L)) return at(r);
  double sw = 0, swd = 0;
  for (const auto &s : rows)
    if (s.study == r.study && s.shape == r.shape && s.W == r.W && s.box_w == r.box_w &&
        s.grain_d == r.grain_d && s.dispersity == r.dispersity && !std::isnan(s.L))
      if (const auto d = at(s)) {
        const double w = 1 / (d->err * d->err);
        sw += w;
        swd += w * d->diff;
      }
  if (sw == 0) return std::nullopt;
  return Shift{swd / sw, 1 / std::sqrt(sw)};
}

/* ---------------------------------------------------------------------- */
void write_beyond_markdown(std::ostream &os, const std::vector<BeyondRow> &rows) {
  os << "| study | shape | box_w | grain_d | dispersity | W | L | runs | C_SD | minus the paper's "
        "scene |\n|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto &r : rows) {
    std::string vs;
    if (const auto d = shift_from_reference(rows, r))
      vs = fmt::format("{:+.3f} ± {:.3f} ({:+.1f} sigma)", d->diff, d->err, d->diff / d->err);
    os << fmt::format("| {} | {} | {:g} | {:g} | {:g} | {:g} | {} | {} | {:.3f} ± {:.3f} | {} |\n",
                      r.study, r.shape, r.box_w, r.grain_d, r.dispersity, r.W, L_cell(r.L), r.runs,
                      r.csd, r.csd_err, vs);
  }
}

} // namespace csd
