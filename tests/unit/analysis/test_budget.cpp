// Error against run time: the budget for a target C_SD error and the measured error curve.
#include "csd/budget.h"

#include "helpers.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using csdtest::expect_error;
using csdtest::TempFile;

TEST(Budget, WallTimesByScene) {
  TempFile t("scene\tstatus\twall_s\nc_W6_L7.9_s1\tempty\t360\nc_W6_L7.9_s2\tempty\t720\n", ".tsv");
  const auto cs = csd::read_core_seconds(t.path(), 2);
  EXPECT_EQ(cs.at("c_W6_L7.9_s1"), 720); // 2 ranks
  EXPECT_EQ(cs.at("c_W6_L7.9_s2"), 1440);
  EXPECT_EQ(csd::scene_of("/runs/c_W6_L7.9_s1/scene.series.txt"), "c_W6_L7.9_s1");
  EXPECT_EQ(csd::scene_of("c_W6_L7.9_s1"), "c_W6_L7.9_s1");
  TempFile bad("scene,time\nx,1\n", ".csv");
  expect_error<csd::InputError>([&] { csd::read_core_seconds(bad.path()); },
                                {"no column wall_s", "sweep/scenes.tsv"});
  TempFile nan("scene,wall_s\nx,soon\n", ".csv");
  expect_error<csd::ParseError>([&] { csd::read_core_seconds(nan.path()); },
                                {":2:", "not a time in seconds"});
}

// 4 runs give +-0.02; +-0.01 needs 4 x (0.02/0.01)^2 = 16 runs, of 0.1 + 0.3 / 2 = 0.2 core-hours
// on average (two of the runs are timed): 3.2 core-hours, 2.4 beyond the 4 at hand.
TEST(Budget, RunsAndCoreHoursForATarget) {
  csd::ShapeFit f;
  f.shape = "circle";
  f.sources = {"a", "b", "/r/c/scene.series.txt", "d"};
  f.origin.slope_err = 0.02;
  const std::map<std::string, double> cs{{"a", 360}, {"c", 1080}};
  const auto b = csd::budget(f, cs, 0.01);
  EXPECT_EQ(b.runs_needed, 16u);
  EXPECT_EQ(b.timed, 2u);
  EXPECT_DOUBLE_EQ(b.core_hours_per_run, 0.2);
  EXPECT_DOUBLE_EQ(b.core_hours_needed, 3.2);
  EXPECT_DOUBLE_EQ(b.core_hours_more, 2.4);
  expect_error<csd::InputError>([&] { csd::budget(f, cs, 0); }, {"--target-error"});
  expect_error<csd::InputError>([&] { csd::budget(f, cs, 1e-300); }, {"would need", "runs"});
  expect_error<csd::AnalysisError>([&] { csd::budget(f, {}, 0.01); }, {"none of its 4 runs"});
}

// Runs scattered about C_SD = 0.35: the error of k of them falls about as 1/sqrt(k) (the ratio
// of the mean errors at 16 and 4 runs is within 20 % of 1/2: the draws overlap and the Birge
// factor scatters), and all runs in one draw give the fit of all of them.
TEST(Budget, ErrorCurveFallsAsOneOverSqrtRuns) {
  std::mt19937_64 rng(3);
  std::normal_distribution<double> g(0, 1);
  std::vector<csd::RunRow> runs(20);
  std::map<std::string, double> cs;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    auto &r = runs[i];
    r.source = "s" + std::to_string(i);
    r.meta = {"circle", 6, 8, 1};
    r.Q = 10 + g(rng), r.Q_err = 0.1;
    r.dFdt = -(0.35 * r.Q_mass() + 0.1 * g(rng)), r.dFdt_err = 0.1;
    r.tmin = 0, r.tmax = 100;
    cs[r.source] = 3600;
  }
  const auto curve = csd::error_curve(runs, cs);
  ASSERT_EQ(curve.size(), 19u);
  EXPECT_EQ(curve.front().runs, 2u);
  EXPECT_DOUBLE_EQ(curve[14].core_hours, 16.0);
  EXPECT_NEAR(curve[14].csd_err / curve[2].csd_err, 0.5, 0.1);
  const double all = csd::fit_by_shape(runs).front().origin.slope_err;
  EXPECT_NEAR(curve.back().csd_err, all, 1e-12 * all); // the draw's order: round-off only
  EXPECT_EQ(curve.back().csd_err_sd, 0.0);
}
