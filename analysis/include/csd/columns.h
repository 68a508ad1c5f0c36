// The series' columns, defined once in inputs/series.tsv: their order in in.silo's fix series,
// their LAMMPS names, the stand-ins of a scene without obstacle, and the role csd reads each by.
// csd carries a copy of the file built in (the defaults of its column options), and in.silo a
// generated block that sets the column lists its fix series and thermo output use.
#pragma once

#include <istream>
#include <string>
#include <vector>

namespace csd {

struct SeriesColumn {
  std::string role;    // what csd reads it as: time, count, mass, force_x, force, torque, ...
  std::string column;  // its LAMMPS name in the series (v_time, f_out[1], ...)
  std::string none;    // its stand-in without obstacle (a variable equal to 0); empty if the same
  std::string unit;    // of its values, reduced units
  std::string meaning; // the quantity, in words
};

struct SeriesSchema {
  std::string source;                // the file it was read from, for messages
  std::vector<SeriesColumn> columns; // in the order of the series, after TimeStep
};

// The schema of a series file's text; ParseError (naming source and the line) on a wrong
// header, a row without 5 fields, an unknown, repeated or missing role, a repeated column name,
// or a stand-in that is not a variable (v_*).
SeriesSchema parse_series_schema(std::istream &in, const std::string &source);
SeriesSchema read_series_schema(const std::string &path);

// The copy of inputs/series.tsv built into csd; read once.
const SeriesSchema &series_schema();

// The LAMMPS name of the column with the role `role` of the built-in schema (in.silo's); an
// InputError, listing the roles, for any other.
const std::string &series_column(const std::string &role);

// in.silo's column block: the stand-ins' variables (for ostyle none) and the string variables
// obscols (the columns that have a stand-in) and seriescols (all, in order), between the two
// marker lines.
std::string series_lammps(const SeriesSchema &s);

// The text of an in.silo with the lines from its column block's begin marker to its end marker
// replaced by series_lammps(s); InputError if it lacks either marker (path names it).
std::string splice_series_lammps(const std::string &in_silo, const SeriesSchema &s,
                                 const std::string &path);

} // namespace csd
