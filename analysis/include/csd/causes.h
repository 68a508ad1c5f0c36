// The verdict table of the reproduction (docs/results/causes.csv): C_SD per shape for the
// default runs and for each variant (the same kind of scenes with one setting or one analysis
// choice changed), beside the paper's simulation value, so that what moves a shape towards or
// away from the paper is read off one table.
#pragma once

#include "csd/csdfit.h"
#include "csd/report.h"
#include "csd/run.h"

#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

namespace csd {

// One variant's runs. `base` names the variant its shift is measured against (the same scenes
// (shape, W, L) of that variant's runs); empty for the first, the default.
struct VariantRuns {
  std::string name, base;
  std::vector<RunRow> runs;
};

struct CauseRow {
  std::string shape, variant;
  std::optional<double> W;     // exit width, d; nullopt: the runs of every width together
  std::size_t runs = 0;        // runs in the fit
  double csd = 0, csd_err = 0; // through-origin fit (fit_by_shape), dimensionless
  std::optional<double> paper, paper_err; // the paper's simulation value (Table I), if any
  double sigma = 0; // (csd - paper) / sqrt(csd_err^2 + paper_err^2); NaN without a paper value
  // The base variant's fit over the same runs: the same seeds of the same scenes (shape, W, L)
  // when the base has them all (base_match "seeds"), else the same scenes ("scenes"); and the
  // shift csd - base with both errors in quadrature (an upper bound when the seeds are the
  // same: they make the two correlated). NaN and "" for the default itself or when the base has
  // none of these scenes.
  double base = 0, base_err = 0, shift = 0, shift_err = 0;
  std::string base_match;
};

// Rows per variant (in the order given), per shape (in shapes()'s order) with a fit: one per
// exit width of its runs and, when there are several widths, one over all of them. Throws
// InputError when a base is not the name of an earlier variant or two variants share a name.
std::vector<CauseRow> cause_rows(const std::vector<VariantRuns> &variants, double g = 1.0,
                                 const FitSelection &sel = {});

// shape,variant,W,runs,csd,csd_err,paper,sigma,paper_err,base,base_err,base_match,shift,
// shift_err; W "all"
// for the rows over every width; empty cells where a value is NaN or missing.
void write_causes_csv(std::ostream &os, const std::vector<CauseRow> &rows);
// The same rounded for a report: one table, shift and sigma with one decimal of sigma.
void write_causes_markdown(std::ostream &os, const std::vector<CauseRow> &rows);

// A report's placeholders from the rows: @CAUSES@ the Markdown table, and @CAUSE SHAPE VARIANT
// W FIELD@ one value of one row (W a width in d or "all"; FIELD csd, sigma, gap (the paper's value
// minus csd), shift or runs: "0.410 ± 0.006", "+3.0", "-0.037", "-0.038 ± 0.011", "24"). A row or
// field that is not there throws InputError.
Renderers cause_renderers(const std::vector<CauseRow> &rows);

} // namespace csd
