#include "csd/stability_study.h"

#include "csd/avetime.h"
#include "csd/errors.h"
#include "csd/lines.h"
#include "csd/log.h"
#include "csd/replicas.h"
#include "csd/run.h"

#include "silo/contact.h"

#include <fmt/format.h>
#include <gsl/gsl_statistics_double.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <ostream>
#include <sstream>

namespace csd {

namespace {

// The value of `key=` on the first line starting with `prefix` (a trailing ';' dropped), or "".
std::string field(const std::vector<std::string> &lines, const std::string &prefix,
                  const std::string &key) {
  for (const auto &l : lines) {
    if (l.rfind(prefix, 0) != 0) continue;
    std::istringstream in(l);
    std::string tok;
    while (in >> tok)
      if (tok.rfind(key + "=", 0) == 0) {
        std::string v = tok.substr(key.size() + 1);
        if (!v.empty() && v.back() == ';') v.pop_back();
        return v;
      }
    return "";
  }
  return "";
}

// The rows of a table kept every `every` rows from the first.
Table thinned(const Table &t, std::size_t every) {
  Table out;
  out.columns = t.columns;
  const std::size_t nc = t.columns.size();
  for (std::size_t r = 0; r < t.rows(); r += every) {
    out.values.insert(out.values.end(), t.values.begin() + std::ptrdiff_t(r * nc),
                      t.values.begin() + std::ptrdiff_t((r + 1) * nc));
    out.lines.push_back(t.lines[r]);
  }
  return out;
}

// A number as `csd run --json` writes it (shortest round trip), so that the table keeps it whole.
std::string full(double v) {
  return nlohmann::json(v).dump();
}

double number(const std::string &text, const std::string &path, const char *what) {
  try {
    std::size_t used = 0;
    const double v = std::stod(text, &used);
    if (used == text.size() && std::isfinite(v)) return v;
  } catch (const std::exception &) {
  }
  throw ParseError(path, 0,
                   std::string("the ") + what + " in.silo reports is " + quote_text(text) +
                       ", not a number; is this the log of an inputs/in.silo scene?");
}

// The study's output intervals (every k-th row of the series) and windows (0: automatic, else
// the first that many time units).
struct Spec {
  std::size_t every;
  double window;
};
constexpr Spec kSpecs[] = {{1, 0}, {2, 0}, {4, 0}, {10, 0}, {1, 30}};

} // namespace

SceneLog read_scene_log(const std::string &path) {
  std::vector<std::string> lines;
  {
    LineReader in(path);
    std::string_view l;
    while (in.next(l))
      if (l.rfind("SiloCSD: ", 0) == 0) lines.emplace_back(l);
  }
  SceneLog s;
  s.kn = field(lines, "SiloCSD: kn=", "kn");
  s.gamma_n = field(lines, "SiloCSD: kn=", "gamma_n");
  s.dt = field(lines, "SiloCSD: t_contact=", "dt");
  const std::string settled = "SiloCSD: settled at t = ";
  std::string t_fill;
  for (const auto &l : lines)
    if (l.rfind(settled, 0) == 0) {
      t_fill = l.substr(settled.size(), l.find(' ', settled.size()) - settled.size());
      break;
    }
  number(s.kn, path, "kn");
  number(s.gamma_n, path, "gamma_n");
  number(s.dt, path, "time step dt");
  s.t_fill = number(t_fill, path, "settling time");
  for (const LogRun &r : read_log(path).runs)
    (r.resets > 0 ? s.discharge_wall : s.fill_wall) += r.loop_seconds;
  return s;
}

std::vector<std::string> stability_rows(const std::string &run_dir) {
  namespace fs = std::filesystem;
  fs::path dir = fs::path(run_dir).lexically_normal();
  if (dir.filename().empty()) dir = dir.parent_path(); // "runs/kn2e5/"
  const std::string name = dir.filename().string();
  const std::string series_path = (dir / "scene.series.txt").string();
  const SceneLog log = read_scene_log((dir / "scene.log").string());
  const double dt = std::stod(log.dt);
  silo::ContactInput ci; // the study's collision: two grains at normal speed 1
  ci.model = silo::ContactModel::Hertz;
  ci.kn = std::stod(log.kn);
  ci.gamma_n = std::stod(log.gamma_n);
  ci.v = 1;
  const silo::ContactResult contact = silo::contact(ci);

  const AveTimeFile file = read_avetime(series_path);
  const Table table = merge_blocks(file);
  const std::string title = file.blocks.empty() ? std::string() : file.blocks.front().title;
  const RunMeta meta = meta_from_title(title, RunMeta{});
  const Series whole = make_series(table, SeriesOptions{}, series_path);
  // the series' last time: the run may have been stopped before the silo emptied (tstop)
  const double t_end = whole.t.back();
  const double tout = (whole.t.back() - whole.t.front()) / double(whole.t.size() - 1);

  std::vector<std::string> rows;
  for (const Spec &spec : kSpecs) {
    const Series s = make_series(thinned(table, spec.every), SeriesOptions{}, series_path);
    WindowOptions w;
    if (spec.window > 0) {
      w.tmin = 0;
      w.tmax = spec.window;
    }
    const RunRow r = to_row(analyse_run(s, w, meta));
    if (!r.has_force)
      throw AnalysisError(series_path + ": the series has no obstacle load; the stability study "
                                        "needs a scene with an obstacle.");
    const RunCsd c = run_csd(r);
    rows.push_back(fmt::format(
        "{},{},{},{},{:.2f},{:.4f},{:g},{},{},{},{},{},{},{},{},{},{},{:.4f},{:.4f},{:.1f},{:.1f},"
        "{},{:.0f},{:.0f}",
        name, log.kn, log.gamma_n, log.dt, contact.contact_time / dt, contact.restitution,
        tout * double(spec.every), spec.window > 0 ? fmt::format("{:g}", spec.window) : "auto",
        full(r.Q), full(r.Q_err), full(r.Q_err_ols), full(r.dFdt), full(r.dFdt_err),
        full(r.dFdt_err_ols), full(r.r_F), full(r.tmin), full(r.tmax),
        -std::copysign(c.csd, r.dFdt), c.err, log.fill_wall, log.discharge_wall,
        fmt::format("{:g}", t_end), log.t_fill / dt, t_end / dt));
  }
  return rows;
}

std::string stability_table(const std::vector<std::string> &run_dirs, std::ostream &log) {
  namespace fs = std::filesystem;
  std::string out = std::string(kStabilityHeader) + "\n";
  for (const auto &d : run_dirs) {
    if (!fs::exists(fs::path(d) / "scene.series.txt")) {
      log << "csd: " << d << " has no series yet, left out\n";
      continue;
    }
    for (const auto &row : stability_rows(d))
      out += row + "\n";
  }
  return out;
}

/* ---------------------------------------------------------------------- */
double finest_tout(const CsvTable &t) {
  if (t.rows.empty()) throw ParseError(t.path, 0, "the stability table has no rows.");
  const std::size_t tout = t.column("tout");
  double finest = t.number(0, tout);
  for (std::size_t r = 1; r < t.rows.size(); ++r)
    finest = std::min(finest, t.number(r, tout));
  return finest;
}

/* ---------------------------------------------------------------------- */
// One number of one row, looked up by run name, window and output interval (RUN[:WINDOW[:TOUT]],
// the automatic window and the finest interval by default), and every run's name for `*`.
Renderers stability_renderers(const CsvTable &t) {
  const std::size_t run = t.column("run"), window = t.column("window"), tout = t.column("tout");
  const double finest = finest_tout(t);
  auto cell = [t](std::size_t r, const std::string &column) {
    const auto ends = [&](const char *suffix) {
      const std::string x = suffix;
      return column.size() > x.size() && column.compare(column.size() - x.size(), x.size(), x) == 0;
    };
    const auto base = [&](std::size_t cut) { return column.substr(0, column.size() - cut); };
    if (column == "span") return t.number(r, t.column("tmax")) - t.number(r, t.column("tmin"));
    if (ends("_abs")) return std::fabs(t.number(r, t.column(base(4))));
    if (ends("_pct"))
      return 100 * t.number(r, t.column(base(4) + "_err")) /
             std::fabs(t.number(r, t.column(base(4))));
    return t.number(r, t.column(column));
  };
  // RUN[:WINDOW[:TOUT]] as (run, window, interval)
  struct Row {
    std::string run, window = "auto";
    double tout = 0;
  };
  auto parse = [finest](const std::string &ph, const std::string &sel) {
    std::vector<std::string> w;
    std::istringstream in(sel);
    for (std::string part; std::getline(in, part, ':');)
      w.push_back(part);
    if (w.empty() || w.size() > 3)
      throw InputError(fmt::format("@{}@: {} is not RUN[:WINDOW[:TOUT]].", ph, sel));
    Row row{w[0], w.size() > 1 ? w[1] : "auto", finest};
    if (w.size() > 2) try {
        row.tout = std::stod(w[2]);
      } catch (const std::exception &) {
        throw InputError(fmt::format("@{}@: {} is not an output interval.", ph, w[2]));
      }
    return row;
  };
  // the table's row of `sel`, or rows.size()
  auto find = [t, run, window, tout](const Row &sel) {
    for (std::size_t r = 0; r < t.rows.size(); ++r)
      if (t.rows[r][run] == sel.run && t.rows[r][window] == sel.window &&
          t.number(r, tout) == sel.tout)
        return r;
    return t.rows.size();
  };
  auto value = [t, parse, find, cell](const std::string &ph, const std::string &sel,
                                      const std::string &column) {
    const Row row = parse(ph, sel);
    const std::size_t r = find(row);
    if (r == t.rows.size())
      throw InputError(fmt::format("@{}@: results.csv has no run {} in the window {} at output "
                                   "interval {:g}.",
                                   ph, row.run, row.window, row.tout));
    return cell(r, column);
  };
  // the runs of a set: `*` (with the qualifiers of RUN) stands for every run of the table that
  // has that window and output interval
  auto expand = [t, run, parse, find](const std::string &ph, const std::vector<std::string> &sels) {
    std::vector<std::string> out;
    for (const auto &sel : sels) {
      if (sel.empty() || sel[0] != '*') {
        out.push_back(sel);
        continue;
      }
      Row row = parse(ph, sel);
      for (std::size_t r = 0; r < t.rows.size(); ++r) {
        row.run = t.rows[r][run];
        if (find(row) == r) out.push_back(row.run + sel.substr(1));
      }
    }
    return out;
  };
  struct Args {
    std::vector<std::string> w;
    int dec = 3;
  };
  // the placeholder's words: `fixed` of them before DEC, then DEC, then at least `more` runs
  auto words = [](const std::string &ph, const std::string &arg, std::size_t fixed,
                  std::size_t more) {
    const auto w = placeholder_words(arg);
    Args a;
    if (w.size() < fixed + 2 + more)
      throw InputError("@" + ph + "@ has too few words (see csd/stability_study.h).");
    try {
      a.dec = std::stoi(w[fixed + 1]);
    } catch (const std::exception &) {
      throw InputError("@" + ph + "@: " + w[fixed + 1] + " is not a number of decimals.");
    }
    a.w = w;
    return a;
  };
  struct Set {
    double mean = 0, sd = 0, sem = 0, min = 0, max = 0;
    double err = 0; // the mean of the runs' errors (with_err)
  };
  auto set = [value, expand](const std::string &ph, const std::string &column,
                             const std::vector<std::string> &selected, bool with_err) {
    Set s;
    const std::vector<std::string> runs = expand(ph, selected);
    if (runs.size() < 2)
      throw InputError(fmt::format("@{}@ selects {} run(s); a statistic over runs needs 2 or more.",
                                   ph, runs.size()));
    const double n = static_cast<double>(runs.size());
    std::vector<double> v;
    for (const auto &r : runs)
      v.push_back(value(ph, r, column));
    if (with_err)
      for (const auto &r : runs)
        s.err += value(ph, r, column + "_err") / n;
    gsl_stats_minmax(&s.min, &s.max, v.data(), 1, v.size());
    s.mean = gsl_stats_mean(v.data(), 1, v.size());
    s.sd = gsl_stats_sd_m(v.data(), 1, v.size(), s.mean);
    s.sem = s.sd / std::sqrt(n);
    return s;
  };
  return {{"STAB",
           [=](const std::string &arg) {
             const Args a = words("STAB " + arg, arg, 1, 0);
             return fmt::format("{:.{}f}", value("STAB " + arg, a.w[0], a.w[1]), a.dec);
           }},
          {"STAB_PM",
           [=](const std::string &arg) {
             const std::string ph = "STAB_PM " + arg;
             const Args a = words(ph, arg, 1, 0);
             return fmt::format("{:.{}f} +- {:.{}f}", value(ph, a.w[0], a.w[1]), a.dec,
                                value(ph, a.w[0], a.w[1] + "_err"), a.dec);
           }},
          {"STAB_SET",
           [=](const std::string &arg) {
             const std::string ph = "STAB_SET " + arg;
             const Args a = words(ph, arg, 1, 1);
             const Set s = set(ph, a.w[1], {a.w.begin() + 3, a.w.end()}, a.w[0] == "sd_err");
             const std::map<std::string, double> stat = {
                 {"mean", s.mean}, {"sd", s.sd}, {"sem", s.sem}, {"min", s.min}, {"max", s.max}};
             if (a.w[0] == "sd_err") return fmt::format("{:.1f}", s.sd / s.err);
             const auto it = stat.find(a.w[0]);
             if (it == stat.end())
               throw InputError("@" + ph + "@: " + a.w[0] +
                                " is not a statistic (mean, sd, sem, min, max or sd_err).");
             return fmt::format("{:.{}f}", it->second, a.dec);
           }},
          {"STAB_VS", [=](const std::string &arg) {
             const std::string ph = "STAB_VS " + arg;
             const Args a = words(ph, arg, 1, 1);
             const Set s = set(ph, a.w[1], {a.w.begin() + 3, a.w.end()}, false);
             return fmt::format("{:+.{}f} +- {:.{}f}", value(ph, a.w[0], a.w[1]) - s.mean, a.dec,
                                std::hypot(value(ph, a.w[0], a.w[1] + "_err"), s.sem), a.dec);
           }}};
}

} // namespace csd
