#include "csd/thresholds.h"

#include "csd/errors.h"
#include "csd/shapes.h"
#include "csd/tsv.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <set>
#include <sstream>

namespace csd {

namespace detail {
extern const char kBuiltinThresholdsTsv[]; // inputs/thresholds.tsv as configured
}

namespace {

const std::vector<std::string> kColumns = {"name", "value", "unit", "meaning"};

// A threshold of the file: its name, whether its value is a fraction (in (0, 1), else > 0), and
// the member of Thresholds that holds it.
struct Known {
  const char *name;
  bool fraction;
  double Thresholds::*value;
};
constexpr Known kKnown[] = {{"clog_time", false, &Thresholds::clog_time},
                            {"empty_frac", true, &Thresholds::empty_frac},
                            {"min_window_grains", false, &Thresholds::min_window_grains},
                            {"steady_drift", true, &Thresholds::steady_drift}};

// The names of kKnown, comma separated, for messages.
std::string known_names() {
  std::string names;
  for (const auto &k : kKnown)
    names += std::string(names.empty() ? "" : ", ") + k.name;
  return names;
}

constexpr const char *kBegin =
    "# ---- thresholds: generated from inputs/thresholds.tsv (csd shapes --in-silo "
    "inputs/in.silo -o inputs/in.silo); edit that file, not these lines ----";
constexpr const char *kEnd = "# ---- end of the generated thresholds ----";

} // namespace

Thresholds parse_thresholds(std::istream &in, const std::string &source) {
  Thresholds t;
  t.source = source;
  std::set<std::string> seen;
  for (const auto &row : read_tsv(in, source, kColumns)) {
    const auto &f = row.fields;
    const std::size_t no = row.line;
    const auto known = std::find_if(std::begin(kKnown), std::end(kKnown),
                                    [&](const Known &k) { return f[0] == k.name; });
    if (known == std::end(kKnown))
      throw ParseError(source, no,
                       "the threshold " + quote_text(f[0]) + " is not one csd knows (" +
                           known_names() + ").");
    if (!seen.insert(f[0]).second)
      throw ParseError(source, no, "the threshold " + f[0] + " is listed twice.");
    double x = 0;
    const auto r = std::from_chars(f[1].data(), f[1].data() + f[1].size(), x);
    if (f[1].empty() || r.ec != std::errc() || r.ptr != f[1].data() + f[1].size() ||
        !std::isfinite(x) || x <= 0 || (known->fraction && x >= 1))
      throw ParseError(source, no,
                       "the threshold " + f[0] + " has the value " + quote_text(f[1]) +
                           ", not a number " + (known->fraction ? "between 0 and 1." : "above 0."));
    t.*(known->value) = x;
    if (f[0] == "clog_time") t.clog_time_text = f[1];
    if (f[0] == "empty_frac") t.empty_frac_text = f[1];
  }
  for (const auto &k : kKnown)
    if (!seen.count(k.name))
      throw ParseError(source, 0, std::string("the file has no threshold ") + k.name + ".");
  return t;
}

double threshold(const Thresholds &t, const std::string &name) {
  for (const auto &k : kKnown)
    if (name == k.name) return t.*(k.value);
  throw InputError("There is no threshold " + quote_text(name) + " (" + known_names() + ").");
}

Thresholds read_thresholds(const std::string &path) {
  std::ifstream in(path);
  if (!in) throw ParseError(path, 0, "the thresholds file cannot be opened.");
  return parse_thresholds(in, path);
}

const Thresholds &thresholds() {
  static const Thresholds t = [] {
    std::istringstream in(detail::kBuiltinThresholdsTsv);
    return parse_thresholds(in, "inputs/thresholds.tsv (built into csd)");
  }();
  return t;
}

std::string thresholds_lammps(const Thresholds &t) {
  std::ostringstream o;
  o << kBegin << "\n"
    << std::left << "variable " << std::setw(13) << "tclog"
    << "index " << std::setw(17) << t.clog_time_text
    << "# stalled: no outflow for this long (clog_time, sqrt(d/g))\n"
    << "variable " << std::setw(13) << "empty_frac"
    << "index " << std::setw(17) << t.empty_frac_text
    << "# stalled with more of the grains left: clogged, else empty\n"
    << kEnd << "\n";
  return o.str();
}

std::string splice_thresholds_lammps(const std::string &in_silo, const Thresholds &t,
                                     const std::string &path) {
  return splice_block(in_silo, kBegin, kEnd, thresholds_lammps(t), "thresholds", path);
}

} // namespace csd
