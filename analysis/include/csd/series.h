// From a table of LAMMPS output to the two series the paper fits: the discharged mass
// M(t) and the obstacle load difference F(t) = f(t) - f(t0).
//
// Sign convention. The obstacle force column holds the force the grains exert on the obstacle,
// e.g. Fy < 0 when the obstacle carries the pile's weight. The load is f(t) = s * column(t) with
// s = -1 or +1 chosen so that the load is positive on average (s = -1 for such an Fy), or forced
// with force_sign. F(t) = f(t) - f(t0) then decreases during the discharge, so dF/dt < 0, and the
// paper's |dF/dt| is the magnitude of the fitted slope. Because s is a constant, the slope is the
// exact negative of the slope of the raw column when s = -1: no information is lost.
#pragma once

#include "csd/columns.h"
#include "csd/lines.h"

#include <optional>
#include <string>
#include <vector>

namespace csd {

// Grain mass in reduced units (d = 1, rho = 1): pi/6.
constexpr double kGrainMass = 0.5235987755982988;

struct Series {
  std::string source;
  std::vector<double> t;          // time, unit of the input (sqrt(d/g) in reduced units)
  std::vector<double> grains;     // grains discharged since t0
  std::vector<double> M;          // discharged mass since t0 = grains * mass per grain (rho d^3)
  std::vector<double> F;          // load difference f(t) - f(t0), force unit (rho d^3 g)
  std::vector<std::size_t> lines; // source line of every point
  // Height of the pile's free surface above the obstacle's top at its centre line (length unit,
  // d); empty when the file has no such column (series written before in.silo measured it).
  std::vector<double> surface;
  double mass_per_grain = kGrainMass;
  // Rows of the file in each point: 1 (every row a point), or for a long file read binned
  // (csd/stream.h) the 2^k rows of each bin, whose means the points are (the last bin may hold
  // fewer).
  std::size_t rows_per_point = 1;
  int force_sign = -1; // s above
  bool has_force = true;
};

// The names a time column is looked for by when none is given, in order: in.silo's, then v_t,
// time and Time; and the same as text ("v_time, v_t, time or Time") for messages.
const std::vector<std::string> &time_column_names();
std::string time_column_text();

struct SeriesOptions {
  // The defaults are in.silo's columns (inputs/series.tsv, csd/columns.h).
  std::string time; // column name or 1-based index; empty = auto (time_column_names())
  std::string count = series_column("count"); // cumulative grains counted
  std::string mass; // cumulative mass column; when set, used instead of count * mass
  std::string force = series_column("force");     // obstacle force component; "none" for none
  std::string surface = series_column("surface"); // free-surface height above the obstacle;
                                                  // used if present, "none" ignores it
  std::optional<double> dt;                       // time per TimeStep when there is no time column
  double mass_per_grain = kGrainMass;
  std::optional<double> t0; // exit opening; default: the first row
  int force_sign = 0;       // 0 = automatic (see above), else +1 or -1
};

// Checks every time is later than the one before (a repeated time, as at the junction of two
// appended runs, drops the later row when it holds the same values: check_repeat), that the
// count never decreases and stays a count (at most 2^53), and that there are points after t0.
Series make_series(const Table &table, const SeriesOptions &opt, const std::string &path);

// The columns make_series reads, found in a table's header (its columns; rows are not used),
// with the ParseErrors of make_series for a missing one.
struct SeriesColumns {
  std::size_t time = 0, count = 0, force = 0, surface = 0; // 0-based column indices
  bool has_force = true, has_surface = false;
  double scale_t = 1;   // time unit per unit of the time column (--dt for TimeStep, else 1)
  double per_grain = 1; // grains per unit of the count column (1 / mass per grain for --mass)
};
SeriesColumns series_columns(const Table &header, const SeriesOptions &opt,
                             const std::string &path);

// Throws InputError unless opt.mass_per_grain > 0.
void check_mass_per_grain(const SeriesOptions &opt);

// The errors of make_series, shared with the streaming reader (csd/stream.h).
namespace detail {
[[noreturn]] void time_backwards(const std::string &path, std::size_t line, double t, double prev,
                                 std::size_t prev_line);
[[noreturn]] void count_decreases(const std::string &path, const std::string &column,
                                  std::size_t line, double count, std::size_t prev_line,
                                  double prev_count);
[[noreturn]] void not_a_count(const std::string &path, std::size_t line, double grains, double t);
[[noreturn]] void too_few_points(const std::string &path, std::size_t points, double t0);
} // namespace detail

} // namespace csd
