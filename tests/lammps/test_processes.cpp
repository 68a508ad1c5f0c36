// Runs of lmp_silo as child processes: bad input ends LAMMPS with a message naming the problem;
// a restart continues the count and force series (1 to 4 MPI ranks: test_mpi.cpp); siloplugin.so
// loads into a LAMMPS built with the PLUGIN package.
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
     "fix obstacle: circle: spacing must be between 0.01 and 1 grain diameter"},
    {"spacing too close", "fix o obs obstacle circle 17 5 8 type 2 spacing 1e-9",
     "fix obstacle: circle: spacing must be between 0.01 and 1 grain diameter (at most one, so "
     "that no grain can pass between two outline grains), got 0.000000"},
    {"polygon count overflow", "fix o obs obstacle polygon 1073741823 13 3 21 3 17 9.93 type 2",
     "fix obstacle: polygon 1073741823 needs 2 N = 2147483646 vertex coordinates, got 8"},
    {"negative thickness", "fix o obs obstacle bar 17 5 6 thickness -1 type 2",
     "fix obstacle: thickness must be positive (at least one diameter), got -1"},
    {"two obstacles, one group",
     "fix o obs obstacle circle 17 5 8 type 2\nfix o2 obs obstacle circle 17 20 8 type 2",
     "fix obstacle o2: group obs already holds the grains of fix obstacle o"},
    {"a group of moving grains",
     "create_atoms 1 single 17 25 0\ngroup mv id 1\nfix o mv obstacle circle 17 5 8 type 2",
     "fix obstacle o: group mv holds 1 atom(s) not of type 2"},
    {"a group of too few grains",
     "create_atoms 2 single 17 25 0\ngroup mv id 1\nfix o mv obstacle circle 17 5 8 type 2",
     "fix obstacle o: group mv holds 1 atom(s) but this circle has 44 grains"},
    {"unfixed obstacle", "fix o obs obstacle circle 17 5 8 type 2\nunfix o\nrun 0",
     "fix freeze/silo: 44 frozen grain(s) belong to no fix obstacle"},
    {"obstacle replaced on another group",
     "fix o obs obstacle circle 17 5 8 type 2\ngroup obs2 empty\n"
     "fix o obs2 obstacle bar 17 20 6 type 2\nrun 0",
     "fix freeze/silo: 44 frozen grain(s) belong to no fix obstacle"},
    {"outflow above the box", "fix out all outflow 50",
     "fix outflow: exit plane yexit = 50 is outside the box (y from -20 to 40)"},
    {"outflow deletes below the box", "fix out all outflow 0 delete 30",
     "fix outflow: the deletion plane yexit - dy = -30 is not above the box bottom y = -20"},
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
// above it load it at once, so counts and loads are non-zero within the first time unit; the
// integrator and walls those of the pair style (motion).
const char *OBSTACLES = "fix floor floor obstacle floor 0 10 type 2\n"
                        "fix obs obs obstacle bar 17 12 10 type 2\n";
std::string motion(const std::string &pair) {
  return silo_motion(pair) +
         "fix out flow outflow 0 delete 2\n"
         "timestep 2e-4\n"
         "thermo_style custom step f_out[1] f_out[2] f_obs[1] f_obs[2] f_obs[3] f_obs[4]\n"
         "thermo_modify format float %.15g\n"
         "thermo 1000\n";
}

std::string flowing_scene(const std::string &tail, const std::string &pair = STOCK_PAIR) {
  return silo_header(34.0, -20.0, 40.0, pair) + "group floor empty\ngroup obs empty\n" + OBSTACLES +
         "lattice sq 0.8\n"
         "region below block 1 33 1 11 -0.5 0.5 units box\n"
         "region above block 1 33 13.6 24 -0.5 0.5 units box\n"
         "create_atoms 1 region below\n"
         "create_atoms 1 region above\n"
         "group flow subtract all silo_frozen\n" +
         motion(pair) + tail;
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

class Restart : public PairStyleTest {};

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

TEST_P(Restart, CountAndForceSeriesContinueAcrossReadRestart) {
  const std::string dir = write_temp("keep", "");
  const std::string d = dir.substr(0, dir.rfind('/'));
  const Result whole = run_lmp_silo(
      flowing_scene("run 10000\nwrite_restart " + d + "/half.restart\nrun 5000\n", GetParam()));
  ASSERT_EQ(whole.status, 0) << whole.output;
  // the continuation: same styles re-issued after read_restart, as a user would
  const std::string cont = "read_restart " + d + "/half.restart\n" + silo_pair(GetParam()) +
                           OBSTACLES + motion(GetParam()) + "run 5000\n";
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

SILO_FOR_EACH_PAIR(Restart);

TEST(Plugin, LoadsIntoLammpsWithThePluginPackage) {
  if (std::string(SILO_PLUGIN_LMP).empty())
    GTEST_SKIP() << "no LAMMPS with PLUGIN given (configure with -DSILO_PLUGIN_LMP=...)";
  const std::string in = write_temp("in.plugin", std::string("plugin load ") + SILO_PLUGIN_SO +
                                                     "\ncontact_time tc kn 2e5 v 1\n" +
                                                     flowing_scene("run 5000\n", PAIR_2D));
  const std::string dir = in.substr(0, in.rfind('/'));
  const Result r = run("cd " + dir + " && " + SILO_PLUGIN_LMP + " -nocite -in " + in);
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("Loading plugin: frozen-grain obstacle"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("Loading plugin: gran/hertz/history with a contact kernel"),
            std::string::npos);
  EXPECT_NE(r.output.find("fix obstacle obs: built a bar of 19 grains"), std::string::npos);
  EXPECT_NE(r.output.find("contact_time: tc = "), std::string::npos) << r.output;
  // the same scene in lmp_silo gives the same numbers
  const Result ref = run_lmp_silo(flowing_scene("run 5000\n", PAIR_2D));
  const auto a = thermo_rows(r.output), b = thermo_rows(ref.output);
  ASSERT_EQ(a.size(), 6u);
  ASSERT_EQ(b.size(), a.size());
  for (size_t k = 0; k < a.size(); ++k)
    for (int c = 1; c <= 6; ++c)
      EXPECT_EQ(a[k][c], b[k][c]) << "step " << a[k][0];
}
