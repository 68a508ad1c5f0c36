#include "csd/columns.h"

#include "csd/errors.h"
#include "csd/shapes.h"
#include "csd/tsv.h"

#include <algorithm>
#include <fstream>
#include <iomanip>
#include <set>
#include <sstream>

namespace csd {

namespace detail {
extern const char kBuiltinSeriesTsv[]; // inputs/series.tsv as configured (builtin_tsv.cpp.in)
}

namespace {

const std::vector<std::string> kHeader = {"role", "column", "none", "unit", "meaning"};

// The roles csd reads a column by (the file may order them as in.silo writes them).
const std::vector<std::string> kRoles = {"time",  "count",  "mass",     "force_x",
                                         "force", "torque", "contacts", "surface"};

std::string role_names() {
  std::string names;
  for (const auto &r : kRoles)
    names += (names.empty() ? "" : ", ") + r;
  return names;
}

// A LAMMPS name goes inside LAMMPS quotes in in.silo and is one word there.
bool lammps_word(const std::string &s) {
  return !s.empty() && s.find_first_of(" \t\r'\"&$#") == std::string::npos;
}

constexpr const char *kBegin =
    "# ---- series columns: generated from inputs/series.tsv (csd shapes --in-silo "
    "inputs/in.silo -o inputs/in.silo); edit that file, not these lines ----";
constexpr const char *kEnd = "# ---- end of the generated series columns ----";

// The columns' names, space separated: the obstacle's only (those with a stand-in) or all;
// with the stand-ins (a scene without obstacle) or not.
std::string names(const SeriesSchema &s, bool obstacle_only, bool stand_ins) {
  std::string out;
  for (const auto &c : s.columns) {
    if (obstacle_only && c.none.empty()) continue;
    out += (out.empty() ? "" : " ") + (stand_ins && !c.none.empty() ? c.none : c.column);
  }
  return out;
}

} // namespace

SeriesSchema parse_series_schema(std::istream &in, const std::string &source) {
  SeriesSchema s;
  s.source = source;
  std::set<std::string> roles, names;
  for (const auto &row : read_tsv(in, source, kHeader)) {
    const auto &f = row.fields;
    const auto bad = [&](const std::string &what) {
      return ParseError(source, row.line,
                        "the column of role " + quote_text(f[0]) + " " + what + ".");
    };
    if (std::find(kRoles.begin(), kRoles.end(), f[0]) == kRoles.end())
      throw ParseError(source, row.line,
                       "the role " + quote_text(f[0]) + " is not one csd knows (" + role_names() +
                           ").");
    if (!roles.insert(f[0]).second) throw bad("is listed twice");
    if (!lammps_word(f[1]) || !names.insert(f[1]).second)
      throw bad("needs a LAMMPS name of one word, without quotes, that no other column has");
    SeriesColumn c{f[0], f[1], f[2] == "-" ? "" : f[2], f[3], f[4]};
    if (f[2] != "-" && (c.none.rfind("v_", 0) != 0 || c.none.size() < 3 || !lammps_word(c.none) ||
                        !names.insert(c.none).second))
      throw bad("has the stand-in " + quote_text(f[2]) +
                ", not - or a variable v_NAME that no other column has");
    if (c.unit.empty() || c.meaning.empty()) throw bad("needs a unit and a meaning");
    s.columns.push_back(std::move(c));
  }
  for (const auto &r : kRoles)
    if (!roles.count(r)) throw ParseError(source, 0, "the file has no column of role " + r + ".");
  return s;
}

SeriesSchema read_series_schema(const std::string &path) {
  std::ifstream in(path);
  if (!in) throw ParseError(path, 0, "the series columns file cannot be opened.");
  return parse_series_schema(in, path);
}

const SeriesSchema &series_schema() {
  static const SeriesSchema s = [] {
    std::istringstream in(detail::kBuiltinSeriesTsv);
    return parse_series_schema(in, "inputs/series.tsv (built into csd)");
  }();
  return s;
}

const std::string &series_column(const std::string &role) {
  for (const auto &c : series_schema().columns)
    if (c.role == role) return c.column;
  throw InputError("There is no series column of role " + quote_text(role) + " (" + role_names() +
                   ").");
}

std::string series_lammps(const SeriesSchema &s) {
  std::size_t rw = 0, cw = 0, uw = 0;
  for (const auto &c : s.columns) {
    rw = std::max(rw, c.role.size());
    cw = std::max(cw, c.column.size());
    uw = std::max(uw, c.unit.size());
  }
  std::ostringstream o;
  o << kBegin << "\n# fix series writes TimeStep, then (role, LAMMPS name, unit, meaning):\n";
  for (const auto &c : s.columns)
    o << std::left << "#   " << std::setw(rw + 2) << c.role << std::setw(cw + 2) << c.column
      << std::setw(uw + 2) << c.unit << c.meaning << "\n";
  o << "# without obstacle (ostyle none) the obstacle's columns are stand-ins equal to 0\n"
    << "if \"${ostyle} == none\" then &\n";
  for (const auto &c : s.columns)
    if (!c.none.empty()) o << "   \"variable " << c.none.substr(2) << " equal 0\" &\n";
  o << "   \"variable obscols string '" << names(s, true, true) << "'\" &\n"
    << "   \"variable seriescols string '" << names(s, false, true) << "'\" &\n"
    << "   else &\n"
    << "   \"variable obscols string '" << names(s, true, false) << "'\" &\n"
    << "   \"variable seriescols string '" << names(s, false, false) << "'\"\n"
    << kEnd << "\n";
  return o.str();
}

std::string splice_series_lammps(const std::string &in_silo, const SeriesSchema &s,
                                 const std::string &path) {
  return splice_block(in_silo, kBegin, kEnd, series_lammps(s), "series columns", path);
}

} // namespace csd
