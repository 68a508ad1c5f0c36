// Time-averaged outputs of the plugin's computes (fix ave/time ... mode vector files):
// the load along an obstacle's outline (compute obstacle/profile) and the velocity and packing
// profiles across the exit (compute silo/exit) against the self-similar forms of Janda et al.,
// PRL 108, 248001 (2012):
//   v(x)/v(0)     = sqrt(1 - (2x/W)^2)
//   phi(x)/phi(0) = (1 - (2x/W)^2)^(1/nu)
// x from the exit centre, W the exit width as given to the compute.
#pragma once

#include "csd/lines.h"
#include "csd/plot.h"

#include <ostream>
#include <string>
#include <vector>

namespace csd {

// Per row of a vector-mode fix ave/time table, the mean of every value column over the output
// steps in [step_min, step_max].
// Names of compute obstacle/profile's columns, in order (grains: since plugin column 9).
inline const std::vector<const char *> kProfileColumns = {"s",  "x",  "y",        "fn",    "ft",
                                                          "fx", "fy", "contacts", "grains"};

struct Profile {
  std::vector<std::string> columns; // the value columns (TimeStep and Row left out)
  std::vector<std::vector<double>> rows;
  std::size_t steps = 0; // output steps averaged
};
Profile average_profile(const Table &vector_table, double step_min, double step_max,
                        const std::string &path);

// The exit profiles normalised by their centre values and fitted by the self-similar forms.
// v(0) is the least-squares amplitude of v = v0 sqrt(1 - xi^2) (xi = 2x/W); phi(0) and 1/nu come
// from the straight-line fit ln phi = ln phi0 + (1/nu) ln(1 - xi^2) over the cells with phi > 0.
struct ExitFit {
  double v0 = 0, phi0 = 0;
  double nu = 0, nu_err = 0;      // nu and its standard error (from that of 1/nu)
  double v_rms = 0;               // rms of v/v0 - sqrt(1 - xi^2) over the cells
  double phi_rms = 0;             // rms of phi/phi0 - (1 - xi^2)^(1/nu)
  std::vector<double> xi, v, phi; // cell centres 2x/W; v/v0, phi/phi0
};
// exit: the average of a compute silo/exit array (columns x, phi, vy, grains).
ExitFit fit_exit(const Profile &exit, double xexit, double W);

// Tables (Markdown, or CSV when csv): the averaged load profiles, one block of rows per label;
// the normalised exit profiles beside the self-similar forms, with the fit.
void write_profiles(std::ostream &os, const std::vector<std::string> &labels,
                    const std::vector<Profile> &profiles, bool csv);
void write_exit(std::ostream &os, const ExitFit &fit, bool csv);

// Figures: normal and tangential load per bin (per obstacle grain when the files have the grain
// count) against s/P (one curve per file), and the exit
// profiles with the self-similar forms.
std::vector<std::string> plot_profiles(const std::vector<std::string> &labels,
                                       const std::vector<Profile> &profiles,
                                       const std::string &stem, const PlotOptions &opt);
std::vector<std::string> plot_exit(const ExitFit &fit, const std::string &stem,
                                   const PlotOptions &opt);

} // namespace csd
