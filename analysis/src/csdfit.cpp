#include "csd/csdfit.h"

#include "csd/errors.h"
#include "csd/table.h"
#include "silo/gsl_guard.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <sstream>

namespace csd {

namespace {

struct Points {
  const std::vector<XYPoint> *p;
};

double chi2_at(const std::vector<XYPoint> &p, double c) {
  double s = 0;
  for (const auto &q : p) {
    const double r = q.y - c * q.x;
    s += r * r / (q.sy * q.sy + c * c * q.sx * q.sx);
  }
  return s;
}

// dS/dC, analytic.
double dchi2(double c, void *params) {
  const auto &p = *static_cast<Points *>(params)->p;
  double d = 0;
  for (const auto &q : p) {
    const double r = q.y - c * q.x;
    const double v = q.sy * q.sy + c * c * q.sx * q.sx;
    d += -2 * q.x * r / v - 2 * c * q.sx * q.sx * r * r / (v * v);
  }
  return d;
}

void check_points(const std::vector<XYPoint> &p, std::size_t min_n, const char *what) {
  if (p.size() < min_n)
    throw AnalysisError(std::string(what) + " needs at least " + std::to_string(min_n) +
                        " runs, got " + std::to_string(p.size()) + "; add runs for this shape.");
  for (const auto &q : p)
    if (!(q.sx > 0 || q.sy > 0) || !std::isfinite(q.x) || !std::isfinite(q.y))
      throw AnalysisError(std::string(what) +
                          ": a run has neither a Q error nor a dF/dt error (or a non-finite "
                          "value); every run needs its standard errors.");
}

} // namespace

OriginFit fit_through_origin(const std::vector<XYPoint> &p) {
  check_points(p, 1, "The through-origin C_SD fit");
  // Start: weighted LS with the y errors only; then refine on dS/dC = 0 with Brent's method.
  double sxy = 0, sxx = 0;
  for (const auto &q : p) {
    const double w = 1.0 / (q.sy * q.sy + 1e-300 + q.sx * q.sx);
    sxy += w * q.x * q.y;
    sxx += w * q.x * q.x;
  }
  if (!(sxx > 0)) throw AnalysisError("All Q are zero: no slope through the origin exists.");
  const double c0 = sxy / sxx;
  Points params{&p};
  gsl_function fn{&dchi2, &params};
  // Bracket a sign change of dS/dC around c0 by expanding.
  double lo = c0 - 0.5 * std::fabs(c0) - 1e-12, hi = c0 + 0.5 * std::fabs(c0) + 1e-12;
  for (int i = 0; i < 60 && dchi2(lo, &params) * dchi2(hi, &params) > 0; ++i) {
    const double w = hi - lo;
    lo -= w;
    hi += w;
  }
  double c = c0;
  if (dchi2(lo, &params) * dchi2(hi, &params) <= 0)
    c = silo::brent_root(fn, lo, hi, 0, 1e-14, "The through-origin C_SD fit (Brent root of dS/dC)",
                         "check the runs' Q, dF/dt and errors for absurd values.");
  OriginFit f;
  f.slope = c;
  f.chi2 = chi2_at(p, c);
  f.ndof = p.size() - 1;
  const double h = 1e-5 * (std::fabs(c) + 1e-12);
  const double curv = (dchi2(c + h, &params) - dchi2(c - h, &params)) / (2 * h);
  f.slope_err_stat = curv > 0 ? std::sqrt(2.0 / curv) : INFINITY;
  const double birge = f.ndof > 0 ? std::sqrt(f.chi2 / static_cast<double>(f.ndof)) : 1.0;
  f.slope_err = f.slope_err_stat * std::max(1.0, birge);
  for (const auto &q : p) {
    const double r = q.y - c * q.x;
    f.residuals.push_back(r);
    f.pulls.push_back(r / std::sqrt(q.sy * q.sy + c * c * q.sx * q.sx));
  }
  return f;
}

YorkFit fit_york(const std::vector<XYPoint> &p) {
  check_points(p, 3, "The free-intercept (York) fit");
  // York et al. (2004), uncorrelated x and y errors; start from the unweighted LS slope.
  const double n = static_cast<double>(p.size());
  double mx = 0, my = 0;
  for (const auto &q : p) {
    mx += q.x / n;
    my += q.y / n;
  }
  double sxy = 0, sxx = 0;
  for (const auto &q : p) {
    sxy += (q.x - mx) * (q.y - my);
    sxx += (q.x - mx) * (q.x - mx);
  }
  if (!(sxx > 0)) throw AnalysisError("All Q are equal: the free-intercept fit has no slope.");
  double b = sxy / sxx, xbar = 0, ybar = 0, sumW = 0;
  std::vector<double> W(p.size()), beta(p.size());
  for (int it = 0; it < 200; ++it) {
    sumW = xbar = ybar = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      const double wx = 1.0 / std::max(p[i].sx * p[i].sx, 1e-300);
      const double wy = 1.0 / std::max(p[i].sy * p[i].sy, 1e-300);
      W[i] = wx * wy / (wx + b * b * wy);
      sumW += W[i];
      xbar += W[i] * p[i].x;
      ybar += W[i] * p[i].y;
    }
    xbar /= sumW;
    ybar /= sumW;
    double num = 0, den = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      const double U = p[i].x - xbar, V = p[i].y - ybar;
      const double wx = 1.0 / std::max(p[i].sx * p[i].sx, 1e-300);
      const double wy = 1.0 / std::max(p[i].sy * p[i].sy, 1e-300);
      beta[i] = W[i] * (U / wy + b * V / wx);
      num += W[i] * beta[i] * V;
      den += W[i] * beta[i] * U;
    }
    const double nb = num / den;
    const bool done = std::fabs(nb - b) <= 1e-14 * std::fabs(nb);
    b = nb;
    if (done) break;
  }
  YorkFit f;
  f.slope = b;
  f.intercept = ybar - b * xbar;
  double xadj = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    xadj += W[i] * (xbar + beta[i]) / sumW;
  double su = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double u = xbar + beta[i] - xadj;
    su += W[i] * u * u;
  }
  f.slope_err = std::sqrt(1.0 / su);
  f.intercept_err = std::sqrt(1.0 / sumW + xadj * xadj * f.slope_err * f.slope_err);
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double r = p[i].y - b * p[i].x - f.intercept;
    f.chi2 += W[i] * r * r;
  }
  return f;
}

std::vector<ShapeFit> fit_by_shape(const std::vector<RunRow> &runs, double g,
                                   const FitSelection &sel) {
  std::vector<ShapeFit> out;
  std::map<std::string, std::vector<const RunRow *>> groups;
  std::vector<std::string> order;
  for (const auto &r : runs) {
    if (!r.has_force || r.meta.shape == "none") continue;
    if (groups[r.meta.shape].empty()) order.push_back(r.meta.shape);
    groups[r.meta.shape].push_back(&r);
  }
  if (order.empty())
    throw AnalysisError("No run with an obstacle and a force series; give --shape to `csd run` "
                        "(shape \"none\" runs only give Q_no).");
  for (const auto &shape : order) {
    ShapeFit f;
    f.shape = shape;
    std::vector<XYPoint> pts;
    for (const RunRow *r : groups[shape]) {
      if (shape == kUnknownShape) {
        f.excluded.push_back({r->source, "its shape is unknown (the series' title names none): "
                                         "rerun `csd run` with --shape"});
        continue;
      }
      if (sel.too_few_grains(*r)) {
        const double grains = FitSelection::window_grains(*r);
        std::ostringstream why;
        // Q (tmax - tmin) estimates the count; a fraction of a grain would be false precision.
        why << "its window (t = " << r->tmin << " .. " << r->tmax << ") discharged about "
            << std::lround(grains) << " grains, fewer than " << sel.min_window_grains
            << (r->clogged ? " (clogged)" : "");
        f.excluded.push_back({r->source, why.str()});
        continue;
      }
      f.sources.push_back(r->source);
      // the noise errors: the slow change of a non-steady discharge moves a point along the
      // ray through the origin, not off the line
      pts.push_back(
          {g * r->Q_mass(), g * r->Q_mass_err_noise(), std::fabs(r->dFdt), r->dFdt_err_noise()});
    }
    if (!pts.empty()) f.origin = fit_through_origin(pts);
    if (pts.size() >= 3) f.free = fit_york(pts);
    out.push_back(std::move(f));
  }
  return out;
}

/* ---------------------------------------------------------------------- */
// The bars' C_SD by width, one series per W, over all W, and the paper's.
std::vector<WidthSeries> csd_vs_bar_width(const std::vector<RunRow> &runs, double g,
                                          const FitSelection &sel) {
  // bar C_SD of a set of runs, by width
  auto bars = [&](const std::vector<RunRow> &rs) {
    std::vector<WidthPoint> pts;
    for (const auto &f : fit_by_shape(rs, g, sel))
      if (const auto w = bar_width(f.shape); w && !f.sources.empty())
        pts.push_back({*w, f.origin.slope, f.origin.slope_err});
    std::sort(pts.begin(), pts.end(),
              [](const WidthPoint &a, const WidthPoint &b) { return a.width < b.width; });
    return pts;
  };
  std::map<double, std::vector<RunRow>> byW;
  for (const auto &r : runs)
    if (bar_width(r.meta.shape)) byW[r.meta.W].push_back(r);
  std::vector<WidthSeries> series;
  for (const auto &[W, rs] : byW) {
    std::ostringstream t;
    t << "W = " << W << " d";
    series.push_back({t.str(), bars(rs)});
  }
  if (byW.size() > 1) series.push_back({"all W", bars(runs)});
  std::set<double> widths;
  for (const auto &s : series)
    for (const auto &p : s.points)
      widths.insert(p.width);
  if (widths.size() < 2) return {};
  WidthSeries paper{"paper (simulation)", {}};
  for (double w : widths)
    if (const auto p = paper_csd("bar" + std::to_string(static_cast<int>(w))))
      paper.points.push_back({w, p->simulation, p->simulation_err});
  series.push_back(std::move(paper));
  return series;
}

} // namespace csd
