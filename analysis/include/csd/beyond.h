// C_SD of the scenes beyond the paper's (docs/beyond.md): other silo widths, grain sizes and
// size distributions. Runs are grouped by their scene's size (RunMeta::box_w, grain_d,
// dispersity), shape and W, and each group is fitted as `csd fit` fits a shape (fit_by_shape):
// once per L and once over all its L together. docs/results/beyond.csv.
#pragma once

#include "csd/csdfit.h"
#include "csd/run.h"

#include <cmath>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

namespace csd {

struct BeyondRow {
  // "reference" for the paper's scene (box_w = kSiloWidth, grain_d = 1, dispersity = 0), else
  // what differs from it: "width", "grain size", "dispersity", joined by '+' when several do
  std::string study;
  std::string shape;
  double box_w = kSiloWidth, grain_d = 1, dispersity = 0; // d, d, dimensionless
  double W = 0;                                           // exit width, d
  double L = std::nan("");                                // d; NaN: all the group's L together
  std::size_t runs = 0;                                   // runs in the fit
  double csd = 0, csd_err = 0;                            // dimensionless (Birge-scaled)
};

// The study a scene belongs to (BeyondRow::study).
std::string study_of(const RunMeta &m);

// One row per (size, shape, W, L) with a C_SD fit, and one per (size, shape, W) over all L
// when it has more than one L; ordered by study (the reference first), shape, sizes, W, L.
// Throws AnalysisError when no run enters a fit.
std::vector<BeyondRow> beyond_table(const std::vector<RunRow> &runs, double g = 1.0,
                                    const FitSelection &sel = {});

// docs/results/beyond.csv: study,shape,box_w,grain_d,dispersity,W,L,runs,csd,csd_err (L "all"
// for the fit over all L).
void write_beyond_csv(std::ostream &os, const std::vector<BeyondRow> &rows);

// A study row's C_SD minus the paper's scene's at the same shape, W and L, and its error. For
// the fit over all L (L NaN) the inverse-variance mean of the differences at each L, so that
// the two sides weigh the L alike (the reference may have more runs at some L). nullopt for a
// reference row or without a reference at any of its L.
struct Shift {
  double diff = 0, err = 0; // dimensionless
};
std::optional<Shift> shift_from_reference(const std::vector<BeyondRow> &rows, const BeyondRow &r);

// A Markdown table of the rows, with each non-reference row's shift_from_reference and its
// size in standard deviations (empty without one).
void write_beyond_markdown(std::ostream &os, const std::vector<BeyondRow> &rows);

} // namespace csd
