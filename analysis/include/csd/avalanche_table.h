// Tables of avalanche statistics, one row per scene: CSV (docs/results/avalanches.csv) and
// Markdown (the report). Sizes in grains, W and L in d.
#pragma once

#include "csd/avalanche.h"

#include <ostream>
#include <vector>

namespace csd {

// AnalysisError naming the first scene without size statistics (fewer than two clogged
// avalanches) and `what` needs them (the tables, the findings, the figures).
void require_stats(const std::vector<AvalancheScene> &scenes, const std::string &what);

// The gain of an obstacle: <s> of a scene over <s> of the no-obstacle scene at the same W
// (dimensionless), with its error from both means' errors (independent runs, delta method).
// NaN for the no-obstacle scenes themselves, where no such scene is among `scenes`, and where
// either scene has no size statistics.
struct AvalancheGain {
  double gain, gain_err;
};
std::vector<AvalancheGain> avalanche_gains(const std::vector<AvalancheScene> &scenes);

// One row per scene: shape,W,L,files,n,n_zero,mean,mean_err,sd,rho1,J,J_err,smin,n_tail,J_tail,
// J_tail_err,ks,gain,gain_err (gain cells empty where NaN), full precision.
void write_avalanches_csv(std::ostream &os, const std::vector<AvalancheScene> &scenes);

// The same as a Markdown table, rounded to the errors' precision.
void write_avalanches_markdown(std::ostream &os, const std::vector<AvalancheScene> &scenes);

// The findings in sentences, a Markdown list per W: the no-obstacle <s>, and per shape over its
// heights the L of the largest and of the smallest <s> with their gains, and whether the largest
// lies at an intermediate height (the shape of the curve the literature reports) with its
// distance in standard errors from the <s> at the lowest and the highest L.
void write_avalanches_summary(std::ostream &os, const std::vector<AvalancheScene> &scenes);

} // namespace csd
