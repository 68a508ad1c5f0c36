#include "csd/shapes.h"

#include "csd/errors.h"
#include "csd/run.h"
#include "csd/tsv.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <set>
#include <sstream>

namespace csd {

namespace detail {
extern const char kBuiltinShapesTsv[]; // inputs/shapes.tsv as configured (builtin_tsv.cpp.in)
}

namespace {

const std::vector<std::string> kColumns = {"name",    "style", "width",  "height",
                                           "paper",   "label", "table1", "exp",
                                           "exp_err", "sim",   "sim_err"};

constexpr const char *kBegin =
    "# ---- shape table: generated from inputs/shapes.tsv (csd shapes --in-silo "
    "inputs/in.silo -o inputs/in.silo); edit that file, not these "
    "lines ----";
constexpr const char *kEnd = "# ---- end of the generated shape table ----";

// A value of in.silo's shape table goes inside LAMMPS quotes and is one word there.
bool lammps_word(const std::string &s) {
  return !s.empty() && s.find_first_of(" \t\r'\"") == std::string::npos;
}

double paper_value(const std::string &s, bool &ok) {
  if (s == "-") return NAN;
  double x = 0;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), x);
  ok = ok && r.ec == std::errc() && r.ptr == s.data() + s.size() && std::isfinite(x) && x >= 0;
  return x;
}

std::string pad(std::string s, std::size_t n) {
  if (s.size() < n) s.append(n - s.size(), ' ');
  return s;
}

std::string join(const std::vector<std::string> &v, const char *sep) {
  std::string out;
  for (std::size_t i = 0; i < v.size(); ++i)
    out += (i ? sep : "") + v[i];
  return out;
}

// The names of the paper's shapes and of the others, in the file's order.
std::pair<std::vector<std::string>, std::vector<std::string>> names_by_paper(const ShapeTable &t) {
  std::pair<std::vector<std::string>, std::vector<std::string>> out;
  for (const auto &s : t.shapes)
    (s.paper ? out.first : out.second).push_back(s.name);
  return out;
}

} // namespace

const Shape *ShapeTable::find(const std::string &name) const {
  const auto it =
      std::find_if(shapes.begin(), shapes.end(), [&](const Shape &s) { return s.name == name; });
  return it == shapes.end() ? nullptr : &*it;
}

ShapeTable parse_shapes(std::istream &in, const std::string &source) {
  ShapeTable t;
  t.source = source;
  std::set<int> rows;
  for (const auto &row : read_tsv(in, source, kColumns)) {
    const auto &f = row.fields;
    const auto bad = [&](const std::string &what) {
      return ParseError(source, row.line, "the shape " + quote_text(f[0]) + " " + what + ".");
    };
    Shape s;
    s.name = f[0];
    s.style = f[1];
    s.width = f[2];
    s.height = f[3];
    s.label = f[5];
    if (!lammps_word(s.name) || s.name == kUnknownShape)
      throw bad("is not a name (one word without quotes, not " + std::string(kUnknownShape) + ")");
    if (t.find(s.name)) throw bad("is listed twice");
    if (!lammps_word(s.style) || !lammps_word(s.width) || !lammps_word(s.height))
      throw bad("needs a style, width and height of one word each, without quotes");
    if (f[4] != "yes" && f[4] != "no")
      throw bad("has paper " + quote_text(f[4]) + ", not yes or no");
    s.paper = f[4] == "yes";
    if (s.label.empty()) throw bad("has no label");
    if (f[6] != "-") {
      const auto r = std::from_chars(f[6].data(), f[6].data() + f[6].size(), s.table1);
      if (r.ec != std::errc() || r.ptr != f[6].data() + f[6].size() || s.table1 < 1)
        throw bad("has table1 " + quote_text(f[6]) + ", not a row number from 1 or -");
      if (!rows.insert(s.table1).second)
        throw bad("has the Table I row " + f[6] + " of another shape");
    }
    bool ok = true;
    s.csd = {paper_value(f[7], ok), paper_value(f[8], ok), paper_value(f[9], ok),
             paper_value(f[10], ok)};
    if (!ok) throw bad("has a paper value that is neither a number >= 0 nor -");
    const bool exp = !std::isnan(s.csd.experiment), sim = !std::isnan(s.csd.simulation);
    if (exp != !std::isnan(s.csd.experiment_err) || sim != !std::isnan(s.csd.simulation_err))
      throw bad("has a paper value without its error or an error without its value");
    if ((s.table1 > 0) != sim)
      throw bad("needs the paper's simulation value exactly when it has a Table I row");
    if (exp && !sim) throw bad("has the paper's experiment value but not its simulation value");
    t.shapes.push_back(std::move(s));
  }
  if (t.shapes.empty()) throw ParseError(source, 0, "the file lists no shape.");
  return t;
}

ShapeTable read_shapes(const std::string &path) {
  std::ifstream in(path);
  if (!in) throw ParseError(path, 0, "the shapes file cannot be opened.");
  return parse_shapes(in, path);
}

const ShapeTable &shapes() {
  static const ShapeTable t = [] {
    const char *env = std::getenv("SILO_SHAPES");
    if (env && *env) return read_shapes(env);
    std::istringstream in(detail::kBuiltinShapesTsv);
    return parse_shapes(in, "inputs/shapes.tsv (built into csd)");
  }();
  return t;
}

std::string shape_names(const ShapeTable &t) {
  const auto [paper, other] = names_by_paper(t);
  std::string out = join(paper, ", ");
  if (!paper.empty()) out += " (the paper's)";
  if (!paper.empty() && !other.empty()) out += " or ";
  return out + join(other, ", ");
}

std::string shapes_lammps(const ShapeTable &t) {
  std::size_t nw = 0, sw = 0, ww = 0;
  for (const auto &s : t.shapes) {
    nw = std::max(nw, s.name.size());
    sw = std::max(sw, s.style.size());
    ww = std::max(ww, s.width.size());
  }
  std::ostringstream o;
  o << kBegin
    << "\n# name -> in.silo's obstacle style (ostyle), envelope width (ow) and height (oh)\n"
    << "variable ostyle string unknown\n";
  bool beyond = false;
  for (const auto &s : t.shapes) {
    if (!s.paper && !beyond) {
      o << "# beyond the paper\n";
      beyond = true;
    }
    o << "if " << pad("\"${shape} == " + s.name + "\"", nw + 14) << " then "
      << pad("\"variable ostyle string " + s.style + "\"", sw + 25) << " "
      << pad("\"variable ow equal " + s.width + "\"", ww + 20) << " \"variable oh equal "
      << s.height << "\"\n";
  }
  const auto [paper, other] = names_by_paper(t);
  std::string names = join(paper, " ");
  if (!other.empty()) names += (paper.empty() ? "" : "; ") + std::string("beyond the paper: ");
  names += join(other, " ");
  o << "if " << pad("\"${ostyle} == unknown\"", nw + 14)
    << " then \"print 'ERROR: unknown shape ${shape} (" << names << ")'\" \"quit 2\"\n"
    << kEnd << "\n";
  return o.str();
}

std::string splice_lammps(const std::string &in_silo, const ShapeTable &t,
                          const std::string &path) {
  return splice_block(in_silo, kBegin, kEnd, shapes_lammps(t), "shape table", path);
}

std::string splice_block(const std::string &text, const std::string &begin, const std::string &end,
                         const std::string &block, const std::string &what,
                         const std::string &path) {
  const auto line_at = [&](const std::string &marker, std::size_t from) {
    for (auto at = text.find(marker, from); at != std::string::npos; at = text.find(marker, at + 1))
      if ((at == 0 || text[at - 1] == '\n') &&
          (at + marker.size() == text.size() || text[at + marker.size()] == '\n'))
        return at;
    return std::string::npos;
  };
  const auto first = line_at(begin, 0);
  const auto last = first == std::string::npos ? first : line_at(end, first);
  if (last == std::string::npos)
    throw InputError(path + " has no generated " + what + " (the line " + quote_text(begin, 200) +
                     " and, after it, the line " + quote_text(end) + ").");
  const auto after = std::min(text.size(), last + end.size() + 1);
  return text.substr(0, first) + block + text.substr(after);
}

} // namespace csd
