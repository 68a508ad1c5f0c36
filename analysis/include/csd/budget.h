// Error against run time: what the C_SD of a shape costs. The error of a shape's fit falls as
// 1/sqrt(runs) when the runs scatter as they do now (the fit's error includes their scatter);
// the runs' core time, from the sweep's table of wall times, turns runs into core-hours.
#pragma once

#include "csd/csdfit.h"
#include "csd/run.h"

#include <map>
#include <string>
#include <vector>

namespace csd {

// Core seconds of each run, by scene name: a table with a header naming the columns `scene` and
// `wall_s` (inputs/sweep's sweep/scenes.tsv, docs/results/scenes*.tsv), tab- or comma-separated.
// Throws InputError when the file cannot be read or lacks the columns. ranks multiplies the wall
// time (every scene ran on that many ranks).
std::map<std::string, double> read_core_seconds(const std::string &path, int ranks = 1);

// The scene of a run's source: the source itself, or the directory holding scene.series.txt
// (inputs/sweep's layout RUNS/<scene>/scene.series.txt).
std::string scene_of(const std::string &source);

struct Budget {
  std::size_t runs = 0;          // runs in the fit
  double core_hours_per_run = 0; // mean over the fit's runs with a known wall time
  std::size_t timed = 0;         // how many of them had one
  double target = 0;             // the C_SD error asked for
  std::size_t runs_needed = 0;   // in all (the runs at hand included): n (err / target)^2
  double core_hours_needed = 0;  // runs_needed * core_hours_per_run
  double core_hours_more = 0;    // beyond the runs at hand
};

// Throws InputError for a target that is not positive, AnalysisError for a fit without runs or
// when none of its runs has a wall time.
Budget budget(const ShapeFit &fit, const std::map<std::string, double> &core_seconds,
              double target);

// The measured curve: for k = 2 .. n runs of one shape, the C_SD error of fits of k runs drawn
// without replacement (`draws` draws), its mean and spread over the draws, and the mean core
// time of k runs. runs: one shape's runs, as fit_by_shape would select them.
struct CurvePoint {
  std::size_t runs = 0;
  double core_hours = 0; // mean over the draws
  double csd_err = 0;    // mean over the draws
  double csd_err_sd = 0; // spread over the draws
};
std::vector<CurvePoint> error_curve(const std::vector<RunRow> &runs,
                                    const std::map<std::string, double> &core_seconds,
                                    double g = 1.0, std::size_t draws = 200,
                                    unsigned long seed = 1);

} // namespace csd
