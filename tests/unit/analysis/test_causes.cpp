// The verdict table: per-variant fits per width and over all widths, the paper's value and the
// shift against the base on the same seeds or the same scenes.
#include "csd/causes.h"

#include "csd/table.h"

#include "helpers.h"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

using csdtest::expect_error;

namespace {

// A circle run at (W, L, seed) whose |dF/dt| is exactly c g Q_mass, with 1 % errors on both.
csd::RunRow run(double W, double L, long seed, double Q, double c) {
  csd::RunRow r;
  r.meta.shape = "circle";
  r.meta.W = W;
  r.meta.L = L;
  r.meta.seed = seed;
  r.source =
      "circle_W" + std::to_string(W) + "_L" + std::to_string(L) + "_s" + std::to_string(seed);
  r.tmin = 0;
  r.tmax = 100; // Q * 100 grains in the window: above the fits' 200
  r.Q = Q;
  r.Q_err = 0.01 * Q;
  r.dFdt = -c * r.Q_mass();
  r.dFdt_err = 0.01 * c * r.Q_mass();
  return r;
}

} // namespace

// Exact lines: each fit's slope is the c of its runs; rows per W and over all widths; sigma
// from the paper's simulation value in shapes(); the shift against the same seeds.
TEST(Causes, RowsShiftAndSigma) {
  csd::VariantRuns def{"default",
                       "",
                       {run(4, 3, 1, 10, 0.30), run(4, 6, 2, 12, 0.30), run(6, 3, 3, 20, 0.30),
                        run(6, 6, 4, 24, 0.30)}};
  csd::VariantRuns stiff{"stiff", "default", {run(6, 3, 3, 18, 0.33), run(6, 6, 4, 22, 0.33)}};
  const auto rows = csd::cause_rows({def, stiff});
  ASSERT_EQ(rows.size(), 4u); // default W 4, 6, all; stiff W 6
  EXPECT_EQ(rows[0].variant, "default");
  EXPECT_EQ(*rows[0].W, 4);
  EXPECT_FALSE(rows[2].W.has_value());
  EXPECT_EQ(rows[2].runs, 4u);
  EXPECT_NEAR(rows[2].csd, 0.30, 1e-12);
  const auto p = csd::paper_csd("circle");
  ASSERT_TRUE(p);
  EXPECT_NEAR(rows[2].sigma,
              (rows[2].csd - p->simulation) / std::hypot(rows[2].csd_err, p->simulation_err),
              1e-12);
  EXPECT_TRUE(std::isnan(rows[0].shift));
  const auto &s = rows[3];
  EXPECT_EQ(s.variant, "stiff");
  EXPECT_EQ(s.base_match, "seeds");
  EXPECT_NEAR(s.csd, 0.33, 1e-12);
  EXPECT_NEAR(s.base, 0.30, 1e-12);
  EXPECT_NEAR(s.shift, 0.03, 1e-12);
  EXPECT_NEAR(s.shift_err, std::hypot(s.csd_err, s.base_err), 1e-15);
}

// A variant run without a twin seed in the base: the base is its scenes with any seed.
TEST(Causes, BaseFallsBackToScenes) {
  csd::VariantRuns def{
      "default", "", {run(6, 3, 1, 20, 0.30), run(6, 6, 2, 24, 0.40), run(6, 9, 3, 28, 0.50)}};
  csd::VariantRuns other{"other", "default", {run(6, 3, 7, 20, 0.30), run(6, 6, 2, 24, 0.40)}};
  const auto rows = csd::cause_rows({def, other});
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[1].base_match, "scenes");
  // the base's fit over L = 3 and 6 only, not the L = 9 run
  const auto base = csd::cause_rows({{"b", "", {def.runs[0], def.runs[1]}}});
  EXPECT_NEAR(rows[1].base, base[0].csd, 1e-12);
}

TEST(Causes, Errors) {
  csd::VariantRuns a{"a", "", {run(6, 3, 1, 20, 0.3)}};
  csd::VariantRuns b{"b", "zzz", {run(6, 3, 1, 20, 0.3)}};
  expect_error<csd::InputError>(
      [&] {
        csd::cause_rows({a, b});
      },
      {"'b'", "'zzz'", "not an earlier variant"});
  expect_error<csd::InputError>([&] { csd::cause_rows({a, a}); }, {"two variants", "'a'"});
}

// The CSV: W "all", empty cells for what is not defined, the header of docs/results/causes.csv.
TEST(Causes, Csv) {
  csd::VariantRuns def{"default", "", {run(4, 3, 1, 10, 0.3), run(6, 3, 2, 20, 0.3)}};
  std::ostringstream os;
  csd::write_causes_csv(os, csd::cause_rows({def}));
  const std::string t = os.str();
  EXPECT_EQ(t.substr(0, t.find('\n')),
            "shape,variant,W,runs,csd,csd_err,paper,sigma,paper_err,base,base_err,base_match,"
            "shift,shift_err");
  EXPECT_NE(t.find("\ncircle,default,all,2,0.3,"), std::string::npos) << t;
  EXPECT_NE(t.find(",0.361,"), std::string::npos) << t;
  EXPECT_NE(t.find(",,,,,\n"), std::string::npos) << t; // no base: five empty cells
}

// The report's placeholders: one value of one row, and a missing row named.
TEST(Causes, Renderers) {
  csd::VariantRuns def{"default", "", {run(6, 3, 1, 20, 0.30), run(6, 6, 2, 24, 0.30)}};
  csd::VariantRuns stiff{"stiff", "default", {run(6, 3, 1, 18, 0.33), run(6, 6, 2, 22, 0.33)}};
  const auto r = csd::cause_renderers(csd::cause_rows({def, stiff}));
  EXPECT_EQ(r.at("CAUSE")("circle stiff 6 runs"), "2");
  EXPECT_EQ(r.at("CAUSE")("circle stiff 6 shift").rfind("+0.030 ± 0.", 0), 0u);
  EXPECT_EQ(r.at("CAUSE")("circle default 6 csd").rfind("0.300 ± 0.", 0), 0u);
  EXPECT_NE(r.at("CAUSES")("").find("| circle | stiff | 6 | 2 | 0.330 ±"), std::string::npos);
  expect_error<csd::InputError>([&] { r.at("CAUSE")("circle stiff 4 csd"); },
                                {"no row for circle, variant stiff, W = 4"});
  expect_error<csd::InputError>([&] { r.at("CAUSE")("circle default 6 shift"); }, {"has no shift"});
  expect_error<csd::InputError>([&] { r.at("CAUSE")("circle default"); }, {"four words"});
}
