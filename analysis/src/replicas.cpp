#include "csd/replicas.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <ostream>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>

namespace csd {

Spread spread(const std::vector<double> &values, const std::vector<double> &errors) {
  const std::size_t n = values.size();
  if (n < 2)
    throw std::invalid_argument("A spread needs at least 2 replicas; got " + std::to_string(n) +
                                ".");
  if (errors.size() != n)
    throw std::invalid_argument("Replica values and errors differ in number (" + std::to_string(n) +
                                " and " + std::to_string(errors.size()) + ").");
  Spread s;
  s.n = n;
  const double dn = static_cast<double>(n);
  double sum_var = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (!(errors[i] > 0) || !std::isfinite(errors[i]))
      throw std::invalid_argument("Replica " + std::to_string(i + 1) + " has the error " +
                                  std::to_string(errors[i]) +
                                  "; every error must be positive and finite.");
    s.mean += values[i] / dn;
    sum_var += errors[i] * errors[i];
  }
  double ss = 0, pp = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double r = values[i] - s.mean;
    const double var = errors[i] * errors[i] * (1 - 2 / dn) + sum_var / (dn * dn);
    ss += r * r;
    pp += r * r / var;
    s.pulls.push_back(r / std::sqrt(var));
  }
  s.sd = std::sqrt(ss / (dn - 1));
  s.excess_sd = std::sqrt(std::max(ss / (dn - 1) - sum_var / dn, 0.0));
  s.pull_sd = std::sqrt(pp / dn);
  s.pull_sd_err = s.pull_sd / std::sqrt(2 * dn);
  std::vector<double> e = errors;
  std::sort(e.begin(), e.end());
  s.err_median = n % 2 ? e[n / 2] : 0.5 * (e[n / 2 - 1] + e[n / 2]);
  return s;
}

RunCsd run_csd(const RunRow &r, double g) {
  const double q = g * r.Q_mass();
  const double c = std::fabs(r.dFdt) / q;
  // the noise errors: a non-steady discharge's slow change moves both rates together
  const double rel_f = r.dFdt_err_noise() / std::fabs(r.dFdt),
               rel_q = r.Q_mass_err_noise() / r.Q_mass();
  return {c, c * std::hypot(rel_f, rel_q)};
}

std::vector<ReplicaSet> replica_sets(const std::vector<RunRow> &runs, double g,
                                     const FitSelection &sel, std::size_t min_runs) {
  std::map<std::tuple<std::string, double, double>, std::vector<const RunRow *>> groups;
  std::vector<std::tuple<std::string, double, double>> order;
  for (const auto &r : runs) {
    if (!r.has_force || r.meta.shape == "none" || r.meta.shape == kUnknownShape ||
        sel.too_few_grains(r))
      continue;
    const auto key = std::make_tuple(r.meta.shape, r.meta.W, r.meta.L);
    if (groups[key].empty()) order.push_back(key);
    groups[key].push_back(&r);
  }
  std::vector<ReplicaSet> out;
  for (const auto &key : order) {
    const auto &rs = groups[key];
    if (rs.size() < std::max<std::size_t>(min_runs, 2)) continue;
    ReplicaSet set;
    std::tie(set.shape, set.W, set.L) = key;
    std::vector<double> q, qe, f, fe, c, ce, drift;
    for (const RunRow *r : rs) {
      set.sources.push_back(r->source);
      set.reliable.push_back(r->reliable);
      q.push_back(r->Q);
      qe.push_back(r->Q_err);
      f.push_back(r->dFdt);
      fe.push_back(r->dFdt_err);
      const RunCsd rc = run_csd(*r, g);
      c.push_back(rc.csd);
      ce.push_back(rc.err);
      drift.push_back(r->Q_drift);
    }
    if (std::all_of(drift.begin(), drift.end(), [](double d) { return std::isfinite(d); })) {
      const double n = static_cast<double>(drift.size());
      const double mean = std::accumulate(drift.begin(), drift.end(), 0.0) / n;
      double ss = 0;
      for (double d : drift)
        ss += (d - mean) * (d - mean);
      set.Q_drift = mean;
      set.Q_drift_err = std::sqrt(ss / (n - 1) / n);
    }
    set.Q = spread(q, qe);
    set.dFdt = spread(f, fe);
    set.csd = spread(c, ce);
    out.push_back(std::move(set));
  }
  return out;
}

PooledPulls pooled_pulls(const std::vector<ReplicaSet> &sets) {
  if (sets.empty()) throw std::invalid_argument("Pooled pulls need at least one replica set.");
  PooledPulls p;
  p.sets = sets.size();
  for (const auto &s : sets) {
    const double n = static_cast<double>(s.csd.n);
    p.runs += s.csd.n;
    p.Q += n * s.Q.pull_sd * s.Q.pull_sd;
    p.dFdt += n * s.dFdt.pull_sd * s.dFdt.pull_sd;
    p.csd += n * s.csd.pull_sd * s.csd.pull_sd;
  }
  const double n = static_cast<double>(p.runs);
  for (auto [v, e] : {std::pair{&p.Q, &p.Q_err}, {&p.dFdt, &p.dFdt_err}, {&p.csd, &p.csd_err}}) {
    *v = std::sqrt(*v / n);
    *e = *v / std::sqrt(2 * n);
  }
  return p;
}

namespace {
// A CSV cell: empty for an unknown (NaN) value.
std::string cell(double v) {
  return std::isfinite(v) ? fmt::format("{:.10g}", v) : "";
}
} // namespace

ReliabilityPulls pulls_by_reliability(const std::vector<ReplicaSet> &sets) {
  ReliabilityPulls p;
  double pp_rel = 0, pp_unrel = 0;
  for (const auto &s : sets)
    for (std::size_t i = 0; i < s.csd.pulls.size(); ++i) {
      const double p2 = s.csd.pulls[i] * s.csd.pulls[i];
      if (s.reliable.at(i)) {
        pp_rel += p2;
        ++p.reliable_runs;
      } else {
        pp_unrel += p2;
        ++p.unreliable_runs;
      }
    }
  auto pooled = [](double pp, std::size_t n, double &sd, double &err) {
    if (n == 0) return;
    sd = std::sqrt(pp / static_cast<double>(n));
    err = sd / std::sqrt(2.0 * static_cast<double>(n));
  };
  pooled(pp_rel, p.reliable_runs, p.reliable, p.reliable_err);
  pooled(pp_unrel, p.unreliable_runs, p.unreliable, p.unreliable_err);
  return p;
}

/* ---------------------------------------------------------------------- */
// One CSV row per replica set: C_SD, Q and dF/dt spreads.
void write_replicas_csv(std::ostream &os, const std::vector<ReplicaSet> &sets) {
  os << "shape,W,L,runs,csd_mean,csd_sd,err_median,pull_sd,pull_sd_err,excess_sd,q_mean,q_sd,"
        "q_err_median,q_pull_sd,q_excess_sd,dfdt_mean,dfdt_sd,dfdt_err_median,dfdt_pull_sd,"
        "dfdt_excess_sd,q_drift,q_drift_err\n";
  for (const auto &s : sets)
    os << fmt::format("{},{:.10g},{:.10g},{},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g},"
                      "{:.10g},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g},"
                      "{:.10g},{},{}\n",
                      s.shape, s.W, s.L, s.csd.n, s.csd.mean, s.csd.sd, s.csd.err_median,
                      s.csd.pull_sd, s.csd.pull_sd_err, s.csd.excess_sd, s.Q.mean, s.Q.sd,
                      s.Q.err_median, s.Q.pull_sd, s.Q.excess_sd, s.dFdt.mean, s.dFdt.sd,
                      s.dFdt.err_median, s.dFdt.pull_sd, s.dFdt.excess_sd, cell(s.Q_drift),
                      cell(s.Q_drift_err));
}

/* ---------------------------------------------------------------------- */
// One Markdown row per replica set, then the pulls pooled over them.
void write_replicas_markdown(std::ostream &os, const std::vector<ReplicaSet> &sets) {
  os << "| shape | W | L | runs | C_SD mean | sd | median error | pull sd | spread beyond the "
        "errors | Q pull sd | dF/dt pull sd | Q drift |\n"
        "|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto &s : sets)
    os << fmt::format("| {} | {:g} | {:g} | {} | {:.4f} | {:.4f} | {:.4f} | {:.2f} +- {:.2f} | "
                      "{:.4f} | {:.2f} +- {:.2f} | {:.2f} +- {:.2f} | {} |\n",
                      s.shape, s.W, s.L, s.csd.n, s.csd.mean, s.csd.sd, s.csd.err_median,
                      s.csd.pull_sd, s.csd.pull_sd_err, s.csd.excess_sd, s.Q.pull_sd,
                      s.Q.pull_sd_err, s.dFdt.pull_sd, s.dFdt.pull_sd_err,
                      std::isfinite(s.Q_drift)
                          ? fmt::format("{:+.2f} +- {:.2f}", s.Q_drift, s.Q_drift_err)
                          : "-");
  const PooledPulls p = pooled_pulls(sets);
  os << fmt::format("\nPooled over the {} scenes ({} runs): pull sd {:.2f} +- {:.2f} for C_SD, "
                    "{:.2f} +- {:.2f} for Q, {:.2f} +- {:.2f} for dF/dt (1 when the errors are "
                    "right).\n",
                    p.sets, p.runs, p.csd, p.csd_err, p.Q, p.Q_err, p.dFdt, p.dFdt_err);
  const ReliabilityPulls r = pulls_by_reliability(sets);
  os << fmt::format("C_SD pull sd {:.2f} +- {:.2f} over the {} runs marked reliable = 0 (a window "
                    "of fewer than {:g} correlation times), {:.2f} +- {:.2f} over the other {}.\n",
                    r.unreliable, r.unreliable_err, r.unreliable_runs, kMinCorrelationTimes,
                    r.reliable, r.reliable_err, r.reliable_runs);
}

} // namespace csd
