// One discharge: Q and dF/dt with their errors over the steady window. Q is the slope of the
// grain count (grains per time unit) and of M(t) (mass per time unit); dF/dt is the slope of the
// load difference F(t) (force per time unit, negative while the load decreases, see series.h).
#pragma once

#include "csd/fit.h"
#include "csd/series.h"
#include "csd/window.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>

namespace csd {

// The shape of a run whose series' title names none and for which --shape was not given. Never
// taken for "none" (no obstacle): csd fit, beverloo and plot leave such runs out.
constexpr const char *kUnknownShape = "unknown";

// The silo's width, d: inputs/in.silo's paper_box_w (34 d, the paper's 210 mm with
// d = 6.35 mm; CMake reads it from the input into SILO_BOX_W), the width W_flow over which the
// grains flow above the exit.
constexpr double kSiloWidth = SILO_BOX_W;

// Scene parameters of a run, as given on the command line (or read back from a table).
struct RunMeta {
  // a name of shapes() (inputs/shapes.tsv: circle, ..., none for no obstacle) or kUnknownShape
  std::string shape = kUnknownShape;
  double W = 0; // exit width, d
  double L = 0; // exit plane to the obstacle's lowest point, d
  long seed = 0;
  long ngrains = 0; // grains poured into the silo (in.silo's ngrains), 0 = unknown
  // the scene's size (in.silo's box_w, grain_d, dispersity; the paper's scene by default)
  double box_w = kSiloWidth; // silo width, d
  double grain_d = 1;        // mean diameter of the moving grains, d
  double dispersity = 0;     // their diameters uniform in grain_d [1 - s/2, 1 + s/2] (s)
};

struct RunResult {
  std::string source;
  RunMeta meta;
  Window window;
  double mass_per_grain = kGrainMass; // rho d^3
  LineFit flow;                       // grains vs t: slope = Q in grains per time unit
  LineFit force; // F vs t: slope = dF/dt in force per time unit (n = 0 without a force column)
  // dF/dt over Q (force per grain) with the error of that ratio, which holds what the load and
  // the count share (fit_ratio): C_SD's error; zero without a force column or when no grain left
  RatioFit load_per_grain;
  bool has_force = true;
  // relative change of the outflow rate from the window's start to its end (dimensionless,
  // negative when the flow slows; 0 in a steady discharge) and its error; NaN for a window of
  // fewer than 4 points
  double Q_drift = std::nan(""), Q_drift_err = std::nan("");
  // relative error (dimensionless) that a discharge which is not steady adds to Q and |dF/dt|
  // alike: the rate's slow change, from batch means (see analyse_run); 0 when steady. Both
  // rates carry it in flow.slope_err and force.slope_err; C_SD, their ratio, does not.
  double rate_slow = 0;
  double Q() const { return flow.slope; }
  double Q_err() const { return flow.slope_err; }
  double Q_mass() const { return flow.slope * mass_per_grain; } // rho d^3 per time unit
  double Q_mass_err() const { return flow.slope_err * mass_per_grain; }
};

// A run reduced to the numbers the tables and the C_SD fit need; what `csd run` writes and
// `csd fit` reads back (CSV or JSON). Units as in RunResult.
struct RunRow {
  std::string source;
  RunMeta meta;
  double tmin = 0, tmax = 0; // time unit of the input
  std::size_t n = 0;
  double mass_per_grain = kGrainMass;
  double Q = 0, Q_err = 0, Q_err_ols = 0, r_M = 0;          // grains per time unit
  double dFdt = 0, dFdt_err = 0, dFdt_err_ols = 0, r_F = 0; // force per time unit
  double tau_F = 1;                                         // samples
  // RunResult::Q_drift (dimensionless); NaN (an empty cell) in tables written before it
  double Q_drift = std::nan(""), Q_drift_err = std::nan("");
  // RunResult::rate_slow (dimensionless), part of Q_err and dFdt_err; NaN (an empty cell) in
  // tables written before it, whose errors hold none
  double rate_slow = std::nan("");
  // RunResult::load_per_grain: C_SD's relative error and RatioFit::follow (both dimensionless);
  // NaN (an empty cell) without a force and in tables written before them
  double csd_rel_err = std::nan(""), load_follow = std::nan("");
  bool has_force = true, reliable = true, clogged = false;
  std::string start_reason, end_reason;
  std::string diagnostic; // Window::diagnostic; not in the CSV table
  double Q_mass() const { return Q * mass_per_grain; }
  double Q_mass_err() const { return Q_err * mass_per_grain; }
  // The errors without the slow part common to both rates (rate_slow): the noise about the
  // window's mean rates, which is what C_SD = |dF/dt| / (g Q) and a fit of |dF/dt| against Q
  // see, since a slow change of the flow moves both along the same ray through the origin.
  double Q_mass_err_noise() const { return without_slow(Q_err, Q) * mass_per_grain; }
  double dFdt_err_noise() const { return without_slow(dFdt_err, dFdt); }

 private:
  double without_slow(double err, double value) const {
    if (!(std::isfinite(rate_slow) && rate_slow > 0)) return err;
    const double s = rate_slow * value;
    return std::sqrt(std::max(err * err - s * s, 0.0));
  }
};

RunRow to_row(const RunResult &r);

// Names accepted for RunMeta::shape; throws InputError for anything else.
void check_shape(const std::string &shape);

// Width (d) of a bar obstacle named "bar<N>" (N d wide, one grain thick); nullopt for any other
// shape.
std::optional<double> bar_width(const std::string &shape);

// The scene a series file names in its title: inputs/in.silo writes "SiloCSD scene shape=...
// W=... L=... seed=... ngrains=..." into the first header line of its fix ave/time file. Fields the
// title lacks keep `fallback`'s; a title without "SiloCSD scene" returns `fallback` unchanged.
// Throws InputError for a field that does not parse (naming the title).
RunMeta meta_from_title(const std::string &title, RunMeta fallback);

// The grains of a scene beyond the paper's, as inputs/in.silo names them in the series' title:
// grain_mass= (the mean grain mass, rho d^3) becomes opt.mass_per_grain unless `per_grain_given`
// (and unless it is pi/6 to 12 digits, so the paper's scenes keep kGrainMass exactly); with
// dispersity= above 0 the grains differ in mass, so M(t) is read from the mass column
// of role mass (csd/columns.h: the mass the outflow counted) unless `mass_given`. Q_mass is then
// the mass flow and Q that over the mean grain mass. A title without these fields leaves opt
// unchanged. Throws InputError for a field that does not parse.
void grains_from_title(const std::string &title, SeriesOptions &opt, bool mass_given,
                       bool per_grain_given);

RunResult analyse_run(const Series &s, const WindowOptions &wopt, const RunMeta &meta);

// Fits over [window.begin, window.end) only (used by convergence to grow the span).
RunResult analyse_span(const Series &s, const Window &w, const RunMeta &meta);

} // namespace csd
