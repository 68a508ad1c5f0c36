// Error against run time: the estimates and their errors as the analysed span of simulated time
// grows from the start of the steady window, with the wall-clock time that span costs (from the
// run's log.lammps), so that a user can read off how long to run for a target error.
#pragma once

#include "csd/log.h"
#include "csd/run.h"

#include <cmath>
#include <optional>
#include <vector>

namespace csd {

struct SpanPoint {
  double span = 0;           // analysed simulated time from the window start (time unit)
  double wall_seconds = NAN; // wall time to simulate from t0 to the span's end (NaN: no log)
  RunRow run;                // the fits over that span
};

// The most spans convergence() computes: each is a full fit of up to the whole window (about
// 0.1 s for 10^5 points), and the errors of neighbouring spans are so correlated that more
// than this many add nothing to the figure.
constexpr std::size_t kMaxSpans = 100;

// Spans k/steps of the full window, k = 1..steps, skipping those with fewer than 3 points.
// Throws InputError for steps = 0 or above kMaxSpans.
std::vector<SpanPoint> convergence(const Series &s, const Window &full, const RunMeta &meta,
                                   std::size_t steps, std::optional<double> wall_per_time);

// Wall seconds per unit of simulated time of one run of the log (default: the last, which is the
// discharge in a fill-then-discharge input), from its Loop time and step count; dt is the time
// per step. Throws InputError for an unknown run index.
double wall_per_time(const LogFile &log, double dt, std::optional<std::size_t> run = {});

} // namespace csd
