// The thresholds file (inputs/thresholds.tsv): its parser, the defaults csd takes from it and
// in.silo's generated blocks.
#include "csd/columns.h"
#include "csd/csdfit.h"
#include "csd/run.h"
#include "csd/shapes.h"
#include "csd/thresholds.h"
#include "csd/window.h"
#include "helpers.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

using csdtest::expect_error;

namespace {

const std::string kHeader = "name\tvalue\tunit\tmeaning\n";
const std::string kRows = "clog_time\t5\tsqrt(d/g)\tstall\n"
                          "empty_frac\t0.25\tof the grains\tclog or empty\n"
                          "min_window_grains\t200\tgrains\tfit\n"
                          "steady_drift\t0.1\tof the rate\tsteady\n";

csd::Thresholds parse(const std::string &text) {
  std::istringstream in(text);
  return csd::parse_thresholds(in, "fixture.tsv");
}

std::string slurp(const std::string &path) {
  std::ifstream in(path);
  std::ostringstream all;
  all << in.rdbuf();
  return all.str();
}

} // namespace

TEST(Thresholds, BuiltInTableIsTheSourceFileAndCsdsDefaults) {
  const auto file = csd::read_thresholds(std::string(CSD_SOURCE_DIR) + "/inputs/thresholds.tsv");
  const auto &built = csd::thresholds();
  EXPECT_EQ(built.clog_time, file.clog_time) << "rebuild after editing thresholds.tsv";
  EXPECT_EQ(built.empty_frac, file.empty_frac);
  EXPECT_EQ(built.min_window_grains, file.min_window_grains);
  EXPECT_EQ(file.clog_time, 5);
  EXPECT_EQ(file.empty_frac, 0.25);
  EXPECT_EQ(built.steady_drift, file.steady_drift);
  EXPECT_EQ(file.min_window_grains, 200);
  EXPECT_EQ(file.steady_drift, 0.1);
  EXPECT_EQ(csd::WindowOptions{}.clog_time, file.clog_time);
  EXPECT_EQ(csd::WindowOptions{}.empty_frac, file.empty_frac);
  EXPECT_EQ(csd::FitSelection{}.min_window_grains, file.min_window_grains);
}

TEST(Thresholds, ParsesAFixtureInAnyOrder) {
  const auto t = parse("# comment\n" + kHeader +
                       "min_window_grains\t50\tgrains\tfit\n"
                       "empty_frac\t0.5\tof the grains\tx\n"
                       "clog_time\t2.5\tsqrt(d/g)\tstall\n"
                       "steady_drift\t0.2\tof the rate\tsteady\n");
  EXPECT_EQ(t.clog_time, 2.5);
  EXPECT_EQ(t.clog_time_text, "2.5");
  EXPECT_EQ(t.empty_frac, 0.5);
  EXPECT_EQ(t.min_window_grains, 50);
  EXPECT_EQ(t.steady_drift, 0.2);
  EXPECT_EQ(t.source, "fixture.tsv");
  // by name, as the reports' @THRESHOLD NAME@ reads them
  EXPECT_EQ(csd::threshold(t, "min_window_grains"), 50);
  EXPECT_EQ(csd::threshold(t, "clog_time"), 2.5);
  EXPECT_EQ(csd::threshold(t, "empty_frac"), 0.5);
  EXPECT_EQ(csd::threshold(t, "steady_drift"), 0.2);
  expect_error<csd::InputError>([&] { csd::threshold(t, "tclog"); },
                                {"no threshold 'tclog'", "min_window_grains"});
}

TEST(Thresholds, RefusesBadFiles) {
  expect_error<csd::ParseError>([] { parse("name\tvalue\tunit\n" + kRows); },
                                {"fixture.tsv", "header"});
  expect_error<csd::ParseError>([] { parse(kHeader + "clog_time\t5\tsqrt(d/g)\n"); },
                                {"3 tab-separated fields, not 4"});
  expect_error<csd::ParseError>([] { parse(kHeader + kRows + "tmax\t3000\tsqrt(d/g)\tx\n"); },
                                {"'tmax'", "not one csd knows", "steady_drift"});
  expect_error<csd::ParseError>([] { parse(kHeader + kRows + "clog_time\t6\tsqrt(d/g)\tx\n"); },
                                {"clog_time is listed twice"});
  expect_error<csd::ParseError>([] { parse(kHeader + "clog_time\t5\tsqrt(d/g)\tstall\n"); },
                                {"no threshold empty_frac"});
  expect_error<csd::ParseError>([] { parse(kHeader + "clog_time\t5s\tsqrt(d/g)\tx\n"); },
                                {"'5s'", "not a number above 0"});
  expect_error<csd::ParseError>([] { parse(kHeader + "empty_frac\t1\tof the grains\tx\n"); },
                                {"not a number between 0 and 1"});
  expect_error<csd::ParseError>([] { csd::read_thresholds("/nonexistent/thresholds.tsv"); },
                                {"/nonexistent/thresholds.tsv", "cannot be opened"});
}

TEST(Thresholds, SplicesTheBlockIntoAnInput) {
  const auto t = parse(kHeader + kRows);
  const auto block = csd::thresholds_lammps(t);
  EXPECT_NE(block.find("\nvariable tclog        index 5 "), std::string::npos) << block;
  EXPECT_NE(block.find("\nvariable empty_frac   index 0.25 "), std::string::npos) << block;
  const auto end = block.substr(block.rfind('\n', block.size() - 2) + 1);
  const auto begin = block.substr(0, block.find('\n') + 1);
  const std::string in = "before\n" + begin + "variable tclog index 10\n" + end + "after\n";
  EXPECT_EQ(csd::splice_thresholds_lammps(in, t, "in.x"), "before\n" + block + "after\n");
  expect_error<csd::InputError>(
      [&] { csd::splice_thresholds_lammps("before\n" + begin, t, "in.x"); },
      {"in.x has no generated thresholds"});
}

// What `csd shapes --in-silo inputs/in.silo` writes is in.silo itself: its three generated
// blocks are current (else: csd shapes --in-silo inputs/in.silo -o inputs/in.silo).
TEST(Thresholds, InSilosGeneratedBlocksAreCurrent) {
  const std::string path = std::string(CSD_SOURCE_DIR) + "/inputs/in.silo";
  const std::string in = slurp(path);
  ASSERT_FALSE(in.empty());
  EXPECT_EQ(csd::splice_lammps(in, csd::shapes(), path), in) << "stale shape table";
  EXPECT_EQ(csd::splice_thresholds_lammps(in, csd::thresholds(), path), in)
      << "stale thresholds: rerun csd shapes --in-silo inputs/in.silo -o inputs/in.silo";
  EXPECT_EQ(csd::splice_series_lammps(in, csd::series_schema(), path), in)
      << "stale series columns: rerun csd shapes --in-silo inputs/in.silo -o inputs/in.silo";
}

// csd's silo width is in.silo's paper_box_w, and in.silo's default box_w is that variable.
TEST(Thresholds, SiloWidthIsInSilosPaperBoxW) {
  std::istringstream in(slurp(std::string(CSD_SOURCE_DIR) + "/inputs/in.silo"));
  std::string line, var, name, style, value;
  double width = 0;
  std::string box_w_default;
  while (std::getline(in, line)) {
    std::istringstream l(line);
    if (!(l >> var >> name >> style >> value) || var != "variable") continue;
    if (name == "paper_box_w" && style == "equal") width = std::stod(value);
    if (name == "box_w" && style == "index") box_w_default = value;
  }
  EXPECT_EQ(width, 34) << "the paper's silo";
  EXPECT_EQ(csd::kSiloWidth, width);
  EXPECT_EQ(box_w_default, "${paper_box_w}");
}
