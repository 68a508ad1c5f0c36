// Tables of per-run results and per-shape C_SD: CSV, JSON and Markdown (the per-shape Markdown
// is laid out like Table I of the paper, with the paper's values beside ours), in reduced units
// or converted to SI.
#pragma once

#include "csd/csdfit.h"
#include "csd/run.h"
#include "csd/shapes.h"

#include <nlohmann/json.hpp>

#include <iosfwd>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace csd {

// Reduced units (d = rho = g = 1) and their SI values; the defaults are the paper's
// (d = 6.35 mm, rho = 7950 kg/m^3, g = 9.8 m/s^2).
struct Units {
  bool si = false;
  double d = 6.35e-3; // m
  double rho = 7950;  // kg/m^3
  double g = 9.8;     // m/s^2
  // Factors that turn a reduced-unit value into SI (1 when si is false).
  double time() const;           // sqrt(d/g), s
  double mass() const;           // rho d^3, kg
  double force() const;          // rho d^3 g, N
  double length() const;         // d, m
  std::string time_unit() const; // "s" or "sqrt(d/g)"
  std::string flow_unit() const; // Q in grains: "grains/s" or "grains/sqrt(d/g)"
  std::string mass_flow_unit() const;
  std::string force_rate_unit() const;
};

nlohmann::json run_json(const RunRow &r, const Units &u);
// {"runs": [run_json of each row]}
nlohmann::json runs_json(const std::vector<RunRow> &rows, const Units &u);
void write_runs_csv(std::ostream &os, const std::vector<RunRow> &rows, const Units &u);
void write_runs_markdown(std::ostream &os, const std::vector<RunRow> &rows, const Units &u);

// Reads what write_runs_csv (reduced units) or `csd run --json` wrote. Throws ParseError naming
// the file and line.
std::vector<RunRow> read_runs(const std::string &path);
// The rows of every file, in the order given.
std::vector<RunRow> read_all_runs(const std::vector<std::string> &paths);

// A CSV file as text: its header's names and each row's cells, so that a column is found by its
// name. A cell keeps the file's text ("2e5", "0.05"), a number is parsed when asked for.
struct CsvTable {
  std::string path;
  std::vector<std::string> columns;
  std::vector<std::vector<std::string>> rows;
  std::vector<std::size_t> lines; // the file's 1-based line of each row

  // Index of the column `name`; throws ParseError naming the file and listing its columns.
  std::size_t column(const std::string &name) const;
  // The cell (row, col) as a number; throws ParseError naming the file and line when it is not.
  double number(std::size_t row, std::size_t col) const;
};

// Reads a comma-separated table with a header line (cells quoted as write_runs_csv quotes
// them); blank lines are skipped. Throws ParseError when the file cannot be read, has no header,
// or a row has another number of cells than the header.
CsvTable read_csv(const std::string &path);

nlohmann::json shapes_json(const std::vector<ShapeFit> &fits);
void write_shapes_csv(std::ostream &os, const std::vector<ShapeFit> &fits);
void write_shapes_markdown(std::ostream &os, const std::vector<ShapeFit> &fits);

// The paper's Table I for one shape (shapes()); nullopt for a shape the paper did not study.
std::optional<PaperCsd> paper_csd(const std::string &shape);

// A value and its error as the text outputs print them ("0.3491 +- 0.0082").
std::string pm(double v, double e);

// The lines of the text output of `csd fit` that say which runs a shape's fit left out
// ("circle: left out SOURCE: REASON"), and that it has no C_SD when every run was.
void write_left_out(std::ostream &os, const ShapeFit &fit);

// The label of a shape in shapes() ("Inverted triangle", "Bar (short $6d$ width)"), else its name.
std::string shape_label(const std::string &shape);

} // namespace csd
