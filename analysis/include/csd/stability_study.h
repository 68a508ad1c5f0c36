// The stability study's table (docs/stability/results.csv, docs/stability/run.sh): each run of
// inputs/in.silo at one contact stiffness and time step, analysed as `csd run` would at several
// output intervals, with its contact parameters and its cost from the run's log.
#pragma once

#include "csd/report.h"
#include "csd/table.h"

#include <iosfwd>
#include <string>
#include <vector>

namespace csd {

// The header of the table (comma-separated). Units: dt, Q, dF/dt, times in the input's reduced
// units; wall times in s; csd_ratio = -dF/dt / (g Q_mass) with g = 1.
constexpr const char *kStabilityHeader =
    "run,kn,gamma_n,dt,tc_over_dt,restitution,tout,window,Q,Q_err,Q_err_naive,dFdt,dFdt_err,"
    "dFdt_err_naive,r_F,tmin,tmax,csd_ratio,csd_ratio_err,fill_wall_s,discharge_wall_s,"
    "discharge_time,fill_steps,discharge_steps";

// What in.silo reports about a scene in its log (<out>.log): its "SiloCSD: kn=... gamma_n=..."
// and "SiloCSD: t_contact=... dt=..." lines, the time it took to settle, and the LAMMPS loop
// times before the exit opens (the fill) and after (the discharge).
struct SceneLog {
  std::string kn, gamma_n, dt; // as the log prints them (copied into the table as they are)
  double t_fill = 0;           // time the silo took to settle, reduced units
  double fill_wall = 0, discharge_wall = 0; // s
};

// Throws ParseError naming the log and the line in.silo did not write.
SceneLog read_scene_log(const std::string &path);

// The rows of one run directory (scene.log and scene.series.txt, named by the directory): the
// series every 1, 2, 4 and 10 output rows in the automatic window, and every row over the first
// 30 time units (the window every run of the study reached).
std::vector<std::string> stability_rows(const std::string &run_dir);

// The table: the header, then the rows of each directory in turn; a directory without a series
// yet is left out with a line on `log`.
std::string stability_table(const std::vector<std::string> &run_dirs, std::ostream &log);

// The output interval (time units) whose rows a report quotes: the table's finest, the series'
// own (docs/stability/run.sh's -var tout; the others are thinned from it). Throws ParseError for
// a table without rows.
double finest_tout(const CsvTable &t);

// A report's numbers from the table (results.csv). RUN selects one row: RUN[:WINDOW[:TOUT]], the
// run in its automatic window (WINDOW "auto", or "30" for the first 30 time units) at the output
// interval TOUT (the table's finest, finest_tout, by default); in a set, `*` with the same
// qualifiers stands for every run of the table. COLUMN is a column of the table, its error
// COLUMN_err, or: span (tmax - tmin), X_abs (|X|), X_pct (100 X_err / |X|). DEC decimals.
//   @STAB RUN COLUMN DEC@                "0.339"
//   @STAB_PM RUN COLUMN DEC@             "0.339 +- 0.018"
//   @STAB_SET STAT COLUMN DEC RUN...@    over the runs: mean, sd (sample standard deviation),
//                                        sem (sd / sqrt(n)), min, max or sd_err (sd over the
//                                        mean error, always 1 decimal)
//   @STAB_VS RUN COLUMN DEC RUN...@      RUN minus the mean of the others, with its error
//                                        (RUN's error and the others' sem in quadrature):
//                                        "-0.006 +- 0.020"
// Throws InputError naming the placeholder for a run, column or statistic the table lacks.
Renderers stability_renderers(const CsvTable &t);

} // namespace csd
