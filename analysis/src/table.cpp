#include "csd/table.h"

#include "csd/errors.h"
#include "csd/lines.h"

#include <fmt/format.h>
#include <fmt/ostream.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <map>
#include <ostream>
#include <sstream>
#include <tuple>

namespace csd {

using nlohmann::json;

double Units::time() const {
  return si ? std::sqrt(d / g) : 1.0;
}
double Units::mass() const {
  return si ? rho * d * d * d : 1.0;
}
double Units::force() const {
  return si ? rho * d * d * d * g : 1.0;
}
double Units::length() const {
  return si ? d : 1.0;
}
std::string Units::time_unit() const {
  return si ? "s" : "sqrt(d/g)";
}
std::string Units::flow_unit() const {
  return "grains/" + time_unit();
}
std::string Units::mass_flow_unit() const {
  return si ? "kg/s" : "rho d^3/sqrt(d/g)";
}
std::string Units::force_rate_unit() const {
  return si ? "N/s" : "rho d^3 g/sqrt(d/g)";
}

namespace {

// The shapes of the paper's Table I, in its order.
std::vector<const Shape *> table1_shapes() {
  std::vector<const Shape *> out;
  for (const auto &s : shapes().shapes)
    if (s.table1 > 0) out.push_back(&s);
  std::sort(out.begin(), out.end(),
            [](const Shape *a, const Shape *b) { return a->table1 < b->table1; });
  return out;
}

std::string quote(const std::string &s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s)
    q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

std::vector<std::string> csv_fields(const std::string &line) {
  std::vector<std::string> out;
  std::string cur;
  bool inq = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (inq) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        cur += '"';
        ++i;
      } else if (c == '"') {
        inq = false;
      } else {
        cur += c;
      }
    } else if (c == '"') {
      inq = true;
    } else if (c == ',') {
      out.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  out.push_back(cur);
  return out;
}

std::string fmt(double v, int prec = 6) {
  std::ostringstream o;
  o << std::setprecision(prec) << v;
  return o.str();
}

// The columns of `csd run --csv`; ngrains, Q_drift, Q_drift_err, rate_slow, the scene's size
// (box_w, grain_d, dispersity), csd_rel_err and load_follow last (added later),
// so that scripts reading the table by column number keep working.
const char *kRunColumns[] = {"source",      "shape",      "W",
                             "L",           "seed",       "tmin",
                             "tmax",        "n",          "mass_per_grain",
                             "Q",           "Q_err",      "Q_err_ols",
                             "r_M",         "Q_mass",     "Q_mass_err",
                             "dFdt",        "dFdt_err",   "dFdt_err_ols",
                             "r_F",         "tau_F",      "has_force",
                             "reliable",    "clogged",    "start_reason",
                             "end_reason",  "ngrains",    "Q_drift",
                             "Q_drift_err", "rate_slow",  "box_w",
                             "grain_d",     "dispersity", "csd_rel_err",
                             "load_follow"};

// An integer field (seed, ngrains, n) of a run record, 0 when absent; a JSON number of any kind
// is read as a double first, since converting one beyond the integer's range would be undefined.
double integer_field(const json &j, const char *key, double lowest, const std::string &path) {
  const double v = j.value(key, 0.0);
  if (v != std::floor(v) || v < lowest || v > kMaxCount)
    throw ParseError(path, 0,
                     std::string("the field ") + key + " holds " + fmt(v, 17) +
                         ", which is not an integer from " + fmt(lowest, 17) + " to 2^53.");
  return v;
}

RunRow row_from_json(const json &j, const std::string &path) {
  RunRow r;
  try {
    r.source = j.value("source", path);
    r.meta.shape = j.at("shape").get<std::string>();
    r.meta.W = j.value("W", 0.0);
    r.meta.L = j.value("L", 0.0);
    r.meta.seed = static_cast<long>(integer_field(j, "seed", -kMaxCount, path));
    r.meta.ngrains = static_cast<long>(integer_field(j, "ngrains", 0, path));
    // absent in tables written before csd read them: the paper's scene, the only one then
    r.meta.box_w = j.value("box_w", kSiloWidth);
    r.meta.grain_d = j.value("grain_d", 1.0);
    r.meta.dispersity = j.value("dispersity", 0.0);
    if (j.value("units", std::string("reduced")) != "reduced")
      throw ParseError(path, 0,
                       "this result is in SI units; `csd fit` needs the reduced-unit "
                       "output of `csd run` (without --si).");
    r.tmin = j.at("tmin").get<double>();
    r.tmax = j.at("tmax").get<double>();
    r.n = static_cast<std::size_t>(integer_field(j, "n", 0, path));
    r.mass_per_grain = j.value("mass_per_grain", kGrainMass);
    r.Q = j.at("Q").get<double>();
    r.Q_err = j.at("Q_err").get<double>();
    r.Q_err_ols = j.value("Q_err_ols", 0.0);
    r.r_M = j.value("r_M", 0.0);
    r.has_force = j.value("has_force", true);
    if (r.has_force) {
      r.dFdt = j.at("dFdt").get<double>();
      r.dFdt_err = j.at("dFdt_err").get<double>();
      r.dFdt_err_ols = j.value("dFdt_err_ols", 0.0);
      r.r_F = j.value("r_F", 0.0);
      r.tau_F = j.value("tau_F", 1.0);
      r.csd_rel_err = j.value("csd_rel_err", std::nan(""));
      r.load_follow = j.value("load_follow", std::nan(""));
    }
    r.Q_drift = j.value("Q_drift", std::nan(""));
    r.Q_drift_err = j.value("Q_drift_err", std::nan(""));
    r.rate_slow = j.value("rate_slow", std::nan(""));
    r.reliable = j.value("reliable", true);
    r.clogged = j.value("clogged", false);
    r.start_reason = j.value("start_reason", std::string());
    r.end_reason = j.value("end_reason", std::string());
    r.diagnostic = j.value("diagnostic", std::string());
  } catch (const json::exception &e) {
    throw ParseError(path, 0,
                     std::string("a run record lacks a field or has a wrong type (") + e.what() +
                         "); give files written by `csd run --json` or `--csv`.");
  }
  try {
    check_shape(r.meta.shape);
  } catch (const InputError &e) {
    throw ParseError(path, 0, e.what());
  }
  return r;
}

} // namespace

std::optional<PaperCsd> paper_csd(const std::string &shape) {
  const Shape *s = shapes().find(shape);
  if (!s || s->table1 == 0) return std::nullopt;
  return s->csd;
}

std::string shape_label(const std::string &shape) {
  const Shape *s = shapes().find(shape);
  return s ? s->label : shape;
}

json run_json(const RunRow &r, const Units &u) {
  json j;
  const double tt = u.time();
  j["source"] = r.source;
  j["shape"] = r.meta.shape;
  j["W"] = r.meta.W * u.length();
  j["L"] = r.meta.L * u.length();
  j["seed"] = r.meta.seed;
  j["ngrains"] = r.meta.ngrains;
  j["box_w"] = r.meta.box_w * u.length();
  j["grain_d"] = r.meta.grain_d * u.length();
  j["dispersity"] = r.meta.dispersity;
  j["units"] = u.si ? "SI" : "reduced";
  j["tmin"] = r.tmin * tt;
  j["tmax"] = r.tmax * tt;
  j["n"] = r.n;
  j["mass_per_grain"] = r.mass_per_grain * u.mass();
  j["Q"] = r.Q / tt;
  j["Q_err"] = r.Q_err / tt;
  j["Q_err_ols"] = r.Q_err_ols / tt;
  j["r_M"] = r.r_M;
  j["Q_mass"] = r.Q_mass() * u.mass() / tt;
  j["Q_mass_err"] = r.Q_mass_err() * u.mass() / tt;
  j["has_force"] = r.has_force;
  if (r.has_force) {
    j["dFdt"] = r.dFdt * u.force() / tt;
    j["dFdt_err"] = r.dFdt_err * u.force() / tt;
    j["dFdt_err_ols"] = r.dFdt_err_ols * u.force() / tt;
    j["r_F"] = r.r_F;
    j["tau_F"] = r.tau_F;
    if (std::isfinite(r.csd_rel_err)) { // absent: a table written before it
      j["csd_rel_err"] = r.csd_rel_err;
      j["load_follow"] = r.load_follow;
    }
  }
  if (std::isfinite(r.Q_drift)) { // absent: unknown (a table written before it)
    j["Q_drift"] = r.Q_drift;
    j["Q_drift_err"] = r.Q_drift_err;
  }
  if (std::isfinite(r.rate_slow)) j["rate_slow"] = r.rate_slow;
  j["reliable"] = r.reliable;
  j["clogged"] = r.clogged;
  j["start_reason"] = r.start_reason;
  j["end_reason"] = r.end_reason;
  if (!r.diagnostic.empty()) j["diagnostic"] = r.diagnostic;
  j["unit_Q"] = u.flow_unit();
  j["unit_Q_mass"] = u.mass_flow_unit();
  j["unit_dFdt"] = u.force_rate_unit();
  return j;
}

json runs_json(const std::vector<RunRow> &rows, const Units &u) {
  json j;
  j["runs"] = json::array();
  for (const auto &r : rows)
    j["runs"].push_back(run_json(r, u));
  return j;
}

void write_runs_csv(std::ostream &os, const std::vector<RunRow> &rows, const Units &u) {
  // SI tables get "_SI" column names so that they cannot be read back as reduced units.
  bool first = true;
  for (const char *c : kRunColumns) {
    const std::string name = c;
    const bool unit = name != "source" && name != "shape" && name != "seed" && name != "ngrains" &&
                      name.rfind("Q_drift", 0) != 0 && name != "rate_slow" &&
                      name != "csd_rel_err" && name != "load_follow" && name != "dispersity" &&
                      name != "n" && name.rfind("r_", 0) != 0 && name != "tau_F" &&
                      name != "has_force" && name != "reliable" && name != "clogged" &&
                      name.find("reason") == std::string::npos;
    os << (first ? "" : ",") << name << (u.si && unit ? "_SI" : "");
    first = false;
  }
  os << "\n";
  for (const auto &r : rows) {
    const json j = run_json(r, u);
    first = true;
    for (const char *c : kRunColumns) {
      os << (first ? "" : ",");
      first = false;
      if (!j.contains(c)) continue;
      const json &v = j.at(c);
      if (v.is_string())
        os << quote(v.get<std::string>());
      else if (v.is_boolean())
        os << (v.get<bool>() ? 1 : 0);
      else if (v.is_number_float())
        os << std::setprecision(10) << v.get<double>();
      else
        os << v.dump();
    }
    os << "\n";
  }
}

void write_runs_markdown(std::ostream &os, const std::vector<RunRow> &rows, const Units &u) {
  os << "| Shape | W | L | Q (" << u.flow_unit() << ") | dQ | |dF/dt| (" << u.force_rate_unit()
     << ") | d(dF/dt) | r_M | r_F | window (" << u.time_unit() << ") |\n";
  os << "|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto &r : rows) {
    const double tt = u.time(), fr = u.force() / tt;
    os << "| " << shape_label(r.meta.shape) << " | " << fmt(r.meta.W * u.length(), 4) << " | "
       << fmt(r.meta.L * u.length(), 4) << " | " << fmt(r.Q / tt, 5) << " | "
       << fmt(r.Q_err / tt, 2) << " | " << (r.has_force ? fmt(std::fabs(r.dFdt) * fr, 4) : "-")
       << " | " << (r.has_force ? fmt(r.dFdt_err * fr, 2) : "-") << " | " << fmt(r.r_M, 4) << " | "
       << (r.has_force ? fmt(r.r_F, 3) : "-") << " | " << fmt(r.tmin * tt, 4) << "-"
       << fmt(r.tmax * tt, 4) << (r.clogged ? " (clog)" : "") << " |\n";
  }
}

std::vector<RunRow> read_runs(const std::string &path) {
  std::ifstream in(path);
  if (!in) throw ParseError(path, 0, "cannot open the file; check the path.");
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  const auto first = text.find_first_not_of(" \t\r\n");
  if (first == std::string::npos) throw ParseError(path, 0, "the file is empty.");
  std::vector<RunRow> rows;
  if (text[first] == '{' || text[first] == '[') {
    json j;
    try {
      j = json::parse(text);
    } catch (const json::exception &e) { // parse_error, and out_of_range for 1e3100
      throw ParseError(path, 0, std::string("invalid JSON (") + e.what() + ").");
    }
    const json &list = j.is_array() ? j : (j.contains("runs") ? j.at("runs") : json::array({j}));
    for (const auto &r : list)
      rows.push_back(row_from_json(r, path));
    return rows;
  }
  std::istringstream lines(text);
  std::string line;
  std::getline(lines, line);
  const auto header = csv_fields(line);
  std::size_t lineno = 1;
  while (std::getline(lines, line)) {
    ++lineno;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const auto f = csv_fields(line);
    if (f.size() != header.size())
      throw ParseError(path, lineno,
                       "the row has " + std::to_string(f.size()) + " fields, the header " +
                           std::to_string(header.size()) +
                           "; the table is truncated or edited: "
                           "repair it or rerun `csd run --csv`.");
    json j;
    for (std::size_t i = 0; i < header.size(); ++i) {
      const std::string &k = header[i];
      if (k.size() > 3 && k.compare(k.size() - 3, 3, "_SI") == 0) j["units"] = "SI";
      if (f[i].empty()) continue;
      if (k == "source" || k == "shape" || k.find("reason") != std::string::npos) {
        j[k] = f[i];
        try { // a text field goes into JSON output later: it must be valid UTF-8 now
          (void)j[k].dump();
        } catch (const json::type_error &) {
          throw ParseError(path, lineno,
                           "field " + std::to_string(i + 1) + " (" + k + ") holds " +
                               quote_text(f[i]) +
                               ", which is not UTF-8 text; the table is corrupt: repair it or "
                               "rerun `csd run --csv`.");
        }
      } else if (k == "has_force" || k == "reliable" || k == "clogged") {
        j[k] = f[i] == "1";
      } else if (k == "seed" || k == "ngrains" || k == "n") {
        j[k] = parse_integer(f[i], path, lineno, i + 1);
      } else {
        j[k] = parse_number(f[i], path, lineno, i + 1);
      }
    }
    rows.push_back(row_from_json(j, path + ":" + std::to_string(lineno)));
  }
  if (rows.empty()) throw ParseError(path, 0, "the table has a header but no runs.");
  return rows;
}

std::vector<RunRow> read_all_runs(const std::vector<std::string> &paths) {
  std::vector<RunRow> rows;
  for (const auto &p : paths)
    for (auto &r : read_runs(p))
      rows.push_back(std::move(r));
  return rows;
}

/* ---------------------------------------------------------------------- */
// Index of a column by its header name.
std::size_t CsvTable::column(const std::string &name) const {
  const auto it = std::find(columns.begin(), columns.end(), name);
  if (it != columns.end()) return static_cast<std::size_t>(it - columns.begin());
  std::string have;
  for (const auto &c : columns)
    have += (have.empty() ? "" : ", ") + c;
  throw ParseError(path, 1, "the table has no column '" + name + "' (it has " + have + ").");
}

/* ---------------------------------------------------------------------- */
// One cell as a finite number.
double CsvTable::number(std::size_t row, std::size_t col) const {
  return parse_number(rows.at(row).at(col), path, lines.at(row), col + 1);
}

/* ---------------------------------------------------------------------- */
// A comma-separated table with a header, as text cells.
CsvTable read_csv(const std::string &path) {
  std::ifstream in(path);
  if (!in) throw ParseError(path, 0, "cannot open the file; check the path.");
  CsvTable t;
  t.path = path;
  std::string line;
  std::size_t lineno = 0;
  const auto next = [&] {
    if (!std::getline(in, line)) return false;
    ++lineno;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    return true;
  };
  if (!next() || line.empty()) throw ParseError(path, 0, "the file has no header line.");
  t.columns = csv_fields(line);
  while (next()) {
    if (line.find_first_not_of(" \t") == std::string::npos) continue;
    auto f = csv_fields(line);
    if (f.size() != t.columns.size())
      throw ParseError(path, lineno,
                       "the row has " + std::to_string(f.size()) + " cells, the header " +
                           std::to_string(t.columns.size()) + ".");
    t.rows.push_back(std::move(f));
    t.lines.push_back(lineno);
  }
  return t;
}

json shapes_json(const std::vector<ShapeFit> &fits) {
  json out = json::object();
  for (const auto &f : fits) {
    json j;
    j["label"] = shape_label(f.shape);
    j["n"] = f.sources.size();
    json excluded = json::array();
    for (const auto &e : f.excluded)
      excluded.push_back({{"source", e.source}, {"reason", e.reason}});
    j["excluded"] = excluded;
    if (f.sources.empty()) { // every run left out: no value
      out[f.shape] = j;
      continue;
    }
    j["csd"] = f.origin.slope;
    j["csd_err"] = f.origin.slope_err;
    j["csd_err_stat"] = f.origin.slope_err_stat;
    j["chi2"] = f.origin.chi2;
    j["ndof"] = f.origin.ndof;
    if (f.free) {
      j["free_intercept"] = f.free->intercept;
      j["free_intercept_err"] = f.free->intercept_err;
      j["free_slope"] = f.free->slope;
      j["free_slope_err"] = f.free->slope_err;
    }
    json runs = json::array();
    for (std::size_t i = 0; i < f.sources.size(); ++i)
      runs.push_back({{"source", f.sources[i]},
                      {"residual", f.origin.residuals[i]},
                      {"pull", f.origin.pulls[i]}});
    j["runs"] = runs;
    if (const auto p = paper_csd(f.shape)) j["paper_simulation"] = p->simulation;
    out[f.shape] = j;
  }
  return out;
}

void write_shapes_csv(std::ostream &os, const std::vector<ShapeFit> &fits) {
  os << "shape,csd,csd_err,runs,excluded,csd_err_stat,chi2,ndof,free_intercept,"
        "free_intercept_err,free_slope,free_slope_err\n";
  for (const auto &f : fits) {
    if (f.sources.empty()) { // every run left out: no value
      os << f.shape << ",,,0," << f.excluded.size() << ",,,,,,,\n";
      continue;
    }
    os << f.shape << "," << std::setprecision(8) << f.origin.slope << "," << f.origin.slope_err
       << "," << f.sources.size() << "," << f.excluded.size() << "," << f.origin.slope_err_stat
       << "," << f.origin.chi2 << "," << f.origin.ndof;
    if (f.free)
      os << "," << f.free->intercept << "," << f.free->intercept_err << "," << f.free->slope << ","
         << f.free->slope_err;
    else
      os << ",,,,";
    os << "\n";
  }
}

void write_shapes_markdown(std::ostream &os, const std::vector<ShapeFit> &fits) {
  // Rows in the paper's order; columns as Table I plus ours and the difference from each of the
  // paper's values in units of the combined standard error.
  std::map<std::string, const ShapeFit *> by;
  for (const auto &f : fits)
    by[f.shape] = &f;
  os << "| Shape | Experiment (paper) | Simulation (paper) | This work | runs | "
        "(this - sim.)/sigma | (this - exp.)/sigma |\n";
  os << "|---|---|---|---|---|---|---|\n";
  auto paper = [](double v, double e) {
    return std::isnan(v) ? std::string("-") : fmt(v, 3) + " ± " + fmt(e, 2);
  };
  for (const Shape *s : table1_shapes()) {
    const PaperCsd &p = s->csd;
    const auto it = by.find(s->name);
    os << "| " << s->label << " | " << paper(p.experiment, p.experiment_err) << " | "
       << paper(p.simulation, p.simulation_err) << " | ";
    if (it == by.end() || it->second->sources.empty()) {
      os << "- | 0 | - | - |\n";
      continue;
    }
    const double c = it->second->origin.slope, e = it->second->origin.slope_err;
    auto pull = [&](double v, double ve) {
      if (std::isnan(v)) return std::string("-");
      std::ostringstream o;
      o << std::fixed << std::setprecision(1) << (c - v) / std::hypot(e, ve);
      return o.str();
    };
    os << fmt(c, 3) << " ± " << fmt(e, 2) << " | " << it->second->sources.size() << " | "
       << pull(p.simulation, p.simulation_err) << " | " << pull(p.experiment, p.experiment_err)
       << " |\n";
  }
  // shapes the paper did not simulate: bars by width, then the others by name
  std::vector<const ShapeFit *> others;
  for (const auto &f : fits)
    if (!paper_csd(f.shape) && !f.sources.empty()) others.push_back(&f);
  auto key = [](const ShapeFit *f) {
    const auto w = bar_width(f->shape);
    return std::make_tuple(!w, w.value_or(0.0), f->shape);
  };
  std::sort(others.begin(), others.end(),
            [&](const ShapeFit *a, const ShapeFit *b) { return key(a) < key(b); });
  for (const ShapeFit *pf : others) {
    const ShapeFit &f = *pf;
    os << "| " << shape_label(f.shape) << " (not in the paper) | - | - | " << fmt(f.origin.slope, 3)
       << " ± " << fmt(f.origin.slope_err, 2) << " | " << f.sources.size() << " | - | - |\n";
  }
}

/* ---------------------------------------------------------------------- */
// A value with its error to 4 and 2 significant digits.
std::string pm(double v, double e) {
  return fmt::format("{:.4g} +- {:.2g}", v, e);
}

/* ---------------------------------------------------------------------- */
// The fit's left-out runs, one line each, and the line saying it has no C_SD if so.
void write_left_out(std::ostream &os, const ShapeFit &f) {
  for (const auto &e : f.excluded)
    fmt::print(os, "{}: left out {}: {}\n", f.shape, e.source, e.reason);
  if (f.sources.empty())
    fmt::print(os, "{}: no C_SD, every run was left out (--min-grains)\n", f.shape);
}

} // namespace csd
