// Replicas: runs of one scene (shape, W, L) that differ only in the seed, i.e. in the packing.
// Their spread tests the errors `csd run` quotes: if the errors are right, the pulls
// (value - mean) / error have a standard deviation of 1 over the replicas.
//
// The mean is the plain mean of the n replicas, so a residual x_i - mean has the variance
//   Var_i = s_i^2 (1 - 2/n) + (1/n^2) sum_j s_j^2
// (s_i the quoted errors), not s_i^2; the pull is the residual over sqrt(Var_i), which makes
// E[pull_i^2] = 1 exactly for Gaussian errors that are right, whatever n and the s_i.
//
// Scatter the errors do not hold is a spread of the replicas' true values (each packing has its
// own), of variance tau^2: E[sd^2] = tau^2 + mean(s_i^2) for the plain mean, which gives the
// moment estimate tau^2 = sd^2 - mean(s_i^2), 0 when negative.
//
// That spread is the packing's (csd/packing.h). Each set is judged twice: with the errors csd run
// quotes (the run's own noise: Q_run, dFdt_run, csd_run) and with those errors widened by the
// packing sd of the shape, estimated from the shape's other scenes only (leave one scene out),
// so that the check of the total errors is not fitted to the set it checks.
#pragma once

#include "csd/csdfit.h"
#include "csd/packing.h"
#include "csd/run.h"

#include <cmath>
#include <iosfwd>
#include <string>
#include <vector>

namespace csd {

struct Spread {
  std::size_t n = 0;
  double mean = 0;           // plain mean of the values (unit of the quantity)
  double sd = 0;             // their sample standard deviation (n - 1)
  double err_median = 0;     // median of the quoted errors
  double pull_sd = 0;        // sqrt(mean of pull_i^2), pulls as above: 1 when the errors are right
  double pull_sd_err = 0;    // its statistical error for Gaussian pulls, pull_sd / sqrt(2 n)
  double excess_sd = 0;      // tau above: the replicas' spread beyond their errors (unit of x)
  std::vector<double> pulls; // each replica's pull, in the order of the values
};

// Throws std::invalid_argument for fewer than 2 values, sizes that differ, or an error that is
// not positive and finite.
Spread spread(const std::vector<double> &values, const std::vector<double> &errors);

// One run's C_SD = |dF/dt| / (g Q_mass) and its error: RunRow::csd_rel_err (fit_ratio's,
// which holds what the load and the count share) where the row has it; else, for tables
// written before it, the noise errors of dF/dt and Q combined as if independent.
struct RunCsd {
  double csd = 0, err = 0; // dimensionless
};
RunCsd run_csd(const RunRow &r, double g = 1.0);

struct ReplicaSet {
  std::string shape;
  double W = 0, L = 0;              // d
  std::vector<std::string> sources; // the replicas' runs
  std::vector<bool> reliable;       // each run's RunRow::reliable
  // with the total errors (run noise and the packing sd of the shape's other scenes)
  Spread Q;    // grains per time unit
  Spread dFdt; // force per time unit (signed, as csd run gives it)
  Spread csd;  // dimensionless
  // with the errors csd run quotes (the run's own noise)
  Spread Q_run, dFdt_run, csd_run;
  // the relative packing sds of Q, dF/dt and C_SD used for the totals (dimensionless), from the
  // shape's other scenes, or from every other scene when the shape has no other
  double Q_pack = 0, dFdt_pack = 0, csd_pack = 0;
  // mean Q_drift of the replicas and its error (their sd / sqrt(n)), dimensionless; NaN when a
  // replica's is unknown (a table written before it). Far from 0, the discharge is not steady:
  // Q then depends on where the window ends, and its pull sd on the windows' spread.
  double Q_drift = std::nan(""), Q_drift_err = std::nan("");
};

// The chance (0..1) that the pull sd of n replicas lies in [lo, hi] when their errors are right:
// (n - 1) pull_sd^2 then follows chi-square with n - 1 degrees of freedom (for equal errors, by
// Spread's definition of the pulls). Throws std::invalid_argument for n < 2 or lo > hi.
double pull_sd_chance(std::size_t n, double lo, double hi);

// The runs of one scene.
struct SceneRuns {
  std::string shape;
  double W = 0, L = 0; // d
  std::vector<const RunRow *> runs;
};
// Groups the runs that enter a C_SD fit (a force, a known shape other than "none", and `sel`'s
// minimum of grains in the window) by (shape, W, L) and returns the groups of at least
// min_runs (and 2) replicas, in the order of their first run.
std::vector<SceneRuns> scene_runs(const std::vector<RunRow> &runs, const FitSelection &sel = {},
                                  std::size_t min_runs = 3);

// The packing sd of Q and dF/dt per shape from its scenes (scene_runs), in the order of the
// shapes' first scene, and the kAllShapes row over every scene. Throws std::invalid_argument
// when no scene has min_runs replicas.
PackingTable packing_table(const std::vector<RunRow> &runs, const FitSelection &sel = {},
                           std::size_t min_runs = 3);

// The scenes of scene_runs with their spreads (see above).
std::vector<ReplicaSet> replica_sets(const std::vector<RunRow> &runs, double g = 1.0,
                                     const FitSelection &sel = {}, std::size_t min_runs = 3);

// The pulls of all sets together: sqrt of the mean pull^2 over every replica of every set (each
// set's pull_sd^2 weighted by its n), with the error pooled / sqrt(2 sum n). One number per
// quantity that says whether the errors are right across the scenes (1 when they are).
struct PooledPulls {
  std::size_t sets = 0, runs = 0;
  double Q = 0, Q_err = 0, dFdt = 0, dFdt_err = 0, csd = 0, csd_err = 0; // dimensionless
};
// Throws std::invalid_argument for no sets.
// within_run: of the errors csd run quotes (Q_run, ...) rather than of the total errors.
PooledPulls pooled_pulls(const std::vector<ReplicaSet> &sets, bool within_run = false);

// The C_SD pulls pooled separately over the replicas whose run is reliable and over those that
// are not (a window of fewer than kMinCorrelationTimes correlation times, whose errors are
// themselves uncertain): whether the latter's errors are as right, the reason to keep them in
// the fits. A group without runs has pull_sd 0.
struct ReliabilityPulls {
  std::size_t reliable_runs = 0, unreliable_runs = 0;
  double reliable = 0, reliable_err = 0, unreliable = 0, unreliable_err = 0; // dimensionless
};
ReliabilityPulls pulls_by_reliability(const std::vector<ReplicaSet> &sets);

// The sets as a CSV table, one row per scene (docs/results/replicas.csv).
void write_replicas_csv(std::ostream &os, const std::vector<ReplicaSet> &sets);
// The sets as a Markdown table and the pooled pulls below it; throws std::invalid_argument for
// no sets.
void write_replicas_markdown(std::ostream &os, const std::vector<ReplicaSet> &sets);

} // namespace csd
