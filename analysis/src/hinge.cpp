#include "csd/hinge.h"

#include "csd/fit.h"

#include <Eigen/Dense>

#include <algorithm>

namespace csd {

// The scan over breaks does not solve each candidate's least squares: a QR per break is O(n),
// so O(n^2) per fit (a series of 10^5 samples has 40 000 candidates in its second half less the
// last tenth, each a QR of 10^5 x 3), where this whole fit takes 0.2 s. Instead
// (Frisch-Waugh-Lovell) every candidate shares the straight line fitted once on centred times;
// the hinge column h_j can only explain what that line leaves, and it lowers the squared
// residual by exactly D_j = (h_j . r)^2 / |h_j - P h_j|^2 (r the line's residuals, P the
// projection onto (1, t)). Both factors come in O(1) from suffix sums of residuals and of
// centred times, so no sum of y^2 is formed and nothing scales with the level of y (the normal
// equations by Cramer's rule with the SSE as sum y^2 - p.v lost every digit of it for a count
// of 10^6 grains: tests/unit/analysis/test_hinge.cpp). The chosen break is then fitted by a pivoted
// Householder QR, whose residuals give the SSE and whose R gives (X^T X)^-1.
Hinge hinge_fit(const std::vector<double> &t, const std::vector<double> &y, std::size_t begin,
                std::size_t end, std::size_t jlo, std::size_t jhi) {
  Hinge best;
  const std::size_t n = end - begin;
  jhi = std::min(jhi, n);
  if (n < 4 || jlo >= jhi) return best;
  const double t0 = t[begin];
  double tbar = 0, ybar = 0;
  for (std::size_t k = 0; k < n; ++k) {
    tbar += t[begin + k] - t0;
    ybar += y[begin + k];
  }
  tbar = t0 + tbar / double(n);
  ybar /= double(n);
  std::vector<double> u(n), r(n);
  double suu = 0, suy = 0;
  for (std::size_t k = 0; k < n; ++k) {
    u[k] = t[begin + k] - tbar;
    suu += u[k] * u[k];
    suy += u[k] * (y[begin + k] - ybar);
  }
  if (!(suu > 0)) return best;
  const double slope = suy / suu;
  for (std::size_t k = 0; k < n; ++k)
    r[k] = y[begin + k] - ybar - slope * u[k];
  // suffix sums from sample k on: count, u, u^2 (the hinge column), r, u r (its overlap with r)
  std::vector<double> S0(n + 1, 0), S1(n + 1, 0), S2(n + 1, 0), R0(n + 1, 0), R1(n + 1, 0);
  for (std::size_t k = n; k-- > 0;) {
    S0[k] = S0[k + 1] + 1;
    S1[k] = S1[k + 1] + u[k];
    S2[k] = S2[k + 1] + u[k] * u[k];
    R0[k] = R0[k + 1] + r[k];
    R1[k] = R1[k + 1] + u[k] * r[k];
  }
  double best_gain = -1;
  for (std::size_t j = jlo; j < jhi; ++j) {
    const double uj = u[j];
    const double h1 = S1[j] - uj * S0[j];                       // sum h
    const double h2 = S2[j] - 2 * uj * S1[j] + uj * uj * S0[j]; // sum h^2
    const double uh = S2[j] - uj * S1[j];                       // sum u h
    const double hh = h2 - h1 * h1 / double(n) - uh * uh / suu; // |h - P h|^2
    if (!(hh > 1e-12 * h2)) continue; // h_j is (numerically) a combination of 1 and t
    const double hr = R1[j] - uj * R0[j];
    const double gain = hr * hr / hh;
    if (gain > best_gain) {
      best_gain = gain;
      best.j = j;
    }
  }
  if (best_gain < 0) return best;
  const double uj = u[best.j];
  Eigen::MatrixXd X(n, 3);
  Eigen::VectorXd v(n);
  for (std::size_t k = 0; k < n; ++k) {
    const auto i = static_cast<Eigen::Index>(k);
    X(i, 0) = 1;
    X(i, 1) = u[k];
    X(i, 2) = std::max(0.0, u[k] - uj);
    v(i) = y[begin + k] - ybar;
  }
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(X);
  if (qr.rank() < 3) return best;
  const Eigen::Vector3d p = qr.solve(v);
  const Eigen::VectorXd res = v - X * p;
  // (X^T X)^-1 = P R^-1 R^-T P^T for X P = Q R
  const Eigen::Matrix3d R = qr.matrixR().topLeftCorner(3, 3).triangularView<Eigen::Upper>();
  const Eigen::Matrix3d Rinv = R.inverse();
  const Eigen::Matrix3d cov =
      qr.colsPermutation() * (Rinv * Rinv.transpose()) * qr.colsPermutation().transpose();
  best.found = true;
  best.b = p(1);
  best.c = p(2);
  best.a = ybar + p(0) + p(1) * (t0 - tbar); // the hinge is 0 at t[begin]
  // The broken line's own residuals: their correlation time inflates the naive error of c.
  const std::vector<double> resv(res.data(), res.data() + n);
  const double tau = integrated_autocorr_time(autocorrelation(resv)).tau;
  const double sigma2 = res.squaredNorm() / static_cast<double>(n - 3);
  best.se_c = std::sqrt(sigma2 * cov(2, 2) * tau);
  return best;
}

} // namespace csd
