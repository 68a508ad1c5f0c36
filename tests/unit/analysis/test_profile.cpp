// Averages of fix ave/time vector tables, the exit fit recovering the self-similar forms of
// Janda et al. (2012) from exact profiles, and what the load and vs-L figures draw.
#include "csd/errors.h"
#include "csd/plot.h"
#include "csd/profile.h"
#include "csd/shapes.h"
#include "helpers.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iterator>
#include <map>
#include <set>
#include <sstream>

namespace {

// A vector-mode table: for each step, one row per cell (x, phi, vy, grains) from f(step, x).
template <class F> csd::Table exit_table(const std::vector<double> &steps, int cells, F f) {
  csd::Table t;
  t.columns = {"TimeStep", "Row", "c_ex[1]", "c_ex[2]", "c_ex[3]", "c_ex[4]"};
  for (double s : steps)
    for (int r = 0; r < cells; ++r) {
      const double x = 17.0 + 6.0 * ((r + 0.5) / cells - 0.5);
      const auto v = f(s, x);
      for (double c : {s, r + 1.0, x, v[0], v[1], 3.0})
        t.values.push_back(c);
      t.lines.push_back(t.lines.size() + 3);
    }
  return t;
}

} // namespace

TEST(Profile, AverageTakesTheMeanOfEachRowOverTheChosenSteps) {
  const auto t = exit_table({100, 200, 300}, 4, [](double s, double x) {
    return std::vector<double>{s / 100.0, x * s};
  });
  const auto p = csd::average_profile(t, 150, 300, "t");
  EXPECT_EQ(p.steps, 2u);
  ASSERT_EQ(p.rows.size(), 4u);
  ASSERT_EQ(p.columns.size(), 4u);
  EXPECT_DOUBLE_EQ(p.rows[0][1], 2.5);                  // phi: mean of 2 and 3
  EXPECT_DOUBLE_EQ(p.rows[3][2], p.rows[3][0] * 250.0); // vy: x times the mean step
  EXPECT_THROW(csd::average_profile(t, 400, 500, "t"), csd::InputError);
}

TEST(Profile, ExitFitRecoversNuAndTheCentreValues) {
  const double W = 6.0, nu = 2.3, phi0 = 0.8, v0 = -1.7;
  const auto t = exit_table({100, 200}, 12, [&](double, double x) {
    const double w = 1.0 - std::pow(2.0 * (x - 17.0) / W, 2);
    return std::vector<double>{phi0 * std::pow(w, 1.0 / nu), v0 * std::sqrt(w)};
  });
  const auto f = csd::fit_exit(csd::average_profile(t, 0, 1e9, "t"), 17.0, W);
  EXPECT_NEAR(f.nu, nu, 1e-10);
  EXPECT_NEAR(f.phi0, phi0, 1e-12);
  EXPECT_NEAR(f.v0, v0, 1e-12);
  EXPECT_NEAR(f.v_rms, 0.0, 1e-12);
  EXPECT_NEAR(f.phi_rms, 0.0, 1e-12);
  ASSERT_EQ(f.xi.size(), 12u);
  EXPECT_NEAR(f.xi[0], -11.0 / 12.0, 1e-12);
  std::ostringstream md;
  csd::write_exit(md, f, false);
  EXPECT_NE(md.str().find("nu = 2.3"), std::string::npos) << md.str();
}

// The load figure plots the normal and tangential columns (per bin, or per obstacle grain when
// the file has the grain count), not their neighbours: checked by evaluating what the script
// plots against the profile it was given.
TEST(Profile, LoadFigurePlotsTheNormalAndTangentialColumns) {
  csd::Profile p;
  p.columns = {"c_p[1]", "c_p[2]", "c_p[3]", "c_p[4]", "c_p[5]",
               "c_p[6]", "c_p[7]", "c_p[8]", "c_p[9]"};
  // s x y fn ft fx fy contacts grains: distinct values, so a wrong column shows
  p.rows = {{0.0, 17, 6, -4.0, 1.0, 0.5, -3.5, 2, 2}, {1.0, 18, 6, -9.0, 3.0, 1.5, -8.5, 3, 3}};
  csd::PlotOptions opt;
  opt.outdir = ::testing::TempDir();
  opt.run = false;
  for (bool grains : {true, false}) {
    auto q = p;
    if (!grains) {
      q.columns.pop_back();
      for (auto &r : q.rows)
        r.pop_back();
    }
    csd::plot_profiles({"x"}, {q}, "loadfig", opt);
    std::ifstream gp(opt.outdir + "/loadfig.gp"), dat(opt.outdir + "/loadfig.0.dat");
    const std::string script((std::istreambuf_iterator<char>(gp)), {});
    std::string line;
    std::getline(dat, line); // header
    std::vector<std::vector<double>> cols;
    while (std::getline(dat, line)) {
      std::istringstream in(line);
      cols.emplace_back(std::istream_iterator<double>(in), std::istream_iterator<double>());
    }
    ASSERT_EQ(cols.size(), 2u);
    // gnuplot's $k is cols[i][k - 1]
    const std::string fn = grains ? "u 1:($5/$10)" : "u 1:5",
                      ft = grains ? "u 1:($6/$10)" : "u 1:6";
    EXPECT_NE(script.find(fn), std::string::npos) << script;
    EXPECT_NE(script.find(ft), std::string::npos) << script;
    for (std::size_t i = 0; i < 2; ++i) {
      const double per = grains ? cols[i][9] : 1.0;
      EXPECT_EQ(cols[i][4] / per, p.rows[i][3] / (grains ? p.rows[i][8] : 1.0)); // fn
      EXPECT_EQ(cols[i][5] / per, p.rows[i][4] / (grains ? p.rows[i][8] : 1.0)); // ft
    }
  }
}

// The Q, |dF/dt| against L figure draws the runs the C_SD fit uses: a run that clogged with 40
// grains in its window is not in the data file, the steady ones are.
TEST(Plot, VsLLeavesOutTheRunsTheFitLeavesOut) {
  std::vector<csd::RunRow> runs(3);
  for (std::size_t i = 0; i < runs.size(); ++i) {
    runs[i].meta = {"circle", 6, 4.0 + 4.0 * static_cast<double>(i), 1};
    runs[i].Q = 10, runs[i].Q_err = 0.1, runs[i].dFdt = -2, runs[i].dFdt_err = 0.1;
    runs[i].tmin = 0, runs[i].tmax = 100;
  }
  runs[0].tmax = 4; // 40 grains: clogged at once
  csd::PlotOptions opt;
  opt.outdir = ::testing::TempDir();
  opt.run = false;
  csd::plot_vs_L(runs, "vsl", opt);
  std::ifstream dat(opt.outdir + "/vsl_circle.dat");
  std::vector<double> L;
  for (std::string line; std::getline(dat, line);)
    if (!line.empty() && line[0] != '#') L.push_back(std::stod(line));
  EXPECT_EQ(L, (std::vector<double>{8.0, 12.0}));
  csd::plot_vs_L(runs, "vsl", opt, csd::FitSelection{0.0});
  std::ifstream all(opt.outdir + "/vsl_circle.dat");
  int n = 0;
  for (std::string line; std::getline(all, line);)
    n += !line.empty() && line[0] != '#';
  EXPECT_EQ(n, 3);
  // every run left out: no figure (a sweep of short runs still gets its tables), not an error;
  // no obstacle run at all is one
  EXPECT_TRUE(csd::plot_vs_L(runs, "vsl", opt, csd::FitSelection{5000.0}).empty());
  for (auto &r : runs)
    r.meta.shape = "none";
  EXPECT_THROW(csd::plot_vs_L(runs, "vsl", opt), csd::AnalysisError);
}

// The C_SD-against-bar-width figure fits each W's bars and all runs together: bars 4 d and 8 d
// at W = 6 d with |dF/dt| / (g Q_mass) = 0.2 and 0.4, bar 8 d at W = 10 d with 0.5, a circle
// (not a bar) that must not appear; the paper's point is bar8's simulation value.
TEST(Plot, VsWidthFitsTheBarsPerExitWidth) {
  auto run = [](const std::string &shape, double W, double ratio, double L) {
    csd::RunRow r;
    r.meta = {shape, W, L, 1};
    r.Q = 10 + L, r.Q_err = 0.1, r.tmin = 0, r.tmax = 100;
    r.dFdt = -ratio * r.Q_mass(), r.dFdt_err = 0.01;
    return r;
  };
  const std::vector<csd::RunRow> runs = {run("bar4", 6, 0.2, 4),  run("bar4", 6, 0.2, 8),
                                         run("bar8", 6, 0.4, 4),  run("bar8", 6, 0.4, 8),
                                         run("bar8", 10, 0.5, 4), run("circle", 6, 0.9, 4)};
  csd::PlotOptions opt;
  opt.outdir = ::testing::TempDir();
  opt.run = false;
  ASSERT_FALSE(csd::plot_vs_width(runs, 1.0, "width", opt).empty());
  std::ifstream dat(opt.outdir + "/width.dat");
  std::map<std::string, std::vector<std::pair<double, double>>> blocks;
  std::string block;
  for (std::string line; std::getline(dat, line);) {
    if (line.rfind("# ", 0) == 0)
      block = line.substr(2);
    else if (!line.empty()) {
      std::istringstream in(line);
      double w, c, e;
      in >> w >> c >> e;
      blocks[block].emplace_back(w, c);
    }
  }
  ASSERT_EQ(blocks["W = 6 d"].size(), 2u);
  EXPECT_EQ(blocks["W = 6 d"][0].first, 4.0);
  EXPECT_NEAR(blocks["W = 6 d"][0].second, 0.2, 1e-9);
  EXPECT_NEAR(blocks["W = 6 d"][1].second, 0.4, 1e-9);
  ASSERT_EQ(blocks["W = 10 d"].size(), 1u);
  EXPECT_NEAR(blocks["W = 10 d"][0].second, 0.5, 1e-9);
  ASSERT_EQ(blocks["all W"].size(), 2u); // bar8 over both W lies between 0.4 and 0.5
  EXPECT_GT(blocks["all W"][1].second, 0.4);
  EXPECT_LT(blocks["all W"][1].second, 0.5);
  ASSERT_EQ(blocks["paper (simulation)"].size(), 1u);
  EXPECT_EQ(blocks["paper (simulation)"][0], (std::pair<double, double>{8.0, 0.324}));
  // one bar width only: no figure
  EXPECT_TRUE(csd::plot_vs_width({runs[2], runs[3]}, 1.0, "width1", opt).empty());
}

// Every shape of the |dF/dt| against Q figure has its own colour and point shape (gnuplot's
// default line types repeat their colours after 8, so bar10 and ellipse2 used to share one).
TEST(Plot, CsdFigureGivesEveryShapeItsOwnColour) {
  std::vector<csd::RunRow> runs;
  std::size_t n = 0; // every shape with an obstacle
  for (const auto &shape : csd::shapes().shapes) {
    if (shape.style == "none") continue;
    ++n;
    for (int k = 0; k < 2; ++k) {
      csd::RunRow r;
      r.source = shape.name + std::to_string(k);
      r.meta = {shape.name, 6, 8.0 + k, 1};
      r.Q = 10 + k, r.Q_err = 0.1, r.dFdt = -2 - k, r.dFdt_err = 0.1, r.tmin = 0, r.tmax = 100;
      runs.push_back(r);
    }
  }
  ASSERT_GT(n, 8u) << "more shapes than gnuplot's 8 default colours";
  csd::PlotOptions opt;
  opt.outdir = ::testing::TempDir();
  opt.run = false;
  csd::plot_csd(runs, csd::fit_by_shape(runs), 1.0, "colours", opt);
  std::ifstream gp(opt.outdir + "/colours.gp");
  const std::string script((std::istreambuf_iterator<char>(gp)), std::istreambuf_iterator<char>());
  std::set<std::string> colours, points;
  for (std::size_t p = script.find("xyerrorbars lc rgb '"); p != std::string::npos;
       p = script.find("xyerrorbars lc rgb '", p + 1)) {
    colours.insert(script.substr(p + 20, 7));
    const std::size_t q = script.find(" t '", p); // "' pt N" between the colour and the title
    points.insert(script.substr(p + 27, q - p - 27));
  }
  EXPECT_EQ(colours.size(), n) << script;
  EXPECT_EQ(points.size(), n) << script;
}

// Per-run C_SD against L: one data block per exit width holding each run's |dF/dt| / (g Q_mass),
// and the chosen model's line for each width (here 0.3 + 0.01 (L - 7.9), found exactly).
TEST(Plot, CsdAgainstLDrawsTheRunsAndTheModel) {
  std::vector<csd::RunRow> runs;
  for (double L = 2; L <= 14; L += 2) {
    csd::RunRow r;
    r.source = "c" + std::to_string(L);
    r.meta = {"circle", 6, L, 1};
    r.Q = 10, r.Q_err = 1e-3, r.tmin = 0, r.tmax = 100;
    r.dFdt = -(0.3 + 0.01 * (L - 7.9)) * r.Q_mass(), r.dFdt_err = 0.01 * r.Q_mass();
    runs.push_back(r);
  }
  csd::PlotOptions opt;
  opt.outdir = ::testing::TempDir();
  opt.run = false;
  csd::plot_csd_vs_L(runs, csd::fit_by_shape(runs), 1.0, "cl", opt);
  std::ifstream dat(opt.outdir + "/cl_circle.dat");
  std::vector<double> c;
  for (std::string line; std::getline(dat, line);)
    if (!line.empty() && line[0] != '#') {
      std::istringstream in(line);
      double L, v, e;
      in >> L >> v >> e;
      c.push_back(v - (0.3 + 0.01 * (L - 7.9)));
    }
  ASSERT_EQ(c.size(), 7u);
  for (double d : c)
    EXPECT_NEAR(d, 0, 1e-12);
  std::ifstream gp(opt.outdir + "/cl_circle.gp");
  const std::string script((std::istreambuf_iterator<char>(gp)), std::istreambuf_iterator<char>());
  EXPECT_NE(script.find("L trend model"), std::string::npos) << script;
  EXPECT_NE(script.find("0.3+(0.01"), std::string::npos) << script;
}

// The error figures: one data set per curve (gnuplot's index), the stiff curves thick and dashed,
// the target as a line, titles as they are (no enhanced-text subscripts); none without points.
TEST(Plot, ErrorFiguresWriteOneDataSetPerCurve) {
  csd::PlotOptions opt;
  opt.outdir = ::testing::TempDir();
  opt.run = false;
  const auto read = [&](const std::string &name) {
    std::ifstream in(opt.outdir + "/" + name);
    return std::string((std::istreambuf_iterator<char>(in)), {});
  };
  const std::vector<csd::Curve> soft = {{"bar_10 (kn = 2e5)", {0.1, 0.2}, {0.03, 0.02}}},
                                stiff = {{"circle (kn = 2e8)", {1.5}, {0.004}}};
  csd::plot_error_vs_core(soft, stiff, 0.01, "evc", opt);
  EXPECT_EQ(read("evc.dat"),
            "# bar_10 (kn = 2e5)\n0.1 0.03\n0.2 0.02\n\n\n# circle (kn = 2e8)\n1.5 0.004\n\n\n");
  const std::string gp = read("evc.gp");
  EXPECT_NE(gp.find("'evc.dat' index 0 u 1:2 w lp t 'bar_10 (kn = 2e5)' noenhanced, '' index 1 "
                    "u 1:2 w lp lw 2 dt 2 t 'circle (kn = 2e8)' noenhanced, 0.01 w l lc rgb "
                    "'black' dt 3 t '+-0.01' noenhanced"),
            std::string::npos)
      << gp;
  const std::vector<csd::Curve> runs = {{"kn2e5", {14.45, 28.95}, {0.569, 19.1}},
                                        {"it's", {15.3}, {2.25}}};
  const auto files = csd::plot_error_vs_span(runs, "evs", opt);
  ASSERT_EQ(files.size(), 1u); // the script only: gnuplot not run
  EXPECT_EQ(read("evs.dat"), "# kn2e5\n14.45 0.569\n28.95 19.1\n\n\n# it's\n15.3 2.25\n\n\n");
  EXPECT_NE(read("evs.gp").find("'' index 1 u 1:2 w lp t 'it''s' noenhanced"), std::string::npos);
  EXPECT_TRUE(csd::plot_error_vs_span({{"empty", {}, {}}}, "none", opt).empty());
  csdtest::expect_error<csd::AnalysisError>(
      [&] {
        csd::plot_error_vs_span({{"odd", {1, 2}, {1}}}, "odd", opt);
      },
      {"'odd'", "2 x values but 1 y values"});
}
