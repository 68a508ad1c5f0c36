// The stability study's table (csd/stability_study.h) from a fake run directory
// (data/stability/kn2e5): a scene.log with in.silo's report lines and LAMMPS runs of known loop
// times, and a series of 60 time units every 0.05 with Q = 10 grains per time unit and a load
// falling at 2 per time unit (small deterministic ripples on both).
#include "helpers.h"

#include "csd/log.h"
#include "csd/stability_study.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

namespace {

const std::string kRun = csdtest::data("stability/kn2e5");

// A row as column name -> cell.
std::map<std::string, std::string> cells(const std::string &row) {
  std::map<std::string, std::string> out;
  std::istringstream h(csd::kStabilityHeader), r(row);
  std::string name, cell;
  while (std::getline(h, name, ',')) {
    std::getline(r, cell, ',');
    out[name] = cell;
  }
  EXPECT_TRUE(r.eof()) << "no cell beyond the header's: " << row;
  return out;
}

TEST(StabilityStudy, SceneLog) {
  const csd::SceneLog s = csd::read_scene_log(kRun + "/scene.log");
  EXPECT_EQ(s.kn, "2e5");
  EXPECT_EQ(s.gamma_n, "158.489319246111");
  EXPECT_EQ(s.dt, "0.000735294117647059"); // "dt=...": not t_c/dt's "(t_c/dt = ..."
  EXPECT_DOUBLE_EQ(s.t_fill, 41);
  EXPECT_DOUBLE_EQ(s.fill_wall, 1.25 + 100.51);      // the two runs before reset_timestep
  EXPECT_DOUBLE_EQ(s.discharge_wall, 200.2 + 150.5); // the two after
  const csd::LogFile log = csd::read_log(kRun + "/scene.log");
  ASSERT_EQ(log.runs.size(), 4u);
  EXPECT_EQ(log.runs[1].resets, 0u);
  EXPECT_EQ(log.runs[2].resets, 1u);
}

TEST(StabilityStudy, RowsOfARun) {
  const auto rows = csd::stability_rows(kRun);
  ASSERT_EQ(rows.size(), 5u);
  const char *tout[] = {"0.05", "0.1", "0.2", "0.5", "0.05"};
  for (std::size_t i = 0; i < rows.size(); ++i) {
    auto c = cells(rows[i]);
    SCOPED_TRACE(rows[i]);
    EXPECT_EQ(c["run"], "kn2e5");
    EXPECT_EQ(c["kn"], "2e5");
    EXPECT_EQ(c["dt"], "0.000735294117647059");
    // Hertz at v = 1: t_c = 0.0189 against dt = 7.35e-4; e from gamma_n = 158.5
    EXPECT_EQ(c["tc_over_dt"], "25.71");
    EXPECT_EQ(c["restitution"], "0.9601");
    EXPECT_EQ(c["tout"], tout[i]);
    EXPECT_EQ(c["window"], i < 4 ? "auto" : "30");
    // the series' rates, to the ripples' effect on the slopes (largest every 10 rows: 1e-4)
    EXPECT_NEAR(std::stod(c["Q"]), 10, 1e-3);
    EXPECT_NEAR(std::stod(c["dFdt"]), -2, 2e-4);
    EXPECT_GT(std::stod(c["Q_err"]), std::stod(c["Q_err_naive"])); // a count: correlated errors
    EXPECT_NEAR(std::stod(c["r_F"]), -1, 1e-4);
    EXPECT_EQ(c["tmin"], "0.0");
    EXPECT_EQ(c["tmax"], i < 4 ? "60.0" : "30.0");
    // 2 / (10 pi/6) = 0.38197
    EXPECT_EQ(c["csd_ratio"], "0.3820");
    EXPECT_LE(std::stod(c["csd_ratio_err"]), 0.0010);
    EXPECT_EQ(c["fill_wall_s"], "101.8");
    EXPECT_EQ(c["discharge_wall_s"], "350.7");
    EXPECT_EQ(c["discharge_time"], "60");
    EXPECT_EQ(c["fill_steps"], "55760");      // 41 time units at 1360 steps each
    EXPECT_EQ(c["discharge_steps"], "81600"); // 60
  }
}

TEST(StabilityStudy, TableLeavesOutRunsWithoutSeries) {
  std::ostringstream log;
  const std::string t = csd::stability_table({kRun, csdtest::data("")}, log);
  EXPECT_EQ(t.substr(0, t.find('\n')), csd::kStabilityHeader);
  EXPECT_EQ(std::count(t.begin(), t.end(), '\n'), 6);
  EXPECT_NE(log.str().find("has no series yet, left out"), std::string::npos) << log.str();
}

TEST(StabilityStudy, LogWithoutTheSceneLines) {
  csdtest::TempFile f("Per MPI rank memory allocation (min/avg/max) = 1 | 1 | 1 Mbytes\n"
                      "Step Time\n0 0\nLoop time of 1 on 1 procs for 10 steps with 5 atoms\n",
                      ".log");
  EXPECT_THROW(csd::read_scene_log(f.path()), csd::ParseError);
}

} // namespace

// The report's placeholders on a table of three runs (and a row at another output interval, which
// they must not read): values, a value with its error, statistics over runs computed here by
// hand, one run against the others' mean, and the errors for a missing run or statistic.
TEST(StabilityStudy, ReportPlaceholders) {
  csd::CsvTable t;
  t.path = "results.csv";
  t.columns = {"run", "tout", "window", "csd_ratio", "csd_ratio_err", "tmin", "tmax", "dFdt"};
  t.rows = {{"a", "0.05", "auto", "0.30", "0.02", "0", "150", "-1.5"},
            {"b", "0.05", "auto", "0.34", "0.02", "0", "150", "-1.6"},
            {"b", "0.1", "auto", "9", "9", "0", "150", "-1.6"},
            {"c", "0.05", "auto", "0.35", "0.03", "0.1", "145", "-1.7"},
            {"c", "0.05", "30", "7", "7", "0", "30", "1"}};
  t.lines = {2, 3, 4, 5, 6};
  const auto r = csd::stability_renderers(t);
  EXPECT_EQ(r.at("STAB")("b csd_ratio 3"), "0.340");
  EXPECT_EQ(r.at("STAB_PM")("c csd_ratio 2"), "0.35 +- 0.03");
  // a, b: mean 0.32, sd sqrt(2 x 0.02^2) = 0.028284, sem 0.02, mean error 0.02
  EXPECT_EQ(r.at("STAB_SET")("mean csd_ratio 3 a b"), "0.320");
  EXPECT_EQ(r.at("STAB_SET")("sd csd_ratio 4 a b"), "0.0283");
  EXPECT_EQ(r.at("STAB_SET")("sem csd_ratio 3 a b"), "0.020");
  EXPECT_EQ(r.at("STAB_SET")("min csd_ratio 2 a b c"), "0.30");
  EXPECT_EQ(r.at("STAB_SET")("max csd_ratio 2 a b c"), "0.35");
  EXPECT_EQ(r.at("STAB_SET")("sd_err csd_ratio 3 a b"), "1.4");
  // another window and output interval, derived columns, and every run of the table
  EXPECT_EQ(r.at("STAB")("c:30 csd_ratio 0"), "7");
  EXPECT_EQ(r.at("STAB")("b:auto:0.1 csd_ratio 0"), "9");
  EXPECT_EQ(r.at("STAB")("c csd_ratio_pct 2"), "8.57"); // 100 x 0.03 / 0.35
  EXPECT_EQ(r.at("STAB")("c span 1"), "144.9");
  EXPECT_EQ(r.at("STAB")("a dFdt_abs 2"), "1.50");
  EXPECT_EQ(r.at("STAB_SET")("mean csd_ratio 3 *"), "0.330"); // a, b, c
  // c alone has the window 30 and b alone the interval 0.1; * with a plain run is two
  EXPECT_EQ(r.at("STAB_SET")("max csd_ratio 0 * *:30"), "7");
  // c - 0.32 = +0.03, error hypot(0.03, 0.02) = 0.036
  EXPECT_EQ(r.at("STAB_VS")("c csd_ratio 3 a b"), "+0.030 +- 0.036");
  auto message = [&](const std::string &name, const std::string &arg) {
    try {
      r.at(name)(arg);
    } catch (const csd::InputError &e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message("STAB", "d csd_ratio 3"), "@STAB d csd_ratio 3@: results.csv has no run d in "
                                              "the window auto at output interval 0.05.");
  EXPECT_EQ(message("STAB", "a:30 csd_ratio 3"), "@STAB a:30 csd_ratio 3@: results.csv has no "
                                                 "run a in the window 30 at output interval 0.05.");
  EXPECT_EQ(message("STAB", "a:auto:x csd_ratio 3"),
            "@STAB a:auto:x csd_ratio 3@: x is not an output interval.");
  EXPECT_EQ(message("STAB_SET", "median csd_ratio 3 a b"),
            "@STAB_SET median csd_ratio 3 a b@: median is not a statistic (mean, sd, sem, min, "
            "max or sd_err).");
  EXPECT_EQ(message("STAB_SET", "mean csd_ratio 3 a"),
            "@STAB_SET mean csd_ratio 3 a@ selects 1 run(s); a statistic over runs needs 2 or "
            "more.");
  EXPECT_EQ(message("STAB_SET", "mean csd_ratio 3"),
            "@STAB_SET mean csd_ratio 3@ has too few words (see csd/stability_study.h).");
  EXPECT_EQ(message("STAB_SET", "min csd_ratio 0 *:auto:0.1"),
            "@STAB_SET min csd_ratio 0 *:auto:0.1@ selects 1 run(s); a statistic over runs needs "
            "2 or more.");
  EXPECT_EQ(message("STAB", "a csd_ratio x"),
            "@STAB a csd_ratio x@: x is not a number of decimals.");
}
