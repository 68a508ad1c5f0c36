// A synthetic silo discharge with a known steady flow rate and load slope, built to look like
// the series inputs/in.silo writes (reduced units: time sqrt(d/g), length d, force rho d^3 g),
// for checks of the whole of `csd run` (window and errors) against the truth.
//
// Every number below was measured on the W = 6 d replicas in /work/runs-rep (10 circle, 6
// triangle and 4 bar10 runs at L = 7.9 d, window from the opening to the surface rule):
//  - outflow: ~10-11 grains per time unit after a start-up of ~3 time units;
//  - load residuals about the fitted line: sd 61-90 (mean 70) force units; their mean
//    autocorrelation is a fast decay (rho(1) = 0.78, rho(3) = 0.41, zero at lag ~6 samples)
//    followed by a damped oscillation of period ~2 time units (rho = -0.22 at lag 9, +0.13 at
//    lag 19); block means over 10-20 time units scatter more than that noise alone gives, which a
//    slow component of sd ~10 with a correlation time of ~5 time units accounts for;
//  - load: ~80 at the opening, rising within ~1 time unit and overshooting the line by ~35
//    around t = 3, then falling at 1.5-2.1 per time unit;
//  - free surface v_hsurf: 37 d above the obstacle's top at the opening, falling ~0.3 d per
//    time unit, with a scatter of ~0.1 d about its trend.
#pragma once

#include "csd/series.h"

#include <algorithm>
#include <cmath>
#include <random>

namespace csdtest {

struct DischargeSpec {
  double dt = 0.1;           // output interval (in.silo's tout)
  double Q = 10;             // steady outflow, grains per time unit
  double ramp = 3;           // the outflow rate ramps linearly from 0 to Q over this time
  double F0 = 230;           // load of the steady line at t = 0, force units
  double dFdt = -1.7;        // steady load slope, force per time unit
  double h0 = 37;            // free surface above the obstacle's top at the opening, d
  double surface_rate = 0.3; // d per time unit
  double stop = 2;           // the linear regime ends when the surface is this high (d)
  double after = 40;         // series length after the end of the linear regime
  // load noise (force units): a fast AR(1), a damped oscillation, a slow Ornstein-Uhlenbeck
  double sd_fast = 53, phi_fast = 0.65;         // per sample
  double sd_osc = 43, r_osc = 0.95, period = 2; // period in time units
  double sd_slow = 10, tau_slow = 5;            // correlation time in time units
  double sd_surface = 0.12;                     // d
  // start of the steady part: the flow's ramp and the load's start-up are over by then
  double t_steady = 6;
  // end of the linear regime: the surface comes down to `stop` (without its noise)
  double t_end() const { return (h0 - stop) / surface_rate; }
};

// The series as make_series would give it: F(t) = f(t) - f(t0) with f the load (force_sign
// -1 on the obstacle's Fy), so its slope is the load's slope.
inline csd::Series synthetic_discharge(const DischargeSpec &p, std::mt19937_64 &rng) {
  csd::Series s;
  s.source = "synthetic";
  std::normal_distribution<double> g(0, 1);
  const double te = p.t_end(), tlast = te + p.after;
  const auto n = static_cast<std::size_t>(std::floor(tlast / p.dt + 1e-9)) + 1;
  // Stationary starts: every noise is drawn from its stationary distribution at t = 0.
  const double pi = std::acos(-1.0);
  const double a1 = 2 * p.r_osc * std::cos(2 * pi * p.dt / p.period), a2 = -p.r_osc * p.r_osc;
  // variance of the AR(2) x_i = a1 x_{i-1} + a2 x_{i-2} + e_i per unit innovation variance
  const double g0 = (1 - a2) / ((1 + a2) * ((1 - a2) * (1 - a2) - a1 * a1));
  const double phi_slow = std::exp(-p.dt / p.tau_slow), phi_surf = 0.9;
  const double e_fast = p.sd_fast * std::sqrt(1 - p.phi_fast * p.phi_fast);
  const double e_osc = p.sd_osc / std::sqrt(g0);
  const double e_slow = p.sd_slow * std::sqrt(1 - phi_slow * phi_slow);
  const double e_surf = p.sd_surface * std::sqrt(1 - phi_surf * phi_surf);
  double u = p.sd_fast * g(rng), x1 = p.sd_osc * g(rng), x2 = x1 * p.r_osc, v = p.sd_slow * g(rng);
  double hs = p.sd_surface * g(rng);
  for (int burn = 0; burn < 200; ++burn) { // the AR(2)'s two lags need to settle
    const double x = a1 * x1 + a2 * x2 + e_osc * g(rng);
    x2 = x1, x1 = x;
  }
  double grains = 0, f_first = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double t = static_cast<double>(i) * p.dt;
    if (i > 0) {
      // grains leaving during (t - dt, t]: Poisson at the rate at the interval's midpoint; the
      // silo slows to 30 % of the rate 15 time units after the end of the linear regime
      const double tm = t - 0.5 * p.dt;
      const double rate = tm < p.ramp ? p.Q * tm / p.ramp : tm < te + 15 ? p.Q : 0.3 * p.Q;
      grains += std::poisson_distribution<int>(rate * p.dt)(rng);
      u = p.phi_fast * u + e_fast * g(rng);
      const double x = a1 * x1 + a2 * x2 + e_osc * g(rng);
      x2 = x1, x1 = x;
      v = phi_slow * v + e_slow * g(rng);
      hs = phi_surf * hs + e_surf * g(rng);
    }
    // the load: its start-up (a rise within ~0.5 and an overshoot around t = 3.2), the line,
    // and past the end of the linear regime a bend to a level over ~3 time units
    double f = p.F0 + p.dFdt * std::min(t, te) - 150 * std::exp(-t / 0.5) +
               35 * std::exp(-std::pow((t - 3.2) / 1.3, 2));
    if (t > te) f += p.dFdt * 3 * (1 - std::exp(-(t - te) / 3));
    f += u + x1 + v;
    if (i == 0) f_first = f;
    s.t.push_back(t);
    s.grains.push_back(grains);
    s.M.push_back(grains * s.mass_per_grain);
    s.F.push_back(f - f_first);
    s.surface.push_back(std::max(0.45, p.h0 - p.surface_rate * t + hs));
    s.lines.push_back(i + 3); // two header lines in an in.silo series
  }
  return s;
}

} // namespace csdtest
