// Runs of lmp_silo as child processes: bad input ends LAMMPS with a message naming the problem;
// 1 and 2 MPI ranks give the same count and force; a restart continues the count and force
// series; siloplugin.so loads into a LAMMPS built with the PLUGIN package.
#include "silo_test.h"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

using namespace silotest;

namespace {

struct BadInput {
  const char *what;
  const char *lines; // after the header, with an empty group obs defined
  const char *message;
};

const BadInput BAD[] = {
    {"unknown shape", "fix o obs obstacle blob 17 5 8 type 2",
     "fix obstacle: unknown shape 'blob' (use circle, ellipse, triangle, itriangle, bar, "
     "polygon or floor)"},
    {"missing type", "fix o obs obstacle circle 17 5 8",
     "fix obstacle: missing required keyword 'type'"},
    {"negative width", "fix o obs obstacle circle 17 5 -8 type 2",
     "fix obstacle: circle: width must be positive"},
    {"too few args", "fix o obs obstacle ellipse 17 5 8 type 2",
     "fix obstacle: shape ellipse needs 4 numbers (xc ylow width height); argument 4 is 'type'"},
    {"W wider than box", "fix o obs obstacle floor 0 40 type 2",
     "fix obstacle: floor: exit width W = 40.000000 is wider than the box (34.000000)"},
    {"outside the box", "fix o obs obstacle circle 2 5 8 type 2",
     "fix obstacle: the circle's grains span x = [-2, 6], outside the box [0, 34]"},
    {"above the box", "fix o obs obstacle bar 17 39.5 6 type 2",
     "fix obstacle: the bar's grains span y = [39.5, 40.5], outside the box"},
    {"overlap", "create_atoms 1 single 17 5.7 0\nfix o obs obstacle circle 17 5 8 type 2",
     "fix obstacle: 1 existing atom(s) overlap the circle's grains (one at x = 17, y = 5.7)"},
    {"bad type", "fix o obs obstacle circle 17 5 8 type 7",
     "fix obstacle: type 7 is not between 1 and 2"},
    {"unknown keyword", "fix o obs obstacle circle 17 5 8 type 2 colour red",
     "fix obstacle: unknown keyword 'colour'"},
    {"spacing too wide", "fix o obs obstacle circle 17 5 8 type 2 spacing 1.5",
     "fix obstacle: circle: spacing must be positive and at most one grain diameter"},
    {"integrated obstacle",
     "fix o obs obstacle circle 17 5 8 type 2\nfix nve all nve/sphere\nrun 0",
     "fix obstacle: fix nve (nve/sphere) integrates 44 grains of obstacle o"},
    {"fix freeze", "fix o obs obstacle circle 17 5 8 type 2\nfix fr obs freeze\nrun 0",
     "fix obstacle: fix fr is a fix freeze"},
    {"outflow without yexit", "fix out all outflow", "fix outflow: missing yexit"},
    {"outflow bad xrange", "fix out all outflow 0 xrange 5 1", "fix outflow: xrange needs x1 < x2"},
    {"outflow bad keyword", "fix out all outflow 0 speed 2",
     "fix outflow: unknown keyword 'speed'"},
};

// A deterministic flowing scene: grains below a bar drain through the exit at once, grains
// above it load it at once, so counts and loads are non-zero within the first time unit.
const char *OBSTACLES = "fix floor floor obstacle floor 0 10 type 2\n"
                        "fix obs obs obstacle bar 17 12 10 type 2\n";
const char *MOTION =
    "fix nve flow nve/sphere\n"
    "fix grav flow gravity 1.0 vector 0 -1 0\n"
    "fix walls flow wall/gran hertz/history 2e5 NULL 158 NULL 0.5 1 xplane 0 34\n"
    "fix 2d all enforce2d\n"
    "fix out flow outflow 0 delete 2\n"
    "timestep 2e-4\n"
    "thermo_style custom step f_out[1] f_out[2] f_obs[1] f_obs[2] f_obs[3] f_obs[4]\n"
    "thermo_modify format float %.15g\n"
    "thermo 1000\n";

std::string flowing_scene(const std::string &tail) {
  return silo_header() + "group floor empty\ngroup obs empty\n" + OBSTACLES +
         "lattice sq 0.8\n"
         "region below block 1 33 1 11 -0.5 0.5 units box\n"
         "region above block 1 33 13.6 24 -0.5 0.5 units box\n"
         "create_atoms 1 region below\n"
         "create_atoms 1 region above\n"
         "group flow subtract all silo_frozen\n" +
         MOTION + tail;
}

// Thermo rows (step, values...) from a LAMMPS screen output.
std::vector<std::vector<double>> thermo_rows(const std::string &out) {
  std::vector<std::vector<double>> rows;
  std::istringstream in(out);
  std::string line;
  bool on = false;
  while (std::getline(in, line)) {
    if (line.rfind("Step", 0) == 0 || line.find(" Step ") != std::string::npos) {
      on = true;
      continue;
    }
    if (line.rfind("Loop time", 0) == 0) on = false;
    if (!on) continue;
    std::istringstream ls(line);
    std::vector<double> row;
    double v;
    while (ls >> v)
      row.push_back(v);
    if (row.size() == 7) rows.push_back(row);
  }
  return rows;
}

} // namespace

TEST(Errors, EveryBadArgumentNamesTheProblem) {
  for (const auto &bad : BAD) {
    const Result r = run_lmp_silo(silo_header() + "group obs empty\n" + bad.lines + "\n");
    EXPECT_NE(r.status, 0) << bad.what;
    // LAMMPS 4 Feb 2025's granular pair styles refuse a second fix freeze themselves, in their
    // init, before fix obstacle's; 29 Sep 2021 has no such message
    const bool lammps_refused =
        bad.what == std::string("fix freeze") &&
        r.output.find("ERROR: Only one fix freeze command at a time allowed") != std::string::npos;
    EXPECT_TRUE(lammps_refused ||
                r.output.find(std::string("ERROR: ") + bad.message) != std::string::npos)
        << bad.what << ":\n"
        << r.output.substr(r.output.size() > 600 ? r.output.size() - 600 : 0);
  }
}

TEST(Mpi, OneAndTwoRanksGiveTheSameCountAndForce) {
  const std::string scene = flowing_scene("run 10000\n");
  const Result one = run_lmp_silo(scene, 1);
  const Result two = run_lmp_silo(scene, 2);
  ASSERT_EQ(one.status, 0) << one.output;
  ASSERT_EQ(two.status, 0) << two.output;
  const auto a = thermo_rows(one.output), b = thermo_rows(two.output);
  ASSERT_EQ(a.size(), 11u);
  ASSERT_EQ(b.size(), a.size());
  EXPECT_GT(a.back()[1], 0.0) << "no grain left: the test would not test counting";
  EXPECT_LT(a.back()[4], 0.0) << "the obstacle carries no load: the test would not test force";
  for (size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k][1], b[k][1]) << "count at step " << a[k][0];
    EXPECT_EQ(a[k][2], b[k][2]) << "mass at step " << a[k][0];
    for (int c = 3; c <= 5; ++c) // summation order differs between rank counts
      EXPECT_NEAR(a[k][c], b[k][c], 1e-9 * (1.0 + std::fabs(a[k][c]))) << "step " << a[k][0];
    EXPECT_EQ(a[k][6], b[k][6]) << "contacts at step " << a[k][0];
  }
}

TEST(Restart, CountAndForceSeriesContinueAcrossReadRestart) {
  const std::string dir = write_temp("keep", "");
  const std::string d = dir.substr(0, dir.rfind('/'));
  const Result whole =
      run_lmp_silo(flowing_scene("run 10000\nwrite_restart " + d + "/half.restart\nrun 5000\n"));
  ASSERT_EQ(whole.status, 0) << whole.output;
  // the continuation: same styles re-issued after read_restart, as a user would
  const std::string cont =
      "read_restart " + d + "/half.restart\n" + silo_pair() + OBSTACLES + MOTION + "run 5000\n";
  const Result rest = run_lmp_silo(cont);
  ASSERT_EQ(rest.status, 0) << rest.output;
  EXPECT_NE(rest.output.find("group obs already holds 19 grains; building none"),
            std::string::npos);
  const auto a = thermo_rows(whole.output), b = thermo_rows(rest.output);
  ASSERT_EQ(a.size(), 11u + 6u); // two runs: 0..10000 and 10000..15000
  ASSERT_EQ(b.size(), 6u);
  EXPECT_GT(a[10][1], 0.0) << "nothing counted before the restart: the test would not test it";
  for (size_t k = 0; k < b.size(); ++k) {
    const auto &ref = a[11 + k];
    ASSERT_EQ(ref[0], b[k][0]);
    EXPECT_EQ(ref[1], b[k][1]) << "count at step " << ref[0];
    EXPECT_EQ(ref[2], b[k][2]) << "mass at step " << ref[0];
    for (int c = 3; c <= 5; ++c)
      EXPECT_NEAR(ref[c], b[k][c], 1e-6 * (1.0 + std::fabs(ref[c]))) << "step " << ref[0];
  }
}

TEST(Plugin, LoadsIntoLammpsWithThePluginPackage) {
  if (std::string(SILO_PLUGIN_LMP).empty())
    GTEST_SKIP() << "no LAMMPS with PLUGIN given (configure with -DSILO_PLUGIN_LMP=...)";
  const std::string in = write_temp("in.plugin", std::string("plugin load ") + SILO_PLUGIN_SO +
                                                     "\n" + flowing_scene("run 5000\n"));
  const std::string dir = in.substr(0, in.rfind('/'));
  const Result r = run("cd " + dir + " && " + SILO_PLUGIN_LMP + " -nocite -in " + in);
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("Loading plugin: frozen-grain obstacle"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("fix obstacle obs: built a bar of 19 grains"), std::string::npos);
  // the same scene in lmp_silo gives the same numbers
  const Result ref = run_lmp_silo(flowing_scene("run 5000\n"));
  const auto a = thermo_rows(r.output), b = thermo_rows(ref.output);
  ASSERT_EQ(a.size(), 6u);
  ASSERT_EQ(b.size(), a.size());
  for (size_t k = 0; k < a.size(); ++k)
    for (int c = 1; c <= 6; ++c)
      EXPECT_EQ(a[k][c], b[k][c]) << "step " << a[k][0];
}
