// Per-run and per-shape tables: round trips, SI conversion, the Table I layout, bad tables.
#include "csd/table.h"
#include "helpers.h"

#include <gtest/gtest.h>

#include <iomanip>

#include <cmath>
#include <sstream>

using csdtest::expect_error;
using csdtest::TempFile;

namespace {
csd::RunRow sample(const char *shape, double W, double L, double Q, double dfdt) {
  csd::RunRow r;
  r.source = std::string("runs/") + shape + ",1"; // a comma forces CSV quoting
  r.meta = {shape, W, L, 3, 1900};
  r.tmin = 5;
  r.tmax = 55.5;
  r.n = 1000;
  r.Q = Q;
  r.Q_err = 0.01 * Q;
  r.Q_err_ols = 0.001 * Q;
  r.r_M = 0.999;
  r.dFdt = -dfdt;
  r.dFdt_err = 0.2 * dfdt;
  r.dFdt_err_ols = 0.02 * dfdt;
  r.r_F = -0.7;
  r.end_reason = "clog: no outflow for 5 after t = 55.5, 1300 grains left";
  r.clogged = true;
  return r;
}
} // namespace

TEST(Table, CsvRoundTrip) {
  const std::vector<csd::RunRow> rows = {sample("circle", 6, 3, 20, 3.7),
                                         sample("none", 6, 0, 25, 0)};
  std::ostringstream os;
  csd::write_runs_csv(os, rows, {});
  TempFile tf(os.str(), ".csv");
  const auto back = csd::read_runs(tf.path());
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(back[0].source, rows[0].source);
  EXPECT_EQ(back[0].meta.shape, "circle");
  EXPECT_EQ(back[0].meta.W, 6);
  EXPECT_EQ(back[0].meta.seed, 3);
  EXPECT_EQ(back[0].meta.ngrains, 1900);
  EXPECT_TRUE(back[0].clogged);
  EXPECT_NEAR(back[0].dFdt, -3.7, 1e-9);
  EXPECT_NEAR(back[0].dFdt_err, 0.74, 1e-9);
  EXPECT_NEAR(back[0].Q_mass(), 20 * csd::kGrainMass, 1e-9);
  EXPECT_EQ(back[0].end_reason, rows[0].end_reason);
  EXPECT_EQ(back[1].meta.shape, "none");
}

TEST(Table, JsonRoundTripAndSi) {
  const auto r = sample("triangle", 4, 2, 10, 1.5);
  csd::Units si;
  si.si = true;
  const auto j = csd::run_json(r, si);
  // Paper units: d = 6.35 mm, rho = 7950 kg/m^3, g = 9.8 m/s^2 -> sqrt(d/g) = 25.455 ms,
  // rho d^3 = 2.03559 g.
  const double tau = std::sqrt(6.35e-3 / 9.8), mass = 7950 * std::pow(6.35e-3, 3);
  EXPECT_NEAR(tau, 0.025455, 1e-6);
  EXPECT_NEAR(j["Q_mass"].get<double>(), 10 * csd::kGrainMass * mass / tau, 1e-9);
  EXPECT_NEAR(j["dFdt"].get<double>(), -1.5 * mass * 9.8 / tau, 1e-9);
  EXPECT_NEAR(j["W"].get<double>(), 4 * 6.35e-3, 1e-12);
  EXPECT_EQ(j["unit_dFdt"], "N/s");
  TempFile si_file(j.dump(), ".json");
  expect_error<csd::ParseError>([&] { csd::read_runs(si_file.path()); }, {"SI units"});
  TempFile tf(csd::run_json(r, {}).dump(), ".json");
  const auto back = csd::read_runs(tf.path());
  ASSERT_EQ(back.size(), 1u);
  EXPECT_NEAR(back[0].Q, 10, 1e-12);
}

// What csd fit, table, plot, beverloo and replicas read: a CSV and a {"runs": [...]} JSON
// file (runs_json, as `csd run --json` of several files writes) together, in the order given.
TEST(Table, ReadAllRunsKeepsTheFilesOrder) {
  std::ostringstream os;
  csd::write_runs_csv(os, {sample("circle", 6, 3, 20, 3.7)}, {});
  TempFile csv(os.str(), ".csv");
  TempFile json(
      csd::runs_json({sample("bar8", 4, 2, 10, 1.5), sample("none", 6, 0, 25, 0)}, {}).dump(),
      ".json");
  const auto rows = csd::read_all_runs({json.path(), csv.path()});
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0].meta.shape, "bar8");
  EXPECT_EQ(rows[1].meta.shape, "none");
  EXPECT_EQ(rows[2].meta.shape, "circle");
  EXPECT_NEAR(rows[2].Q, 20, 1e-12);
}

TEST(Table, ShapeMarkdownFollowsTableI) {
  std::vector<csd::RunRow> rows;
  for (double q : {10.0, 20.0, 30.0})
    rows.push_back(sample("itriangle", 6, 3, q, 0.377 * q * csd::kGrainMass));
  const auto fits = csd::fit_by_shape(rows);
  std::ostringstream os;
  csd::write_shapes_markdown(os, fits);
  const std::string md = os.str();
  EXPECT_NE(md.find("| Shape | Experiment (paper) | Simulation (paper) | This work | runs | "
                    "(this - sim.)/sigma | (this - exp.)/sigma |"),
            std::string::npos);
  // exactly the paper's simulation value: 0 sigma from it; (0.377 - 0.355)/hypot(e, 0.003)
  const double e = fits[0].origin.slope_err;
  std::ostringstream row;
  row << std::setprecision(2) << "| Inverted triangle | 0.355 ± 0.003 | 0.377 ± 0.014 | 0.377 ± "
      << e << " | 3 | 0.0 | " << std::fixed << std::setprecision(1) << 0.022 / std::hypot(e, 0.003)
      << " |";
  EXPECT_NE(md.find(row.str()), std::string::npos) << md << "\n" << row.str();
  EXPECT_NE(md.find("| Bar (long $10d$ width) | - | 0.373 ± 0.011 | - | 0 | - | - |"),
            std::string::npos)
      << md;
  const auto j = csd::shapes_json(fits);
  EXPECT_NEAR(j["itriangle"]["csd"].get<double>(), 0.377, 1e-9);
  EXPECT_TRUE(j["itriangle"].contains("csd_err"));
  EXPECT_EQ(j["itriangle"]["runs"].size(), 3u);
}

// A run that clogged 4 time units after the opening (41.2 grains in its window) with a steep
// start-up slope is left out of the fit and listed; with --min-grains 0 it pulls C_SD away.
TEST(Table, ShortClogWindowIsLeftOutAndListed) {
  std::vector<csd::RunRow> rows;
  for (double q : {10.0, 11.0, 12.0})
    rows.push_back(sample("circle", 6, 3, q, 0.36 * q * csd::kGrainMass)); // 505-606 grains
  csd::RunRow clog = sample("circle", 6, 1.6, 10.3, 10.0);
  clog.source = "runs/clogged";
  clog.tmin = 1, clog.tmax = 5, clog.clogged = true;
  clog.dFdt_err = 0.5; // 5 % "errors": it would dominate the fit
  rows.push_back(clog);
  const auto fits = csd::fit_by_shape(rows);
  ASSERT_EQ(fits.size(), 1u);
  EXPECT_NEAR(fits[0].origin.slope, 0.36, 1e-9);
  EXPECT_EQ(fits[0].sources.size(), 3u);
  ASSERT_EQ(fits[0].excluded.size(), 1u);
  EXPECT_EQ(fits[0].excluded[0].source, "runs/clogged");
  EXPECT_EQ(fits[0].excluded[0].reason,
            "its window (t = 1 .. 5) discharged about 41 grains, fewer than 200 (clogged)");
  const auto j = csd::shapes_json(fits);
  EXPECT_EQ(j["circle"]["excluded"].size(), 1u);
  std::ostringstream csv;
  csd::write_shapes_csv(csv, fits);
  EXPECT_EQ(csv.str().substr(0, csv.str().find('\n')),
            "shape,csd,csd_err,runs,excluded,csd_err_stat,chi2,ndof,free_intercept,"
            "free_intercept_err,free_slope,free_slope_err");
  EXPECT_NE(csv.str().find("\ncircle,0.36,"), std::string::npos) << csv.str();
  EXPECT_NE(csv.str().find(",3,1,"), std::string::npos) << csv.str();
  const auto all = csd::fit_by_shape(rows, 1.0, csd::FitSelection{0.0});
  EXPECT_EQ(all[0].sources.size(), 4u);
  EXPECT_GT(all[0].origin.slope, 0.5) << "the clogged run should have pulled C_SD up";
  // every run left out: no value, and the Markdown table says so
  const auto none = csd::fit_by_shape({clog});
  EXPECT_TRUE(none[0].sources.empty());
  std::ostringstream md;
  csd::write_shapes_markdown(md, none);
  EXPECT_NE(md.str().find("| Circle | 0.353 ± 0.005 | 0.361 ± 0.0097 | - | 0 | - | - |"),
            std::string::npos)
      << md.str();
}

TEST(Table, ShapesBeyondThePaperFollowTableI) {
  std::vector<csd::RunRow> rows;
  for (double q : {10.0, 20.0, 30.0})
    for (const char *shape : {"diamond", "bar12", "bar4", "square"})
      rows.push_back(sample(shape, 6, 3, q, 0.31 * q * csd::kGrainMass));
  rows.push_back(sample("circle", 6, 3, 10.0, 0.36 * 10.0 * csd::kGrainMass));
  std::ostringstream os;
  csd::write_shapes_markdown(os, csd::fit_by_shape(rows));
  const std::string md = os.str();
  const auto diamond = md.find("| Diamond ($8d$) (not in the paper) | - | - | 0.31 ± ");
  EXPECT_NE(diamond, std::string::npos) << md;
  EXPECT_GT(diamond, md.find("| Bar (long $10d$ width) |")) << "after the paper's rows";
  // beyond the paper: the bars by width (4 before 12, not by name), then the others by name
  const auto bar4 = md.find("| Bar ($4d$ width) (not"), bar12 = md.find("| Bar ($12d$ width) (not"),
             square = md.find("| Square ($8d$) (not");
  ASSERT_NE(bar4, std::string::npos) << md;
  EXPECT_GT(bar4, md.find("| Bar (long $10d$ width) |"));
  EXPECT_LT(bar4, bar12);
  EXPECT_LT(bar12, diamond);
  EXPECT_LT(diamond, square);
  EXPECT_THROW(csd::check_shape("hexagon"), csd::InputError);
  EXPECT_NO_THROW(csd::check_shape("square"));
  EXPECT_EQ(csd::bar_width("bar12"), 12.0);
  EXPECT_EQ(csd::bar_width("bar4"), 4.0);
  EXPECT_FALSE(csd::bar_width("bar"));
  EXPECT_FALSE(csd::bar_width("barx"));
  EXPECT_FALSE(csd::bar_width("circle"));
  ASSERT_TRUE(csd::paper_csd("itriangle"));
  EXPECT_EQ(csd::paper_csd("itriangle")->simulation_err, 0.014);
  EXPECT_EQ(csd::paper_csd("itriangle")->experiment, 0.355);
  EXPECT_FALSE(csd::paper_csd("square"));
}

TEST(Table, BadTables) {
  TempFile short_row("source,shape,tmin,tmax,Q,Q_err,dFdt,dFdt_err\na,circle,1,2,3\n", ".csv");
  expect_error<csd::ParseError>([&] { csd::read_runs(short_row.path()); },
                                {short_row.path() + ":2:", "5 fields", "header 8"});
  TempFile no_q("source,shape,tmin,tmax\na,circle,1,2\n", ".csv");
  expect_error<csd::ParseError>([&] { csd::read_runs(no_q.path()); }, {"lacks a field"});
  TempFile bad_shape("source,shape,tmin,tmax,Q,Q_err,dFdt,dFdt_err\na,hexagon,1,2,3,1,1,1\n",
                     ".csv");
  expect_error<csd::ParseError>([&] { csd::read_runs(bad_shape.path()); },
                                {bad_shape.path() + ":2: ", "Unknown shape 'hexagon'"});
  TempFile nan("source,shape,tmin,tmax,Q,Q_err,dFdt,dFdt_err\na,circle,1,2,nan,1,1,1\n", ".csv");
  expect_error<csd::ParseError>([&] { csd::read_runs(nan.path()); }, {":2:", "not finite"});
}

// A CSV read as text: columns found by name, cells kept as written (quoted commas too),
// numbers parsed on request, and the errors name the file, the line and what is there.
TEST(CsvTable, ReadsCellsByColumnName) {
  TempFile f("run,kn,tout\r\nkn2e5,2e5,0.05\n\n\"a,b\",2e8,0.1\n", ".csv");
  const csd::CsvTable t = csd::read_csv(f.path());
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_EQ(t.column("kn"), 1u);
  EXPECT_EQ(t.rows[0][t.column("kn")], "2e5");
  EXPECT_EQ(t.rows[0][t.column("tout")], "0.05"); // the header's '\r' is gone
  EXPECT_EQ(t.rows[1][0], "a,b");
  EXPECT_EQ(t.lines[1], 4u); // the blank line counts
  EXPECT_DOUBLE_EQ(t.number(1, t.column("kn")), 2e8);
  expect_error<csd::ParseError>([&] { t.column("window"); },
                                {"no column 'window'", "run, kn, tout"});
  expect_error<csd::ParseError>([&] { t.number(1, 0); }, {f.path(), "4"});
  TempFile bad("a,b\n1,2,3\n", ".csv");
  expect_error<csd::ParseError>([&] { csd::read_csv(bad.path()); }, {":2", "3 cells", "header 2"});
  TempFile empty("", ".csv");
  expect_error<csd::ParseError>([&] { csd::read_csv(empty.path()); }, {"no header"});
}
