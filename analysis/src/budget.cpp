#include "csd/budget.h"

#include "csd/errors.h"
#include "csd/lines.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numeric>
#include <random>
#include <sstream>

namespace csd {

namespace {

std::vector<std::string> split_fields(const std::string &line) {
  std::vector<std::string> f;
  std::string cur;
  for (char ch : line) {
    if (ch == '\t' || ch == ',') {
      f.push_back(cur);
      cur.clear();
    } else if (ch != '\r') {
      cur += ch;
    }
  }
  f.push_back(cur);
  return f;
}

double core_hours(const std::vector<const RunRow *> &rs, const std::map<std::string, double> &cs,
                  std::size_t &timed) {
  double sum = 0;
  timed = 0;
  for (const RunRow *r : rs) {
    const auto it = cs.find(scene_of(r->source));
    if (it == cs.end()) continue;
    sum += it->second / 3600.0;
    ++timed;
  }
  return timed ? sum / static_cast<double>(timed) : 0.0;
}

} // namespace

std::map<std::string, double> read_core_seconds(const std::string &path, int ranks) {
  std::ifstream in(path);
  if (!in) throw InputError("Cannot read the wall-time table " + path + ".");
  std::string line;
  if (!std::getline(in, line))
    throw InputError(path + " is empty; it needs a header with the columns scene and wall_s.");
  const auto head = split_fields(line);
  const auto col = [&](const std::string &name) {
    const auto it = std::find(head.begin(), head.end(), name);
    if (it == head.end())
      throw InputError(path + " has no column " + name +
                       "; give a table with the columns scene and wall_s, as inputs/sweep's "
                       "sweep/scenes.tsv.");
    return static_cast<std::size_t>(it - head.begin());
  };
  const std::size_t cs = col("scene"), cw = col("wall_s");
  std::map<std::string, double> out;
  std::size_t lineno = 1;
  while (std::getline(in, line)) {
    ++lineno;
    if (line.empty()) continue;
    const auto f = split_fields(line);
    if (f.size() <= std::max(cs, cw))
      throw ParseError(path, lineno, "the row has fewer fields than the header.");
    char *end = nullptr;
    const double w = std::strtod(f[cw].c_str(), &end);
    if (end == f[cw].c_str() || !(w >= 0) || !std::isfinite(w))
      throw ParseError(path, lineno, "wall_s '" + f[cw] + "' is not a time in seconds.");
    out[f[cs]] = w * ranks;
  }
  return out;
}

std::string scene_of(const std::string &source) {
  const std::string leaf = "/scene.series.txt";
  if (source.size() > leaf.size() &&
      source.compare(source.size() - leaf.size(), leaf.size(), leaf) == 0) {
    const std::string dir = source.substr(0, source.size() - leaf.size());
    const auto slash = dir.find_last_of('/');
    return slash == std::string::npos ? dir : dir.substr(slash + 1);
  }
  return source;
}

Budget budget(const ShapeFit &fit, const std::map<std::string, double> &core_seconds,
              double target) {
  if (!(target > 0) || !std::isfinite(target))
    throw InputError("--target-error must be a positive C_SD error, e.g. 0.01.");
  if (fit.sources.empty())
    throw AnalysisError(fit.shape + ": no runs in the fit, so no error to extrapolate.");
  std::vector<RunRow> rows(fit.sources.size());
  std::vector<const RunRow *> rs;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    rows[i].source = fit.sources[i];
    rs.push_back(&rows[i]);
  }
  Budget b;
  b.runs = fit.sources.size();
  b.target = target;
  b.core_hours_per_run = core_hours(rs, core_seconds, b.timed);
  if (b.timed == 0)
    throw AnalysisError(fit.shape + ": none of its " + std::to_string(b.runs) +
                        " runs has a wall time in the table (matched by scene name).");
  const double ratio = fit.origin.slope_err / target;
  const double needed = std::ceil(static_cast<double>(b.runs) * ratio * ratio - 1e-9);
  if (!(needed < 1e12)) { // also NaN: no count of runs to cast
    std::ostringstream m;
    m << fit.shape << ": +- " << target << " would need " << needed
      << " runs at the present scatter; ask for an error a run can reach.";
    throw InputError(m.str());
  }
  b.runs_needed = static_cast<std::size_t>(needed);
  b.runs_needed = std::max<std::size_t>(b.runs_needed, 2);
  b.core_hours_needed = static_cast<double>(b.runs_needed) * b.core_hours_per_run;
  b.core_hours_more =
      std::max(0.0, static_cast<double>(b.runs_needed) - static_cast<double>(b.runs)) *
      b.core_hours_per_run;
  return b;
}

std::vector<CurvePoint> error_curve(const std::vector<RunRow> &runs,
                                    const std::map<std::string, double> &core_seconds, double g,
                                    std::size_t draws, unsigned long seed) {
  std::vector<CurvePoint> out;
  if (runs.size() < 2) return out;
  std::mt19937_64 rng(seed);
  std::vector<std::size_t> idx(runs.size());
  std::iota(idx.begin(), idx.end(), 0);
  const FitSelection keep_all{0.0}; // the runs are already the fit's
  for (std::size_t k = 2; k <= runs.size(); ++k) {
    CurvePoint p;
    p.runs = k;
    const std::size_t nd = k == runs.size() ? 1 : draws; // all runs: one draw is all of them
    double s = 0, s2 = 0, h = 0;
    for (std::size_t d = 0; d < nd; ++d) {
      std::shuffle(idx.begin(), idx.end(), rng);
      std::vector<RunRow> sub;
      std::vector<const RunRow *> ptrs;
      for (std::size_t i = 0; i < k; ++i)
        sub.push_back(runs[idx[i]]);
      for (const auto &r : sub)
        ptrs.push_back(&r);
      const auto fits = fit_by_shape(sub, g, keep_all);
      const double e = fits.front().origin.slope_err;
      s += e;
      s2 += e * e;
      std::size_t timed = 0;
      h += core_hours(ptrs, core_seconds, timed) * static_cast<double>(k);
    }
    const double dn = static_cast<double>(nd);
    p.csd_err = s / dn;
    p.csd_err_sd = nd > 1 ? std::sqrt(std::max(s2 / dn - p.csd_err * p.csd_err, 0.0)) : 0.0;
    p.core_hours = h / dn;
    out.push_back(p);
  }
  return out;
}

} // namespace csd
