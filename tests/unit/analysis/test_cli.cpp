// The csd binary as a user runs it: JSON on stdout, messages on stderr, exit status.
#include "csd/packing.h"
#include "csd/table.h"
#include "helpers.h"

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <regex>
#include <sstream>
#include <sys/wait.h>

using csdtest::data;
using csdtest::TempFile;
using nlohmann::json;

namespace {

struct Result {
  int status;
  std::string out;
};

// Runs `csd ARGS`, stderr merged into the output when merge_err.
Result run_csd(const std::string &args, bool merge_err = false) {
  const std::string cmd =
      std::string(CSD_BIN) + " " + args + (merge_err ? " 2>&1" : " 2>/dev/null");
  FILE *p = popen(cmd.c_str(), "r");
  std::string out;
  std::array<char, 4096> buf{};
  std::size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), p)) > 0)
    out.append(buf.data(), n);
  const int st = pclose(p);
  return {WIFEXITED(st) ? WEXITSTATUS(st) : -1, out};
}

} // namespace

TEST(Cli, HelpShowsUnitsAndSubcommands) {
  const auto r = run_csd("--help");
  EXPECT_EQ(r.status, 0);
  for (const char *s : {"run", "fit", "table", "plot", "convergence", "stability", "sqrt(d/g)"})
    EXPECT_NE(r.out.find(s), std::string::npos) << s;
  EXPECT_NE(run_csd("run --help").out.find("--mass-per-grain"), std::string::npos);
}

// Q from the real LAMMPS series against a model-free estimate: grains discharged over the
// window divided by its length (the fit and this differ by the count's noise, < 2 %).
TEST(Cli, RunJsonOnRealLammpsSeries) {
  const auto r = run_csd("run " + data("series.txt") + " --json --shape circle --W 5 --L 3.5");
  ASSERT_EQ(r.status, 0) << r.out;
  const auto j = json::parse(r.out);
  for (const char *k : {"Q", "Q_err", "dFdt", "dFdt_err", "tmin", "tmax", "Q_err_ols",
                        "dFdt_err_ols", "r_M", "r_F", "Q_mass"})
    EXPECT_TRUE(j.contains(k)) << k;
  EXPECT_EQ(j["shape"], "circle");
  // series.txt: 0 grains at t = 6, 329 at t = 66 (last line of the file).
  const double tmin = j["tmin"].get<double>(), tmax = j["tmax"].get<double>();
  EXPECT_GE(tmin, 6.0);
  EXPECT_LE(tmax, 66.0);
  EXPECT_NEAR(j["Q"].get<double>(), 329.0 / 60.0, 0.02 * 329.0 / 60.0);
  EXPECT_NEAR(j["Q_mass"].get<double>(), j["Q"].get<double>() * 0.5235987755982988, 1e-9);
  EXPECT_LT(j["dFdt"].get<double>(), 0); // the load decreases
  // The correlated force noise: the honest error is several times the naive one.
  EXPECT_GT(j["dFdt_err"].get<double>(), 3 * j["dFdt_err_ols"].get<double>());
}

TEST(Cli, RunFromDumpAgreesWithSeries) {
  const auto a =
      json::parse(run_csd("run " + data("series.txt") + " --json --tmin 10 --tmax 60").out);
  const auto r = run_csd("run --dump " + data("dump.txt.gz") +
                         " --exit-y 0 --obstacle-type 3 --grain-type 1 --json --tmin 10 --tmax 60");
  ASSERT_EQ(r.status, 0) << r.out;
  const auto b = json::parse(r.out);
  EXPECT_NEAR(b["Q"].get<double>(), a["Q"].get<double>(), 3 * b["Q_err"].get<double>());
}

TEST(Cli, MalformedInputFailsWithMessage) {
  TempFile tf("# TimeStep v_time f_out[1] f_out[2] f_obs[1] f_obs[2]\n0 0 0 0 0 -5\n50 0.01 1\n");
  const auto r = run_csd("run " + tf.path(), true);
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.out.find(tf.path() + ":3:"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("truncated"), std::string::npos) << r.out;
  const auto c = run_csd("run " + data("series.txt") + " --force f_nope", true);
  EXPECT_NE(c.status, 0);
  EXPECT_NE(c.out.find("no column named 'f_nope'"), std::string::npos) << c.out;
  const auto s = run_csd("run " + data("series.txt") + " --shape hexagon", true);
  EXPECT_EQ(s.status, 2);
  EXPECT_NE(s.out.find("Unknown shape"), std::string::npos) << s.out;
}

// Three synthetic runs on the line |dF/dt| = 0.3 Q_mass, through csv -> csd fit --json.
TEST(Cli, FitJsonGivesCsdPerShape) {
  std::string csv = "source,shape,tmin,tmax,Q,Q_err,dFdt,dFdt_err\n";
  for (double q : {8.0, 12.0, 20.0}) {
    const double dfdt = -0.3 * q * 0.5235987755982988;
    csv += "r" + std::to_string(int(q)) + ",bar8,0,50," + std::to_string(q) + ",0.05," +
           std::to_string(dfdt) + ",0.2\n";
  }
  TempFile tf(csv, ".csv");
  const auto r = run_csd("fit " + tf.path() + " --json");
  ASSERT_EQ(r.status, 0) << r.out;
  const auto j = json::parse(r.out);
  EXPECT_NEAR(j["bar8"]["csd"].get<double>(), 0.3, 1e-5); // std::to_string keeps 6 decimals
  EXPECT_GT(j["bar8"]["csd_err"].get<double>(), 0);
}

TEST(Cli, BeverlooJsonFromNoObstacleRuns) {
  // Q_no = 0.9 (W - 1.5)^(3/2) at W = 4, 6, 10, a circle run that must be ignored
  std::string csv = "source,shape,W,L,tmin,tmax,Q,Q_err,dFdt,dFdt_err\n";
  for (double W : {4.0, 6.0, 10.0}) {
    char line[200];
    std::snprintf(line, sizeof(line), "n%g,none,%g,0,0,100,%.12g,0.1,0,1\n", W, W,
                  0.9 * std::pow(W - 1.5, 1.5));
    csv += line;
  }
  csv += "c6,circle,6,3,0,100,3.0,0.1,-1,0.1\n";
  TempFile tf(csv, ".csv");
  const auto r = run_csd("beverloo " + tf.path() + " --json");
  ASSERT_EQ(r.status, 0) << r.out;
  const auto j = json::parse(r.out);
  EXPECT_NEAR(j["C"].get<double>(), 0.9, 1e-9);
  EXPECT_NEAR(j["k"].get<double>(), 1.5, 1e-9);
  EXPECT_EQ(j["points"].size(), 3u);
  EXPECT_EQ(j["ndof"], 1);
  TempFile only_circle("source,shape,W,L,tmin,tmax,Q,Q_err,dFdt,dFdt_err\nc,circle,6,3,0,9,3,"
                       "0.1,-1,0.1\n",
                       ".csv");
  const auto bad = run_csd("beverloo " + only_circle.path(), true);
  EXPECT_NE(bad.status, 0);
  EXPECT_NE(bad.out.find("No run with shape \"none\""), std::string::npos) << bad.out;
}

// in.silo names the scene in the series' title: csd takes shape, W, L and seed from it, and an
// option that disagrees wins with a warning.
TEST(Cli, SceneComesFromTheSeriesTitle) {
  std::string series = "# Time-averaged data for fix series; SiloCSD scene shape=bar8 W=4 L=3.2 "
                       "seed=7 ngrains=1900 kn=2e5 dt=0.0002 tout=0.1 t0=0\n"
                       "# TimeStep v_time f_out[1] f_out[2] f_obs[1] f_obs[2] f_obs[3] f_obs[4]\n";
  for (int i = 0; i <= 400; ++i) {
    char line[200];
    std::snprintf(line, sizeof(line), "%d %g %d %g 0 %g 0 3\n", 500 * i, 0.1 * i, 2 * i / 3,
                  0.5 * (2 * i / 3), -100.0 + 0.05 * i + ((i * 7919) % 13 - 6) * 0.3);
    series += line;
  }
  TempFile tf(series, ".txt");
  const auto r = run_csd("run " + tf.path() + " --json");
  ASSERT_EQ(r.status, 0) << r.out;
  const auto j = json::parse(r.out);
  EXPECT_EQ(j["shape"], "bar8");
  EXPECT_EQ(j["W"].get<double>(), 4.0);
  EXPECT_EQ(j["L"].get<double>(), 3.2);
  EXPECT_EQ(j["seed"].get<long>(), 7);
  EXPECT_EQ(j["ngrains"].get<long>(), 1900);
  EXPECT_FALSE(j["clogged"].get<bool>()); // the outflow never stops
  const auto w = run_csd("run " + tf.path() + " --L 5 --json", true);
  ASSERT_EQ(w.status, 0) << w.out;
  EXPECT_NE(w.out.find("--L 5 differs from the file's title (L=3.2); using --L"), std::string::npos)
      << w.out;
  // a title without seed: --seed fills it in, with nothing to disagree with
  const std::string noseed = std::regex_replace(series, std::regex(" seed=7"), "");
  TempFile nf(noseed, ".txt");
  const auto n = run_csd("run " + nf.path() + " --seed 9 --json", true);
  ASSERT_EQ(n.status, 0) << n.out;
  EXPECT_EQ(n.out.find("warning"), std::string::npos) << n.out;
  EXPECT_NE(n.out.find("\"seed\": 9"), std::string::npos) << n.out;
  EXPECT_NE(n.out.find("\"shape\": \"bar8\""), std::string::npos) << n.out;
}

// Grains of other sizes: the title's grain_mass is the mass per grain, and with dispersity > 0
// M(t) is the mass column (the count times the mean mass is not the mass that left).
TEST(Cli, GrainMassComesFromTheSeriesTitle) {
  const auto series = [](const std::string &grains) {
    std::string s = "# Time-averaged data for fix series; SiloCSD scene shape=circle W=6 L=6.3 "
                    "seed=7 ngrains=1900 box_w=34 " +
                    grains +
                    " kn=2e5 t0=0\n"
                    "# TimeStep v_time f_out[1] f_out[2] f_obs[1] f_obs[2] f_obs[3] f_obs[4]\n";
    for (int i = 0; i <= 400; ++i) {
      char line[200];
      // the mass column: 0.6 per grain counted, not the title's mean grain mass
      std::snprintf(line, sizeof(line), "%d %g %d %.12g 0 %g 0 3\n", 500 * i, 0.1 * i, 2 * i / 3,
                    0.6 * (2 * i / 3), -100.0 + 0.05 * i + ((i * 7919) % 13 - 6) * 0.3);
      s += line;
    }
    return s;
  };
  const auto run = [](const std::string &text, const std::string &opts) {
    TempFile tf(text, ".txt");
    const auto r = run_csd("run " + tf.path() + " --json" + opts);
    EXPECT_EQ(r.status, 0) << r.out;
    return json::parse(r.out);
  };
  const double m = 0.0654498469497873; // pi/48: grain_d 0.5
  const auto mono = run(series("grain_d=0.5 dispersity=0 grain_mass=0.0654498469497873"), "");
  EXPECT_EQ(mono["mass_per_grain"].get<double>(), m);
  EXPECT_NEAR(mono["Q_mass"].get<double>(), mono["Q"].get<double>() * m, 1e-12);
  const double q = mono["Q"].get<double>(); // grains per time unit, from the count
  const auto poly = run(series("grain_d=1 dispersity=0.2 grain_mass=0.5"), "");
  EXPECT_EQ(poly["mass_per_grain"].get<double>(), 0.5);
  EXPECT_NEAR(poly["Q_mass"].get<double>(), 0.6 * q, 1e-9 * q); // the mass column's slope
  EXPECT_NEAR(poly["Q"].get<double>(), 1.2 * q, 1e-9 * q);      // over the mean mass
  // the options win: the count times --mass-per-grain
  const auto given = run(series("grain_d=1 dispersity=0.2 grain_mass=0.5"),
                         " --count f_out[1] --mass-per-grain 0.7 --mass f_out[2]");
  EXPECT_NEAR(given["Q_mass"].get<double>(), 0.6 * q, 1e-9 * q);
  EXPECT_EQ(given["mass_per_grain"].get<double>(), 0.7);
  // the paper's grains keep pi/6 exactly, whatever digits the title gives
  const auto paper = run(series("grain_d=1 dispersity=0 grain_mass=0.52359877559829882"), "");
  EXPECT_EQ(paper["mass_per_grain"].get<double>(), 0.5235987755982988);
  TempFile bad(series("grain_d=1 dispersity=x grain_mass=0.5"), ".txt");
  const auto b = run_csd("run " + bad.path() + " --json", true);
  EXPECT_NE(b.status, 0);
  EXPECT_NE(b.out.find("dispersity=x"), std::string::npos) << b.out;
}

TEST(Cli, StabilityJson) {
  const auto r = run_csd("stability --model hooke --kn 2e5 --gamma-n 50 --json --dt 5e-5");
  ASSERT_EQ(r.status, 0) << r.out;
  const auto j = json::parse(r.out);
  const double meff = M_PI / 12;
  EXPECT_NEAR(j["contact_time"].get<double>(), M_PI / std::sqrt(2e5 / meff - 625), 1e-12);
  EXPECT_NEAR(j["dt_max"].get<double>(), j["contact_time_undamped"].get<double>() / 50, 1e-12);
  EXPECT_EQ(j["verdict"], "ok");
  // A step above t_c/10 is refused with exit status 3.
  EXPECT_EQ(run_csd("stability --model hooke --kn 2e5 --gamma-n 50 --dt 1e-2").status, 3);
}

TEST(Cli, TableAndPlot) {
  const auto run = run_csd("run " + data("series.txt") + " --csv --shape circle --W 5 --L 3.5");
  ASSERT_EQ(run.status, 0);
  TempFile tf(run.out, ".csv");
  const auto t = run_csd("table " + tf.path());
  EXPECT_EQ(t.status, 0);
  EXPECT_NE(t.out.find("| Circle | 5 | 3.5 |"), std::string::npos) << t.out;
  const auto s = run_csd("table --shapes " + tf.path());
  EXPECT_NE(s.out.find("| Circle | 0.353 ± 0.005 | 0.361 ± 0.0097 |"), std::string::npos) << s.out;
  const std::string dir = ::testing::TempDir();
  const auto p = run_csd("plot " + tf.path() + " --out " + dir);
  ASSERT_EQ(p.status, 0) << p.out;
  for (const char *f : {"dfdt_vs_Q.png", "dfdt_vs_Q.svg", "q_dfdt_vs_L_circle.png"})
    EXPECT_NE(p.out.find(f), std::string::npos) << p.out;
  FILE *png = std::fopen((dir + "/dfdt_vs_Q.png").c_str(), "rb");
  ASSERT_NE(png, nullptr);
  unsigned char sig[4] = {0, 0, 0, 0};
  EXPECT_EQ(std::fread(sig, 1, 4, png), 4u);
  std::fclose(png);
  EXPECT_EQ(sig[1], 'P'); // \x89PNG
}

TEST(Cli, ConvergenceWithLog) {
  const auto r = run_csd("convergence " + data("series.txt") + " --log " + data("log.lammps") +
                         " --steps 4 --json");
  ASSERT_EQ(r.status, 0) << r.out;
  const auto j = json::parse(r.out);
  const auto &pts = j["runs"][0]["points"];
  ASSERT_EQ(pts.size(), 4u);
  // The last run of log.lammps took loop_seconds for 150000 steps of 2e-4: wall time grows
  // with the span, and the error of dF/dt shrinks.
  EXPECT_GT(pts[3]["wall_seconds"].get<double>(), pts[0]["wall_seconds"].get<double>());
  EXPECT_LT(pts[3]["dFdt_err"].get<double>(), pts[0]["dFdt_err"].get<double>());
}

// Issue 17: every option value csd cannot use is refused by the parser with exit status 2 and a
// message naming the option, before any file is read.
TEST(Cli, OptionValuesAreValidated) {
  const std::string run = "run " + data("series.txt") + " ";
  for (const auto &[args, option] : std::vector<std::pair<std::string, std::string>>{
           {run + "--force-sign 5", "--force-sign"},
           {run + "--clog-time 0", "--clog-time"},
           {run + "--clog-time -1", "--clog-time"},
           {run + "--tmin nan", "--tmin"},
           {run + "--tmax inf", "--tmax"},
           {run + "--t0 nan", "--t0"},
           {run + "--W -3", "--W"},
           {run + "--W nan", "--W"},
           {run + "--L -1", "--L"},
           {run + "--dt 0", "--dt"},
           {run + "--mass-per-grain nan", "--mass-per-grain"},
           {"convergence " + data("series.txt") + " --steps 100000", "--steps"},
           {"convergence " + data("series.txt") + " --steps 0", "--steps"},
           {"stability --kn 2e5 --gamma-n nan", "--gamma-n"},
           {"stability --kn inf --gamma-n 1", "--kn"},
           {"fit " + data("series.txt") + " --g 0", "--g"}}) {
    const auto r = run_csd(args, true);
    EXPECT_EQ(r.status, 2) << args << "\n" << r.out;
    EXPECT_NE(r.out.find(option), std::string::npos) << args << "\n" << r.out;
  }
  const auto ok = run_csd(run + "--force-sign -1 --clog-time 2 --json");
  EXPECT_EQ(ok.status, 0) << ok.out;
}

// Two output formats at once are refused by the parser (exit 2, both flags named), not one of
// them silently picked.
TEST(Cli, OutputFormatsExcludeEachOther) {
  const std::string series = data("series.txt");
  TempFile runs(run_csd("run " + series + " --csv --shape circle --W 5 --L 3.5").out, ".csv");
  for (const auto &[args, a, b] : std::vector<std::array<std::string, 3>>{
           {"run " + series + " --json --csv", "--json", "--csv"},
           {"run " + series + " --markdown --json", "--markdown", "--json"},
           {"fit " + runs.path() + " --csv --markdown", "--csv", "--markdown"},
           {"convergence " + series + " --csv --json", "--csv", "--json"}}) {
    const auto r = run_csd(args, true);
    EXPECT_EQ(r.status, 2) << args << "\n" << r.out;
    EXPECT_NE(r.out.find(a), std::string::npos) << args << "\n" << r.out;
    EXPECT_NE(r.out.find(b), std::string::npos) << args << "\n" << r.out;
    EXPECT_NE(r.out.find("excludes"), std::string::npos) << args << "\n" << r.out;
  }
  EXPECT_EQ(run_csd("fit " + runs.path() + " --markdown").status, 0);
}

// Option values the subcommands once checked by hand, after reading their input, now refused by
// the parser: exit 2, the option named, before any file is read (the files here do not exist,
// so a check after reading would fail on them instead).
TEST(Cli, NamesAndNeedsAreCheckedByTheParser) {
  const std::string none = data("no-such-file.csv");
  for (const auto &[args, option] : std::vector<std::pair<std::string, std::string>>{
           {"table " + none + " --format xml", "--format"},
           {"stability --kn 2e5 --gamma-n 50 --model hook", "--model"},
           {"stability --kn 2e5 --gamma-n 50 --partner floor", "--partner"},
           {"run " + none + " --shape hexagon", "--shape"},
           {"convergence " + none + " --shape hexagon", "--shape"},
           {"fit " + none + " --target-error 0.01", "--target-error requires --walltimes"},
           {"fit " + none + " --error-curve c.csv", "--error-curve requires --walltimes"},
           // CLI11's positive check let NaN through, into a failed replica fit (exit 1)
           {"replicas " + data("series.txt") + " --g nan", "--g"},
           {"replicas " + data("series.txt") + " --min-grains inf", "--min-grains"}}) {
    const auto r = run_csd(args, true);
    EXPECT_EQ(r.status, 2) << args << "\n" << r.out;
    EXPECT_NE(r.out.find(option), std::string::npos) << args << "\n" << r.out;
  }
  const auto s = run_csd("stability --kn 2e5 --gamma-n 50 --model hooke --partner wall --json");
  ASSERT_EQ(s.status, 0) << s.out;
  EXPECT_EQ(json::parse(s.out)["partner"], "wall");
  EXPECT_EQ(run_csd("table " + none + " --format json", true).status, 1); // no such file
}

// -o into a directory that does not exist: the same message and exit status in every
// subcommand (replicas and fit --error-curve said 2, the others 1).
TEST(Cli, UnwritableOutputIsOneError) {
  std::string csv = "source,shape,W,L,seed,tmin,tmax,Q,Q_err,dFdt,dFdt_err\n"; // three replicas
  for (int seed : {1, 2, 3})
    csv += "r" + std::to_string(seed) + ",circle,6,3," + std::to_string(seed) + ",0,50," +
           std::to_string(10 + 0.1 * seed) + ",0.1," + std::to_string(-1.5 - 0.02 * seed) +
           ",0.05\n";
  TempFile runs(csv, ".csv");
  TempFile walltimes("scene\twall_s\nr1\t60\n", ".tsv");
  const std::string bad = ::testing::TempDir() + "no-such-dir/out.txt";
  for (const std::string &args :
       {"run " + data("series.txt") + " --shape circle --csv -o " + bad,
        "fit " + runs.path() + " -o " + bad, "table " + runs.path() + " -o " + bad,
        "replicas " + runs.path() + " -o " + bad,
        "fit " + runs.path() + " --walltimes " + walltimes.path() + " --error-curve " + bad}) {
    const auto r = run_csd(args, true);
    EXPECT_EQ(r.status, 1) << args << "\n" << r.out;
    EXPECT_NE(
        r.out.find("csd: error: Cannot write " + bad + "; check that the output directory exists."),
        std::string::npos)
        << args << "\n"
        << r.out;
  }
  EXPECT_EQ(run_csd("replicas " + runs.path()).status, 0); // the table itself is fine
}

// csd packing writes the table csd fit --packing reads: three replicas of a circle whose dF/dt
// spread (sd 0.2 of 1.6, 12 %) is four times their errors (0.05) get a packing sd near that,
// and the fit's statistical C_SD error grows by it (without the packing it is the error bars').
TEST(Cli, PackingTableWidensTheFit) {
  std::string csv = "source,shape,W,L,seed,tmin,tmax,Q,Q_err,dFdt,dFdt_err\n";
  const double dfdt[] = {-1.4, -1.6, -1.8};
  for (int seed : {1, 2, 3})
    csv += fmt::format("r{},circle,6,3,{},0,50,{},0.1,{},0.05\n", seed, seed, 9.9 + 0.1 * seed,
                       dfdt[seed - 1]);
  TempFile runs(csv, ".csv");
  TempFile table("", ".csv");
  ASSERT_EQ(run_csd("packing " + runs.path() + " --csv -o " + table.path()).status, 0);
  const auto pack = csd::read_packing_csv(table.path());
  ASSERT_EQ(pack.size(), 2u); // circle and all
  EXPECT_EQ(pack[0].shape, "circle");
  EXPECT_NEAR(pack[0].dFdt.value, std::sqrt(0.04 - 0.0025) / 1.6, 0.01);
  const auto own = json::parse(run_csd("fit " + runs.path() + " --json").out)["circle"];
  const auto total = json::parse(
      run_csd("fit " + runs.path() + " --json --packing " + table.path()).out)["circle"];
  EXPECT_GT(total["csd_err_stat"].get<double>(), 3 * own["csd_err_stat"].get<double>());
  const auto bad = run_csd("fit " + runs.path() + " --packing " + runs.path(), true);
  EXPECT_NE(bad.status, 0);
  EXPECT_NE(bad.out.find("no column 'scenes'"), std::string::npos) << bad.out; // named
}

TEST(Cli, StiffDampingIsRefusedFast) {
  const auto r = run_csd("stability --kn 2e5 --gamma-n 1e12", true);
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("overdamps the Hertz contact"), std::string::npos) << r.out;
}

// A series whose title names no shape: a named warning and shape "unknown", which beverloo does
// not take for a no-obstacle run and fit lists as left out.
TEST(Cli, RunWithoutShapeIsUnknownNotNone) {
  const auto r = run_csd("run " + data("series.txt") + " --csv", true);
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("csd: warning: " + data("series.txt") + ": no shape"), std::string::npos)
      << r.out;
  TempFile csv(run_csd("run " + data("series.txt") + " --csv").out, ".csv");
  EXPECT_EQ(csd::read_runs(csv.path()).front().meta.shape, csd::kUnknownShape);
  const auto b = run_csd("beverloo " + csv.path(), true);
  EXPECT_EQ(b.status, 1);
  EXPECT_NE(b.out.find("No run with shape \"none\""), std::string::npos) << b.out;
  const auto f = run_csd("fit " + csv.path(), true);
  EXPECT_EQ(f.status, 0) << f.out;
  EXPECT_NE(f.out.find("unknown: left out " + data("series.txt") + ": its shape is unknown"),
            std::string::npos)
      << f.out;
}

TEST(Cli, DumpWithoutTheObstacleTypeIsAnError) {
  const auto r = run_csd(
      "run --dump " + data("dump.txt.gz") + " --exit-y 0 --obstacle-type 9 --shape circle", true);
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(r.out.find("csd: error: " + data("dump.txt.gz") +
                       ":1: the frame holds no atom of the obstacle (--obstacle-type 9)"),
            std::string::npos)
      << r.out;
}

// `csd run` on a series cut inside a line: exit 1 with the file and the cut line; a cut at a
// line end still gives a result.
TEST(Cli, RunOnACutSeriesNamesTheCutLine) {
  std::ifstream in(data("series.txt"));
  std::string full((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  for (const std::size_t n : {std::size_t{70}, std::size_t{5000}, std::size_t{120001}}) {
    const std::string prefix = full.substr(0, n);
    TempFile tf(prefix);
    const auto line = std::count(prefix.begin(), prefix.end(), '\n') + 1;
    const auto r = run_csd("run " + tf.path() + " --shape circle", true);
    EXPECT_EQ(r.status, 1) << r.out;
    EXPECT_NE(r.out.find("csd: error: " + tf.path() + ":" + std::to_string(line) +
                         ": the file ends inside this line"),
              std::string::npos)
        << r.out;
  }
  TempFile whole_lines(full.substr(0, full.find('\n', 120001) + 1));
  EXPECT_EQ(run_csd("run " + whole_lines.path() + " --shape circle --json").status, 0);
}

// csd causes: NAME=FILE specs, the CSV's rows, and a malformed spec refused with what to write.
TEST(Cli, CausesFromVariantFiles) {
  auto table = [](double c) {
    std::string csv = "source,shape,W,L,seed,tmin,tmax,Q,Q_err,dFdt,dFdt_err\n";
    for (double q : {8.0, 12.0, 20.0})
      csv += "r" + std::to_string(int(q)) + ",bar8,6," + std::to_string(q) + ",1,0,50," +
             std::to_string(q) + ",0.05," + std::to_string(-c * q * 0.5235987755982988) + ",0.2\n";
    return csv;
  };
  TempFile a(table(0.3), ".csv"), b(table(0.36), ".csv");
  const auto r = run_csd("causes default=" + a.path() + " wide=" + b.path() + " --csv");
  ASSERT_EQ(r.status, 0) << r.out;
  const auto at = r.out.find("\nbar8,wide,6,3,");
  ASSERT_NE(at, std::string::npos) << r.out;
  std::vector<std::string> cell;
  std::istringstream line(r.out.substr(at + 1, r.out.find('\n', at + 1) - at - 1));
  for (std::string c; std::getline(line, c, ',');)
    cell.push_back(c);
  ASSERT_EQ(cell.size(), 14u) << r.out;
  EXPECT_NEAR(std::stod(cell[4]), 0.36, 1e-6); // csd (std::to_string keeps 6 decimals)
  EXPECT_EQ(cell[6], "0.324");                 // bar8's simulation value in the paper
  EXPECT_NEAR(std::stod(cell[9]), 0.30, 1e-6); // the default on the same seeds
  EXPECT_EQ(cell[11], "seeds");
  EXPECT_NEAR(std::stod(cell[12]), 0.06, 1e-6); // the shift
  const auto bad = run_csd("causes default" + a.path(), true);
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.out.find("is not NAME=FILE or NAME=FILE:BASE"), std::string::npos) << bad.out;
}
