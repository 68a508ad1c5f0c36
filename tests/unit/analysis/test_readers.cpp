// Readers on files written by real LAMMPS runs (data/in.silo_small made them) and on every kind
// of malformed input.
#include "csd/avetime.h"
#include "csd/convergence.h"
#include "csd/dump.h"
#include "csd/log.h"
#include "csd/series.h"
#include "csd/window.h"
#include "helpers.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

using csdtest::data;
using csdtest::expect_error;
using csdtest::TempFile;

namespace {

std::string slurp(const std::string &p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

const char *kHeader = "# Time-averaged data for fix series\n"
                      "# TimeStep v_time f_out[1] f_out[2] f_obs[1] f_obs[2]\n";

} // namespace

// in.silo_small: fix series every 50 steps over two runs of 150000 steps after the opening.
TEST(AveTime, RealLammpsScalarFile) {
  const auto f = csd::read_avetime(data("series.txt"));
  ASSERT_EQ(f.blocks.size(), 1u);
  const auto &b = f.blocks[0];
  EXPECT_EQ(b.mode, csd::AveTimeMode::Scalar);
  EXPECT_EQ(b.title, "Time-averaged data for fix series");
  EXPECT_EQ(b.table.columns, (std::vector<std::string>{"TimeStep", "v_time", "f_out[1]", "f_out[2]",
                                                       "f_obs[1]", "f_obs[2]"}));
  EXPECT_EQ(b.table.rows(), 300000u / 50 + 1);
  EXPECT_EQ(b.table.lines.front(), 3u);
  // Column meanings from the input: mass = count x pi/6, time = 6 + step x 2e-4.
  for (std::size_t r = 0; r < b.table.rows(); r += 97) {
    EXPECT_NEAR(b.table.at(r, 3), b.table.at(r, 2) * csd::kGrainMass,
                1e-4 * (1 + b.table.at(r, 3)));
    EXPECT_NEAR(b.table.at(r, 1), 6.0 + b.table.at(r, 0) * 2e-4, 1e-9);
  }
}

// fix vec: c_fobs (2 values) in vector mode every 250 steps; row 2 is the same Fy as f_obs[2].
TEST(AveTime, RealLammpsVectorFile) {
  const auto f = csd::read_avetime(data("vector.txt"));
  ASSERT_EQ(f.blocks.size(), 1u);
  const auto &t = f.blocks[0].table;
  EXPECT_EQ(f.blocks[0].mode, csd::AveTimeMode::Vector);
  EXPECT_EQ(t.columns, (std::vector<std::string>{"TimeStep", "Row", "c_fobs"}));
  EXPECT_EQ(t.rows(), 2 * (300000u / 250 + 1));
  const auto fy = csd::select_row(t, 2, "vector.txt");
  const auto scalar = csd::read_avetime(data("series.txt")).blocks[0].table;
  ASSERT_EQ(fy.rows(), 1201u);
  for (std::size_t k = 0; k < fy.rows(); k += 50) {
    const std::size_t r = k * 5; // every 5th scalar row is at the same step
    ASSERT_EQ(scalar.at(r, 0), fy.at(k, 0));
    EXPECT_NEAR(fy.at(k, 2), scalar.at(r, 5), 1e-4 * (1 + std::fabs(fy.at(k, 2))));
  }
}

// Two outputs of a redefined fix concatenated: the repeated junction step is dropped.
TEST(AveTime, AppendedRunsAreMerged) {
  TempFile tf(std::string(kHeader) + "0 0 0 0 0 -5\n10 1 2 1.04 0 -4\n" + kHeader +
              "10 1 2 1.04 0 -4\n20 2 4 2.09 0 -3\n");
  const auto f = csd::read_avetime(tf.path());
  ASSERT_EQ(f.blocks.size(), 2u);
  const auto t = csd::merge_blocks(f);
  ASSERT_EQ(t.rows(), 3u);
  EXPECT_EQ(t.at(2, 0), 20);
  EXPECT_EQ(t.lines[2], 8u);
}

TEST(AveTime, DifferentColumnsInOneFileAreRefused) {
  TempFile tf(std::string(kHeader) + "0 0 0 0 0 -5\n# TimeStep v_time c_x\n10 1 2\n");
  expect_error<csd::ParseError>([&] { csd::merge_blocks(csd::read_avetime(tf.path())); },
                                {tf.path() + ":4:", "differ", "line 2"});
}

TEST(AveTime, TruncatedLineNamesFileAndLine) {
  TempFile tf(std::string(kHeader) + "0 0 0 0 0 -5\n50 0.01 1 0.52\n");
  expect_error<csd::ParseError>([&] { csd::read_avetime(tf.path()); },
                                {tf.path() + ":4:", "4 numbers", "names 6 columns", "truncated"});
}

TEST(AveTime, NonNumericToken) {
  TempFile tf(std::string(kHeader) + "0 0 0 0 0 -5\n50 0.01 1 abc 0 -4\n");
  expect_error<csd::ParseError>([&] { csd::read_avetime(tf.path()); },
                                {":4:", "column 4", "'abc'", "not a number"});
}

TEST(AveTime, NanAndInfAreRejected) {
  for (const char *bad : {"nan", "-nan", "inf", "-inf", "1e999"}) {
    TempFile tf(std::string(kHeader) + "0 0 0 0 0 -5\n50 0.01 1 0.5 0 " + bad + "\n");
    expect_error<csd::ParseError>([&] { csd::read_avetime(tf.path()); }, {":4:", "column 6"});
  }
  TempFile tf(std::string(kHeader) + "0 0 0 0 0 -nan\n");
  expect_error<csd::ParseError>([&] { csd::read_avetime(tf.path()); },
                                {"not finite", "csd stability"});
}

TEST(AveTime, NoHeader) {
  TempFile tf("0 0 0 0 0 -5\n");
  expect_error<csd::ParseError>([&] { csd::read_avetime(tf.path()); }, {":1:", "header"});
}

TEST(AveTime, MissingFile) {
  expect_error<csd::ParseError>([&] { csd::read_avetime("/nonexistent/series.txt"); },
                                {"/nonexistent/series.txt", "cannot open"});
}

TEST(AveTime, VectorModeCutShort) {
  TempFile tf("# Time-averaged data for fix v\n# TimeStep Number-of-rows\n# Row c_a\n0 2\n1 5\n");
  expect_error<csd::ParseError>([&] { csd::read_avetime(tf.path()); }, {"1 rows short"});
}

TEST(AveTime, UnknownAndOutOfRangeColumns) {
  const auto t = csd::merge_blocks(csd::read_avetime(data("series.txt")));
  EXPECT_EQ(t.find("f_obs[2]", "s"), 5u);
  EXPECT_EQ(t.find("3", "s"), 2u);
  expect_error<csd::ParseError>([&] { t.find("f_force[2]", "s"); },
                                {"no column named 'f_force[2]'", "6:f_obs[2]"});
  expect_error<csd::ParseError>([&] { t.find("7", "s"); }, {"out of range", "6 columns"});
}

TEST(AveTime, GzipIsReadTransparently) {
  // The same reader handles gzip'd ave/time files; the shipped dump is gzip, so use its bytes.
  const auto text = std::string(kHeader) + "0 0 0 0 0 -5\n10 1 2 1.04 0 -4\n";
  TempFile plain(text);
  ASSERT_EQ(std::system(("gzip -c " + plain.path() + " > " + plain.path() + ".gz").c_str()), 0);
  const auto f = csd::read_avetime(plain.path() + ".gz");
  std::remove((plain.path() + ".gz").c_str());
  EXPECT_EQ(f.blocks[0].table.rows(), 2u);
}

TEST(Series, TimeGoingBackwards) {
  TempFile tf(std::string(kHeader) +
              "0 0 0 0 0 -5\n10 1 2 1 0 -4\n20 0.5 3 1 0 -3\n30 3 4 2 0 -2\n");
  const auto t = csd::merge_blocks(csd::read_avetime(tf.path()));
  expect_error<csd::ParseError>([&] { csd::make_series(t, {}, tf.path()); },
                                {tf.path() + ":5:", "time goes backwards", "line 4"});
}

TEST(Series, SignConventionAndT0) {
  TempFile tf(std::string(kHeader) + "0 0 0 0 0 -9\n10 1 1 0.5 0 -10\n20 2 3 1.5 0 -8\n30 3 5 "
                                     "2.6 0 -6\n");
  const auto t = csd::merge_blocks(csd::read_avetime(tf.path()));
  csd::SeriesOptions o;
  o.t0 = 1.0;
  const auto s = csd::make_series(t, o, tf.path());
  ASSERT_EQ(s.t.size(), 3u);
  EXPECT_EQ(s.force_sign, -1); // Fy < 0 carries load: load = -Fy
  EXPECT_EQ(s.F[1], -2.0);     // load 10 -> 8: F decreases
  EXPECT_EQ(s.grains[2], 4.0);
  EXPECT_NEAR(s.M[2], 4 * csd::kGrainMass, 1e-15);
}

// in.silo's v_hsurf column becomes Series::surface, read from t0 on like the other columns;
// --surface none (or a file without it) leaves it empty.
TEST(Series, SurfaceHeightColumn) {
  TempFile tf("# TimeStep v_time f_out[1] f_obs[2] v_hsurf\n0 0 0 -9 30\n10 1 1 -8 29.5\n"
              "20 2 3 -7 28\n30 3 5 -6 26.25\n");
  const auto t = csd::merge_blocks(csd::read_avetime(tf.path()));
  csd::SeriesOptions o;
  o.t0 = 1.0;
  EXPECT_EQ(csd::make_series(t, o, tf.path()).surface, (std::vector<double>{29.5, 28, 26.25}));
  o.surface = "none";
  EXPECT_TRUE(csd::make_series(t, o, tf.path()).surface.empty());
}

TEST(Series, TooFewPoints) {
  TempFile tf(std::string(kHeader) + "0 0 0 0 0 -9\n10 1 1 0.5 0 -10\n");
  const auto t = csd::merge_blocks(csd::read_avetime(tf.path()));
  expect_error<csd::AnalysisError>([&] { csd::make_series(t, {}, tf.path()); },
                                   {"only 2 output rows", "at least 3"});
}

TEST(Series, NoTimeColumnWithoutDt) {
  TempFile tf("# TimeStep c_n c_f\n0 0 -1\n10 1 -1\n20 2 -1\n");
  const auto t = csd::merge_blocks(csd::read_avetime(tf.path()));
  csd::SeriesOptions o;
  o.count = "c_n";
  o.force = "c_f";
  expect_error<csd::ParseError>([&] { csd::make_series(t, o, tf.path()); }, {"--dt"});
  o.dt = 0.5;
  EXPECT_EQ(csd::make_series(t, o, tf.path()).t.back(), 10.0);
}

TEST(Window, NoOutflowIsAnError) {
  TempFile tf(std::string(kHeader) + "0 0 7 0 0 -9\n10 1 7 0 0 -9\n20 2 7 0 0 -9\n30 3 7 0 0 -9\n");
  const auto s = csd::make_series(csd::merge_blocks(csd::read_avetime(tf.path())), {}, tf.path());
  expect_error<csd::AnalysisError>([&] { csd::find_window(s, {}, 0); },
                                   {tf.path(), "no grain flows out", "--count"});
}

// in.silo_small dumps every 10000 steps with dump_modify time yes.
TEST(Dump, RealLammpsGzipDump) {
  std::size_t frames = 0;
  double last_time = 0;
  csd::read_dump(data("dump.txt.gz"), [&](const csd::DumpFrame &f) {
    if (frames == 0) {
      EXPECT_EQ(f.natoms, 494u);
      EXPECT_EQ(f.columns, (std::vector<std::string>{"id", "type", "x", "y", "fx", "fy"}));
      EXPECT_EQ(f.box[0][0], -10.5);
      EXPECT_EQ(f.box[1][1], 44.0);
    }
    ASSERT_TRUE(f.time.has_value());
    EXPECT_NEAR(*f.time, 6.0 + f.timestep * 2e-4, 1e-9);
    last_time = *f.time;
    ++frames;
  });
  EXPECT_EQ(frames, 31u);
  EXPECT_EQ(last_time, 66.0);
}

// The dump's outflow count and obstacle force agree with the fix ave/time series of the same run.
TEST(Dump, SeriesMatchesAveTimeSeries) {
  csd::DumpSeriesOptions o;
  o.exit_y = 0;
  o.obstacle_types = {3};
  o.grain_types = {1};
  const auto d = csd::dump_series({data("dump.txt.gz")}, o);
  EXPECT_EQ(d.columns, (std::vector<std::string>{"time", "count", "fx", "fy"}));
  const auto s = csd::merge_blocks(csd::read_avetime(data("series.txt")));
  ASSERT_EQ(d.rows(), 31u);
  for (std::size_t k = 0; k < d.rows(); ++k) {
    const std::size_t r = k * 200; // 10000 / 50
    EXPECT_EQ(d.at(k, 0), s.at(r, 1));
    EXPECT_EQ(d.at(k, 1), s.at(r, 2)) << "t = " << d.at(k, 0);
    EXPECT_NEAR(d.at(k, 3), s.at(r, 5), 1e-3 * (1 + std::fabs(s.at(r, 5))));
  }
}

TEST(Dump, TruncatedFrame) {
  const std::string frame = "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n3\nITEM: BOX BOUNDS ff ff "
                            "pp\n0 1\n0 1\n0 1\nITEM: ATOMS id type x y fx fy\n";
  TempFile tf(frame + "1 1 0 0 0 0\n2 1 0 0 0 0\n");
  expect_error<csd::ParseError>([&] { csd::read_dump(tf.path(), [](const csd::DumpFrame &) {}); },
                                {tf.path(), "the file ends", "truncated"});
  TempFile tf2(frame + "1 1 0 0 0 0\n2 1 0 0\n3 1 0 0 0 0\n");
  expect_error<csd::ParseError>([&] { csd::read_dump(tf2.path(), [](const csd::DumpFrame &) {}); },
                                {tf2.path() + ":11:", "4 numbers", "6 columns"});
}

TEST(Dump, NeedsTimeAndObstacle) {
  TempFile tf("ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n2\nITEM: BOX BOUNDS ff ff pp\n0 1\n0 1\n0 "
              "1\nITEM: ATOMS id type x y fx fy\n1 1 0 0 0 0\n2 3 0 1 0 0\n");
  csd::DumpSeriesOptions o;
  expect_error<csd::InputError>([&] { csd::dump_series({tf.path()}, o); }, {"--obstacle-type"});
  o.obstacle_types = {3};
  expect_error<csd::ParseError>([&] { csd::dump_series({tf.path()}, o); },
                                {tf.path() + ":1:", "--dt"});
  o.dt = 0.001;
  EXPECT_EQ(csd::dump_series({tf.path()}, o).rows(), 1u);
}

TEST(Dump, NotADump) {
  TempFile tf("hello\n");
  expect_error<csd::ParseError>([&] { csd::read_dump(tf.path(), [](const csd::DumpFrame &) {}); },
                                {":1:", "ITEM:"});
}

// in.silo_small has three runs: 30000 settling steps, then 2 x 150000 after the opening.
TEST(Log, RealLammpsLog) {
  const auto log = csd::read_log(data("log.lammps"));
  ASSERT_EQ(log.runs.size(), 3u);
  EXPECT_EQ(log.runs[0].steps, 30000);
  EXPECT_EQ(log.runs[1].steps, 150000);
  EXPECT_EQ(log.runs[0].atoms, 499);
  EXPECT_EQ(log.runs[1].atoms, 340);
  EXPECT_EQ(log.runs[1].procs, 1);
  EXPECT_GT(log.runs[1].loop_seconds, 0);
  EXPECT_EQ(log.runs[1].thermo.columns,
            (std::vector<std::string>{"Step", "Time", "Atoms", "KinEng"}));
  EXPECT_EQ(log.runs[1].thermo.rows(), 150000u / 5000 + 1);
  EXPECT_EQ(log.runs[1].thermo.at(0, 1), 6.0);
  for (const auto &run : log.runs) {
    ASSERT_EQ(run.timing.size(), 6u);
    EXPECT_EQ(run.timing[0].section, "Pair");
    EXPECT_EQ(run.timing[5].section, "Other");
    double pct = 0, secs = 0;
    for (const auto &t : run.timing) {
      pct += t.percent;
      secs += t.avg;
    }
    EXPECT_NEAR(pct, 100.0, 0.1); // LAMMPS rounds each share to 0.01 %
    EXPECT_NEAR(secs, run.loop_seconds, 0.01 * run.loop_seconds + 1e-4);
  }
  ASSERT_TRUE(log.total_wall_seconds.has_value());
  const auto text = slurp(data("log.lammps"));
  EXPECT_NE(text.find("Total wall time"), std::string::npos);
}

TEST(Log, UnfinishedRun) {
  TempFile tf("LAMMPS (29 Sep 2021)\nPer MPI rank memory allocation (min/avg/max) = 1 | 1 | 1 "
              "Mbytes\nStep Temp\n0 1.0\n10 1.1\n");
  expect_error<csd::ParseError>([&] { csd::read_log(tf.path()); }, {tf.path(), "no finished run"});
}

TEST(Log, TruncatedThermoRow) {
  TempFile tf("Per MPI rank memory allocation (min/avg/max) = 1 | 1 | 1 Mbytes\nStep Temp Press\n0 "
              "1.0 2.0\n10 1.1\nLoop time of 1 on 1 procs for 10 steps with 5 atoms\n");
  expect_error<csd::ParseError>([&] { csd::read_log(tf.path()); }, {":4:", "2 numbers"});
}

// The fuzzer's find (CI, session 7): sscanf reads "inf", "nan" and overflowing times.
TEST(Log, NonFiniteLoopTime) {
  for (const char *secs : {"inf", "nan", "1e999", "-1"}) {
    TempFile tf(std::string("Per MPI rank memory allocation (min/avg/max) = 1 | 1 | 1 Mbytes\n"
                            "Step Temp\n0 1.0\nLoop time of ") +
                secs + " on 1 procs for 10 steps with 5 atoms\n");
    expect_error<csd::ParseError>([&] { csd::read_log(tf.path()); }, {":4:", "not a finite"});
  }
}

TEST(Log, WallPerTimeOverflow) {
  TempFile tf("Per MPI rank memory allocation (min/avg/max) = 1 | 1 | 1 Mbytes\nStep Temp\n0 1.0\n"
              "Loop time of 1e300 on 1 procs for 1 steps with 5 atoms\n");
  const csd::LogFile log = csd::read_log(tf.path());
  EXPECT_DOUBLE_EQ(csd::wall_per_time(log, 1.0), 1e300);
  expect_error<csd::InputError>([&] { csd::wall_per_time(log, 1e-10); }, {"overflows"});
}

// in.silo's log ends with a `run 0`: the default run is the last one that took steps.
TEST(Log, WallPerTimeSkipsATrailingRunOfNoSteps) {
  const std::string head = "Per MPI rank memory allocation (min/avg/max) = 1 | 1 | 1 Mbytes\n";
  TempFile tf(head + "Step Temp\n0 1.0\nLoop time of 8 on 1 procs for 4 steps with 5 atoms\n" +
              head + "Step Temp\n4 1.0\nLoop time of 0 on 1 procs for 0 steps with 5 atoms\n");
  const csd::LogFile log = csd::read_log(tf.path());
  ASSERT_EQ(log.runs.size(), 2u);
  EXPECT_DOUBLE_EQ(csd::wall_per_time(log, 0.5), 4.0); // 8 s / (4 steps x 0.5)
  expect_error<csd::InputError>([&] { csd::wall_per_time(log, 0.5, 1); },
                                {"run 1", "no steps", "--log-run"});
}
