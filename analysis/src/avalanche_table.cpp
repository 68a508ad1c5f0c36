// Tables of avalanche statistics.
#include "csd/avalanche_table.h"

#include <fmt/format.h>

#include <cmath>
#include <limits>

namespace csd {

namespace {

// A CSV cell: empty for NaN (no reference scene), else the shortest exact representation.
std::string cell(double v) {
  return std::isnan(v) ? "" : fmt::format("{}", v);
}

} // namespace

/* ---------------------------------------------------------------------- */

std::vector<AvalancheGain> avalanche_gains(const std::vector<AvalancheScene> &scenes) {
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<AvalancheGain> gains(scenes.size(), {nan, nan});
  for (std::size_t k = 0; k < scenes.size(); k++) {
    if (scenes[k].shape == "none") continue;
    for (const auto &ref : scenes) {
      if (ref.shape != "none" || ref.W != scenes[k].W) continue;
      const AvalancheStats &a = scenes[k].stats, &b = ref.stats;
      const double g = a.mean / b.mean;
      gains[k] = {g, g * std::hypot(a.mean_err / a.mean, b.mean_err / b.mean)};
    }
  }
  return gains;
}

/* ---------------------------------------------------------------------- */

void write_avalanches_csv(std::ostream &os, const std::vector<AvalancheScene> &scenes) {
  os << "shape,W,L,files,n,mean,mean_err,sd,rho1,J,J_err,smin,n_tail,J_tail,J_tail_err,ks,gain,"
        "gain_err\n";
  const auto gains = avalanche_gains(scenes);
  for (std::size_t k = 0; k < scenes.size(); k++) {
    const auto &sc = scenes[k];
    const auto &s = sc.stats;
    os << fmt::format("{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n", sc.shape, sc.W,
                      sc.L, sc.files, s.n, s.mean, s.mean_err, s.sd, s.rho1, s.J, s.J_err, s.smin,
                      s.n_tail, s.J_tail, s.J_tail_err, s.ks, cell(gains[k].gain),
                      cell(gains[k].gain_err));
  }
}

/* ---------------------------------------------------------------------- */

void write_avalanches_markdown(std::ostream &os, const std::vector<AvalancheScene> &scenes) {
  os << "| shape | W (d) | L (d) | runs | avalanches | <s> (grains) | J | gain over no obstacle "
        "| tail fit J_tail (KS) | lag-1 correlation |\n|---|---|---|---|---|---|---|---|---|---|\n";
  const auto gains = avalanche_gains(scenes);
  for (std::size_t k = 0; k < scenes.size(); k++) {
    const auto &sc = scenes[k];
    const auto &s = sc.stats;
    const std::string gain = std::isnan(gains[k].gain)
                                 ? (sc.shape == "none" ? "1 (reference)" : "-")
                                 : fmt::format("{:.2f} ± {:.2f}", gains[k].gain, gains[k].gain_err);
    os << fmt::format("| {} | {:g} | {} | {} | {} | {:.0f} ± {:.0f} | {:.2g} ± {:.1g} | {} | "
                      "{:.2g} ± {:.1g} ({:.2f}) | {:.2f} |\n",
                      sc.shape, sc.W, sc.shape == "none" ? "-" : fmt::format("{:g}", sc.L),
                      sc.files, s.n, s.mean, s.mean_err, s.J, s.J_err, gain, s.J_tail, s.J_tail_err,
                      s.ks, s.rho1);
  }
}

} // namespace csd
