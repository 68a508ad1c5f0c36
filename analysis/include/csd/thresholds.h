// The scene's thresholds, defined once in inputs/thresholds.tsv: how long a stall lasts before
// in.silo stops and csd ends the steady window, how many grains left make it a clog rather than
// an empty silo, and the fewest grains a window needs for the C_SD fit. csd carries a copy of
// the file built in (its defaults), and in.silo a generated block of the ones it uses.
#pragma once

#include <istream>
#include <string>

namespace csd {

struct Thresholds {
  std::string source;           // the file it was read from, for messages
  double clog_time = 0;         // no outflow this long stops a run, sqrt(d/g)
  double empty_frac = 0;        // a stall with more of the grains left is a clog (fraction)
  double min_window_grains = 0; // the C_SD fit's fewest grains per window
  double steady_drift = 0;      // the largest change of the outflow rate over a steady window
                                // (fraction of Q)
  std::string clog_time_text, empty_frac_text; // the file's values, as written (for in.silo)
};

// The thresholds of a thresholds file's text; ParseError (naming source and the line) on a
// wrong header, a row without 4 fields, an unknown, repeated or missing name, or a value that
// is not a number in its range.
Thresholds parse_thresholds(std::istream &in, const std::string &source);
Thresholds read_thresholds(const std::string &path);

// The value of the threshold `name` (its name in the file); InputError, listing the names, for
// any other.
double threshold(const Thresholds &t, const std::string &name);

// The copy of inputs/thresholds.tsv built into csd; read once.
const Thresholds &thresholds();

// in.silo's threshold block: its variables tclog and empty_frac, between the two marker lines.
std::string thresholds_lammps(const Thresholds &t);

// The text of an in.silo with the lines from its threshold block's begin marker to its end
// marker replaced by thresholds_lammps(t); InputError if it lacks either marker (path names it).
std::string splice_thresholds_lammps(const std::string &in_silo, const Thresholds &t,
                                     const std::string &path);

} // namespace csd
