#include "csd/convergence.h"

#include "csd/errors.h"

#include <algorithm>
#include <cmath>

namespace csd {

std::vector<SpanPoint> convergence(const Series &s, const Window &full, const RunMeta &meta,
                                   std::size_t steps, std::optional<double> wall_per_time) {
  if (steps == 0 || steps > kMaxSpans)
    throw InputError("--steps must be 1 to " + std::to_string(kMaxSpans) + ", not " +
                     std::to_string(steps) + ".");
  std::vector<SpanPoint> out;
  const double t_start = s.t[full.begin];
  const double total = full.tmax - t_start;
  for (std::size_t k = 1; k <= steps; ++k) {
    const double span = total * static_cast<double>(k) / static_cast<double>(steps);
    Window w = full;
    w.end = static_cast<std::size_t>(
        std::upper_bound(s.t.begin() + static_cast<std::ptrdiff_t>(full.begin),
                         s.t.begin() + static_cast<std::ptrdiff_t>(full.end), t_start + span) -
        s.t.begin());
    if (w.end < w.begin + 3) continue;
    w.tmax = s.t[w.end - 1];
    SpanPoint p;
    p.span = w.tmax - t_start;
    if (wall_per_time) p.wall_seconds = (w.tmax - s.t.front()) * *wall_per_time;
    p.run = to_row(analyse_span(s, w, meta));
    out.push_back(p);
  }
  return out;
}

double wall_per_time(const LogFile &log, double dt, std::optional<std::size_t> run) {
  if (!(dt > 0)) throw InputError("The time step for the wall-time rate must be positive.");
  // by default the last run that took steps: in.silo ends with a `run 0` after its last chunk
  std::size_t i = run ? *run : log.runs.size() - 1;
  if (!run)
    while (i > 0 && log.runs[i].steps <= 0)
      --i;
  if (i >= log.runs.size())
    throw InputError(log.path + " has " + std::to_string(log.runs.size()) +
                     " finished runs; --log-run must be below that.");
  const LogRun &r = log.runs[i];
  if (r.steps <= 0)
    throw InputError(log.path + ": run " + std::to_string(i) +
                     " of the log has no steps; give --log-run the discharge's run.");
  const double rate = r.loop_seconds / (static_cast<double>(r.steps) * dt);
  if (!std::isfinite(rate))
    throw InputError(log.path + ": the loop time over steps times dt overflows; check --dt.");
  return rate;
}

} // namespace csd
