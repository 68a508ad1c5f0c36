#include "csd/beverloo.h"

#include "csd/errors.h"
#include "csd/table.h"

#include <fmt/ostream.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

namespace csd {

std::vector<BeverlooPoint> qno_points(const std::vector<RunRow> &runs) {
  std::map<double, std::pair<double, double>> sums; // W -> (sum w Q, sum w)
  std::map<double, std::size_t> count;
  for (const auto &r : runs) {
    if (r.meta.shape != "none") continue;
    if (!(r.Q_err > 0))
      throw AnalysisError("The no-obstacle run " + r.source +
                          " has no flow-rate error; it cannot be weighted in the Beverloo fit.");
    const double w = 1.0 / (r.Q_err * r.Q_err);
    sums[r.meta.W].first += w * r.Q;
    sums[r.meta.W].second += w;
    ++count[r.meta.W];
  }
  if (sums.empty())
    throw AnalysisError("No run with shape \"none\" (no obstacle): Q_no needs them; run the "
                        "grid's no-obstacle scenes.");
  std::vector<BeverlooPoint> p;
  for (const auto &[W, s] : sums)
    p.push_back({W, s.first / s.second, 1.0 / std::sqrt(s.second), count[W]});
  return p;
}

BeverlooFit fit_beverloo(const std::vector<BeverlooPoint> &points) {
  std::set<double> widths;
  for (const auto &p : points) {
    if (!(p.Q_err > 0) || !(p.Q > 0))
      throw AnalysisError("Beverloo fit: every point needs Q > 0 and an error > 0 (W = " +
                          std::to_string(p.W) + ").");
    widths.insert(p.W);
  }
  if (widths.size() < 2)
    throw AnalysisError("Beverloo fit: C and k need no-obstacle runs at two exit widths at "
                        "least; got " +
                        std::to_string(widths.size()) + ".");
  const auto n = static_cast<Eigen::Index>(points.size());
  Eigen::VectorXd W(n), Q(n), wt(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const auto &p = points[static_cast<std::size_t>(i)];
    W(i) = p.W, Q(i) = p.Q, wt(i) = 1.0 / (p.Q_err * p.Q_err);
  }
  // start: weighted line through (W, Q^(2/3)), sigma(Q^(2/3)) = (2/3) Q^(-1/3) sigma(Q)
  Eigen::MatrixXd A(n, 2);
  Eigen::VectorXd y(n), sw(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const double s = (2.0 / 3.0) * std::pow(Q(i), -1.0 / 3.0) / std::sqrt(wt(i));
    sw(i) = 1.0 / s;
    A(i, 0) = sw(i), A(i, 1) = sw(i) * W(i);
    y(i) = sw(i) * std::cbrt(Q(i) * Q(i));
  }
  const Eigen::Vector2d line = A.colPivHouseholderQr().solve(y);   // b0 + b1 W
  Eigen::Vector2d par(std::pow(line(1), 1.5), -line(0) / line(1)); // C, k
  if (!(line(1) > 0)) throw AnalysisError("Beverloo fit: Q_no does not grow with W; no fit.");

  Eigen::MatrixXd J(n, 2);
  Eigen::VectorXd r(n);
  auto evaluate = [&](const Eigen::Vector2d &c) {
    for (Eigen::Index i = 0; i < n; ++i) {
      const double g = W(i) - c(1);
      if (!(g > 0)) return false;
      r(i) = Q(i) - c(0) * std::pow(g, 1.5);
      J(i, 0) = std::pow(g, 1.5);           // dQ/dC
      J(i, 1) = -1.5 * c(0) * std::sqrt(g); // dQ/dk
    }
    return true;
  };
  if (!evaluate(par))
    throw AnalysisError("Beverloo fit: the straight-line start puts k beyond the narrowest exit.");
  for (int it = 0; it < 100; ++it) {
    const Eigen::Matrix2d N = J.transpose() * wt.asDiagonal() * J;
    const Eigen::Vector2d step = N.ldlt().solve(J.transpose() * wt.asDiagonal() * r);
    double chi2 = r.dot(wt.asDiagonal() * r), lambda = 1.0;
    Eigen::Vector2d next = par + step;
    // halve the step until chi2 does not grow and every W stays above k
    while (lambda > 1e-6 && (!evaluate(next) || r.dot(wt.asDiagonal() * r) > chi2 * (1 + 1e-12))) {
      lambda *= 0.5;
      next = par + lambda * step;
    }
    if (!evaluate(next)) throw AnalysisError("Beverloo fit: no k below the narrowest exit.");
    const bool done = (next - par).cwiseAbs().maxCoeff() <= 1e-13 * (1 + par.cwiseAbs().maxCoeff());
    par = next;
    if (done) break;
  }
  BeverlooFit f;
  f.C = par(0), f.k = par(1);
  f.chi2 = r.dot(wt.asDiagonal() * r);
  f.ndof = points.size() - 2;
  Eigen::Matrix2d cov = (J.transpose() * wt.asDiagonal() * J).inverse();
  if (f.ndof > 0 && f.chi2 > f.ndof) cov *= f.chi2 / static_cast<double>(f.ndof);
  f.C_err = std::sqrt(cov(0, 0)), f.k_err = std::sqrt(cov(1, 1));
  f.corr = cov(0, 1) / (f.C_err * f.k_err);
  f.residuals.assign(r.data(), r.data() + n);
  return f;
}

/* ---------------------------------------------------------------------- */
// The Beverloo fit as text: C, k, their correlation and chi2, then each width's Q_no.
void write_beverloo_text(std::ostream &os, const std::vector<BeverlooPoint> &pts,
                         const BeverlooFit &f) {
  fmt::print(os,
             "Q_no = C (W - k d)^(3/2): C = {} grains/sqrt(d/g)/d^(3/2), k = {} (correlation "
             "{:.2g}; chi2/ndof = {:.3g}/{})\n",
             pm(f.C, f.C_err), pm(f.k, f.k_err), f.corr, f.chi2, f.ndof);
  for (std::size_t i = 0; i < pts.size(); ++i)
    fmt::print(os, "  W = {:g}: Q_no = {} ({} runs), residual {:.3g}\n", pts[i].W,
               pm(pts[i].Q, pts[i].Q_err), pts[i].runs, f.residuals[i]);
}

} // namespace csd
