// csd report beyond: docs/beyond.md from the committed tables: the studies' runs
// (results/runs-replicas.csv as the paper's scene, results/runs-STUDY.csv for each study run),
// the measured cost (results/beyond-cost.csv), the predicted one (results/beyond-predict.csv) and
// the predicted step time on many ranks (results/beyond-ranks.csv).
#include "report.h"

#include "csd/beyond.h"
#include "csd/errors.h"
#include "csd/plot.h"
#include "csd/table.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>

namespace csdcli {

namespace {

// The studies' run tables (collect.sh --variant NAME: dispersity, sizes for box_w and grain_d),
// those present are read.
const char *kStudyTables[] = {"runs-dispersity.csv", "runs-sizes.csv"};

/* ---------------------------------------------------------------------- */
// A committed CSV as a Markdown table of the given columns, in that order.
std::string csv_markdown(const std::string &path, const std::vector<std::string> &columns) {
  const csd::CsvTable t = csd::read_csv(path);
  std::vector<std::size_t> idx;
  std::string out = "|", rule = "|";
  for (const auto &c : columns) {
    idx.push_back(t.column(c));
    out += " " + c + " |";
    rule += "---|";
  }
  out += "\n" + rule + "\n";
  for (const auto &row : t.rows) {
    out += "|";
    for (std::size_t i : idx)
      out += " " + row[i] + " |";
    out += "\n";
  }
  return out;
}

/* ---------------------------------------------------------------------- */
// The row of study/shape at L ("all": the fit over all L); InputError when there is none.
const csd::BeyondRow &row_of(const std::vector<csd::BeyondRow> &rows, const std::string &arg) {
  std::istringstream in(arg);
  std::string study, shape, L;
  if (!(in >> study >> shape >> L))
    throw csd::InputError("a placeholder of the studies needs 'STUDY SHAPE L' (L a number or "
                          "all), not '" +
                          arg + "'.");
  std::replace(study.begin(), study.end(), '_', ' '); // "grain_size" in the template
  for (const auto &r : rows)
    if (r.study == study && r.shape == shape &&
        (L == "all" ? std::isnan(r.L) : !std::isnan(r.L) && fmt::format("{:g}", r.L) == L))
      return r;
  throw csd::InputError("the studies have no row " + study + " " + shape + " at L = " + L +
                        ": run and collect it, or change the template.");
}

// The scenes of a study's sweep (results/scenes-STUDY.tsv from collect.sh) and the sum of their
// wall times, s (one core each).
std::pair<std::size_t, double> scenes_wall(const std::string &results, const std::string &study) {
  const std::string path = results + "/scenes-" + study + ".tsv";
  std::ifstream in(path);
  if (!in) throw csd::ParseError(path, 0, "the file cannot be opened: collect the study first.");
  std::string line;
  std::getline(in, line);
  std::size_t n = 0;
  double wall = 0;
  for (std::size_t lineno = 2; std::getline(in, line); ++lineno) {
    const auto tab = line.rfind('\t');
    try {
      wall += std::stod(line.substr(tab + 1));
    } catch (const std::exception &) {
      throw csd::ParseError(path, lineno, "the last cell (wall_s) is not a number.");
    }
    ++n;
  }
  return {n, wall};
}

} // namespace

/* ---------------------------------------------------------------------- */
csd::Renderers beyond_report(const ReportPaths &p) {
  namespace fs = std::filesystem;
  std::vector<std::string> files{p.results + "/runs-replicas.csv"};
  for (const char *f : kStudyTables)
    if (fs::exists(p.results + "/" + f)) files.push_back(p.results + "/" + f);
  std::vector<csd::RunRow> runs;
  for (auto &r : csd::read_all_runs(files))
    if (r.meta.W == 6) runs.push_back(r); // the studies' exit; the reference's other W are not run
  // only the shapes a study ran: the reference rows of the others compare with nothing
  std::vector<std::string> shapes;
  for (const auto &r : runs)
    if (csd::study_of(r.meta) != "reference") shapes.push_back(r.meta.shape);
  runs.erase(std::remove_if(runs.begin(), runs.end(),
                            [&](const csd::RunRow &r) {
                              return std::find(shapes.begin(), shapes.end(), r.meta.shape) ==
                                     shapes.end();
                            }),
             runs.end());
  const auto rows = std::make_shared<std::vector<csd::BeyondRow>>(csd::beyond_table(runs));
  {
    std::ofstream csv = open_for_writing(p.results + "/beyond.csv");
    csd::write_beyond_csv(csv, *rows);
  }
  std::string figs;
  for (const auto &f : csd::plot_beyond(*rows, "csd_vs_L_beyond", p.plot))
    if (fs::path(f).extension() == ".png")
      figs += "![" + fs::path(f).stem().string() + "](" + p.figs + "/" +
              fs::path(f).filename().string() + ")\n";
  std::ostringstream table;
  csd::write_beyond_markdown(table, *rows);
  std::string inputs;
  for (const auto &f : files)
    inputs += (inputs.empty() ? "" : ", ") + fs::path(f).filename().string();
  return {{"STUDIES", [t = table.str()](const std::string &) { return t; }},
          {"INPUTS", [inputs](const std::string &) { return inputs; }},
          {"FIGS", [figs](const std::string &) { return figs; }},
          {"CSD",
           [rows](const std::string &arg) {
             const auto &r = row_of(*rows, arg);
             return fmt::format("{:.3f} ± {:.3f} ({} runs)", r.csd, r.csd_err, r.runs);
           }},
          {"WBAND",
           [rows](const std::string &arg) {
             const auto &r = row_of(*rows, arg);
             return fmt::format("{:.1f} ± {:.1f}", r.csd * r.box_w, r.csd_err * r.box_w);
           }},
          {"SHIFT",
           [rows](const std::string &arg) {
             const auto d = csd::shift_from_reference(*rows, row_of(*rows, arg));
             if (!d)
               throw csd::InputError("the paper's scene has no row to compare " + arg + " with.");
             return fmt::format("{:+.3f} ± {:.3f} ({:+.1f} sigma)", d->diff, d->err,
                                d->diff / d->err);
           }},
          {"CELL",
           [res = p.results](const std::string &arg) {
             std::istringstream in(arg);
             std::string file, key, column;
             if (!(in >> file >> key >> column))
               throw csd::InputError("@CELL@ needs 'FILE KEY COLUMN', not '" + arg + "'.");
             const csd::CsvTable t = csd::read_csv(res + "/" + file);
             const std::size_t c = t.column(column);
             for (const auto &row : t.rows)
               if (row.front() == key) return row[c];
             throw csd::InputError(res + "/" + file + " has no row " + key + ".");
           }},
          {"POSITIVE",
           [rows](const std::string &arg) {
             std::istringstream in(arg);
             std::string study, shape;
             in >> study >> shape;
             std::size_t up = 0, n = 0;
             for (const auto &r : *rows)
               if (r.study == study && r.shape == shape && !std::isnan(r.L)) {
                 const auto d = csd::shift_from_reference(*rows, r);
                 n += d.has_value();
                 up += d && d->diff > 0;
               }
             if (n == 0) throw csd::InputError("the studies have no " + study + " " + shape + ".");
             return fmt::format("{} of {}", up, n);
           }},
          {"PREDICT_TOTAL",
           [res = p.results](const std::string &) {
             const csd::CsvTable t = csd::read_csv(res + "/beyond-predict.csv");
             const std::size_t c = t.column("core_h");
             double sum = 0;
             for (std::size_t i = 0; i < t.rows.size(); ++i)
               sum += t.number(i, c);
             return fmt::format("{:.0f}", sum);
           }},
          {"STUDY_SCENES",
           [res = p.results](const std::string &arg) {
             return std::to_string(scenes_wall(res, arg).first);
           }},
          {"STUDY_CORE_H",
           [res = p.results](const std::string &arg) {
             return fmt::format("{:.2f}", scenes_wall(res, arg).second / 3600);
           }},
          {"COST",
           [res = p.results](const std::string &) {
             return csv_markdown(res + "/beyond-cost.csv",
                                 {"label", "ngrains", "phase", "ranks", "sim_time", "wall_s",
                                  "cpu_pct", "cpu_s", "cpu_s_per_time", "ns_per_atom_step",
                                  "load_start", "load_end"});
           }},
          {"RANKS",
           [res = p.results](const std::string &) {
             return csv_markdown(res + "/beyond-ranks.csv",
                                 {"label", "box_w", "grain_d", "ngrains", "pile_height", "ranks",
                                  "grid", "atoms_per_rank", "step_us", "speedup", "efficiency",
                                  "measured_speedup"});
           }},
          {"PREDICT", [res = p.results](const std::string &) {
             return csv_markdown(res + "/beyond-predict.csv",
                                 {"study", "shapes", "box_w", "grain_d", "dispersity", "ngrains",
                                  "dt", "fill_time", "discharge_time", "core_h_per_scene", "scenes",
                                  "core_h"});
           }}};
}

} // namespace csdcli
