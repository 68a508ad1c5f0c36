#include "csd/profile.h"

#include "csd/errors.h"
#include "csd/fit.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <sstream>

namespace csd {

namespace {

std::string in_dir(const std::string &dir, const std::string &file) {
  return dir.empty() || dir == "." ? file : dir + "/" + file;
}

} // namespace

Profile average_profile(const Table &t, double step_min, double step_max, const std::string &path) {
  const std::size_t cstep = t.find("TimeStep", path), crow = t.find("Row", path);
  Profile p;
  for (std::size_t c = 0; c < t.columns.size(); ++c)
    if (c != cstep && c != crow) p.columns.push_back(t.columns[c]);
  std::vector<std::size_t> count;
  double last_step = NAN;
  for (std::size_t i = 0; i < t.rows(); ++i) {
    const double step = t.at(i, cstep);
    if (step < step_min || step > step_max) continue;
    if (step != last_step) ++p.steps, last_step = step;
    const double row = t.at(i, crow);
    // rows are numbered 1..R and each occurs at every step, so R cannot exceed the table's rows
    if (!(row >= 1 && row <= static_cast<double>(t.rows())) || row != std::floor(row))
      throw ParseError(path, t.lines[i],
                       "the Row column holds " + std::to_string(row) +
                           ", which is not a vector row number from 1 to " +
                           std::to_string(t.rows()) + "; the file is corrupt.");
    const auto r = static_cast<std::size_t>(row) - 1;
    if (r >= p.rows.size()) p.rows.resize(r + 1, std::vector<double>(p.columns.size(), 0.0));
    if (r >= count.size()) count.resize(r + 1, 0);
    std::size_t k = 0;
    for (std::size_t c = 0; c < t.columns.size(); ++c)
      if (c != cstep && c != crow) p.rows[r][k++] += t.at(i, c);
    ++count[r];
  }
  if (p.steps == 0)
    throw InputError(path + ": no output step in [" + std::to_string(step_min) + ", " +
                     std::to_string(step_max) + "]");
  for (std::size_t r = 0; r < p.rows.size(); ++r)
    for (double &v : p.rows[r])
      v /= static_cast<double>(count[r]);
  return p;
}

ExitFit fit_exit(const Profile &exit, double xexit, double W) {
  if (exit.columns.size() < 3)
    throw InputError("the exit profile needs the columns x, phi, vy of compute silo/exit");
  ExitFit f;
  std::vector<double> vy, ph, lnw, lnphi;
  double sfv = 0, sff = 0;
  for (const auto &row : exit.rows) {
    const double xi = 2.0 * (row[0] - xexit) / W, w = 1.0 - xi * xi;
    if (!(w > 0.0)) throw InputError("a cell centre lies outside the exit width W");
    f.xi.push_back(xi);
    ph.push_back(row[1]);
    vy.push_back(row[2]);
    sfv += std::sqrt(w) * row[2], sff += w;
    if (row[1] > 0.0) lnw.push_back(std::log(w)), lnphi.push_back(std::log(row[1]));
  }
  f.v0 = sfv / sff;
  if (lnw.size() < 3) throw AnalysisError("fewer than 3 exit cells hold grains: no packing fit");
  const LineFit lf = fit_line(lnw, lnphi);
  f.phi0 = std::exp(lf.intercept);
  f.nu = 1.0 / lf.slope;
  f.nu_err = lf.slope_err_ols / (lf.slope * lf.slope);
  for (std::size_t i = 0; i < f.xi.size(); ++i) {
    const double w = 1.0 - f.xi[i] * f.xi[i];
    f.v.push_back(vy[i] / f.v0);
    f.phi.push_back(ph[i] / f.phi0);
    f.v_rms += std::pow(f.v.back() - std::sqrt(w), 2);
    f.phi_rms += std::pow(f.phi.back() - std::pow(w, 1.0 / f.nu), 2);
  }
  f.v_rms = std::sqrt(f.v_rms / f.xi.size());
  f.phi_rms = std::sqrt(f.phi_rms / f.xi.size());
  return f;
}

void write_profiles(std::ostream &os, const std::vector<std::string> &labels,
                    const std::vector<Profile> &profiles, bool csv) {
  os << std::setprecision(5);
  const std::size_t ncols = profiles.empty() ? 0 : profiles[0].columns.size();
  for (const auto &p : profiles)
    if (p.columns.size() != ncols)
      throw InputError("the profiles have different columns (" + std::to_string(ncols) + " and " +
                       std::to_string(p.columns.size()) + "): write them with one plugin version");
  std::string head = csv ? "label,bin" : "| label | bin", rule = "|---|---|";
  for (std::size_t c = 0; c < ncols; ++c) {
    head += (csv ? "," : " | ") +
            std::string(c < kProfileColumns.size() ? kProfileColumns[c] : profiles[0].columns[c]);
    rule += "---|";
  }
  os << head << (csv ? "\n" : " |\n" + rule + "\n");
  for (std::size_t k = 0; k < profiles.size(); ++k)
    for (std::size_t b = 0; b < profiles[k].rows.size(); ++b) {
      os << (csv ? "" : "| ") << labels[k] << (csv ? "," : " | ") << b;
      for (double v : profiles[k].rows[b])
        os << (csv ? "," : " | ") << v;
      os << (csv ? "\n" : " |\n");
    }
}

void write_exit(std::ostream &os, const ExitFit &f, bool csv) {
  os << std::setprecision(5);
  if (!csv)
    os << "Exit profiles over " << f.xi.size() << " cells: v(0) = " << f.v0
       << ", phi(0) = " << f.phi0 << ", nu = " << f.nu << " +- " << f.nu_err
       << "; rms deviation from the self-similar forms: v " << f.v_rms << ", phi " << f.phi_rms
       << "\n\n| 2x/W | v/v(0) | sqrt(1-(2x/W)^2) | phi/phi(0) | (1-(2x/W)^2)^(1/nu) |\n"
          "|---|---|---|---|---|\n";
  else
    os << "xi,v_over_v0,janda_v,phi_over_phi0,janda_phi\n";
  for (std::size_t i = 0; i < f.xi.size(); ++i) {
    const double w = 1.0 - f.xi[i] * f.xi[i];
    const double cols[] = {f.xi[i], f.v[i], std::sqrt(w), f.phi[i], std::pow(w, 1.0 / f.nu)};
    for (std::size_t c = 0; c < 5; ++c)
      os << (c ? (csv ? "," : " | ") : (csv ? "" : "| ")) << cols[c];
    os << (csv ? "\n" : " |\n");
  }
}

std::vector<std::string> plot_profiles(const std::vector<std::string> &labels,
                                       const std::vector<Profile> &profiles,
                                       const std::string &stem, const PlotOptions &opt) {
  // with the grain count (column 9) the load is shown per obstacle grain: bins that hold
  // unequal numbers of grains would otherwise print that pattern over the load's
  const bool per_grain = std::all_of(profiles.begin(), profiles.end(),
                                     [](const Profile &p) { return p.columns.size() >= 9; });
  const std::string unit = per_grain ? "grain" : "bin";
  // data columns: s/P, then the compute's: s x y fn ft fx fy contacts [grains]
  const std::string fn = per_grain ? "($5/$10)" : "5", ft = per_grain ? "($6/$10)" : "6";
  std::ostringstream b;
  b << "set multiplot layout 2,1\nset grid\nset xlabel 's/P (arc length / outline length)'\n"
    << "set ylabel 'normal force per " << unit << " (f.n, < 0 pressing)'\nplot";
  std::ostringstream tang;
  tang << "set ylabel 'tangential force per " << unit << " (f.t)'\nplot";
  for (std::size_t k = 0; k < profiles.size(); ++k) {
    const std::string dat = stem + "." + std::to_string(k) + ".dat";
    std::ofstream o(in_dir(opt.outdir, dat));
    if (!o) throw ToolError("Cannot write " + in_dir(opt.outdir, dat));
    o << std::setprecision(10) << "# " << labels[k] << ": s/P s x y fn ft fx fy contacts grains\n";
    const auto &rows = profiles[k].rows;
    // the bins are equal, so P = bins * (s of bin 1 - s of bin 0)
    const double P = rows.size() > 1 ? rows.size() * (rows[1][0] - rows[0][0]) : 1.0;
    for (const auto &r : rows) {
      o << r[0] / P;
      for (double v : r)
        o << " " << v;
      o << "\n";
    }
    const char *sep = k ? "," : "";
    b << sep << " '" << dat << "' u 1:" << fn << " w lp t '" << labels[k] << "'";
    tang << sep << " '" << dat << "' u 1:" << ft << " w lp t '" << labels[k] << "'";
  }
  b << "\n" << tang.str() << "\nunset multiplot\n";
  return gnuplot_figure(stem, b.str(), "800,800", opt);
}

std::vector<std::string> plot_exit(const ExitFit &f, const std::string &stem,
                                   const PlotOptions &opt) {
  const std::string dat = stem + ".dat";
  {
    std::ofstream o(in_dir(opt.outdir, dat));
    if (!o) throw ToolError("Cannot write " + in_dir(opt.outdir, dat));
    o << std::setprecision(10) << "# 2x/W v/v0 phi/phi0 (v0 = " << f.v0 << ", phi0 = " << f.phi0
      << ", nu = " << f.nu << ")\n";
    for (std::size_t i = 0; i < f.xi.size(); ++i)
      o << f.xi[i] << " " << f.v[i] << " " << f.phi[i] << "\n";
  }
  std::ostringstream b;
  b << std::setprecision(6)
    << "set grid\nset xlabel '2x/W'\nset ylabel 'normalised by the centre'\n"
    << "set xrange [-1:1]\nset yrange [0:1.3]\nset key bottom center\n"
    << "plot '" << dat << "' u 1:2 w p pt 7 t 'v/v(0)', sqrt(1-x*x) t 'sqrt(1-(2x/W)^2)', '" << dat
    << "' u 1:3 w p pt 5 t 'phi/phi(0)', (1-x*x)**(1.0/" << f.nu
    << ") t '(1-(2x/W)^2)^{1/nu}, nu = " << f.nu << "'\n";
  return gnuplot_figure(stem, b.str(), "800,600", opt);
}

} // namespace csd
